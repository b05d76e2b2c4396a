// Every family x seeds 1..20: valid for both readers (io's file rules after a write, verify's
// geometric rules), round-trips, deterministic, and its witness is really clear in the world.
#include "tensegrone/generate/generate.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "../io/scenario_compare.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/verify/scenario_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::generate {
namespace {

std::string faultText(const std::vector<Fault>& faults) {
  std::string s;
  for (const Fault& f : faults) s += f.str() + "\n";
  return s;
}

// The witness, checked with the world's exact geometry (independent of how it was kept clear):
// rolling legs keep the body's bounding sphere clear and stay on their surface, flights keep
// bounding radius + aerial clearance, and the legs join start to goal.
void expectWitnessClear(const Generated& g, const world::World& w) {
  const Scenario& s = g.scenario;
  const double radius = Tensegrity(s.robot.tensegrity).boundingRadius();
  ASSERT_FALSE(g.witness.legs.empty());
  EXPECT_LT((g.witness.legs.front().points.front().head<2>() - s.start.position).norm(), 0.02);
  const Vec3 end = g.witness.legs.back().points.back();
  EXPECT_LT((end.head<2>() - s.goal.position.head<2>()).norm(), 0.02);
  for (std::size_t l = 0; l < g.witness.legs.size(); ++l) {
    const Witness::Leg& leg = g.witness.legs[l];
    if (l > 0) {
      EXPECT_LT(
          (leg.points.front().head<2>() - g.witness.legs[l - 1].points.back().head<2>()).norm(),
          1e-9);
    }
    const double clearance = leg.fly ? radius + s.robot.aerial.clearance : radius;
    const SurfaceId ignore =
        leg.fly ? kAir : (leg.on == kGround ? kAir : w.surfaceOfObstacle(leg.on));
    std::vector<Vec3> pts = leg.points;
    if (leg.fly) {  // takeoff and landing: the sphere's bottom 1 cm above the surface
      pts.front().z() += s.robot.aerial.clearance + 0.01;
      pts.back().z() += s.robot.aerial.clearance + 0.01;
    }
    for (std::size_t i = 0; i + 1 < pts.size(); ++i) {
      const Vec3& a = pts[i];
      const Vec3& b = pts[i + 1];
      EXPECT_TRUE(w.segmentClear(a, b, clearance, ignore)) << g.witness.describe();
      if (leg.fly) continue;
      const SurfaceId on = leg.on == kGround ? kGround : w.surfaceOfObstacle(leg.on);
      for (int k = 0; k <= 20; ++k) {
        const Vec3 p = a + (b - a) * (k / 20.0);
        EXPECT_TRUE(w.diskOnSurface(on, p.head<2>(), 0.5 * radius)) << p.transpose();
      }
    }
  }
}

class Families : public ::testing::TestWithParam<std::string> {};

TEST_P(Families, ValidRoundTripsAndWitnessClearForSeeds1To20) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    SCOPED_TRACE(GetParam() + " seed " + std::to_string(seed));
    const Generated g = generateScenario(GetParam(), seed);
    const std::string text = io::writeScenario(g.scenario);
    Scenario back;
    ASSERT_NO_THROW(back = io::parseScenario(text, "gen.yaml")) << text;
    EXPECT_EQ(testing::fieldDump(back), testing::fieldDump(g.scenario));
    const world::World w(back.world);
    EXPECT_EQ(faultText(verify::checkScenario(back, w)), "");
    expectWitnessClear(g, w);
  }
}

TEST_P(Families, SameSeedSameBytesOtherSeedOtherBytes) {
  const std::string a = io::writeScenario(generateScenario(GetParam(), 7).scenario);
  EXPECT_EQ(a, io::writeScenario(generateScenario(GetParam(), 7).scenario));
  EXPECT_NE(a, io::writeScenario(generateScenario(GetParam(), 8).scenario));
}

INSTANTIATE_TEST_SUITE_P(All, Families,
                         ::testing::Values("forest", "city", "wall", "plateau", "maze", "scale-10",
                                           "scale-100", "scale-1000"),
                         [](const auto& info) {
                           std::string n = info.param;
                           for (char& c : n) c = c == '-' ? '_' : c;
                           return n;
                         });

