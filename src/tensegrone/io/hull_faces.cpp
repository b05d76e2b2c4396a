// The hull's 20 faces as listed in shared/design/tensegrity.md; io uses only core, so it keeps its
// own table (tests/io checks it against a brute-force convex hull of the node positions).
#include <algorithm>

#include "tensegrone/io/scenario_yaml.hpp"

namespace tensegrone::io {

const std::array<FaceNodes, 20>& hullFaces() {
  static const std::array<FaceNodes, 20> faces = {{
      // closed (equilateral) faces
      {0, 4, 8},
      {0, 9, 10},
      {1, 2, 4},
      {1, 3, 10},
      {2, 5, 6},
      {3, 6, 11},
      {5, 7, 8},
      {7, 9, 11},
      // open (isosceles) faces
      {0, 4, 10},
      {0, 7, 8},
      {0, 7, 9},
      {1, 2, 6},
      {1, 3, 6},
      {1, 4, 10},
      {2, 4, 8},
      {2, 5, 8},
      {3, 9, 10},
      {3, 9, 11},
      {5, 6, 11},
      {5, 7, 11},
  }};
  return faces;
}

bool isHullFace(const FaceNodes& f) {
  const FaceNodes c = canonicalFace(f);
  const auto& all = hullFaces();
  return std::find(all.begin(), all.end(), c) != all.end();
}

}  // namespace tensegrone::io
