// The strict scenario reader (shared/spec/scenario.md): every fault that is a property of the file.
#include <algorithm>
#include <climits>
#include <fstream>
#include <initializer_list>
#include <iterator>
#include <map>
#include <memory>
#include <sstream>
#include <type_traits>

#include "tensegrone/io/enum_text.hpp"
#include "tensegrone/io/polygon_check.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/io/sha256.hpp"
#include "tensegrone/io/yaml_reader.hpp"

namespace tensegrone::io {
namespace {

/// A name is [A-Za-z0-9_.-]{1,128} (scenario.md).
bool validName(const std::string& name) {
  if (name.empty() || name.size() > 128) return false;
  for (const char c : name) {
    const bool ok = (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || (c >= '0' && c <= '9') ||
                    c == '_' || c == '.' || c == '-';
    if (!ok) return false;
  }
  return true;
}

using Kind = YNode::Kind;
constexpr std::size_t kMaxPolygonVertices = 1000;
constexpr std::size_t kMaxObstacles = 100000;

/// Reads one settings struct through its visit() (core/settings.hpp): each field is optional and
/// keeps its default; numbers must be >= 0.
struct SettingReader {
  YamlReader& r;
  Fields& f;
  std::string path;
  void operator()(const char* key, double& v) {
    if (const YNode* n = f.get(key)) r.nonNegative(*n, v);
  }
  void operator()(const char* key, int& v) {
    long long x = 0;
    if (const YNode* n = f.get(key); n && r.integer(*n, 0, INT_MAX, x)) v = static_cast<int>(x);
  }
  void operator()(const char* key, std::uint64_t& v) {
    if (const YNode* n = f.get(key)) r.unsignedInteger(*n, v);
  }
  /// A flag: 1 | 0 as scenario files write it, or true | false.
  void operator()(const char* key, bool& v) {
    const YNode* n = f.get(key);
    if (n == nullptr) return;
    if (n->kind == Kind::kScalar && (n->value == "1" || n->value == "0")) {
      v = n->value == "1";
    } else {
      r.boolean(*n, v);
    }
  }
  /// A method choice: one of its texts (io/enum_text.hpp).
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void operator()(const char* key, E& v) {
    std::string text;
    if (const YNode* n = f.get(key); n && r.choice(*n, textsOf<E>(), text)) v = *fromText<E>(text);
  }
};

Aabb obstacleBox(const Obstacle& o) {
  Aabb b;
  switch (o.type) {
    case ShapeType::kBox: {
      const double c = std::abs(std::cos(deg2rad(o.yaw_deg)));
      const double s = std::abs(std::sin(deg2rad(o.yaw_deg)));
      const Vec3 half(0.5 * (c * o.size.x() + s * o.size.y()),
                      0.5 * (s * o.size.x() + c * o.size.y()), 0.5 * o.size.z());
      return Aabb{o.center - half, o.center + half};
    }
    case ShapeType::kSphere:
      return Aabb{o.center - Vec3::Constant(o.radius), o.center + Vec3::Constant(o.radius)};
    case ShapeType::kCylinder:
      b.min = Vec3(o.center.x() - o.radius, o.center.y() - o.radius, o.z_min);
      b.max = Vec3(o.center.x() + o.radius, o.center.y() + o.radius, o.z_max);
      return b;
    case ShapeType::kPrism:
      b.min = Vec3(o.polygon[0].x(), o.polygon[0].y(), o.z_min);
      b.max = Vec3(o.polygon[0].x(), o.polygon[0].y(), o.z_max);
      for (const Vec2& p : o.polygon) {
        b.min.head<2>() = b.min.head<2>().cwiseMin(p);
        b.max.head<2>() = b.max.head<2>().cwiseMax(p);
      }
      return b;
  }
  return b;
}

bool disjoint(const Aabb& a, const Aabb& b) {
  return (a.max.array() <= b.min.array()).any() || (a.min.array() >= b.max.array()).any();
}

class ScenarioReader {
 public:
  ScenarioReader(YamlReader& r, Scenario& s, std::string base_dir)
      : r_(r), s_(s), base_dir_(std::move(base_dir)) {}

  void read(const YNode& root) {
    if (root.kind == Kind::kNull) {
      r_.fault(root, "the file holds no scenario (it is empty)");
      return;
    }
    Fields f(r_, root);
    if (!f.ok()) return;
    if (const YNode* n = f.require("format")) readFormat(*n);
    if (const YNode* n = f.require("name")) readName(*n);
    if (const YNode* n = f.require("world")) readWorld(*n);
    if (const YNode* n = f.get("robot")) readRobot(*n);
    if (const YNode* n = f.require("start")) readStart(*n);
    if (const YNode* n = f.require("goal")) readGoal(*n);
    if (const YNode* n = f.get("planner")) readPlanner(*n);
    f.finish();
  }

 private:
  void readFormat(const YNode& n) {
    std::string v;
    if (r_.text(n, v) && v != kScenarioFormat) {
      r_.fault(n, std::string("must be ") + kScenarioFormat + ", got " + describe(n));
    }
  }
  void readName(const YNode& n) {
    if (r_.text(n, s_.name) && !validName(s_.name)) {
      r_.fault(n, "must be 1 to 128 of [A-Za-z0-9_.-], got " + describe(n));
    }
  }

  // ---- world
  void readWorld(const YNode& n) {
    Fields f(r_, n);
    if (const YNode* b = f.require("bounds")) readBounds(*b);
    if (const YNode* g = f.get("ground")) {
      std::string v;
      if (r_.choice(*g, {"rollable", "none"}, v)) s_.world.ground_rollable = v == "rollable";
    }
    if (const YNode* o = f.get("obstacles")) readObstacles(*o);
    f.finish();
  }
  void readBounds(const YNode& n) {
    Fields f(r_, n);
    const YNode* lo = f.require("min");
    const YNode* hi = f.require("max");
    f.finish();
    if (lo == nullptr || hi == nullptr) return;
    const bool lo_ok = r_.vec3(*lo, s_.world.bounds.min);  // both read, so both report faults
    const bool hi_ok = r_.vec3(*hi, s_.world.bounds.max);
    const bool ok = lo_ok && hi_ok;
    bounds_ok_ = ok && increasing(*lo, *hi, s_.world.bounds.min, s_.world.bounds.max, 3);
  }
  // hi[i] > lo[i] for each axis, faulting at hi's item.
  bool increasing(const YNode& lo_node, const YNode& hi_node, const Vec3& lo, const Vec3& hi,
                  int axes) {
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
  void readObstacles(const YNode& n) {
    if (!r_.list(n, 0, kMaxObstacles)) return;
    s_.world.obstacles.resize(n.items.size());
    obstacle_ok_.assign(n.items.size(), false);
    for (std::size_t i = 0; i < n.items.size(); ++i) {
      const std::size_t before = r_.faultCount();
      readObstacle(n.items[i], s_.world.obstacles[i]);
      obstacle_ok_[i] = r_.faultCount() == before;
    }
  }
  void readObstacle(const YNode& n, Obstacle& o) {
    Fields f(r_, n);
    if (!f.ok()) return;
    std::string type;
    const YNode* t = f.require("type");
    if (t == nullptr || !r_.choice(*t, {"box", "cylinder", "prism", "sphere"}, type)) {
      return;  // without a type, which keys belong is unknown: no unknown-key faults
    }
    const std::size_t before = r_.faultCount();
    if (type == "box") readBox(f, o);
    if (type == "cylinder") readCylinder(f, o);
    if (type == "prism") readPrism(f, o);
    if (type == "sphere") readSphere(f, o);
    f.finish();
    if (r_.faultCount() == before && bounds_ok_ && disjoint(obstacleBox(o), s_.world.bounds)) {
      r_.fault(n, "lies wholly outside world.bounds");
    }
  }
  void readBox(Fields& f, Obstacle& o) {
    o.type = ShapeType::kBox;
    if (const YNode* c = f.require("center")) r_.vec3(*c, o.center);
    if (const YNode* s = f.require("size")) readPositive3(*s, o.size);
    if (const YNode* y = f.get("yaw_deg")) r_.coordinate(*y, o.yaw_deg);
    readTop(f, o);
  }
  void readCylinder(Fields& f, Obstacle& o) {
    o.type = ShapeType::kCylinder;
    Vec2 c = Vec2::Zero();
    if (const YNode* n = f.require("center"); n && r_.vec2(*n, c)) o.center = Vec3(c.x(), c.y(), 0);
    if (const YNode* n = f.require("radius")) r_.positive(*n, o.radius);
    if (const YNode* n = f.require("z")) readZRange(*n, o);
    readTop(f, o);
  }
  void readPrism(Fields& f, Obstacle& o) {
    o.type = ShapeType::kPrism;
    if (const YNode* n = f.require("polygon")) readPolygon(*n, o.polygon);
    if (const YNode* n = f.require("z")) readZRange(*n, o);
    readTop(f, o);
  }
  void readSphere(Fields& f, Obstacle& o) {
    o.type = ShapeType::kSphere;
    if (const YNode* n = f.require("center")) r_.vec3(*n, o.center);
    if (const YNode* n = f.require("radius")) r_.positive(*n, o.radius);
    if (const YNode* n = f.get("top")) {
      std::string v;
      if (r_.choice(*n, {"none"}, v)) return;  // a sphere has no flat top
    }
  }
  void readTop(Fields& f, Obstacle& o) {
    std::string v;
    if (const YNode* n = f.get("top"); n && r_.choice(*n, {"rollable", "none"}, v)) {
      o.top_rollable = v == "rollable";
    }
  }
  void readPositive3(const YNode& n, Vec3& out) {
    if (!r_.list(n, 3, 3)) return;
    for (int i = 0; i < 3; ++i) r_.positive(n.items[i], out[i]);
  }
  void readZRange(const YNode& n, Obstacle& o) {
    Vec2 z = Vec2::Zero();
    if (!r_.vec2(n, z)) return;
    o.z_min = z.x();
    o.z_max = z.y();
    if (!(z.y() > z.x())) {
      r_.fault(n.items[1],
               "must be > z[0] (" + describe(n.items[0]) + "), got " + describe(n.items[1]));
    }
  }
  void readPolygon(const YNode& n, std::vector<Vec2>& poly) {
    if (!r_.list(n, 3, kMaxPolygonVertices)) return;
    poly.assign(n.items.size(), Vec2::Zero());
    bool ok = true;
    for (std::size_t i = 0; i < n.items.size(); ++i) ok = r_.vec2(n.items[i], poly[i]) && ok;
    if (!ok) return;
    const std::string problem = polygonProblem(poly);
    if (!problem.empty()) r_.fault(n, problem);
  }

  // ---- robot
  void readRobot(const YNode& n) {
    Fields f(r_, n);
    if (const YNode* t = f.get("tensegrity")) readTensegrity(*t);
    if (const YNode* a = f.get("aerial")) readAerial(*a);
    if (const YNode* e = f.get("energy")) readEnergy(*e);
    if (const YNode* m = f.get("modes")) readModes(*m);
    f.finish();
  }
  void readTensegrity(const YNode& n) {
    TensegritySpec& t = s_.robot.tensegrity;
    Fields f(r_, n);
    if (const YNode* v = f.get("rod_length")) r_.positive(*v, t.rod_length);
    if (const YNode* v = f.get("open_face_apex_deg")) readApex(*v, t.open_face_apex_deg);
    takeoff_node_ = f.get("takeoff_faces");
    if (takeoff_node_) readTakeoffFaces(*takeoff_node_);
    if (const YNode* v = f.get("thrust_axis")) readThrust(f, *v);
    if (const YNode* v = f.get("primitives")) readPrimitives(*v, t);
    if (const YNode* v = f.get("roll_s")) r_.positive(*v, t.roll_s);
    if (const YNode* v = f.get("clearance")) r_.nonNegative(*v, t.clearance);
    f.finish();
  }
  void readApex(const YNode& n, double& out) {
    // The hull keeps the face list of shared/design/tensegrity.md for apex angles in (0, 60].
    double v = 0.0;
    if (!r_.number(n, v)) return;
    if (!(v > 0.0 && v <= 60.0)) {
      r_.fault(n, "must be in (0, 60] degrees, got " + describe(n));
      return;
    }
    out = v;
  }
  void readTakeoffFaces(const YNode& n) {
    auto& faces = s_.robot.tensegrity.takeoff_faces;
    faces.clear();
    if (!r_.list(n, 0, 20)) return;
    for (const YNode& item : n.items) {
      FaceNodes face{};
      if (readFace(item, face)) faces.push_back(face);
    }
  }
  void readThrust(Fields& f, const YNode& n) {
    TensegritySpec& t = s_.robot.tensegrity;
    if (takeoff_node_ != nullptr) {
      r_.fault(n, "give takeoff_faces or thrust_axis, not both");
    }
    t.takeoff_faces.clear();
    Vec3 axis = Vec3::Zero();
    if (r_.vec3(n, axis)) {
      if (axis.norm() == 0.0) r_.fault(n, "must not be the zero vector");
      t.thrust_axis = axis;
    }
    if (const YNode* v = f.require("max_takeoff_tilt_deg");
        v && r_.number(*v, t.max_takeoff_tilt_deg)) {
      if (!(t.max_takeoff_tilt_deg > 0.0 && t.max_takeoff_tilt_deg <= 90.0)) {
        r_.fault(*v, "must be in (0, 90] degrees, got " + describe(*v));
      }
    }
  }
  void readPrimitives(const YNode& n, TensegritySpec& t) {
    const std::string& out = t.primitives;
    if (!r_.text(n, t.primitives) || out == "geometric") return;
    if (out.empty()) {
      r_.fault(n, "must be geometric or a file path, got an empty string");
      return;
    }
    const std::string full = out.front() == '/' || base_dir_.empty() ? out : base_dir_ + "/" + out;
    std::ifstream in(full, std::ios::binary);
    if (!in.good()) {
      r_.fault(n, "no such primitive library file: " + full);
      return;
    }
    const std::string bytes((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
    t.primitives_sha256 = sha256Hex(bytes);
  }
  enum class Rule { kPositive, kNonNegative };
  struct NumberField {
    const char* key;
    double* value;
    Rule rule;
  };
  // A map of optional numbers, each keeping its default when absent.
  void readNumbers(const YNode& n, std::initializer_list<NumberField> fields) {
    Fields f(r_, n);
    for (const NumberField& nf : fields) {
      const YNode* v = f.get(nf.key);
      if (v == nullptr) continue;
      if (nf.rule == Rule::kPositive) {
        r_.positive(*v, *nf.value);
      } else {
        r_.nonNegative(*v, *nf.value);
      }
    }
    f.finish();
  }
  void readAerial(const YNode& n) {
    AerialLimits& a = s_.robot.aerial;
    readNumbers(n, {{"max_vel", &a.max_vel, Rule::kPositive},
                    {"max_acc", &a.max_acc, Rule::kPositive},
                    {"clearance", &a.clearance, Rule::kNonNegative},
                    {"max_flight_s", &a.max_flight_s, Rule::kPositive}});
  }
  void readEnergy(const YNode& n) {
    EnergyModel& e = s_.robot.energy;
    readNumbers(n, {{"roll_per_m", &e.roll_per_m, Rule::kNonNegative},
                    {"fly_per_m", &e.fly_per_m, Rule::kNonNegative},
                    {"climb_per_m", &e.climb_per_m, Rule::kNonNegative},
                    {"takeoff", &e.takeoff, Rule::kNonNegative},
                    {"landing", &e.landing, Rule::kNonNegative}});
  }
  void readModes(const YNode& n) {
    if (!r_.list(n, 0, 2)) return;
    if (n.items.empty()) {
      r_.fault(n, "must not be empty: give roll, fly or both");
      return;
    }
    bool roll = false, fly = false;
    for (const YNode& item : n.items) {
      std::string m;
      if (!r_.choice(item, {"roll", "fly"}, m)) continue;
      bool& seen = m == "roll" ? roll : fly;
      if (seen) r_.fault(item, "mode " + m + " is listed twice");
      seen = true;
    }
    s_.robot.can_roll = roll;
    s_.robot.can_fly = fly;
  }

  // ---- start and goal
  bool readFace(const YNode& n, FaceNodes& out) {
    if (!r_.list(n, 3, 3)) return false;
    FaceNodes f{};
    bool ok = true;
    for (int i = 0; i < 3; ++i) {
      long long v = 0;
      ok = r_.integer(n.items[i], 0, 11, v) && ok;
      f[i] = static_cast<int>(v);
    }
    if (!ok) return false;
    if (!isHullFace(f)) {
      r_.fault(n, "[" + std::to_string(f[0]) + ", " + std::to_string(f[1]) + ", " +
                      std::to_string(f[2]) + "] is not a face of the robot's hull");
      return false;
    }
    out = f;
    return true;
  }
  bool readOn(const YNode& n, bool allow_air, SurfaceId& out) {
    long long k = 0;
    if (n.kind == Kind::kScalar && !n.quoted && n.value == "ground") return out = kGround, true;
    if (allow_air && n.kind == Kind::kScalar && !n.quoted && n.value == "air") {
      return out = kAir, true;
    }
    const bool integral = n.kind == Kind::kScalar && !n.quoted && !n.value.empty() &&
                          n.value.find_first_not_of("0123456789") == std::string::npos;
    if (!integral) {
      r_.fault(n, std::string("must be ground") + (allow_air ? ", air" : "") +
                      " or an obstacle index, got " + describe(n));
      return false;
    }
    const long long count = static_cast<long long>(s_.world.obstacles.size());
    if (!r_.integer(n, 0, LLONG_MAX, k)) return false;
    if (k >= count) {
      r_.fault(n, "names obstacle " + n.value + ", but the world has " + std::to_string(count) +
                      " obstacles");
      return false;
    }
    out = static_cast<SurfaceId>(k);
    const Obstacle& o = s_.world.obstacles[k];
    if (obstacle_ok_[k] && !o.top_rollable) {
      r_.fault(n, "obstacle " + n.value + " (" + toString(o.type) + ") has no rollable top");
      return false;
    }
    return true;
  }
  void readStart(const YNode& n) {
    StartSpec& st = s_.start;
    Fields f(r_, n);
    if (const YNode* v = f.require("position"); v && r_.vec2(*v, st.position)) {
      checkInBounds(*v, Vec3(st.position.x(), st.position.y(), s_.world.bounds.min.z()), 2);
    }
    if (const YNode* v = f.get("on")) readOn(*v, false, st.on);
    if (const YNode* v = f.get("face")) readFace(*v, st.face);
    if (const YNode* v = f.get("yaw_deg")) r_.coordinate(*v, st.yaw_deg);
    f.finish();
  }
  void readGoal(const YNode& n) {
    GoalSpec& g = s_.goal;
    Fields f(r_, n);
    if (const YNode* v = f.get("on")) {
      goal_on_node_ = v;
      readOn(*v, true, g.on);
    }
    if (const YNode* v = f.require("position")) readGoalPosition(*v);
    if (const YNode* v = f.get("tolerance")) r_.positive(*v, g.tolerance);
    if (const YNode* v = f.get("face")) readGoalFace(*v);
    f.finish();
  }
  void readGoalPosition(const YNode& n) {
    GoalSpec& g = s_.goal;
    const bool air = g.on == kAir;
    if (air) {
      if (!r_.vec3(n, g.position)) return;
    } else {
      Vec2 p = Vec2::Zero();
      if (n.kind == Kind::kSeq && n.items.size() == 3) {
        r_.fault(n, "a goal on a surface takes [x, y] (a hover goal needs on: air), got 3 items");
        return;
      }
      if (!r_.vec2(n, p)) return;
      g.position = Vec3(p.x(), p.y(), s_.world.bounds.min.z());
    }
    checkInBounds(n, g.position, air ? 3 : 2);
  }
  void readGoalFace(const YNode& n) {
    GoalSpec& g = s_.goal;
    if (n.kind == Kind::kScalar && !n.quoted && (n.value == "any" || n.value == "takeoff")) {
      g.face_requirement = n.value == "any" ? FaceRequirement::kAny : FaceRequirement::kTakeoff;
      return;
    }
    if (n.kind != Kind::kSeq) {
      r_.fault(n, "must be any, takeoff or a node triple, got " + describe(n));
      return;
    }
    if (readFace(n, g.face)) g.face_requirement = FaceRequirement::kFace;
  }
  void checkInBounds(const YNode& n, const Vec3& p, int axes) {
    if (!bounds_ok_) return;
    const Aabb& b = s_.world.bounds;
    for (int i = 0; i < axes; ++i) {
      if (p[i] < b.min[i] || p[i] > b.max[i]) {
        r_.fault(n, "lies outside world.bounds");
        return;
      }
    }
  }

  // ---- planner
  void readPlanner(const YNode& n) {
    PlannerSettings& p = s_.planner;
    Fields f(r_, n);
    if (const YNode* v = f.get("seed")) r_.unsignedInteger(*v, p.seed);
    if (const YNode* v = f.get("time_limit_s")) r_.positive(*v, p.time_limit_s);
    long long attempts = 0;
    if (const YNode* v = f.get("improve_attempts"); v && r_.integer(*v, 0, 1000, attempts))
      p.improve_attempts = static_cast<int>(attempts);
    if (const YNode* v = f.get("roadmap")) readSettings(*v, "planner.roadmap", p.roadmap);
    if (const YNode* v = f.get("rolling")) readSettings(*v, "planner.rolling", p.rolling);
    if (const YNode* v = f.get("aerial")) readSettings(*v, "planner.aerial", p.aerial);
    f.finish();
  }
  template <class Settings>
  void readSettings(const YNode& n, const std::string& path, Settings& settings) {
    Fields f(r_, n);
    if (!f.ok()) return;
    settings.visit(SettingReader{r_, f, path});
    f.finish();
  }

 public:
  // Rules between sections, checked once everything is read.
  void crossCheck(const YNode& root) {
    const RobotSpec& robot = s_.robot;
    if (robot.can_fly && !robot.tensegrity.thrust_axis && robot.tensegrity.takeoff_faces.empty()) {
      r_.fault(takeoff_node_ ? *takeoff_node_ : root,
               "must not be empty while the robot can fly (modes has fly)");
    }
    if (s_.goal.on == kAir && !robot.can_fly && goal_on_node_) {
      r_.fault(*goal_on_node_, "on: air needs a robot that can fly, but modes has no fly");
    }
  }

 private:
  YamlReader& r_;
  Scenario& s_;
  std::string base_dir_;
  bool bounds_ok_ = false;
  std::vector<bool> obstacle_ok_;
  const YNode* takeoff_node_ = nullptr;
  const YNode* goal_on_node_ = nullptr;
};

std::string directoryOf(const std::string& path) {
  const auto slash = path.find_last_of('/');
  if (slash == std::string::npos) return ".";
  return slash == 0 ? "/" : path.substr(0, slash);
}

}  // namespace

Scenario parseScenario(const std::string& text, const std::string& file_label,
                       const std::string& base_dir) {
  // Held on the heap: GCC 12 at -O3 destroyed a named return value that was never built when
  // the function threw after it (seen under valgrind as invalid frees in ~Scenario).
  auto s = std::make_unique<Scenario>();
  s->source.file = file_label;
  s->base_dir = base_dir;
  s->sha256 = sha256Hex(text);
  std::vector<Fault> faults;
  const YNode root = parseYamlTree(text, file_label, faults, s->source);
  if (faults.empty() || root.kind != Kind::kNull) {
    YamlReader r(file_label, faults);
    ScenarioReader reader(r, *s, base_dir);
    reader.read(root);
    reader.crossCheck(root);
  }
  if (!faults.empty()) {
    std::stable_sort(faults.begin(), faults.end(), [](const Fault& a, const Fault& b) {
      return std::make_pair(a.line, a.column) < std::make_pair(b.line, b.column);
    });
    throw InputError(std::move(faults));
  }
  return std::move(*s);
}

Scenario readScenarioFile(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError(std::vector<Fault>{Fault{path, 0, 0, "", "cannot open the file"}});
  in.seekg(0, std::ios::end);
  const std::streamoff size = in.tellg();
  if (size < 0) throw InputError(std::vector<Fault>{Fault{path, 0, 0, "", "cannot read the file"}});
  if (static_cast<std::size_t>(size) > kMaxScenarioBytes) {
    throw InputError(std::vector<Fault>{Fault{
        path, 0, 0, "", "the file is larger than 16 MiB (" + std::to_string(size) + " bytes)"}});
  }
  in.seekg(0, std::ios::beg);
  std::ostringstream buf;
  buf << in.rdbuf();
  return parseScenario(buf.str(), path, directoryOf(path));
}

}  // namespace tensegrone::io