TEST(Generate, FamiliesFollowTargets) {
  const Scenario forest = generateScenario("forest", 3).scenario;
  EXPECT_EQ(forest.world.obstacles.size(), 60u);
  EXPECT_EQ(forest.world.bounds.max, Vec3(40, 40, 5));
  for (const Obstacle& o : forest.world.obstacles) {
    EXPECT_EQ(o.type, ShapeType::kCylinder);
    EXPECT_GE(o.radius, 0.3);
    EXPECT_LE(o.radius, 1.0);
  }
  EXPECT_EQ(generateScenario("city", 3).scenario.world.obstacles.size(), 30u);
  const Scenario wall = generateScenario("wall", 3).scenario;
  EXPECT_EQ(wall.world.obstacles[0].size, Vec3(0.6, 40, 6));
  EXPECT_LT(wall.start.position.x(), 20.0);
  EXPECT_GT(wall.goal.position.x(), 20.0);
  const Scenario plateau = generateScenario("plateau", 3).scenario;
  EXPECT_EQ(plateau.goal.on, 0);
  EXPECT_GE(plateau.world.obstacles.size(), 1u);
  EXPECT_LE(plateau.world.obstacles.size(), 3u);
  // scale-N keeps the city's density: N obstacles per (40 m)^2 * N / 30.
  for (int n : {10, 100, 1000}) {
    const Scenario s = generateScenario("scale-" + std::to_string(n), 2).scenario;
    const double area = s.world.bounds.size().x() * s.world.bounds.size().y();
    EXPECT_EQ(static_cast<int>(s.world.obstacles.size()), n);
    EXPECT_NEAR(n / area, 30.0 / 1600.0, 1e-3 * 30.0 / 1600.0);
  }
}

// maze: rolling only, opposite corners, and at x = 10 and x = 20 a wall that a body sphere can pass
// only through one gap (probed with the world's exact geometry), the two gaps in opposite halves.
TEST(Generate, MazeWallsHaveOneStaggeredGapEach) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    const Scenario s = generateScenario("maze", seed).scenario;
    EXPECT_FALSE(s.robot.can_fly);
    EXPECT_EQ(s.world.bounds.max, Vec3(30, 20, 5));
    EXPECT_GT((s.goal.position.head<2>() - s.start.position).norm(), 28.0);
    const world::World w(s.world);
    const double r = Tensegrity(s.robot.tensegrity).boundingRadius();
    double gap_mid[2] = {0, 0};
    for (int k = 0; k < 2; ++k) {
      const double x = 10.0 + 10.0 * k;
      std::vector<double> open;  // y of the probes that cross the wall line clear
      for (double y = 0.05; y < 20.0; y += 0.05) {
        if (w.segmentClear(Vec3(x - 0.6, y, r), Vec3(x + 0.6, y, r), 0.0, kAir)) open.push_back(y);
      }
      ASSERT_FALSE(open.empty());
      EXPECT_GT(open.back() - open.front(), 2.7);
      EXPECT_LT(open.back() - open.front(), 3.5);  // one gap: the open probes are contiguous
      gap_mid[k] = (open.front() + open.back()) / 2;
    }
    EXPECT_NE(gap_mid[0] < 10.0, gap_mid[1] < 10.0);
  }
}

// The kilometre worlds (docs/suites.md): seed 1 only (each holds 10,000 or 50,000 obstacles),
// checked like the other families, plus their sizes and the site's local trip.
TEST(Generate, KilometreWorldsValidWitnessClearAndSized) {
  for (const std::string family : {"scale-10000", "site"}) {
    for (std::uint64_t seed = 1; seed <= 1; ++seed) {
      SCOPED_TRACE(family + " seed " + std::to_string(seed));
      const Generated g = generateScenario(family, seed);
      const Scenario& s = g.scenario;
      const std::string text = io::writeScenario(s);
      Scenario back;
      ASSERT_NO_THROW(back = io::parseScenario(text, "gen.yaml"));
      EXPECT_EQ(testing::fieldDump(back), testing::fieldDump(s));
      const world::World w(back.world);
      EXPECT_EQ(faultText(verify::checkScenario(back, w)), "");
      expectWitnessClear(g, w);
      const Vec3 size = s.world.bounds.size();
      const double trip = (s.goal.position.head<2>() - s.start.position).norm();
      if (family == "site") {
        EXPECT_EQ(s.world.obstacles.size(), 50000u);
        EXPECT_EQ(size, Vec3(2000, 2000, 8));
        EXPECT_GE(trip, 100.0 - 0.02);  // rounded to 1 cm
        EXPECT_LE(trip, 500.0 + 0.02);
      } else {
        EXPECT_EQ(s.world.obstacles.size(), 10000u);
        EXPECT_NEAR(size.x(), 40.0 * std::sqrt(10000.0 / 30.0), 0.01);  // 730.3 m: city density
        EXPECT_EQ(size.x(), size.y());
        EXPECT_GT(trip, std::sqrt(2.0) * (size.x() - 4.0) - 0.02);  // opposite corners
      }
    }
  }
}

TEST(Generate, CitySeedsMixGoalsOnTopsAndOnTheGround) {
  int on_top = 0;
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    on_top += generateScenario("city", seed).scenario.goal.on != kGround;
  }
  EXPECT_GT(on_top, 0);
  EXPECT_LT(on_top, 20);
}

TEST(Generate, UnknownFamilyIsInputError) {
  EXPECT_THROW(generateScenario("jungle", 1), InputError);
  EXPECT_THROW(generateScenario("scale-50", 1), InputError);
}

}  // namespace
}  // namespace tensegrone::generate
