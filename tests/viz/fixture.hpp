#pragma once
// The viewer tests' fixture: tests/data/viz/scenario.yaml with its hand-made plan and roadmap
// (written by tests/data/viz/make_fixture.mjs from docs/tensegrity.md's node table).
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "tensegrone/core/scenario.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/viz/drawing.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::viz::test {

inline std::string dataPath(const std::string& name) {
  return std::string(TENSEGRONE_SOURCE_DIR) + "/tests/data/viz/" + name;
}

struct Fixture {
  Scenario scenario = io::readScenarioFile(dataPath("scenario.yaml"));
  world::World world{scenario.world};
  RobotDrawing robot = robotDrawing(scenario.robot.tensegrity);
  std::string plan_text = io::readFile(dataPath("plan.json"));
  std::string roadmap_text = io::readFile(dataPath("roadmap.json"));
  nlohmann::json plan = nlohmann::json::parse(plan_text);
  nlohmann::json roadmap = nlohmann::json::parse(roadmap_text);

  /// Independent counts, straight from the JSON files: `per` counts one segment of `mode`.
  template <class F>
  int sum(const char* mode, F&& per) const {
    int n = 0;
    for (const auto& s : plan["segments"])
      if (s["mode"] == mode) n += static_cast<int>(per(s));
    return n;
  }
  int rollSteps() const {
    return sum("roll", [](const auto& s) { return s["steps"].size(); });
  }
  int takeoffSteps() const {
    return sum("roll", [&](const auto& s) {
      int n = 0;
      for (const auto& st : s["steps"])
        for (const auto& f : plan["robot"]["takeoff_faces"]) n += st["face"] == f ? 1 : 0;
      return n;
    });
  }
  int flySamples() const {
    return sum("fly", [](const auto& s) { return s["samples"].size(); });
  }
  int controlPoints() const {
    return sum("fly", [](const auto& s) { return s["bspline"]["control_points"].size(); });
  }
  int nodesOfKind(const std::string& kind) const {
    int n = 0;
    for (const auto& x : roadmap["nodes"]) n += x["kind"] == kind ? 1 : 0;
    return n;
  }
};

}  // namespace tensegrone::viz::test
