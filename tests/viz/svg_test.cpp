// The top-down SVG holds one element per thing drawn, counted against the input files.
#include "tensegrone/viz/svg.hpp"

#include <gtest/gtest.h>

#include <regex>
#include <sstream>
#include <string>
#include <vector>

#include "fixture.hpp"
#include "tensegrone/io/plan_json.hpp"

namespace tensegrone::viz {
namespace {

using test::Fixture;

int count(const std::string& text, const std::string& pattern) {
  const std::regex re(pattern);
  return static_cast<int>(
      std::distance(std::sregex_iterator(text.begin(), text.end(), re), std::sregex_iterator()));
}
int kind(const std::string& svg, const std::string& k) {
  return count(svg, "data-kind=\"" + k + "\"");
}

TEST(Svg, CountsMatchTheScenarioPlanAndRoadmap) {
  const Fixture f;
  const Plan plan = io::parsePlanJson(f.plan_text, "plan.json");
  const RoadmapDrawing roadmap = parseRoadmapDrawing(f.roadmap_text, "roadmap.json");
  const std::string svg = svgTopDown(f.scenario, f.world, f.robot, &plan, &roadmap);
  EXPECT_EQ(svg.rfind("<svg xmlns=\"http://www.w3.org/2000/svg\"", 0), 0u);
  EXPECT_EQ(count(svg, "</svg>"), 1);
  EXPECT_EQ(kind(svg, "obstacle"), static_cast<int>(f.scenario.world.obstacles.size()));
  int rollable = 0;
  for (const auto& o : f.scenario.world.obstacles) rollable += o.top_rollable ? 1 : 0;
  EXPECT_EQ(kind(svg, "top"), rollable);
  EXPECT_EQ(kind(svg, "guard"), f.nodesOfKind("guard"));
  EXPECT_EQ(kind(svg, "bridge"), f.nodesOfKind("bridge"));
  EXPECT_EQ(kind(svg, "roadmap-edge"), static_cast<int>(f.roadmap["edges"].size()));
  EXPECT_EQ(kind(svg, "footprint"), f.rollSteps());
  EXPECT_EQ(count(svg, "data-kind=\"footprint\" class=\"takeoff\""), f.takeoffSteps());
  EXPECT_EQ(kind(svg, "flight"), 1);
  EXPECT_EQ(kind(svg, "control-point"), f.controlPoints());
  EXPECT_EQ(kind(svg, "start"), 1);
  EXPECT_EQ(kind(svg, "goal"), 1);
  // Every <g> is closed, and the file has no reference to anything outside it.
  EXPECT_EQ(count(svg, "<g[ >]"), count(svg, "</g>"));
  EXPECT_EQ(count(svg, "href"), 0);
}

/// The points of the first polyline of `kind` (empty when there is none).
std::vector<std::string> pointsOf(const std::string& svg, const std::string& k) {
  std::smatch m;
  if (!std::regex_search(svg, m,
                         std::regex("<polyline data-kind=\"" + k + "\"[^>]* points=\"([^\"]*)\"")))
    return {};
  std::vector<std::string> out;
  std::istringstream in(m[1].str());
  for (std::string p; in >> p;) out.push_back(p);
  return out;
}

// The cheapest guide path is drawn twice, as in the page: pulled tight (solid) and, dashed, as
// the roadmap found it (its legs' roadmap_polyline); a path whose shortening changed nothing
// (the fixture's) draws no second line.
TEST(Svg, DrawsTheShortenedGuideAndTheRoadmapsOwn) {
  const Fixture f;
  const RoadmapDrawing plain = parseRoadmapDrawing(f.roadmap_text, "roadmap.json");
  const std::string before = svgTopDown(f.scenario, f.world, f.robot, nullptr, &plain);
  EXPECT_EQ(kind(before, "guide-path"), 1);
  EXPECT_EQ(kind(before, "roadmap-guide"), 0);

  // The first leg as the roadmap found it: a detour through one more point, 3 m aside.
  nlohmann::json j = f.roadmap;
  nlohmann::json& leg = j["guide_paths"][0]["legs"][0];
  const nlohmann::json a = leg["polyline"].front(), b = leg["polyline"].back();
  nlohmann::json aside = a;
  aside[0] = 0.5 * (a[0].get<double>() + b[0].get<double>());
  aside[1] = 0.5 * (a[1].get<double>() + b[1].get<double>()) + 3.0;
  leg["roadmap_polyline"] = nlohmann::json::array({a, aside, b});
  const RoadmapDrawing shortened = parseRoadmapDrawing(j.dump(), "roadmap.json");
  const std::string svg = svgTopDown(f.scenario, f.world, f.robot, nullptr, &shortened);
  EXPECT_EQ(kind(svg, "guide-path"), 1);
  EXPECT_EQ(kind(svg, "roadmap-guide"), 1);
  EXPECT_EQ(count(svg, "stroke-dasharray"), count(before, "stroke-dasharray") + 1);
  // The solid line is the shortened one, as before; the dashed one has the extra point.
  const std::vector<std::string> solid = pointsOf(svg, "guide-path");
  const std::vector<std::string> dashed = pointsOf(svg, "roadmap-guide");
  EXPECT_EQ(solid, pointsOf(before, "guide-path"));
  ASSERT_EQ(dashed.size(), solid.size() + 1 - (leg["polyline"].size() - 2));
  EXPECT_EQ(dashed.front(), solid.front());
  EXPECT_EQ(dashed.back(), solid.back());
}

TEST(Svg, WithoutPlanOrRoadmapDrawsTheWorldOnly) {
  const Fixture f;
  const std::string svg = svgTopDown(f.scenario, f.world, f.robot, nullptr, nullptr);
  EXPECT_EQ(kind(svg, "obstacle"), static_cast<int>(f.scenario.world.obstacles.size()));
  EXPECT_EQ(kind(svg, "footprint"), 0);
  EXPECT_EQ(kind(svg, "guard"), 0);
  EXPECT_EQ(kind(svg, "flight"), 0);
}

TEST(Svg, PutsWorldPointsWhereTheScaleSays) {
  // The start (6.5, 7) in a 24 x 14 world drawn 900 px wide with 20 px margins:
  // x = 20 + 6.5 * 860 / 24, y = 20 + (14 - 7) * 860 / 24 (y up).
  const Fixture f;
  const std::string svg = svgTopDown(f.scenario, f.world, f.robot, nullptr, nullptr);
  const double s = 860.0 / 24.0;
  char expected[96];
  std::snprintf(expected, sizeof expected,
                "<circle cx=\"%.2f\" cy=\"%.2f\" r=\"6.00\" data-kind=\"start\"", 20 + 6.5 * s,
                20 + 7 * s);
  EXPECT_NE(svg.find(expected), std::string::npos) << expected;
}

}  // namespace
}  // namespace tensegrone::viz

namespace tensegrone::viz {
namespace {

// A world of 30 rollable tops lists a dozen in the legend and says how many more there are.
TEST(Svg, LegendSummarizesTopsBeyondADozen) {
  Fixture f;
  Scenario sc = f.scenario;
  for (int k = 0; k < 30; ++k) {
    Obstacle o;
    o.type = ShapeType::kBox;
    o.center = Vec3(0.5 + 0.7 * k, 13.5, 0.2);
    o.size = Vec3(0.3, 0.3, 0.4);
    o.top_rollable = true;
    sc.world.obstacles.push_back(o);
  }
  const world::World world(sc.world);
  int tops = 0;
  for (const auto& s : world.surfaces()) tops += s.id != kGround ? 1 : 0;
  ASSERT_GT(tops, 12);
  const std::string svg = svgTopDown(sc, world, f.robot, nullptr, nullptr);
  EXPECT_EQ(count(svg, ">top [0-9]+<"), 12);
  EXPECT_EQ(count(svg, ">\\.\\.\\. " + std::to_string(tops - 12) + " more tops<"), 1);
}

}  // namespace
}  // namespace tensegrone::viz
