// The viewer on a world from a map (docs/viewer.md, Maps): the scene lists the occupied cells as
// runs along x and the surfaces found as runs of columns, counted here against the map itself; the
// page draws them (instanced boxes, squares coloured by label) in headless Chromium without errors.
#include <gtest/gtest.h>

#include <fstream>
#include <memory>
#include <nlohmann/json.hpp>

#include "chromium.hpp"
#include "fixture.hpp"
#include "tensegrone/core/map_data.hpp"
#include "tensegrone/viz/viewer.hpp"
#include "tensegrone/world/map_surfaces.hpp"
#include "tensegrone/world/occupancy_map.hpp"

namespace tensegrone::viz {
namespace {

using namespace test;  // NOLINT: the Chromium helpers

/// The fixture's scenario in a 4 x 4 x 2 m world from a cloud: the ground and a 1 x 1 m top at
/// 0.55 m over cells 1.5-2.5 (unknown space free, so only the points' cells are occupied).
Scenario mapScenario() {
  Scenario sc = Fixture().scenario;
  auto data = std::make_shared<MapData>();
  data->format = MapFormat::kXyz;
  data->file = "box.xyz";
  for (double x = 0.01; x < 4.0; x += 0.05)
    for (double y = 0.01; y < 4.0; y += 0.05) data->points.push_back(Vec3(x, y, 0.0));
  for (double x = 1.51; x < 2.5; x += 0.02)
    for (double y = 1.51; y < 2.5; y += 0.02) data->points.push_back(Vec3(x, y, 0.55));
  WorldSpec w;
  w.bounds = Aabb{Vec3(0, 0, 0), Vec3(4, 4, 2)};
  MapSpec m;
  m.file = "box.xyz";
  m.resolution_m = 0.1;
  m.unknown_free = true;
  m.data = data;
  w.map = m;
  sc.world = w;
  sc.start.position = Vec2(0.8, 0.8);
  sc.start.on = kGround;
  sc.goal.position = Vec3(3.2, 3.2, 0.0);
  sc.goal.on = kGround;
  return sc;
}

TEST(MapPage, TheSceneHoldsTheOccupiedCellsAndTheSurfacesFound) {
  const Scenario sc = mapScenario();
  const world::World w(sc.world);
  const Json scene = Json::parse(sceneJson(sc, w, robotDrawing(sc.robot.tensegrity), 1.0, 20));
  ASSERT_TRUE(scene.contains("map"));
  const Json& m = scene["map"];
  // The top's 10 x 10 cells in layer 5, one run of 10 per row, capped at the top's height.
  EXPECT_EQ(m["cells"], 100);
  ASSERT_EQ(m["runs"].size(), 40u);
  for (std::size_t q = 0; q < 10; ++q) {
    EXPECT_EQ(m["runs"][4 * q], 15);
    EXPECT_EQ(m["runs"][4 * q + 1], 15 + static_cast<int>(q));
    EXPECT_EQ(m["runs"][4 * q + 2], 5);
    EXPECT_EQ(m["runs"][4 * q + 3], 10);
    EXPECT_DOUBLE_EQ(m["top"][q].get<double>(), 0.55);
  }
  // Every column of every surface found, once, labeled as the World names them.
  const Json& s = m["surfaces"];
  ASSERT_EQ(s["id"].size(), w.mapSurfaces().size());
  for (std::size_t k = 0; k < w.mapSurfaces().size(); ++k) {
    const world::MapSurface& ms = w.mapSurfaces()[k];
    if (ms.id == kGround)
      EXPECT_EQ(s["id"][k], "ground");
    else
      EXPECT_EQ(s["id"][k], kMapSurfaceBase + ms.id);
    int columns = 0;
    for (int q = s["start"][k]; q < s["start"][k + 1].get<int>(); ++q)
      columns += s["columns"][3 * q + 2].get<int>();
    EXPECT_EQ(columns, static_cast<int>(ms.cells.size())) << k;
  }
  EXPECT_EQ(s["id"].back(), kMapSurfaceBase + 0);
}

TEST(MapPage, DrawsTheCellsAndSurfacesInChromium) {
  if (!fs::exists(kChromium)) GTEST_SKIP() << "Chromium is not installed at " << kChromium;
  const Scenario sc = mapScenario();
  const world::World w(sc.world);
  const fs::path page = artifactDir() / "map-view.html";
  std::ofstream(page) << viewerHtml(sc, w, robotDrawing(sc.robot.tensegrity), "", "");
  const Json scene = Json::parse(sceneJson(sc, w, robotDrawing(sc.robot.tensegrity), 1.0, 100));
  const fs::path out = artifactDir() / "map-view";
  Json st;
  for (int budget : {2000, 6000}) {  // software rendering on a loaded machine may miss the first
    ASSERT_EQ(chromium("file://" + page.string(), "--dump-dom", out,
                       (artifactDir() / "profile-map-view").string(), "800,600", budget),
              0)
        << slurp(out.string() + ".stderr");
    st = statusOf(slurp(out.string() + ".stdout"));
    if (st.is_object() && st.value("ready", false)) break;
  }
  ASSERT_TRUE(st.is_object()) << "no status element in the dumped page";
  EXPECT_TRUE(st["ready"].get<bool>());
  EXPECT_TRUE(st["errors"].empty()) << st["errors"].dump(1);
  const Json& c = st["counts"];
  EXPECT_EQ(c["obstacles"], 0);
  EXPECT_EQ(c["map_cells"], 100);
  EXPECT_EQ(c["map_boxes"], 10);
  EXPECT_EQ(c["map_points"], 0);
  EXPECT_EQ(c["map_surface_runs"], scene["map"]["surfaces"]["columns"].size() / 3);
  EXPECT_EQ(c["tops"], 1);  // map 0
  EXPECT_LT(c["draw_calls"].get<int>(), 20);
}

}  // namespace
}  // namespace tensegrone::viz
