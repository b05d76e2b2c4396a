// The viewer at scale (docs/viewer.md, Big worlds): a generated scale-1000 world with its plan, and
// 10,000 / 50,000 obstacles made by tiling it, open in headless Chromium without errors, list at
// most a dozen tops in the legend, follow the robot, become interactive within seconds, and grow
// by a few dozen bytes per obstacle. Times are printed (and kept as test properties).
#include <gtest/gtest.h>

#include <chrono>
#include <iostream>

#include "chromium.hpp"
#include "fixture.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/viz/viewer.hpp"

namespace tensegrone::viz {
namespace {

using namespace test;  // NOLINT: the Chromium helpers
using Clock = std::chrono::steady_clock;

int cli(const std::string& args, const fs::path& log) {
  const std::string cmd =
      std::string("'") + TENSEGRONE_CLI + "' " + args + " > '" + log.string() + "' 2>&1";
  const int status = std::system(cmd.c_str());
  return WIFEXITED(status) ? WEXITSTATUS(status) : -1;
}

double seconds(Clock::time_point a) {
  return std::chrono::duration<double>(Clock::now() - a).count();
}

/// The page's status and the wall time Chromium took to load it and dump the DOM. Without virtual
/// time, so the page's clock (interactive_ms) is the real one; the dump follows the load event,
/// which usually comes after the first frame: if not, again with half a second of virtual time.
std::pair<Json, double> open(const fs::path& page, const std::string& name) {
  const fs::path out = artifactDir() / name;
  Json s;
  double wall = 0.0;
  for (int budget : {0, 500}) {
    const auto t0 = Clock::now();
    EXPECT_EQ(chromium("file://" + page.string(), "--dump-dom", out,
                       (artifactDir() / ("profile-" + name)).string(), "1280,800", budget),
              0)
        << slurp(out.string() + ".stderr");
    wall = seconds(t0);
    s = statusOf(slurp(out.string() + ".stdout"));
    if (s.is_object() && s.value("ready", false)) break;
  }
  return {s, wall};
}

class BigWorld : public ::testing::Test {
 protected:
  void SetUp() override {
    if (!fs::exists(kChromium)) GTEST_SKIP() << "Chromium is not installed at " << kChromium;
    if (!fs::exists(TENSEGRONE_CLI)) GTEST_SKIP() << "the CLI is not built";
    dir_ = artifactDir() / "big";
    fs::create_directories(dir_);
  }
  void expectUsable(const Json& s, std::size_t obstacles, const std::string& what) {
    ASSERT_TRUE(s.is_object()) << what << ": no status element";
    EXPECT_TRUE(s["ready"].get<bool>()) << what;
    EXPECT_TRUE(s["errors"].empty()) << what << ": " << s["errors"].dump(1);
    EXPECT_EQ(s["counts"]["obstacles"], obstacles) << what;
    EXPECT_LE(s["counts"]["legend_tops"].get<int>(), 12) << what;
    EXPECT_GE(s["frames"].get<int>(), 1) << what;
    // Instanced: a few draw calls for the whole world, not one per obstacle.
    EXPECT_LT(s["counts"]["draw_calls"].get<int>(), 20) << what;
  }
  fs::path dir_;
};

TEST_F(BigWorld, Scale1000WithItsPlanIsInteractiveWithinSeconds) {
  const fs::path yaml = dir_ / "scale-1000.yaml", plan = dir_ / "scale-1000.plan.json",
                 page = dir_ / "scale-1000.html", log = dir_ / "log";
  ASSERT_EQ(cli("generate scale-1000 --seed 1 -o '" + yaml.string() + "'", log), 0) << slurp(log);
  ASSERT_EQ(cli("plan '" + yaml.string() + "' -o '" + plan.string() + "' --time-limit 120", log), 0)
      << slurp(log);
  auto t0 = Clock::now();
  ASSERT_EQ(
      cli("view '" + yaml.string() + "' '" + plan.string() + "' -o '" + page.string() + "'", log),
      0)
      << slurp(log);
  const double write_s = seconds(t0);
  const auto [s, wall] = open(page, "scale-1000");
  expectUsable(s, 1000, "scale-1000");
  EXPECT_TRUE(s["following"].get<bool>()) << "a kilometre world follows the robot by default";
  const double page_mb = static_cast<double>(fs::file_size(page)) / 1e6;
  std::cout << "scale-1000: view " << write_s << " s, page " << page_mb << " MB, interactive at "
            << s["interactive_ms"] << " ms (page clock), Chromium start+load+dump " << wall
            << " s\n";
  RecordProperty("interactive_ms", s["interactive_ms"].dump());
  RecordProperty("chromium_wall_s", std::to_string(wall));
  // "Within a few seconds": 1.1-2.4 s measured on a loaded 2-core machine; the bound leaves room.
  EXPECT_LT(s["interactive_ms"].get<double>(), 8000.0);
  EXPECT_LT(wall, 60.0);
  // The search's way to a top: the camera goes there and stops following.
  const Json f = open(page.string() + "#find=963", "scale-1000-find").first;
  ASSERT_TRUE(f.is_object());
  EXPECT_TRUE(f["errors"].empty()) << f["errors"].dump(1);
  EXPECT_EQ(f["found"], 963);
  EXPECT_FALSE(f["following"].get<bool>());
}

/// The scale-1000 world tiled k x k times (bounds grown to match): 10,000 and 50,000 obstacles.
Scenario tiled(const Scenario& base, int k, int cap) {
  Scenario sc = base;
  const Vec3 size = base.world.bounds.size();
  sc.world.obstacles.clear();
  for (int a = 0; a < k; ++a)
    for (int b = 0; b < k; ++b)
      for (Obstacle o : base.world.obstacles) {
        if (static_cast<int>(sc.world.obstacles.size()) == cap) break;
        const Vec3 shift(a * size.x(), b * size.y(), 0.0);
        o.center += shift;
        for (auto& p : o.polygon) p += shift.head<2>();
        sc.world.obstacles.push_back(o);
      }
  sc.world.bounds.max.x() = base.world.bounds.min.x() + k * size.x();
  sc.world.bounds.max.y() = base.world.bounds.min.y() + k * size.y();
  return sc;
}

TEST_F(BigWorld, TenAndFiftyThousandObstaclesStayUsableAndSmall) {
  const fs::path yaml = dir_ / "scale-1000-seed2.yaml", log = dir_ / "log2";
  ASSERT_EQ(cli("generate scale-1000 --seed 2 -o '" + yaml.string() + "'", log), 0) << slurp(log);
  const Scenario base = io::readScenarioFile(yaml.string());
  for (auto [k, n] : {std::pair{4, 10000}, std::pair{8, 50000}}) {
    const Scenario sc = tiled(base, k, n);
    ASSERT_EQ(sc.world.obstacles.size(), static_cast<std::size_t>(n));
    const auto t0 = Clock::now();
    const world::World world(sc.world);
    const std::string html = viewerHtml(sc, world, robotDrawing(sc.robot.tensegrity), "", "");
    const double write_s = seconds(t0);
    const fs::path page = dir_ / ("obstacles-" + std::to_string(n) + ".html");
    std::ofstream(page) << html;
    const auto [s, wall] = open(page, "obstacles-" + std::to_string(n));
    expectUsable(s, n, std::to_string(n) + " obstacles");
    // Besides the ~600 KB bundle and the ESDF slice, well under 100 bytes per obstacle.
    const double per = (static_cast<double>(html.size()) - 7e5) / n;
    std::cout << n << " obstacles: page " << html.size() / 1e6 << " MB (" << per
              << " B per obstacle), built in " << write_s << " s, interactive at "
              << s["interactive_ms"] << " ms (page clock), Chromium load+dump " << wall << " s\n";
    EXPECT_LT(per, 100.0);
    EXPECT_LT(s["interactive_ms"].get<double>(), 30000.0);
  }
}

}  // namespace
}  // namespace tensegrone::viz
