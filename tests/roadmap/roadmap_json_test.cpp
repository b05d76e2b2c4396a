#include "tensegrone/io/roadmap_json.hpp"

#include <gtest/gtest.h>

#include <cstdio>
#include <filesystem>
#include <fstream>
#include <nlohmann/json.hpp>

#include "worlds.hpp"

namespace tensegrone::roadmap {
namespace {

using testing::box;
using testing::makeQuery;
using testing::makeWorld;

// Side view: a rollable top T (4 x 4, 1 m high) between S and G on the ground.
//   S ..... [ T ] ..... G
class RoadmapJson : public ::testing::Test {
 protected:
  world::World world = makeWorld(Vec3(16, 10, 5), {box(8, 5, 4, 4, 1.0, true)});
  RoadmapQuery query = makeQuery(Vec2(2, 5), Vec2(14, 5));
  Roadmap roadmap = [this] {
    Rng rng(4);
    RoadmapSettings s;
    s.max_samples = 600;
    return buildRoadmap(world, query, s, rng, Termination{});
  }();
};

TEST_F(RoadmapJson, HoldsNodesEdgesAndGuidePaths) {
  ASSERT_FALSE(roadmap.guide_paths.empty());
  const auto j = nlohmann::json::parse(io::writeRoadmapJson(roadmap, "demo", 4));
  EXPECT_EQ(j["format"], "tensegrone-roadmap/1");
  EXPECT_EQ(j["scenario"], "demo");
  EXPECT_EQ(j["seed"], 4);
  EXPECT_EQ(j["samples"], roadmap.samples);
  ASSERT_EQ(j["nodes"].size(), roadmap.nodes.size());
  ASSERT_EQ(j["edges"].size(), roadmap.edges.size());
  ASSERT_EQ(j["guide_paths"].size(), roadmap.guide_paths.size());
  for (std::size_t i = 0; i < roadmap.nodes.size(); ++i) {
    const auto& n = j["nodes"][i];
    const RoadmapNode& r = roadmap.nodes[i];
    EXPECT_EQ(n["kind"], r.kind == NodeKind::kGuard ? "guard" : "bridge");
    const nlohmann::json label = r.label == kAir      ? nlohmann::json("air")
                                 : r.label == kGround ? nlohmann::json("ground")
                                                      : nlohmann::json(r.label);
    EXPECT_EQ(n["label"], label);
    EXPECT_EQ(n["position"][2].get<double>(), r.position.z());
  }
  for (std::size_t k = 0; k < roadmap.guide_paths.size(); ++k) {
    const auto& p = j["guide_paths"][k];
    const GuidePath& g = roadmap.guide_paths[k];
    EXPECT_EQ(p["graph"], g.graph);
    EXPECT_DOUBLE_EQ(p["cost"].get<double>(), g.cost);
    ASSERT_EQ(p["legs"].size(), g.legs.size());
    ASSERT_EQ(p["switch_points"].size(), g.legs.size() - 1);
    for (std::size_t l = 1; l < g.legs.size(); ++l) {
      EXPECT_EQ(p["switch_points"][l - 1], p["legs"][l]["polyline"][0]);
    }
    EXPECT_EQ(p["legs"][0]["mode"], toString(g.legs[0].mode));
  }
}

TEST_F(RoadmapJson, FileIsWrittenWhole) {
  const std::string path =
      (std::filesystem::temp_directory_path() / "tensegrone_roadmap_json_test.json").string();
  io::writeRoadmapFile(path, roadmap, "demo", 4);
  std::ifstream in(path);
  const std::string text((std::istreambuf_iterator<char>(in)), std::istreambuf_iterator<char>());
  EXPECT_EQ(text, io::writeRoadmapJson(roadmap, "demo", 4));
  std::remove(path.c_str());
}

}  // namespace
}  // namespace tensegrone::roadmap
