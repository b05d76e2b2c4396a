// world.map in scenario files (docs/scenario.md, ### world.map): read strictly, the map file read
// once with the scenario and its digest kept, every key and default documented.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>

#include "scenario_compare.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/map_read.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/io/sha256.hpp"

namespace tensegrone::io {
namespace {

const std::string kMaps = std::string(TENSEGRONE_SOURCE_DIR) + "/tests/data/maps";

std::string slurp(const std::string& p) {
  std::ifstream in(p, std::ios::binary);
  std::ostringstream s;
  s << in.rdbuf();
  return s.str();
}

std::string scenarioWithMap(const std::string& map_block) {
  return "format: tensegrone-scenario/1\nname: m\nworld:\n  bounds: {min: [0, 0, 0], max: [10, "
         "10, 4]}\n  map:\n" +
         map_block + "start: {position: [1, 1]}\ngoal: {position: [8, 8]}\n";
}

std::string faultsOf(const std::string& text) {
  try {
    parseScenario(text, "t.yaml", kMaps);
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(ScenarioMap, DefaultsAndTheFileReadOnce) {
  const Scenario s = parseScenario(scenarioWithMap("    file: cloud.xyz\n"), "t.yaml", kMaps);
  ASSERT_TRUE(s.world.map.has_value());
  const MapSpec& m = *s.world.map;
  EXPECT_EQ(m.file, "cloud.xyz");
  EXPECT_EQ(m.resolution_m, 0.0);
  EXPECT_EQ(m.occupied_threshold, 0.5);
  EXPECT_EQ(m.free_threshold, 0.5);
  EXPECT_FALSE(m.unknown_free);
  EXPECT_TRUE(m.sensor_origins.empty());
  EXPECT_EQ(m.max_range_m, 0.0);
  EXPECT_EQ(m.sensor_step_deg, 1.0);
  EXPECT_EQ(m.range_noise_m, 0.02);
  EXPECT_FALSE(m.no_return_free);
  EXPECT_EQ(m.min_elevation_deg, -90.0);
  EXPECT_EQ(m.max_elevation_deg, 90.0);
  EXPECT_EQ(m.step_m, 0.06);
  EXPECT_EQ(m.max_slope_deg, 5.0);
  EXPECT_EQ(m.min_radius_m, 0.3);
  // The digest is of the file's bytes; the data is what the map reader makes of them.
  EXPECT_EQ(m.sha256, sha256Hex(slurp(kMaps + "/cloud.xyz")));
  ASSERT_NE(m.data, nullptr);
  const MapData direct = readMapFile(kMaps + "/cloud.xyz");
  ASSERT_EQ(m.data->points.size(), direct.points.size());
  for (std::size_t i = 0; i < direct.points.size(); ++i)
    EXPECT_EQ(m.data->points[i], direct.points[i]);
  // A scenario without a map has none.
  const Scenario plain = parseScenario(
      "format: tensegrone-scenario/1\nname: m\nworld:\n  bounds: {min: [0, 0, 0], max: [10, 10, "
      "4]}\nstart: {position: [1, 1]}\ngoal: {position: [8, 8]}\n",
      "t.yaml");
  EXPECT_FALSE(plain.world.map.has_value());
}

TEST(ScenarioMap, EveryKeyIsRead) {
  const Scenario s = parseScenario(
      scenarioWithMap("    file: two_cells.bt\n    resolution_m: 0.2\n    occupied_threshold: 0.7\n"
                      "    free_threshold: 0.2\n    unknown: free\n"
                      "    sensor_origins: [[1, 2, 3], [4, 5, 6]]\n    max_range_m: 12\n"
                      "    sensor_step_deg: 0.5\n    range_noise_m: 0.03\n"
                      "    no_return: free\n    elevation_deg: [-30, 15]\n"
                      "    surfaces: {step_m: 0.04, max_slope_deg: 3, min_radius_m: 0.5}\n"),
      "t.yaml", kMaps);
  const MapSpec& m = *s.world.map;
  EXPECT_EQ(m.resolution_m, 0.2);
  EXPECT_EQ(m.occupied_threshold, 0.7);
  EXPECT_EQ(m.free_threshold, 0.2);
  EXPECT_TRUE(m.unknown_free);
  ASSERT_EQ(m.sensor_origins.size(), 2u);
  EXPECT_EQ(m.sensor_origins[1], Vec3(4, 5, 6));
  EXPECT_EQ(m.max_range_m, 12.0);
  EXPECT_EQ(m.sensor_step_deg, 0.5);
  EXPECT_EQ(m.range_noise_m, 0.03);
  EXPECT_TRUE(m.no_return_free);
  EXPECT_EQ(m.min_elevation_deg, -30.0);
  EXPECT_EQ(m.max_elevation_deg, 15.0);
  EXPECT_EQ(m.step_m, 0.04);
  EXPECT_EQ(m.max_slope_deg, 3.0);
  EXPECT_EQ(m.min_radius_m, 0.5);
  EXPECT_EQ(m.sha256, sha256Hex(slurp(kMaps + "/two_cells.bt")));
  // Written out and read back, the same map block (the writer's contract).
  const Scenario back = parseScenario(writeScenario(s), "back.yaml", kMaps);
  EXPECT_EQ(testing::fieldDump(back), testing::fieldDump(s));
  EXPECT_EQ(back.world.map->sha256, m.sha256);
}

// `on: map` names the map's top under the position (resolved once the world is built); without a
// map it is a fault, and the writer writes it back as `map`.
TEST(ScenarioMap, OnMapNamesTheMapsTopByPosition) {
  const std::string text =
      "format: tensegrone-scenario/1\nname: m\nworld:\n  bounds: {min: [0, 0, 0], max: [10, 10, "
      "4]}\n  map:\n    file: cloud.xyz\nstart: {position: [1, 1], on: map}\ngoal: {position: "
      "[8, 8], on: map}\n";
  const Scenario s = parseScenario(text, "t.yaml", kMaps);
  EXPECT_EQ(s.start.on, kMapTopUnder);
  EXPECT_EQ(s.goal.on, kMapTopUnder);
  const Scenario back = parseScenario(writeScenario(s), "back.yaml", kMaps);
  EXPECT_EQ(back.start.on, kMapTopUnder);
  EXPECT_EQ(back.goal.on, kMapTopUnder);
  Scenario resolved = s;  // a resolved top is written as `map` too: its label is the map's
  resolved.start.on = kMapSurfaceBase + 2;
  EXPECT_EQ(parseScenario(writeScenario(resolved), "back.yaml", kMaps).start.on, kMapTopUnder);
  const std::string no_map =
      "format: tensegrone-scenario/1\nname: m\nworld:\n  bounds: {min: [0, 0, 0], max: [10, 10, "
      "4]}\nstart: {position: [1, 1], on: map}\ngoal: {position: [8, 8]}\n";
  const std::string f = faultsOf(no_map);
  EXPECT_NE(f.find("t.yaml:5:31: start.on: on: map names the map's top under the position, but "
                   "the world has no map"),
            std::string::npos)
      << f;
}

TEST(ScenarioMap, FaultsNameTheFileLineAndColumn) {
  const auto has = [](const std::string& text, const std::string& what) {
    const std::string f = faultsOf(scenarioWithMap(text));
    EXPECT_NE(f.find(what), std::string::npos) << "want: " << what << "\ngot: " << f;
  };
  has("    file: cloud.xyz\n    colour: red\n", "t.yaml:7:5: world.map.colour");
  has("    resolution_m: 0.1\n", "t.yaml:6:5: world.map: missing key 'file'");
  has("    file: nothere.xyz\n", "t.yaml:6:11: world.map.file: no such map file: ");
  has("    file: cloud.xyz\n    resolution_m: -1\n", "t.yaml:7:19: world.map.resolution_m");
  has("    file: cloud.xyz\n    occupied_threshold: 1.5\n",
      "world.map.occupied_threshold: must be a probability in [0, 1], got 1.5");
  has("    file: cloud.xyz\n    occupied_threshold: 0.4\n    free_threshold: 0.6\n",
      "t.yaml:8:21: world.map.free_threshold: must be <= occupied_threshold (0.4), got 0.6");
  has("    file: cloud.xyz\n    unknown: maybe\n", "t.yaml:7:14: world.map.unknown");
  has("    file: cloud.xyz\n    sensor_origins: [[1, 2]]\n", "world.map.sensor_origins[0]");
  has("    file: cloud.xyz\n    surfaces: {max_slope_deg: 90}\n",
      "world.map.surfaces.max_slope_deg: must be in (0, 90) degrees, got 90");
  has("    file: cloud.xyz\n    surfaces: {slope: 3}\n", "world.map.surfaces.slope");
  has("    file: cloud.xyz\n    sensor_step_deg: 12\n",
      "t.yaml:7:22: world.map.sensor_step_deg: must be in (0, 10] degrees, got 12");
  has("    file: cloud.xyz\n    sensor_step_deg: 0\n", "t.yaml:7:22: world.map.sensor_step_deg");
  has("    file: cloud.xyz\n    range_noise_m: 2\n",
      "t.yaml:7:20: world.map.range_noise_m: must be in [0, 1] m, got 2");
  has("    file: cloud.xyz\n    no_return: free\n",
      "t.yaml:7:16: world.map.no_return: no_return: free needs max_range_m");
  has("    file: cloud.xyz\n    no_return: maybe\n", "t.yaml:7:16: world.map.no_return");
  has("    file: cloud.xyz\n    elevation_deg: [10, -10]\n",
      "t.yaml:7:20: world.map.elevation_deg: must be [lowest, highest]");
  // A faulty map file: the scenario's fault, then the map file's own.
  has("    file: empty.xyz\n", "t.yaml:6:11: world.map.file: names a faulty map file: ");
  has("    file: empty.xyz\n", "empty.xyz");
  has("    file: lie_width.pcd\n", "lie_width.pcd:");
  has("    file: ../maps\n", "world.map.file");
}

// A faulty map and a faulty primitive library in one scenario: both files' own faults are listed.
TEST(ScenarioMap, AFaultyMapAndAFaultyLibraryAreBothListed) {
  std::string text = scenarioWithMap("    file: lie_width.pcd\n");
  text += "robot: {tensegrity: {primitives: ../primitives/faulty.json}}\n";
  const std::string f = faultsOf(text);
  EXPECT_NE(f.find("lie_width.pcd:"), std::string::npos) << f;
  EXPECT_NE(f.find("faulty.json:1:"), std::string::npos) << f;
  EXPECT_NE(f.find("roll_s: must be > 0"), std::string::npos) << f;
}

/// The default column of docs/scenario.md's row for `path` ("| path | rule | default |").
std::string documentedDefault(const std::string& doc, const std::string& path) {
  const std::string key = "| " + path + " |";
  const auto at = doc.find(key);
  if (at == std::string::npos) return "<missing row>";
  const std::string row = doc.substr(at, doc.find('\n', at) - at);
  const auto last = row.rfind('|', row.size() - 2);
  std::string cell = row.substr(last + 1);
  cell = cell.substr(cell.find_first_not_of(' '));
  return cell.substr(0, cell.find_first_of(" |"));
}

TEST(ScenarioMap, DocsListEveryKeyWithItsDefault) {
  const std::string doc = slurp(std::string(TENSEGRONE_SOURCE_DIR) + "/docs/scenario.md");
  const MapSpec m;
  const auto g = [](double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return std::string(buf);
  };
  EXPECT_EQ(documentedDefault(doc, "world.map.resolution_m"), g(m.resolution_m));
  EXPECT_EQ(documentedDefault(doc, "world.map.occupied_threshold"), g(m.occupied_threshold));
  EXPECT_EQ(documentedDefault(doc, "world.map.free_threshold"), g(m.free_threshold));
  EXPECT_EQ(documentedDefault(doc, "world.map.unknown"), m.unknown_free ? "free" : "occupied");
  EXPECT_EQ(documentedDefault(doc, "world.map.sensor_origins"), "[]");
  EXPECT_EQ(documentedDefault(doc, "world.map.max_range_m"), g(m.max_range_m));
  EXPECT_EQ(documentedDefault(doc, "world.map.sensor_step_deg"), g(m.sensor_step_deg));
  EXPECT_EQ(documentedDefault(doc, "world.map.range_noise_m"), g(m.range_noise_m));
  EXPECT_EQ(documentedDefault(doc, "world.map.no_return"), m.no_return_free ? "free" : "unknown");
  EXPECT_EQ(documentedDefault(doc, "world.map.elevation_deg"),
            "[" + g(m.min_elevation_deg) + ",");  // the cell up to its first space
  EXPECT_EQ(documentedDefault(doc, "world.map.surfaces.step_m"), g(m.step_m));
  EXPECT_EQ(documentedDefault(doc, "world.map.surfaces.max_slope_deg"), g(m.max_slope_deg));
  EXPECT_EQ(documentedDefault(doc, "world.map.surfaces.min_radius_m"), g(m.min_radius_m));
  EXPECT_NE(doc.find("| world.map.file | path, R"), std::string::npos);
}

}  // namespace
}  // namespace tensegrone::io
