// `on: map` (docs/scenario.md): a start or a goal names a map top by its position, resolved to the
// top found under it once the world is built. The oracle is the analytic box the map was made of.
#include <gtest/gtest.h>

#include <cmath>
#include <memory>

#include "plan_fixtures.hpp"
#include "tensegrone/verify/scenario_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone {
namespace {

constexpr double kRes = 0.25;

// A fully known octree of two boxes on the ground: a 3 x 3 m top at 1 m around (3, 3) and a
// 2 x 2 m top at 2 m around (8, 8); labels in grid order (z, then y, then x), so the lower is 0.
Scenario mapScenario() {
  Scenario sc = testing::smallScenario();
  sc.world.obstacles.clear();
  sc.world.bounds = Aabb{Vec3(0, 0, 0), Vec3(11, 11, 3)};
  const auto inside = [](const Vec3& c) {
    const bool a = std::abs(c.x() - 3) < 1.5 && std::abs(c.y() - 3) < 1.5 && c.z() < 1.0;
    const bool b = std::abs(c.x() - 8) < 1.0 && std::abs(c.y() - 8) < 1.0 && c.z() < 2.0;
    return a || b;
  };
  auto data = std::make_shared<MapData>();
  data->format = MapFormat::kOctomapBinary;
  data->file = "boxes.bt";
  data->resolution = kRes;
  for (int k = 0; k < 12; ++k)
    for (int j = 0; j < 44; ++j)
      for (int i = 0; i < 44; ++i) {
        const Vec3 c = kRes * Vec3(i + 0.5, j + 0.5, k + 0.5);
        data->cells.push_back({c, kRes, k == 0 || inside(c) ? 0.97 : 0.12});
      }
  MapSpec m;
  m.file = "boxes.bt";
  m.data = data;
  sc.world.map = m;
  sc.start.on = kMapTopUnder;
  sc.start.position = Vec2(3, 3);
  sc.goal.on = kMapTopUnder;
  sc.goal.position = Vec3(8, 8, 0);
  return sc;
}

TEST(MapTops, AStartAndAGoalOnAMapTopAreNamedByPosition) {
  Scenario sc = mapScenario();
  const world::World w(sc.world);
  const std::vector<Fault> faults = verify::resolveMapTops(sc, w);
  EXPECT_TRUE(faults.empty()) << (faults.empty() ? "" : faults[0].message);
  EXPECT_EQ(sc.start.on, kMapSurfaceBase + 0);
  EXPECT_EQ(sc.goal.on, kMapSurfaceBase + 1);
  EXPECT_NEAR(w.surfaceHeight(sc.start.on), 1.0 - kRes / 2, 1e-9);  // octree: cell centres
  EXPECT_NEAR(w.surfaceHeight(sc.goal.on), 2.0 - kRes / 2, 1e-9);
  // The checker resolves a scenario built in code the same way: the same faults, none here.
  Scenario unresolved = mapScenario();
  const std::vector<Fault> direct = verify::checkScenario(unresolved, w);
  const std::vector<Fault> after = verify::checkScenario(sc, w);
  ASSERT_EQ(direct.size(), after.size());
  EXPECT_TRUE(after.empty()) << (after.empty() ? "" : after[0].path + ": " + after[0].message);
}

TEST(MapTops, NoTopUnderThePositionIsAFaultAtItsOn) {
  Scenario sc = mapScenario();
  sc.start.position = Vec2(6, 2);  // the ground: no top there
  sc.goal.position = Vec3(8, 8, 0);
  const world::World w(sc.world);
  const std::vector<Fault> faults = verify::resolveMapTops(sc, w);
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].path, "start.on");
  EXPECT_NE(faults[0].message.find("no rollable top was found in the map under (6.000, 2.000)"),
            std::string::npos)
      << faults[0].message;
  EXPECT_EQ(sc.start.on, kMapTopUnder);  // left as it was
  EXPECT_EQ(sc.goal.on, kMapSurfaceBase + 1);
}

}  // namespace
}  // namespace tensegrone
