#include "tensegrone/aerial/guided_astar.hpp"

#include <gtest/gtest.h>

#include <queue>

#include "tensegrone/aerial/bresenham.hpp"
#include "tensegrone/core/random.hpp"

namespace tensegrone::aerial {
namespace {

double pathLength(const VoxelGrid& grid, const std::vector<Voxel>& path) {
  double len = 0.0;
  for (std::size_t i = 1; i < path.size(); ++i)
    len += (path[i] - path[i - 1]).cast<double>().norm();
  return len * grid.resolution;
}

// Brute-force oracle: Dijkstra over the 26-connected free voxels.
double dijkstra(const VoxelGrid& grid, const FreeVoxel& free, const Voxel& s, const Voxel& t) {
  std::vector<double> dist(grid.size(), 1e18);
  using Item = std::pair<double, std::size_t>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> q;
  dist[grid.index(s)] = 0;
  q.push({0.0, grid.index(s)});
  while (!q.empty()) {
    auto [d, i] = q.top();
    q.pop();
    if (d > dist[i]) continue;
    const Voxel v(static_cast<int>(i % grid.dims.x()),
                  static_cast<int>((i / grid.dims.x()) % grid.dims.y()),
                  static_cast<int>(i / (grid.dims.x() * grid.dims.y())));
    if (v == t) return d;
    for (int dz = -1; dz <= 1; ++dz)
      for (int dy = -1; dy <= 1; ++dy)
        for (int dx = -1; dx <= 1; ++dx) {
          const Voxel w = v + Voxel(dx, dy, dz);
          if (w == v || !grid.inside(w) || !free(w)) continue;
          const double nd = d + Voxel(dx, dy, dz).cast<double>().norm() * grid.resolution;
          if (nd < dist[grid.index(w)]) {
            dist[grid.index(w)] = nd;
            q.push({nd, grid.index(w)});
          }
        }
  }
  return -1.0;
}

TEST(GuidedAstar, PlainAstarMatchesDijkstraOnRandomGrids) {
  Rng rng(21);
  const AstarSettings plain{1.0, 0.0, 1000000};
  for (int trial = 0; trial < 20; ++trial) {
    VoxelGrid grid{Vec3::Zero(), 0.2, Voxel(16, 14, 6)};
    std::vector<std::uint8_t> occ(grid.size(), 0);
    for (auto& o : occ) o = rng.uniform01() < 0.3;
    const Voxel s(0, 0, 0), t(15, 13, 5);
    occ[grid.index(s)] = occ[grid.index(t)] = 0;
    const FreeVoxel free = [&](const Voxel& v) { return occ[grid.index(v)] == 0; };
    const double oracle = dijkstra(grid, free, s, t);
    const AstarResult r = guidedAstar(grid, free, s, t, {}, plain, Termination());
    if (oracle < 0) {
      EXPECT_FALSE(r.found);
      EXPECT_EQ(r.reason, "no free path");
      continue;
    }
    ASSERT_TRUE(r.found) << r.reason;
    EXPECT_NEAR(pathLength(grid, r.voxels), oracle, 1e-6);
    for (std::size_t i = 0; i < r.voxels.size(); ++i) {
      EXPECT_TRUE(free(r.voxels[i]));
      if (i > 0) {
        EXPECT_EQ((r.voxels[i] - r.voxels[i - 1]).cwiseAbs().maxCoeff(), 1);
      }
    }
  }
}

//  A wall at x = 10 with a gap near y = 2 and one near y = 17 (one z layer, seen from above):
//      y=19 . . . . . . . . . . # . . . .
//      y=17 S . . . . . . . . . . . . . G   <- gap
//           . . . . . . . . . . # . . . .
//      y=2  . . . . . . . . . . . . . . .   <- gap
//      y=0  . . . . . . . . . . # . . . .
TEST(GuidedAstar, FollowsTheGuideThroughTheFarGap) {
  VoxelGrid grid{Vec3::Zero(), 1.0, Voxel(21, 20, 1)};
  const FreeVoxel free = [](const Voxel& v) { return !(v.x() == 10 && v.y() != 2 && v.y() != 17); };
  const Voxel s(0, 10, 0), t(20, 10, 0);
  const std::vector<Vec3> guide_low{Vec3(0.5, 10.5, 0.5), Vec3(10.5, 2.5, 0.5),
                                    Vec3(20.5, 10.5, 0.5)};
  const std::vector<Vec3> guide_high{Vec3(0.5, 10.5, 0.5), Vec3(10.5, 17.5, 0.5),
                                     Vec3(20.5, 10.5, 0.5)};
  for (const auto* guide : {&guide_low, &guide_high}) {
    const AstarResult r =
        guidedAstar(grid, free, s, t, *guide, AstarSettings{1.5, 3.0, 100000}, Termination());
    ASSERT_TRUE(r.found);
    bool through_expected_gap = false;
    for (const Voxel& v : r.voxels)
      if (v.x() == 10) through_expected_gap = (v.y() == (guide == &guide_low ? 2 : 17));
    EXPECT_TRUE(through_expected_gap);
  }
}

TEST(GuidedAstar, GoalInObstacleIsTruncatedToLastSafeVoxel) {
  VoxelGrid grid{Vec3::Zero(), 1.0, Voxel(20, 5, 5)};
  const FreeVoxel free = [](const Voxel& v) { return v.x() < 15; };
  const AstarResult r =
      guidedAstar(grid, free, Voxel(0, 2, 2), Voxel(18, 2, 2), {}, AstarSettings{}, Termination());
  ASSERT_TRUE(r.found);
  EXPECT_TRUE(r.truncated);
  EXPECT_EQ(r.voxels.back(), Voxel(14, 2, 2));
  EXPECT_EQ(r.goal, Voxel(14, 2, 2));
}

TEST(GuidedAstar, ReportsBlockedStartBudgetAndTimeLimit) {
  VoxelGrid grid{Vec3::Zero(), 1.0, Voxel(30, 30, 3)};
  const FreeVoxel all = [](const Voxel&) { return true; };
  const FreeVoxel none = [](const Voxel&) { return false; };
  EXPECT_EQ(guidedAstar(grid, none, Voxel(0, 0, 0), Voxel(5, 5, 0), {}, {}, Termination()).reason,
            "start not free");
  const AstarResult budget = guidedAstar(grid, all, Voxel(0, 0, 0), Voxel(29, 29, 2), {},
                                         AstarSettings{1.0, 0.0, 5}, Termination());
  EXPECT_FALSE(budget.found);
  EXPECT_EQ(budget.reason, "expansion budget");
  EXPECT_EQ(budget.expansions, 5);
  const auto now = Termination::Clock::now();
  const Termination past(now - std::chrono::seconds(1), [now] { return now; });
  const AstarResult timed = guidedAstar(grid, all, Voxel(0, 0, 0), Voxel(29, 29, 2), {}, {}, past);
  EXPECT_FALSE(timed.found);
  EXPECT_EQ(timed.reason, "time limit");
}

TEST(GuidedAstar, DistanceToPolyline) {
  const std::vector<Vec3> line{Vec3(0, 0, 0), Vec3(10, 0, 0), Vec3(10, 10, 0)};
  EXPECT_NEAR(distanceToPolyline(Vec3(5, 3, 0), line), 3.0, 1e-12);
  EXPECT_NEAR(distanceToPolyline(Vec3(12, 5, 4), line), std::sqrt(4.0 + 16.0), 1e-12);
  EXPECT_NEAR(distanceToPolyline(Vec3(-3, -4, 0), line), 5.0, 1e-12);
}

}  // namespace
}  // namespace tensegrone::aerial
