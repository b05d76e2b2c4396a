// Tests of the viewer's plain data: footprints, plan counts, roadmap reading, the ESDF slice.
#include "tensegrone/viz/drawing.hpp"

#include <gtest/gtest.h>

#include <set>

#include "fixture.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::viz {
namespace {

using test::Fixture;

TEST(RobotDrawing, HasTheDocsNodesRodsAndCables) {
  const RobotDrawing r = robotDrawing(TensegritySpec{});
  ASSERT_EQ(r.nodes_body.size(), 12u);
  EXPECT_EQ(r.rods.size(), 6u);
  EXPECT_EQ(r.cables.size(), 24u);
  // docs/tensegrity.md at 45 deg: every rod has length L = 0.8, every cable the same length c.
  for (const auto& e : r.rods)
    EXPECT_NEAR((r.nodes_body[e[0]] - r.nodes_body[e[1]]).norm(), 0.8, 1e-12);
  const double c = (r.nodes_body[1] - r.nodes_body[4]).norm();
  for (const auto& e : r.cables)
    EXPECT_NEAR((r.nodes_body[e[0]] - r.nodes_body[e[1]]).norm(), c, 1e-12);
  // Node 0 is (s, 0, -h) with 2s / L = 0.469.
  EXPECT_NEAR(2 * r.nodes_body[0].x() / 0.8, 0.469, 5e-4);
  EXPECT_EQ(r.takeoff_faces, (std::vector<FaceNodes>{{0, 9, 10}, {7, 9, 11}}));
}

TEST(Footprints, LieOnTheirSupportAndMatchTheFaces) {
  const Fixture f;
  const Plan plan = io::parsePlanJson(f.plan_text, "plan.json");
  const auto feet = footprints(plan, f.robot);
  ASSERT_EQ(static_cast<int>(feet.size()), f.rollSteps());
  int takeoff = 0;
  std::size_t k = 0;
  for (const auto& seg : plan.segments) {
    if (seg.mode() != Mode::kRoll) continue;
    const double support = seg.roll().on == kGround ? 0.0 : f.world.surface(seg.roll().on)->height;
    for (const auto& st : seg.roll().steps) {
      const Footprint& fp = feet[k++];
      for (int i = 0; i < 3; ++i) {
        EXPECT_NEAR(fp.corners[i].z(), support, 1e-5) << "step " << k;
        // Same distances as the face's body-frame edges: the corners are that face's nodes.
        const int a = st.face[i], b = st.face[(i + 1) % 3];
        EXPECT_NEAR((fp.corners[i] - fp.corners[(i + 1) % 3]).norm(),
                    (f.robot.nodes_body[a] - f.robot.nodes_body[b]).norm(), 1e-5);
      }
      takeoff += fp.takeoff ? 1 : 0;
    }
  }
  EXPECT_EQ(takeoff, f.takeoffSteps());
  EXPECT_GT(takeoff, 0);
}

TEST(PlanCounts, MatchTheFile) {
  const Fixture f;
  const PlanCounts c = countPlan(io::parsePlanJson(f.plan_text, "plan.json"));
  EXPECT_EQ(c.roll_segments, 2);
  EXPECT_EQ(c.fly_segments, 1);
  EXPECT_EQ(c.roll_steps, f.rollSteps());
  EXPECT_EQ(c.flight_samples, f.flySamples());
  EXPECT_EQ(c.control_points, f.controlPoints());
}

TEST(RoadmapDrawing, ReadsNodesEdgesAndGuidePaths) {
  const Fixture f;
  const RoadmapDrawing r = parseRoadmapDrawing(f.roadmap_text, "roadmap.json");
  EXPECT_EQ(r.guards(), f.nodesOfKind("guard"));
  EXPECT_EQ(r.bridges(), f.nodesOfKind("bridge"));
  EXPECT_EQ(r.edges.size(), f.roadmap["edges"].size());
  ASSERT_EQ(r.guide_paths.size(), 1u);
  EXPECT_EQ(r.guide_paths[0].size(), 7u);  // 2 + 5 + 2 points, the shared switch points once
  EXPECT_EQ(r.nodes[0].label, kGround);
  EXPECT_EQ(r.nodes[1].label, 1);
  EXPECT_EQ(r.nodes[6].label, kAir);
}

TEST(RoadmapDrawing, AlsoReadsSeparateGuardAndBridgeLists) {
  const auto r = parseRoadmapDrawing(
      R"({"guards":[{"p":[0,0,0],"on":"ground"},{"p":[1,0,0],"on":3}],"bridges":[{"p":[2,0,1],"on":"air"}],
          "edges":[[0,2],[1,2]]})",
      "r");
  EXPECT_EQ(r.guards(), 2);
  EXPECT_EQ(r.bridges(), 1);
  EXPECT_EQ(r.nodes[1].label, 3);
  EXPECT_EQ(r.edges.size(), 2u);
}

