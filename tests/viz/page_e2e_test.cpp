// End to end: the page for the fixture plan opens in headless Chromium from disk with no network,
// loads without errors, holds the expected counts, animates, and leaves a screenshot in the build
// tree (bin/../viz-artifacts/). Skipped where Chromium is not installed.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "chromium.hpp"
#include "fixture.hpp"
#include "tensegrone/io/trace_json.hpp"
#include "tensegrone/viz/viewer.hpp"

namespace tensegrone::viz {
namespace {

namespace fs = std::filesystem;
using namespace test;  // NOLINT: the Chromium helpers
using Json = nlohmann::json;

class PageInChromium : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kChromium))
      GTEST_SKIP()
          << "Chromium is not installed at " << kChromium
          << ": install it (apt-get install chromium, or scripts/install-deps.sh --viewer) to run "
             "the viewer's end-to-end test";
    page_ = artifactDir() / "fixture-view.html";
    std::ofstream(page_) << viewerHtml(f_.scenario, f_.world, f_.robot, f_.plan_text,
                                       f_.roadmap_text);
  }
  /// The page's status after Chromium ran it. On a loaded machine software rendering may draw a
  /// single frame within the virtual-time budget, so a run whose clock did not move is tried again
  /// with twice the budget (5, 10, 20 s): a page that never animates still fails.
  Json load(const std::string& hash, const std::string& name) {
    const fs::path out = artifactDir() / name;
    Json s;
    for (int budget_ms = 5000; budget_ms <= 20000; budget_ms *= 2) {
      EXPECT_EQ(chromium("file://" + page_.string() + hash, "--dump-dom", out,
                         (artifactDir() / ("profile-" + name)).string(), "800,600", budget_ms),
                0)
          << slurp(out.string() + ".stderr");
      s = statusOf(slurp(out.string() + ".stdout"));
      if (s.is_object() && s.contains("frames") && s["frames"].get<int>() > 2) break;
    }
    return s;
  }
  Fixture f_;
  fs::path page_;
};

// One run for the DOM (counts, errors, animation) and one for the screenshot: Chromium in software
// rendering is slow to start, so the test keeps to two.
TEST_F(PageInChromium, LoadsWithoutErrorsHoldsTheExpectedCountsAndAnimates) {
  const Json s = load("#t=12.5", "playing");
  ASSERT_TRUE(s.is_object()) << "no status element in the dumped page";
  EXPECT_TRUE(s["ready"].get<bool>());
  EXPECT_TRUE(s["errors"].empty()) << s["errors"].dump(1);
  const Json& c = s["counts"];
  EXPECT_EQ(c["obstacles"], f_.scenario.world.obstacles.size());
  int tops = 0;
  for (const auto& o : f_.scenario.world.obstacles) tops += o.top_rollable ? 1 : 0;
  EXPECT_EQ(c["tops"], tops);
  EXPECT_EQ(c["guards"], f_.nodesOfKind("guard"));
  EXPECT_EQ(c["bridges"], f_.nodesOfKind("bridge"));
  EXPECT_EQ(c["edges"], f_.roadmap["edges"].size());
  EXPECT_EQ(c["roll_steps"], f_.rollSteps());
  EXPECT_EQ(c["footprints"], f_.rollSteps());
  EXPECT_EQ(c["flight_samples"], f_.flySamples());
  EXPECT_EQ(c["control_points"], f_.controlPoints());
  EXPECT_EQ(c["rods"], 6);
  EXPECT_EQ(c["cables"], 24);
  // The fixture's guide: 2 + 5 + 2 points, each leg starting where the one before ended; no leg
  // has a roadmap_polyline, so no second guide is drawn.
  EXPECT_EQ(c["guide_points"], 7);
  EXPECT_EQ(c["guide_roadmap_points"], 0);
  EXPECT_EQ(c["region_points"], 0);  // a roadmap file without a region: nothing drawn
  // The three mode graphs of Fig. 9d-f: the ground graph has no air node, the joint graph all
  // nodes.
  EXPECT_EQ(c["graph"]["joint"]["nodes"], f_.roadmap["nodes"].size());
  EXPECT_LT(c["graph"]["ground"]["nodes"].get<int>(), c["graph"]["joint"]["nodes"].get<int>());
  // Animated from the time the URL chose: frames were drawn and the plan's clock moved on.
  EXPECT_DOUBLE_EQ(s["t_first"].get<double>(), 12.5);
  EXPECT_GT(s["frames"].get<int>(), 2);
  EXPECT_GT(s["t"].get<double>(), 12.5);
  EXPECT_NEAR(s["duration_s"].get<double>(), f_.plan["cost"]["duration_s"].get<double>(), 1e-9);
}

