#include "tensegrone/core/guide_path.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone {

const char* toString(ShapeType t) {
  switch (t) {
    case ShapeType::kBox:
      return "box";
    case ShapeType::kCylinder:
      return "cylinder";
    case ShapeType::kPrism:
      return "prism";
    case ShapeType::kSphere:
      return "sphere";
  }
  return "box";
}

const char* toString(Mode m) { return m == Mode::kRoll ? "roll" : "fly"; }

std::pair<int, int> SourceMap::find(const std::string& path) const {
  // The nearest recorded ancestor: "a.b[2].c" falls back to "a.b[2]", "a.b", "a".
  std::string p = path;
  for (;;) {
    auto it = marks.find(p);
    if (it != marks.end()) return it->second;
    const auto cut = p.find_last_of(".[");
    if (cut == std::string::npos || cut == 0) return {0, 0};
    p.resize(cut);
  }
}

}  // namespace tensegrone
