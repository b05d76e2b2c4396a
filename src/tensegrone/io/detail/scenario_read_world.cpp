// The world block of a scenario file (docs/scenario.md): bounds, a map file and obstacles.
#include <algorithm>
#include <cmath>
#include <memory>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/detail/scenario_reader.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/map_read.hpp"
#include "tensegrone/io/sha256.hpp"

namespace tensegrone::io::detail {

void ScenarioReader::readWorld(const YNode& n) {
  Fields f(r_, n);
  if (const YNode* b = f.require("bounds")) readBounds(*b);
  if (const YNode* g = f.get("ground")) {
    std::string v;
    if (r_.choice(*g, {"rollable", "none"}, v)) s_.world.ground_rollable = v == "rollable";
  }
  if (const YNode* m = f.get("map")) readMap(*m);
  if (const YNode* o = f.get("obstacles")) readObstacles(*o);
  f.finish();
}

// world.map (docs/scenario.md, docs/maps.md): the keys first, then the file, read once here so
// that the digest written into plans is of the bytes parsed.
void ScenarioReader::readMap(const YNode& n) {
  Fields f(r_, n);
  if (!f.ok()) return;
  MapSpec m;
  const YNode* file = f.require("file");
  if (const YNode* v = f.get("resolution_m")) r_.positive(*v, m.resolution_m);
  const auto probability = [&](const char* key, double& out) -> const YNode* {
    const YNode* v = f.get(key);
    if (v == nullptr || !r_.number(*v, out)) return nullptr;
    if (!(out >= 0.0 && out <= 1.0)) {
      r_.fault(*v, "must be a probability in [0, 1], got " + describe(*v));
      return nullptr;
    }
    return v;
  };
  const YNode* occupied = probability("occupied_threshold", m.occupied_threshold);
  const YNode* free = probability("free_threshold", m.free_threshold);
  if (occupied != nullptr && free != nullptr && m.free_threshold > m.occupied_threshold) {
    r_.fault(*free,
             "must be <= occupied_threshold (" + describe(*occupied) + "), got " + describe(*free));
  }
  if (const YNode* u = f.get("unknown")) {
    std::string v;
    if (r_.choice(*u, {"occupied", "free"}, v)) m.unknown_free = v == "free";
  }
  if (const YNode* o = f.get("sensor_origins"); o && r_.list(*o, 1, kMaxSensorOrigins)) {
    for (const YNode& item : o->items) {
      Vec3 v = Vec3::Zero();
      if (r_.vec3(item, v)) m.sensor_origins.push_back(v);
    }
  }
  if (const YNode* v = f.get("max_range_m")) r_.positive(*v, m.max_range_m);
  if (const YNode* v = f.get("sensor_step_deg");
      v && r_.positive(*v, m.sensor_step_deg) && m.sensor_step_deg > 10.0)
    r_.fault(*v, "must be in (0, 10] degrees, got " + describe(*v));
  if (const YNode* v = f.get("range_noise_m");
      v && r_.number(*v, m.range_noise_m) && !(m.range_noise_m >= 0.0 && m.range_noise_m <= 1.0))
    r_.fault(*v, "must be in [0, 1] m, got " + describe(*v));
  const YNode* no_return = f.get("no_return");
  if (no_return != nullptr) {
    std::string v;
    if (r_.choice(*no_return, {"unknown", "free"}, v)) m.no_return_free = v == "free";
  }
  if (const YNode* v = f.get("elevation_deg")) {
    Vec2 e(m.min_elevation_deg, m.max_elevation_deg);
    if (r_.vec2(*v, e)) {
      if (!(e.x() >= -90.0 && e.x() < e.y() && e.y() <= 90.0)) {
        r_.fault(*v, "must be [lowest, highest] with -90 <= lowest < highest <= 90 degrees");
      } else {
        m.min_elevation_deg = e.x();
        m.max_elevation_deg = e.y();
      }
    }
  }
  if (m.no_return_free && !(m.max_range_m > 0.0))
    r_.fault(*no_return,
             "no_return: free needs max_range_m (a direction with no return saw nothing "
             "that far)");
  if (const YNode* s = f.get("surfaces")) {
    readNumbers(*s, {{"step_m", &m.step_m, Rule::kPositive},
                     {"max_slope_deg", &m.max_slope_deg, Rule::kPositive},
                     {"min_radius_m", &m.min_radius_m, Rule::kPositive}});
    if (m.max_slope_deg >= 90.0) {
      for (std::size_t i = 0; i < s->keys.size(); ++i)
        if (s->keys[i].value == "max_slope_deg")
          r_.fault(s->items[i], "must be in (0, 90) degrees, got " + describe(s->items[i]));
    }
  }
  f.finish();
  if (file != nullptr && r_.text(*file, m.file)) readMapBytes(*file, m);
  s_.world.map = std::move(m);
}

void ScenarioReader::readMapBytes(const YNode& n, MapSpec& m) {
  if (m.file.empty()) {
    r_.fault(n, "must be a map file path, got an empty string");
    return;
  }
  const std::string full =
      m.file.front() == '/' || base_dir_.empty() ? m.file : base_dir_ + "/" + m.file;
  std::string bytes;
  const std::string problem = tryReadFile(full, kMaxMapBytes, bytes);
  if (problem == "does not exist") {
    r_.fault(n, "no such map file: " + full);
    return;
  }
  if (!problem.empty()) {
    r_.fault(n, "the map file " + full + " " + problem);
    return;
  }
  try {
    m.data = std::make_shared<const MapData>(parseMap(bytes, mapFormatOf(full), full));
    m.sha256 = sha256Hex(bytes);
  } catch (const InputError& e) {
    r_.fault(n, "names a faulty map file: " + full);
    library_faults_.insert(library_faults_.end(), e.faults().begin(), e.faults().end());
  }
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