TEST(RoadmapDrawing, RefusesBrokenFiles) {
  EXPECT_THROW(parseRoadmapDrawing("{not json", "r.json"), InputError);
  EXPECT_THROW(parseRoadmapDrawing(R"({"nodes":[{"position":[0,0]}]})", "r.json"), InputError);
  EXPECT_THROW(parseRoadmapDrawing(R"({"nodes":[{"position":[0,0,0]}],"edges":[[0,1]]})", "r.json"),
               InputError);
  try {
    parseRoadmapDrawing(R"({"nodes":[{"position":[0,0,0],"label":"sea"}]})", "r.json");
    FAIL() << "a bad label was accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("nodes[0].label"), std::string::npos) << e.what();
  }
  EXPECT_TRUE(parseRoadmapDrawing("", "r.json").nodes.empty());
}

//   y
//   8 +----------------+
//     |     +----+     |   one box, 2 m wide, 2 m tall, centred at (5, 4)
//     |     |####|     |
//   0 +----------------+ x = 10
TEST(EsdfSlice, HasTheBoxInsideAndExactDistancesOutside) {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(10, 8, 4)};
  Obstacle box;
  box.center = Vec3(5, 4, 1);
  box.size = Vec3(2, 2, 2);
  spec.obstacles.push_back(box);
  const world::World world(spec);
  const EsdfSlice low = esdfSlice(world, 1.0, 40);
  EXPECT_DOUBLE_EQ(low.resolution, 0.25);
  ASSERT_EQ(low.nx, 40);
  ASSERT_EQ(low.ny, 32);
  ASSERT_EQ(low.distance.size(), 40u * 32u);
  int inside = 0;
  for (int j = 0; j < low.ny; ++j) {
    for (int i = 0; i < low.nx; ++i) {
      const Vec3 p(low.origin.x() + (i + 0.5) * low.resolution,
                   low.origin.y() + (j + 0.5) * low.resolution, 1.0);
      const double d = low.distance[j * low.nx + i];
      const double exact = world.signedDistance(p);
      inside += d < 0 ? 1 : 0;
      if (exact > low.resolution) {
        EXPECT_NEAR(d, exact, low.resolution) << i << "," << j;
      }
      if (exact < -low.resolution) {
        EXPECT_LT(d, 0.0);
      }
    }
  }
  EXPECT_EQ(inside, 8 * 8);  // the box's 2 m x 2 m in 0.25 m cells
  // Above the box (z = 3), nothing is inside, and the box lies 1 m below.
  const EsdfSlice high = esdfSlice(world, 3.0, 40);
  const float above = high.distance[(4 * 4 - 1) * high.nx + 4 * 4];  // the cell at about (4.1, 3.9)
  EXPECT_NEAR(above, 1.0, 0.25);
  for (float d : high.distance) EXPECT_GT(d, 0.0f);
}

TEST(DefaultSliceHeight, IsTheFlightsMedianElseOneMetreUp) {
  const Aabb bounds{Vec3(0, 0, 0), Vec3(10, 10, 5)};
  EXPECT_DOUBLE_EQ(defaultSliceHeight(nullptr, bounds), 1.0);
  Plan plan;
  Segment s;
  s.motion = FlySegment{};
  for (double z : {1.0, 4.0, 2.0, 9.0, 3.0})
    s.fly().samples.push_back({0.0, Vec3(0, 0, z), Vec3::Zero(), Vec3::Zero()});
  plan.segments.push_back(s);
  EXPECT_DOUBLE_EQ(defaultSliceHeight(&plan, bounds), 3.0);
  plan.segments[0].fly().samples = {{0.0, Vec3(0, 0, 9.0), Vec3::Zero(), Vec3::Zero()}};
  EXPECT_DOUBLE_EQ(defaultSliceHeight(&plan, bounds), 5.0);  // clamped into the bounds
}

TEST(LabelColour, TellsAirGroundAndTopsApart) {
  std::set<std::string> colours{labelColour(kAir), labelColour(kGround)};
  for (int k = 0; k < 8; ++k) colours.insert(labelColour(k));
  EXPECT_EQ(colours.size(), 10u);
}

}  // namespace
}  // namespace tensegrone::viz
