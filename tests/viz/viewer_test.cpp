// The HTML builder: one self-contained page, data embedded intact, bad input refused.
#include "tensegrone/viz/viewer.hpp"

#include <gtest/gtest.h>

#include <regex>

#include "fixture.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/viz/bundle.hpp"

namespace tensegrone::viz {
namespace {

using test::Fixture;
using Json = nlohmann::json;

/// The text of the <script type="application/json" id="ID"> element, '\u003c' left as JSON reads
/// it.
std::string dataScript(const std::string& html, const std::string& id) {
  const std::string open = "<script type=\"application/json\" id=\"" + id + "\">";
  const auto a = html.find(open);
  if (a == std::string::npos) return "";
  const auto b = html.find("</script>", a);
  return html.substr(a + open.size(), b - a - open.size());
}

TEST(ViewerHtml, IsOnePageWithTheDataEmbeddedIntact) {
  const Fixture f;
  const std::string html = viewerHtml(f.scenario, f.world, f.robot, f.plan_text, f.roadmap_text);
  EXPECT_EQ(html.rfind("<!doctype html>", 0), 0u);
  EXPECT_NE(html.find("Content-Security-Policy"), std::string::npos);
  EXPECT_NE(html.find("<title>tensegrone view: viz-wall-plateau</title>"), std::string::npos);
  // Nothing loaded from elsewhere: no src/href attributes, no <link> element.
  EXPECT_FALSE(std::regex_search(html, std::regex("<(script|img|link|iframe)[^>]*(src|href)=")));
  EXPECT_EQ(Json::parse(dataScript(html, "tg-plan")), f.plan);
  EXPECT_EQ(Json::parse(dataScript(html, "tg-roadmap")), f.roadmap);
  const Json scene = Json::parse(dataScript(html, "tg-scene"));
  EXPECT_EQ(scene["format"], "tensegrone-view/2");
  EXPECT_EQ(scene["obstacles"]["count"], f.scenario.world.obstacles.size());
  const Json& su = scene["surfaces"];
  ASSERT_EQ(su["id"].size(), f.world.surfaces().size());
  ASSERT_EQ(su["start"].size(), su["id"].size() + 1);
  for (std::size_t k = 0; k < su["id"].size(); ++k) {
    const auto& mine = f.world.surfaces()[k];
    EXPECT_NEAR(su["height"][k], mine.height, 1e-3);
    std::vector<int> obstacles;
    for (int i = su["start"][k]; i < su["start"][k + 1]; ++i)
      obstacles.push_back(su["obstacles"][i]);
    EXPECT_EQ(obstacles, mine.obstacles);
  }
  EXPECT_EQ(scene["robot"]["cables"].size(), 24u);
  EXPECT_EQ(scene["robot"]["rods"].size(), 6u);
  const Json& esdf = scene["esdf"];
  EXPECT_EQ(esdf["distance"].size(), esdf["nx"].get<std::size_t>() * esdf["ny"].get<std::size_t>());
  EXPECT_EQ(scene["three"], viewerThreeVersion());
  // The bundle sits in the page whole, in the last script element.
  EXPECT_NE(html.find(viewerBundle()), std::string::npos);
}

// Obstacles as flat numeric arrays per shape: every obstacle once, under its own index, with its
// numbers; the page then grows by a few numbers per obstacle, not a JSON object.
TEST(ViewerHtml, ObstaclesAreCompactArraysPerShape) {
  const Fixture f;
  const Json scene = Json::parse(
      dataScript(viewerHtml(f.scenario, f.world, f.robot, "", ""), "tg-scene"))["obstacles"];
  std::vector<int> seen(f.scenario.world.obstacles.size(), 0);
  const Json& boxes = scene["boxes"];
  ASSERT_EQ(boxes["center"].size(), 3 * boxes["index"].size());
  ASSERT_EQ(boxes["size"].size(), 3 * boxes["index"].size());
  for (std::size_t k = 0; k < boxes["index"].size(); ++k) {
    const int i = boxes["index"][k];
    ++seen.at(i);
    const Obstacle& o = f.scenario.world.obstacles[i];
    EXPECT_EQ(o.type, ShapeType::kBox);
    for (int d = 0; d < 3; ++d) {
      EXPECT_NEAR(boxes["center"][3 * k + d], o.center[d], 1e-3);
      EXPECT_NEAR(boxes["size"][3 * k + d], o.size[d], 1e-3);
    }
    EXPECT_NEAR(boxes["yaw_deg"][k], o.yaw_deg, 1e-3);
    EXPECT_EQ(boxes["surface"][k].is_null(), !o.top_rollable);
  }
  const Json& cyl = scene["cylinders"];
  for (std::size_t k = 0; k < cyl["index"].size(); ++k) {
    const Obstacle& o = f.scenario.world.obstacles[cyl["index"][k].get<int>()];
    ++seen.at(cyl["index"][k].get<int>());
    EXPECT_NEAR(cyl["radius"][k], o.radius, 1e-3);
    EXPECT_NEAR(cyl["z"][2 * k + 1], o.z_max, 1e-3);
  }
  for (const Json& i : scene["spheres"]["index"]) ++seen.at(i.get<int>());
  const Json& prisms = scene["prisms"];
  ASSERT_EQ(prisms["start"].size(), prisms["index"].size() + 1);
  for (std::size_t k = 0; k < prisms["index"].size(); ++k) {
    const Obstacle& o = f.scenario.world.obstacles[prisms["index"][k].get<int>()];
    ++seen.at(prisms["index"][k].get<int>());
    const int a = prisms["start"][k], b = prisms["start"][k + 1];
    ASSERT_EQ(static_cast<std::size_t>(b - a), o.polygon.size());
    for (int c = a; c < b; ++c) EXPECT_NEAR(prisms["xy"][2 * c + 1], o.polygon[c - a].y(), 1e-3);
    EXPECT_NEAR(prisms["z"][2 * k], o.z_min, 1e-3);
  }
  EXPECT_EQ(seen, std::vector<int>(seen.size(), 1));
}

TEST(ViewerHtml, SliceHeightDefaultsToTheFlightAndCanBeChosen) {
  const Fixture f;
  std::vector<double> zs;
  for (const auto& s : f.plan["segments"])
    if (s["mode"] == "fly")
      for (const auto& x : s["samples"]) zs.push_back(x["p"][2].get<double>());
  std::sort(zs.begin(), zs.end());
  auto sliceZ = [&](const ViewOptions& o) {
    const std::string html = viewerHtml(f.scenario, f.world, f.robot, f.plan_text, "", o);
    return Json::parse(dataScript(html, "tg-scene"))["esdf"]["z"].get<double>();
  };
  EXPECT_DOUBLE_EQ(sliceZ({}), zs[zs.size() / 2]);
  ViewOptions o;
  o.esdf_z = 2.5;
  EXPECT_DOUBLE_EQ(sliceZ(o), 2.5);
}

TEST(ViewerHtml, WithoutPlanAndRoadmapEmbedsNull) {
  const Fixture f;
  const std::string html = viewerHtml(f.scenario, f.world, f.robot, "", "");
  EXPECT_EQ(dataScript(html, "tg-plan"), "null");
  EXPECT_EQ(dataScript(html, "tg-roadmap"), "null");
}

TEST(ViewerHtml, RefusesAMalformedPlanOrRoadmap) {
  const Fixture f;
  EXPECT_THROW(viewerHtml(f.scenario, f.world, f.robot, "{\"format\": 3", ""), InputError);
  EXPECT_THROW(viewerHtml(f.scenario, f.world, f.robot, "{}", ""), InputError);
  EXPECT_THROW(viewerHtml(f.scenario, f.world, f.robot, "", "[1, 2"), InputError);
}

TEST(ScriptSafeJson, CannotEndTheScriptElementAndKeepsTheValue) {
  const Json value = {{"name", "</script><script>alert(1)</script><!--"}, {"n", 1}};
  const std::string safe = scriptSafeJson(value.dump());
  EXPECT_EQ(safe.find('<'), std::string::npos);
  EXPECT_EQ(Json::parse(safe), value);
}

TEST(ViewerBundle, IsBuiltWithThePinnedThreeJs) {
  const std::string bundle = viewerBundle();
  ASSERT_GT(bundle.size(), 100000u) << "viewer/viewer.cmake did not bundle three.js";
  EXPECT_EQ(viewerThreeVersion(), "0.185.0");
  EXPECT_EQ(bundle.find("</script"), std::string::npos);
  EXPECT_EQ(bundle.find("<!--"), std::string::npos);
}

}  // namespace
}  // namespace tensegrone::viz
