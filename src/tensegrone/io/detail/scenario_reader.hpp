#pragma once
// The scenario reader's state, shared by its readers per block (docs/scenario.md): the top level
// and planner settings (scenario_read.cpp), world (scenario_read_world.cpp), robot
// (scenario_read_robot.cpp), start and goal (scenario_read_task.cpp). Internal to io.
#include <climits>
#include <cstdint>
#include <initializer_list>
#include <map>
#include <string>
#include <type_traits>
#include <vector>

#include "tensegrone/core/scenario.hpp"
#include "tensegrone/io/detail/yaml_reader.hpp"
#include "tensegrone/io/enum_text.hpp"

namespace tensegrone::io::detail {

using Kind = YNode::Kind;
inline constexpr std::size_t kMaxPolygonVertices = 1000;
inline constexpr std::size_t kMaxObstacles = 100000;
inline constexpr std::size_t kMaxSensorOrigins = 1000;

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

class ScenarioReader {
 public:
  ScenarioReader(YamlReader& r, Scenario& s, std::string base_dir)
      : r_(r), s_(s), base_dir_(std::move(base_dir)) {}

  void read(const YNode& root);
  /// A file holding only `obstacles:` (docs/execute.md, Unknown obstacles), within `bounds`.
  void readObstacleFile(const YNode& root, const Aabb& bounds) {
    s_.world.bounds = bounds;
    Fields f(r_, root);
    if (!f.ok()) return;
    if (const YNode* o = f.require("obstacles")) readObstacles(*o);
    f.finish();
  }
  std::vector<Fault> library_faults_;  ///< of the primitive library file, listed after the file's

 private:
  enum class Rule { kPositive, kNonNegative };
  struct NumberField {
    const char* key;
    double* value;
    Rule rule;
  };

  // top level and planner (scenario_read.cpp)
  void readFormat(const YNode& n);
  void readName(const YNode& n);
  void readPlanner(const YNode& n);
  // world (scenario_read_world.cpp)
  void readWorld(const YNode& n);
  void readBounds(const YNode& n);
  // hi[i] > lo[i] for each axis, faulting at hi's item.
  bool increasing(const YNode& lo_node, const YNode& hi_node, const Vec3& lo, const Vec3& hi,
                  int axes);
  void readObstacles(const YNode& n);
  void readMap(const YNode& n);
  void readMapBytes(const YNode& n, MapSpec& m);
  void readObstacle(const YNode& n, Obstacle& o);
  void readBox(Fields& f, Obstacle& o);
  void readCylinder(Fields& f, Obstacle& o);
  void readPrism(Fields& f, Obstacle& o);
  void readSphere(Fields& f, Obstacle& o);
  void readTop(Fields& f, Obstacle& o);
  void readPositive3(const YNode& n, Vec3& out);
  void readZRange(const YNode& n, Obstacle& o);
  void readPolygon(const YNode& n, std::vector<Vec2>& poly);
  // robot (scenario_read_robot.cpp)
  void readRobot(const YNode& n);
  void readTensegrity(const YNode& n);
  void readApex(const YNode& n, double& out);
  void readTakeoffFaces(const YNode& n);
  void readThrust(Fields& f, const YNode& n);
  void readPrimitives(const YNode& n, TensegritySpec& t);
  // A map of optional numbers, each keeping its default when absent.
  void readNumbers(const YNode& n, std::initializer_list<NumberField> fields);
  void readAerial(const YNode& n);
  void readEnergy(const YNode& n);
  void readModes(const YNode& n);
  // start and goal (scenario_read_task.cpp)
  bool readFace(const YNode& n, FaceNodes& out);
  bool readOn(const YNode& n, bool allow_air, SurfaceId& out);
  void readStart(const YNode& n);
  void readGoal(const YNode& n);
  void readGoalPosition(const YNode& n);
  void readGoalFace(const YNode& n);
  template <class Settings>
  void readSettings(const YNode& n, const std::string& path, Settings& settings) {
    Fields f(r_, n);
    if (!f.ok()) return;
    settings.visit(SettingReader{r_, f, path});
    f.finish();
  }

  YamlReader& r_;
  Scenario& s_;
  std::string base_dir_;
  const YNode* takeoff_node_ = nullptr;
};

}  // namespace tensegrone::io::detail
