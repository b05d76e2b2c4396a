// End to end: the page for the fixture plan opens in headless Chromium from disk with no network,
// loads without errors, holds the expected counts, animates, and leaves a screenshot in the build
// tree (bin/../viz-artifacts/). Skipped where Chromium is not installed.
#include <gtest/gtest.h>
#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <fstream>

#include "fixture.hpp"
#include "tensegrone/viz/viewer.hpp"

namespace tensegrone::viz {
namespace {

namespace fs = std::filesystem;
using test::Fixture;
using Json = nlohmann::json;

const char* const kChromium = "/usr/bin/chromium";

fs::path artifactDir() {
  const fs::path dir = fs::path(TENSEGRONE_CLI).parent_path().parent_path() / "viz-artifacts";
  fs::create_directories(dir);
  return dir;
}

/// Runs Chromium headless on a file:// URL with the flags of docs/viewer.md (Headless Chromium); no
/// network (every host unresolvable, a dead proxy). Returns the exit status.
int chromium(const std::string& url, const std::string& mode, const fs::path& out,
             const std::string& profile, const std::string& size = "1280,800",
             int virtual_ms = 2000) {
  fs::remove_all(profile);
  const std::string cmd =
      std::string("timeout 120 ") + kChromium +
      " --headless --no-sandbox --disable-gpu --enable-unsafe-swiftshader --disable-quic "
      "--no-first-run"
      " --disable-background-networking --disable-component-update --disable-sync"
      " --host-resolver-rules='MAP * ~NOTFOUND' --proxy-server=127.0.0.1:9"
      " --window-size=" +
      size + " --hide-scrollbars --virtual-time-budget=" + std::to_string(virtual_ms) +
      " --user-data-dir=" + profile + " " + mode + " '" + url + "' > '" + out.string() +
      ".stdout' 2> '" + out.string() + ".stderr'";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

std::string slurp(const fs::path& p) {
  std::ifstream in(p, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

/// The page's own report: the JSON inside <pre id="tg-status">, from the dumped DOM.
Json statusOf(const std::string& dom) {
  const std::string open = "<pre id=\"tg-status\"";
  const auto a = dom.find(open);
  if (a == std::string::npos) return Json();
  const auto b = dom.find('>', a) + 1;
  std::string text = dom.substr(b, dom.find("</pre>", b) - b);
  for (auto [from, to] : {std::pair<std::string, std::string>{"&quot;", "\""},
                          {"&lt;", "<"},
                          {"&gt;", ">"},
                          {"&amp;", "&"}}) {
    for (auto p = text.find(from); p != std::string::npos; p = text.find(from, p + to.size()))
      text.replace(p, from.size(), to);
  }
  return Json::parse(text, nullptr, false);
}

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

}  // namespace
}  // namespace tensegrone::viz
