#include "tensegrone/sim/symmetry.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace tensegrone::sim {

FaceNodes Symmetry::face(const FaceNodes& f) const {
  FaceNodes r{node[f[0]], node[f[1]], node[f[2]]};
  std::sort(r.begin(), r.end());
  return r;
}

std::vector<Symmetry> bodySymmetries(const Tensegrity& body) {
  const auto& x = body.nodesBody();
  constexpr int n = Tensegrity::kNodes;
  const double tol = 1e-9 * body.rodLength();
  const auto dist = [&](int a, int b) { return (x[a] - x[b]).norm(); };
  std::vector<Symmetry> out;
  std::array<int, n> perm{};
  std::array<bool, n> used{};
  // Depth-first over images of nodes 0..11, pruned by every distance to the nodes placed so far.
  std::function<void(int)> place = [&](int i) {
    if (i == n) {
      Symmetry s;
      s.node = perm;
      const auto& cables = Tensegrity::cables();
      for (std::size_t c = 0; c < cables.size(); ++c) {
        const int a = perm[cables[c][0]], b = perm[cables[c][1]];
        for (std::size_t d = 0; d < cables.size(); ++d)
          if ((cables[d][0] == a && cables[d][1] == b) || (cables[d][0] == b && cables[d][1] == a))
            s.cable_map[c] = static_cast<int>(d);
      }
      out.push_back(s);
      return;
    }
    for (int img = 0; img < n; ++img) {
      if (used[img]) continue;
      bool ok = true;
      for (int j = 0; j < i && ok; ++j) ok = std::abs(dist(i, j) - dist(img, perm[j])) <= tol;
      if (!ok) continue;
      perm[i] = img;
      used[img] = true;
      place(i + 1);
      used[img] = false;
    }
  };
  place(0);
  // Isometries keep cables only where a cable and a virtual edge differ in length (every shape
  // but the regular icosahedron): keep the permutations that map cables onto cables.
  std::vector<Symmetry> keep;
  for (const Symmetry& s : out) {
    bool cables_kept = true;
    for (const Edge& e : Tensegrity::cables())
      cables_kept &= Tensegrity::isCable(s.node[e[0]], s.node[e[1]]);
    if (cables_kept) keep.push_back(s);
  }
  return keep;
}

}  // namespace tensegrone::sim
