#include "tensegrone/aerial/bresenham.hpp"

#include <gtest/gtest.h>

#include <cmath>

#include "tensegrone/core/random.hpp"

namespace tensegrone::aerial {
namespace {

Voxel randomVoxel(Rng& rng, int range) {
  return Voxel(static_cast<int>(rng.uniformInt(2 * range + 1)) - range,
               static_cast<int>(rng.uniformInt(2 * range + 1)) - range,
               static_cast<int>(rng.uniformInt(2 * range + 1)) - range);
}

// Brute force: for every step along the dominant axis, the exact line's other coordinates, by
// floating point.
TEST(Bresenham, MatchesBruteForceTraversalOnRandomSegments) {
  Rng rng(42);
  for (int trial = 0; trial < 2000; ++trial) {
    const Voxel a = randomVoxel(rng, 20);
    const Voxel b = randomVoxel(rng, 20);
    const std::vector<Voxel> line = bresenhamLine(a, b);
    const Voxel d = b - a;
    int m = 0;
    for (int axis = 1; axis < 3; ++axis)
      if (std::abs(d[axis]) > std::abs(d[m])) m = axis;
    const int steps = std::abs(d[m]);
    ASSERT_EQ(static_cast<int>(line.size()), steps + 1);
    EXPECT_EQ(line.front(), a);
    EXPECT_EQ(line.back(), b);
    for (int k = 0; k <= steps; ++k) {
      const Voxel& v = line[k];
      EXPECT_EQ(v[m], a[m] + (d[m] > 0 ? k : -k));
      for (int axis = 0; axis < 3; ++axis) {
        if (axis == m || steps == 0) continue;
        const double exact = a[axis] + static_cast<double>(d[axis]) * k / steps;
        EXPECT_LE(std::abs(v[axis] - exact), 0.5 + 1e-12) << "trial " << trial << " k " << k;
      }
      if (k > 0) {
        EXPECT_LE((v - line[k - 1]).cwiseAbs().maxCoeff(), 1);
      }
    }
  }
}

TEST(Bresenham, NearestVoxelWhenNoTie) {
  // Along x from (0,0,0) to (11,3,7): y, z are the rounded exact values (no halves occur).
  const auto line = bresenhamLine(Voxel(0, 0, 0), Voxel(11, 3, 7));
  for (int k = 0; k <= 11; ++k) {
    EXPECT_EQ(line[k].y(), static_cast<int>(std::lround(3.0 * k / 11)));
    EXPECT_EQ(line[k].z(), static_cast<int>(std::lround(7.0 * k / 11)));
  }
}

TEST(Bresenham, VisitStopsAtFirstRefusal) {
  int visited = 0;
  const bool all = visitBresenham(Voxel(0, 0, 0), Voxel(9, 0, 0), [&](const Voxel& v) {
    ++visited;
    return v.x() < 4;
  });
  EXPECT_FALSE(all);
  EXPECT_EQ(visited, 5);
}

//  z = 0 slice, '#' occupied:     . . . . . . . .
//                                 . . . # # . . .
//  path goes around the wall      . . . # # . . .
TEST(LongestVisiblePath, KeepsOnlyCornersAroundAWall) {
  VoxelGrid grid{Vec3::Zero(), 1.0, Voxel(8, 3, 1)};
  const auto free = [](const Voxel& v) { return !(v.x() >= 3 && v.x() <= 4 && v.y() >= 1); };
  std::vector<Voxel> path;
  for (int x = 0; x <= 2; ++x) path.emplace_back(x, 2 - x, 0);  // (0,2) -> (2,0)
  for (int x = 3; x <= 5; ++x) path.emplace_back(x, 0, 0);      // along the bottom row
  for (int x = 6; x <= 7; ++x) path.emplace_back(x, x - 5, 0);  // up to (7,2)
  const auto kept = longestVisiblePath(grid, free, path);
  ASSERT_GE(kept.size(), 3u);
  EXPECT_EQ(kept.front(), 0);
  EXPECT_EQ(kept.back(), static_cast<int>(path.size()) - 1);
  for (std::size_t i = 0; i + 1 < kept.size(); ++i)
    EXPECT_TRUE(lineFree(grid, free, path[kept[i]], path[kept[i + 1]]));
  EXPECT_LT(kept.size(), path.size());
}

TEST(LongestVisiblePath, RandomPathsStayVisibleAndFarthest) {
  Rng rng(9);
  VoxelGrid grid{Vec3::Zero(), 1.0, Voxel(30, 30, 30)};
  std::vector<std::uint8_t> occ(grid.size(), 0);
  for (auto& o : occ) o = rng.uniform01() < 0.15;
  const auto free = [&](const Voxel& v) { return occ[grid.index(v)] == 0; };
  for (int trial = 0; trial < 50; ++trial) {
    // A random 26-connected walk through free voxels.
    std::vector<Voxel> path{Voxel(15, 15, 15)};
    occ[grid.index(path[0])] = 0;
    for (int s = 0; s < 60; ++s) {
      const Voxel n = path.back() + Voxel(static_cast<int>(rng.uniformInt(3)) - 1,
                                          static_cast<int>(rng.uniformInt(3)) - 1,
                                          static_cast<int>(rng.uniformInt(3)) - 1);
      if (grid.inside(n) && free(n) && n != path.back()) path.push_back(n);
    }
    const auto kept = longestVisiblePath(grid, free, path);
    for (std::size_t i = 0; i + 1 < kept.size(); ++i) {
      EXPECT_TRUE(lineFree(grid, free, path[kept[i]], path[kept[i + 1]]));
      for (int j = kept[i + 1] + 1; j < static_cast<int>(path.size());
           ++j)  // nothing farther is visible
        EXPECT_FALSE(lineFree(grid, free, path[kept[i]], path[j]));
    }
  }
}

}  // namespace
}  // namespace tensegrone::aerial
