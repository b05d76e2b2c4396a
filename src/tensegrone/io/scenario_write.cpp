// The scenario writer: every field written out, so that a written file reads back the same
// Scenario.
#include <sstream>
#include <type_traits>

#include "tensegrone/io/detail/yaml_reader.hpp"
#include "tensegrone/io/enum_text.hpp"
#include "tensegrone/io/physics_read.hpp"
#include "tensegrone/io/scenario_yaml.hpp"

namespace tensegrone::io {
namespace {

std::string num(double v) { return formatNumber(v); }

template <class V>
std::string vec(const V& v, int n) {
  std::string s = "[";
  for (int i = 0; i < n; ++i) s += (i ? ", " : "") + num(v[i]);
  return s + "]";
}

std::string face(const FaceNodes& f) {
  return "[" + std::to_string(f[0]) + ", " + std::to_string(f[1]) + ", " + std::to_string(f[2]) +
         "]";
}

// A YAML double-quoted string.
std::string quoted(const std::string& s) {
  std::string out = "\"";
  for (char c : s) {
    if (c == '"' || c == '\\') {
      out += '\\';
      out += c;
    } else if (static_cast<unsigned char>(c) < 0x20) {
      static const char* hex = "0123456789abcdef";
      out += "\\x";
      out += hex[(c >> 4) & 0xf];
      out += hex[c & 0xf];
    } else {
      out += c;
    }
  }
  return out + "\"";
}

std::string surface(SurfaceId on) {
  if (on == kGround) return "ground";
  if (on == kAir) return "air";
  if (on == kMapTopUnder || on >= kMapSurfaceBase) return "map";  // named again by position
  return std::to_string(on);
}

std::string top(const Obstacle& o) { return o.top_rollable ? "rollable" : "none"; }

std::string obstacle(const Obstacle& o) {
  const std::string z = "z: [" + num(o.z_min) + ", " + num(o.z_max) + "]";
  switch (o.type) {
    case ShapeType::kBox:
      return "{type: box, center: " + vec(o.center, 3) + ", size: " + vec(o.size, 3) +
             ", yaw_deg: " + num(o.yaw_deg) + ", top: " + top(o) + "}";
    case ShapeType::kCylinder:
      return "{type: cylinder, center: " + vec(o.center, 2) + ", radius: " + num(o.radius) + ", " +
             z + ", top: " + top(o) + "}";
    case ShapeType::kPrism: {
      std::string poly;
      for (const Vec2& p : o.polygon) poly += (poly.empty() ? "" : ", ") + vec(p, 2);
      return "{type: prism, polygon: [" + poly + "], " + z + ", top: " + top(o) + "}";
    }
    case ShapeType::kSphere:
      return "{type: sphere, center: " + vec(o.center, 3) + ", radius: " + num(o.radius) + "}";
  }
  return "{}";
}

/// Writes one settings struct as a flow map through its visit() (core/settings.hpp).
struct SettingWriter {
  std::string out;
  void add(const char* key, const std::string& v) {
    out += (out.empty() ? "" : ", ") + std::string(key) + ": " + v;
  }
  void operator()(const char* key, double v) { add(key, num(v)); }
  void operator()(const char* key, int v) { add(key, std::to_string(v)); }
  void operator()(const char* key, std::uint64_t v) { add(key, std::to_string(v)); }
  void operator()(const char* key, bool v) { add(key, v ? "1" : "0"); }  // as files always had
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void operator()(const char* key, E v) {
    add(key, quoted(toText(v)));
  }
};

template <class Settings>
std::string settings(Settings s) {
  SettingWriter w;
  s.visit([&w](const char* key, auto& v) { w(key, v); });
  return "{" + w.out + "}";
}

void writeWorld(std::ostream& o, const WorldSpec& w) {
  o << "world:\n  bounds: {min: " << vec(w.bounds.min, 3) << ", max: " << vec(w.bounds.max, 3)
    << "}\n  ground: " << (w.ground_rollable ? "rollable" : "none") << "\n";
  if (w.map) {
    const MapSpec& m = *w.map;
    o << "  map:\n    file: " << quoted(m.file) << "\n";
    if (m.resolution_m > 0.0) o << "    resolution_m: " << num(m.resolution_m) << "\n";
    o << "    occupied_threshold: " << num(m.occupied_threshold)
      << "\n    free_threshold: " << num(m.free_threshold)
      << "\n    unknown: " << (m.unknown_free ? "free" : "occupied") << "\n";
    if (!m.sensor_origins.empty()) {
      std::string origins;
      for (const Vec3& v : m.sensor_origins) origins += (origins.empty() ? "" : ", ") + vec(v, 3);
      o << "    sensor_origins: [" << origins << "]\n";
    }
    if (m.max_range_m > 0.0) o << "    max_range_m: " << num(m.max_range_m) << "\n";
    if (m.sensor_step_deg != MapSpec{}.sensor_step_deg)
      o << "    sensor_step_deg: " << num(m.sensor_step_deg) << "\n";
    if (m.range_noise_m != MapSpec{}.range_noise_m)
      o << "    range_noise_m: " << num(m.range_noise_m) << "\n";
    if (m.no_return_free) o << "    no_return: free\n";
    if (m.min_elevation_deg != MapSpec{}.min_elevation_deg ||
        m.max_elevation_deg != MapSpec{}.max_elevation_deg)
      o << "    elevation_deg: [" << num(m.min_elevation_deg) << ", " << num(m.max_elevation_deg)
        << "]\n";
    o << "    surfaces: {step_m: " << num(m.step_m) << ", max_slope_deg: " << num(m.max_slope_deg)
      << ", min_radius_m: " << num(m.min_radius_m) << "}\n";
  }
  if (w.obstacles.empty()) {
    o << "  obstacles: []\n";
    return;
  }
  o << "  obstacles:\n";
  for (const Obstacle& ob : w.obstacles) o << "    - " << obstacle(ob) << "\n";
}

void writeRobot(std::ostream& o, const RobotSpec& r) {
  const TensegritySpec& t = r.tensegrity;
  o << "robot:\n  tensegrity:\n    rod_length: " << num(t.rod_length)
    << "\n    open_face_apex_deg: " << num(t.open_face_apex_deg) << "\n";
  if (t.thrust_axis) {
    o << "    thrust_axis: " << vec(*t.thrust_axis, 3)
      << "\n    max_takeoff_tilt_deg: " << num(t.max_takeoff_tilt_deg) << "\n";
  } else {
    std::string faces;
    for (const FaceNodes& f : t.takeoff_faces) faces += (faces.empty() ? "" : ", ") + face(f);
    o << "    takeoff_faces: [" << faces << "]\n";
  }
  o << "    primitives: " << quoted(t.primitives) << "\n    roll_s: " << num(t.roll_s)
    << "\n    clearance: " << num(t.clearance) << "\n";
  const AerialLimits& a = r.aerial;
  o << "  aerial: {max_vel: " << num(a.max_vel) << ", max_acc: " << num(a.max_acc)
    << ", clearance: " << num(a.clearance) << ", max_flight_s: " << num(a.max_flight_s) << "}\n";
  const EnergyModel& e = r.energy;
  o << "  energy: {roll_per_m: " << num(e.roll_per_m) << ", fly_per_m: " << num(e.fly_per_m)
    << ", climb_per_m: " << num(e.climb_per_m) << ", takeoff: " << num(e.takeoff)
    << ", landing: " << num(e.landing);
  if (e.max_roll_s > 0.0) o << ", max_roll_s: " << num(e.max_roll_s);  // absent: no limit
  o << "}\n";
  std::string modes = r.can_roll ? "roll" : "";
  if (r.can_fly) modes += modes.empty() ? "fly" : ", fly";
  o << "  modes: [" << modes << "]\n";
  if (r.sensing.range_m > 0.0) o << "  sensing: {range_m: " << num(r.sensing.range_m) << "}\n";
  if (!r.physics.empty()) o << "  physics:\n" << writePhysicsBlock(r.physics, "    ");
}

void writeStartGoal(std::ostream& o, const StartSpec& s, const GoalSpec& g) {
  o << "start: {position: " << vec(s.position, 2) << ", on: " << surface(s.on)
    << ", face: " << face(s.face) << ", yaw_deg: " << num(s.yaw_deg) << "}\n";
  o << "goal: {position: " << vec(g.position, g.on == kAir ? 3 : 2) << ", on: " << surface(g.on)
    << ", tolerance: " << num(g.tolerance) << ", face: ";
  switch (g.face_requirement) {
    case FaceRequirement::kAny:
      o << "any";
      break;
    case FaceRequirement::kTakeoff:
      o << "takeoff";
      break;
    case FaceRequirement::kFace:
      o << face(g.face);
      break;
  }
  o << "}\n";
}

}  // namespace

std::string writeScenario(const Scenario& s) {
  std::ostringstream o;
  o << "format: " << kScenarioFormat << "\nname: " << s.name << "\n";
  writeWorld(o, s.world);
  writeRobot(o, s.robot);
  writeStartGoal(o, s.start, s.goal);
  const PlannerSettings& p = s.planner;
  o << "planner:\n  seed: " << p.seed << "\n  time_limit_s: " << num(p.time_limit_s)
    << "\n  improve_attempts: " << p.improve_attempts << "\n  roadmap: " << settings(p.roadmap)
    << "\n  rolling: " << settings(p.rolling) << "\n  aerial: " << settings(p.aerial) << "\n";
  return o.str();
}

}  // namespace tensegrone::io
