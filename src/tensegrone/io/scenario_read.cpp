// The strict scenario reader (docs/scenario.md): every fault that is a property of the file. The
// top level and the planner block are read here; the other blocks in scenario_read_*.cpp.
#include <algorithm>
#include <memory>

#include "tensegrone/io/detail/physics_block.hpp"
#include "tensegrone/io/detail/scenario_reader.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/io/sha256.hpp"

namespace tensegrone::io {
namespace detail {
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

}  // namespace

void ScenarioReader::read(const YNode& root) {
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

void ScenarioReader::readFormat(const YNode& n) {
  std::string v;
  if (r_.text(n, v) && v != kScenarioFormat) {
    r_.fault(n, std::string("must be ") + kScenarioFormat + ", got " + describe(n));
  }
}

void ScenarioReader::readName(const YNode& n) {
  if (r_.text(n, s_.name) && !validName(s_.name)) {
    r_.fault(n, "must be 1 to 128 of [A-Za-z0-9_.-], got " + describe(n));
  }
}

void ScenarioReader::readPlanner(const YNode& n) {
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

}  // namespace detail

namespace {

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
  std::vector<Fault> faults;
  std::vector<Fault> library_faults;
  const YNode root = parseYamlTree(text, file_label, faults, s->source);
  s->sha256 = scenarioSha256(text, root);  // without robot.physics (docs/plan.md)
  if (faults.empty() || root.kind != YNode::Kind::kNull) {
    YamlReader r(file_label, faults);
    detail::ScenarioReader reader(r, *s, base_dir);
    reader.read(root);
    library_faults = std::move(reader.library_faults_);
  }
  if (!faults.empty()) {
    std::stable_sort(faults.begin(), faults.end(), [](const Fault& a, const Fault& b) {
      return std::make_pair(a.line, a.column) < std::make_pair(b.line, b.column);
    });
    faults.insert(faults.end(), library_faults.begin(), library_faults.end());
    throw InputError(std::move(faults));
  }
  return std::move(*s);
}

std::vector<Obstacle> readObstacleFile(const std::string& path, const Aabb& bounds) {
  auto s = std::make_unique<Scenario>();  // on the heap, as in parseScenario
  s->source.file = path;
  std::vector<Fault> faults;
  const std::string text = readFile(path);
  const YNode root = parseYamlTree(text, path, faults, s->source);
  if (faults.empty()) {
    YamlReader r(path, faults);
    detail::ScenarioReader reader(r, *s, "");
    reader.readObstacleFile(root, bounds);
  }
  if (!faults.empty()) throw InputError(std::move(faults));
  return s->world.obstacles;
}

Scenario readScenarioFile(const std::string& path) {
  std::string text;
  const std::string problem = tryReadFile(path, kMaxScenarioBytes, text);
  if (!problem.empty()) throw InputError({Fault{path, 0, 0, "", "the file " + problem}});
  return parseScenario(text, path, directoryOf(path));
}

}  // namespace tensegrone::io
