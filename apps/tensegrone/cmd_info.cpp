// tensegrone info FILE: a human summary of a scenario: bounds, obstacle counts by type, rollable
// surfaces with their heights and areas, start and goal.
#include <iomanip>
#include <iostream>
#include <map>
#include <sstream>

#include "command.hpp"
#include "map_report.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/verify/scenario_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::cli {
namespace {

std::string vec(const Eigen::VectorXd& v) {
  std::ostringstream o;
  o << "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) o << (i ? ", " : "") << v[i];
  return o.str() + ")";
}

std::string surfaceName(SurfaceId on) {
  if (on == kGround) return "ground";
  if (on == kAir) return "air";
  // A top found in a map carries its label above every obstacle index (docs/maps.md).
  if (on >= world::kMapSurfaceBase) return "map top " + std::to_string(on - world::kMapSurfaceBase);
  return "top of obstacle " + std::to_string(on);
}

void printWorld(const Scenario& s, const world::World& w) {
  const Aabb& b = s.world.bounds;
  std::cout << "bounds: " << vec(b.min) << " to " << vec(b.max) << "  (" << b.size().x() << " x "
            << b.size().y() << " x " << b.size().z() << " m)\n";
  std::map<std::string, int> counts;
  int rollable = 0;
  for (const Obstacle& o : s.world.obstacles) {
    ++counts[toString(o.type)];
    rollable += o.top_rollable;
  }
  std::cout << "obstacles: " << s.world.obstacles.size();
  for (const auto& [type, n] : counts) std::cout << ", " << n << " " << type;
  std::cout << " (" << rollable << " with rollable tops)\n";
  std::cout << "surfaces: " << w.surfaces().size() << "\n";
  for (const world::Surface& surf : w.surfaces()) {
    std::cout << "  " << std::left << std::setw(22)
              << (surf.id == kGround                  ? "ground"
                  : surf.id >= world::kMapSurfaceBase ? surfaceName(surf.id)
                                                      : "surface " + std::to_string(surf.id))
              << std::right << " height " << std::setw(6) << surf.height << " m, area "
              << std::setw(8) << surf.area << " m^2";
    if (!surf.obstacles.empty()) {
      std::cout << ", tops of obstacles";
      for (int k : surf.obstacles) std::cout << " " << k;
    }
    std::cout << "\n";
  }
  if (!s.world.ground_rollable) std::cout << "  (the ground is not rollable)\n";
}

void printRobotStartGoal(const Scenario& s) {
  const RobotSpec& r = s.robot;
  std::cout << "robot: rod " << r.tensegrity.rod_length << " m, apex "
            << r.tensegrity.open_face_apex_deg << " deg, modes" << (r.can_roll ? " roll" : "")
            << (r.can_fly ? " fly" : "") << "\n";
  const StartSpec& st = s.start;
  std::cout << "start: " << vec(st.position) << " on " << surfaceName(st.on) << ", face ["
            << st.face[0] << ", " << st.face[1] << ", " << st.face[2] << "], yaw " << st.yaw_deg
            << " deg\n";
  const GoalSpec& g = s.goal;
  const char* faces[] = {"any", "takeoff", "given"};
  std::cout << "goal: "
            << (g.on == kAir ? vec(g.position) : vec(Eigen::Vector2d(g.position.head<2>())))
            << " on " << surfaceName(g.on) << ", tolerance " << g.tolerance << " m, face "
            << faces[static_cast<int>(g.face_requirement)] << "\n";
  std::cout << "planner: seed " << s.planner.seed << ", time limit " << s.planner.time_limit_s
            << " s\n";
}

int runInfo(const std::string& path, const std::string& map_file,
            const world::MapSettings& map_settings) {
  const Scenario s = io::readScenarioFile(path);
  verify::requireValidScenario(s);
  const world::World w(s.world);
  std::cout << "scenario: " << s.name << "  (" << path << ", sha256 " << s.sha256 << ")\n";
  printWorld(s, w);
  printRobotStartGoal(s);
  if (!map_file.empty()) printMapInfo(map_file, s.world.bounds, map_settings);
  return kExitOk;
}

const bool registered = registerCommand(
    {"info", "summarize a scenario: bounds, obstacles, surfaces, start, goal", [](CLI::App& sub) {
       auto file = std::make_shared<std::string>();
       sub.add_option("file", *file, "scenario file")->required();
       // A map over the scenario's bounds (docs/maps.md): what it holds and the surfaces found in
       // it.
       auto map = std::make_shared<std::string>();
       auto ms = std::make_shared<world::MapSettings>();
       sub.add_option("--map", *map,
                      "a map file (.bt .ot .pcd .ply .xyz) to summarize over the bounds");
       sub.add_option("--map-resolution", ms->resolution_m, "a cloud's cell, m (default 0.1)");
       sub.add_flag("--unknown-free", ms->unknown_is_free,
                    "unknown space is free (default: an obstacle)");
       return [file, map, ms]() { return runInfo(*file, *map, *ms); };
     }});

}  // namespace
}  // namespace tensegrone::cli