TEST_F(PageInChromium, TakesAScreenshot) {
  const fs::path shot = artifactDir() / "fixture-view.png";
  fs::remove(shot);
  EXPECT_EQ(chromium("file://" + page_.string() + "#t=12.5&paused", "--screenshot=" + shot.string(),
                     artifactDir() / "screenshot", (artifactDir() / "profile-shot").string()),
            0);
  ASSERT_TRUE(fs::exists(shot));
  const std::string png = slurp(shot);
  EXPECT_EQ(png.substr(1, 3), "PNG");
  EXPECT_GT(png.size(), 30000u) << "a nearly empty screenshot: the scene did not render";
}

// The roadmap's own guide (roadmap_polyline, before shortening) drawn dashed beside the shortened
// one, on a layer of its own; a leg without roadmap_polyline contributes its polyline to both.
TEST_F(PageInChromium, DrawsTheRoadmapGuideBesideTheShortenedOne) {
  Json roadmap = f_.roadmap;
  Json& legs = roadmap["guide_paths"][0]["legs"];
  const Json a = legs[0]["polyline"][0], b = legs[0]["polyline"][1];
  const double z = a[2].get<double>();
  // Leg 0 went round a corner (3 points, 1 more than its shortened 2); leg 1 climbed in two steps
  // (6 points, shares its first with leg 0's last); leg 2 unchanged (2 points, 1 shared).
  legs[0]["roadmap_polyline"] = Json::array({a, Json::array({7.5, 8.0, z}), b});
  Json climb = legs[1]["polyline"];
  climb.insert(climb.begin() + 1, Json::array({9.0, 7.0, 2.0}));
  legs[1]["roadmap_polyline"] = climb;
  // The query region (docs/roadmap.md): an ellipse round start and goal, drawn as a closed line.
  roadmap["region"] = {{"shape", "ellipse"},
                       {"foci", {{6.5, 7.0}, {17.5, 7.0}}},
                       {"semi_major", 8.0},
                       {"semi_minor", 5.5},
                       {"rounds", 2}};
  page_ = artifactDir() / "raw-guide-view.html";
  std::ofstream(page_) << viewerHtml(f_.scenario, f_.world, f_.robot, f_.plan_text, roadmap.dump());
  const Json s = load("#t=1", "raw-guide");
  ASSERT_TRUE(s.is_object()) << "no status element in the dumped page";
  EXPECT_TRUE(s["errors"].empty()) << s["errors"].dump(1);
  EXPECT_EQ(s["counts"]["guide_points"], 7);
  EXPECT_EQ(s["counts"]["guide_roadmap_points"], 3 + 5 + 1);
  EXPECT_EQ(s["counts"]["region_points"], 96);
  const std::string dom = slurp(artifactDir() / "raw-guide.stdout");
  EXPECT_NE(dom.find("data-layer=\"roadmap_guide\""), std::string::npos);
  EXPECT_NE(dom.find("roadmap guide, before shortening"), std::string::npos);
  EXPECT_NE(dom.find("data-layer=\"region\""), std::string::npos);
}

// The trace layer: run 2 of the fixture trace drawn beside the plan, its path with every measured
// point, its roll markers, its verdicts in the panel, and the simulated body animated.
TEST_F(PageInChromium, ShowsATraceBesideThePlan) {
  const Trace trace = io::readTraceFile(dataPath("trace.json"));
  const Json file = Json::parse(slurp(dataPath("trace.json")));
  ViewOptions o;
  o.trace = &trace;
  o.run = 2;
  page_ = artifactDir() / "trace-view.html";
  std::ofstream(page_) << viewerHtml(f_.scenario, f_.world, f_.robot, f_.plan_text, "", o);
  const Json s = load("#t=3", "trace");
  ASSERT_TRUE(s.is_object()) << "no status element in the dumped page";
  EXPECT_TRUE(s["errors"].empty()) << s["errors"].dump(1);
  const Json& run = file["runs"][1];
  EXPECT_EQ(s["counts"]["trace_points"], run["path"].size());
  EXPECT_EQ(s["counts"]["trace_rolls"], run["rolls"].size());
  EXPECT_EQ(s["counts"]["trace_legs"], run["legs"].size());
  EXPECT_EQ(s["counts"]["trace_contacts"], run["unexpected_contacts"].size());
  EXPECT_EQ(s["trace"]["run"], 2);
  EXPECT_EQ(s["trace"]["verdict"], "wrong_face");
  ASSERT_EQ(s["trace"]["legs"].size(), run["legs"].size());
  for (std::size_t i = 0; i < run["legs"].size(); ++i)
    EXPECT_EQ(s["trace"]["legs"][i], run["legs"][i]["verdict"]);
  EXPECT_GT(s["frames"].get<int>(), 2);
}

}  // namespace
}  // namespace tensegrone::viz
