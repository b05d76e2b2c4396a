// The world block of a scenario file (docs/scenario.md): bounds and obstacles.
#include <algorithm>
#include <cmath>

#include "tensegrone/io/detail/scenario_reader.hpp"

namespace tensegrone::io::detail {

void ScenarioReader::readWorld(const YNode& n) {
  Fields f(r_, n);
  if (const YNode* b = f.require("bounds")) readBounds(*b);
  if (const YNode* g = f.get("ground")) {
    std::string v;
    if (r_.choice(*g, {"rollable", "none"}, v)) s_.world.ground_rollable = v == "rollable";
  }
  if (const YNode* o = f.get("obstacles")) readObstacles(*o);
  f.finish();
}

void ScenarioReader::readBounds(const YNode& n) {
  Fields f(r_, n);
  const YNode* lo = f.require("min");
  const YNode* hi = f.require("max");
  f.finish();
  if (lo == nullptr || hi == nullptr) return;
  const bool lo_ok = r_.vec3(*lo, s_.world.bounds.min);  // both read, so both report faults
  const bool hi_ok = r_.vec3(*hi, s_.world.bounds.max);
  if (lo_ok && hi_ok) increasing(*lo, *hi, s_.world.bounds.min, s_.world.bounds.max, 3);
}

// hi[i] > lo[i] for each axis, faulting at hi's item.
bool ScenarioReader::increasing(const YNode& lo_node, const YNode& hi_node, const Vec3& lo,
                                const Vec3& hi, int axes) {
  bool ok = true;
  for (int i = 0; i < axes; ++i) {
    if (hi[i] > lo[i]) continue;
    const std::string lo_name = lo_node.path.substr(lo_node.path.find_last_of('.') + 1);
    r_.fault(hi_node.items[i], "must be > " + lo_name + "[" + std::to_string(i) + "] (" +
                                   describe(lo_node.items[i]) + "), got " +
                                   describe(hi_node.items[i]));
    ok = false;
  }
  return ok;
}

void ScenarioReader::readObstacles(const YNode& n) {
  if (!r_.list(n, 0, kMaxObstacles)) return;
  s_.world.obstacles.resize(n.items.size());
  for (std::size_t i = 0; i < n.items.size(); ++i) readObstacle(n.items[i], s_.world.obstacles[i]);
}

void ScenarioReader::readObstacle(const YNode& n, Obstacle& o) {
  Fields f(r_, n);
  if (!f.ok()) return;
  std::string type;
  const YNode* t = f.require("type");
  if (t == nullptr || !r_.choice(*t, {"box", "cylinder", "prism", "sphere"}, type)) {
    return;  // without a type, which keys belong is unknown: no unknown-key faults
  }
  if (type == "box") readBox(f, o);
  if (type == "cylinder") readCylinder(f, o);
  if (type == "prism") readPrism(f, o);
  if (type == "sphere") readSphere(f, o);
  f.finish();
}

void ScenarioReader::readBox(Fields& f, Obstacle& o) {
  o.type = ShapeType::kBox;
  if (const YNode* c = f.require("center")) r_.vec3(*c, o.center);
  if (const YNode* s = f.require("size")) readPositive3(*s, o.size);
  if (const YNode* y = f.get("yaw_deg")) r_.coordinate(*y, o.yaw_deg);
  readTop(f, o);
}

void ScenarioReader::readCylinder(Fields& f, Obstacle& o) {
  o.type = ShapeType::kCylinder;
  Vec2 c = Vec2::Zero();
  if (const YNode* n = f.require("center"); n && r_.vec2(*n, c)) o.center = Vec3(c.x(), c.y(), 0);
  if (const YNode* n = f.require("radius")) r_.positive(*n, o.radius);
  if (const YNode* n = f.require("z")) readZRange(*n, o);
  readTop(f, o);
}

void ScenarioReader::readPrism(Fields& f, Obstacle& o) {
  o.type = ShapeType::kPrism;
  if (const YNode* n = f.require("polygon")) readPolygon(*n, o.polygon);
  if (const YNode* n = f.require("z")) readZRange(*n, o);
  readTop(f, o);
}

void ScenarioReader::readSphere(Fields& f, Obstacle& o) {
  o.type = ShapeType::kSphere;
  if (const YNode* n = f.require("center")) r_.vec3(*n, o.center);
  if (const YNode* n = f.require("radius")) r_.positive(*n, o.radius);
  if (const YNode* n = f.get("top")) {
    std::string v;
    if (r_.choice(*n, {"none"}, v)) return;  // a sphere has no flat top
  }
}

void ScenarioReader::readTop(Fields& f, Obstacle& o) {
  std::string v;
  if (const YNode* n = f.get("top"); n && r_.choice(*n, {"rollable", "none"}, v)) {
    o.top_rollable = v == "rollable";
  }
}

void ScenarioReader::readPositive3(const YNode& n, Vec3& out) {
  if (!r_.list(n, 3, 3)) return;
  for (int i = 0; i < 3; ++i) r_.positive(n.items[i], out[i]);
}

void ScenarioReader::readZRange(const YNode& n, Obstacle& o) {
  Vec2 z = Vec2::Zero();
  if (!r_.vec2(n, z)) return;
  o.z_min = z.x();
  o.z_max = z.y();
  if (!(z.y() > z.x())) {
    r_.fault(n.items[1],
             "must be > z[0] (" + describe(n.items[0]) + "), got " + describe(n.items[1]));
  }
}

void ScenarioReader::readPolygon(const YNode& n, std::vector<Vec2>& poly) {
  if (!r_.list(n, 3, kMaxPolygonVertices)) return;
  poly.assign(n.items.size(), Vec2::Zero());
  // Whether it is simple with non-zero area is verify::checkScenario's rule.
  for (std::size_t i = 0; i < n.items.size(); ++i) r_.vec2(n.items[i], poly[i]);
}

}  // namespace tensegrone::io::detail
