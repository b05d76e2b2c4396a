// The voxel index maths shared by the ESDFs and the aerial front end.
#include "tensegrone/world/voxel_grid.hpp"

#include <gtest/gtest.h>

#include <vector>

#include "tensegrone/world/esdf.hpp"

namespace tensegrone::world {
namespace {

const VoxelGrid kGrid{Vec3(-1.0, 2.0, 0.5), 0.25, Eigen::Vector3i(4, 3, 2)};

TEST(VoxelGrid, FlatIndexRunsXFastestThenYThenZ) {
  EXPECT_EQ(kGrid.size(), 24u);
  std::size_t expected = 0;
  std::vector<int> hits(kGrid.size(), 0);
  for (int k = 0; k < 2; ++k)
    for (int j = 0; j < 3; ++j)
      for (int i = 0; i < 4; ++i) {
        const std::size_t n = kGrid.index({i, j, k});
        EXPECT_EQ(n, expected++);
        ++hits.at(n);
      }
  EXPECT_EQ(hits, std::vector<int>(kGrid.size(), 1));
}

TEST(VoxelGrid, CentresAndTheVoxelsHoldingPoints) {
  EXPECT_TRUE(kGrid.centerOf({0, 0, 0}).isApprox(Vec3(-0.875, 2.125, 0.625)));
  EXPECT_TRUE(kGrid.centerOf({3, 2, 1}).isApprox(Vec3(-0.125, 2.625, 0.875)));
  for (int k = -1; k <= 2; ++k)
    for (int j = -1; j <= 3; ++j)
      for (int i = -1; i <= 4; ++i) {
        const Eigen::Vector3i v(i, j, k);
        EXPECT_EQ(kGrid.voxelOf(kGrid.centerOf(v)), v);
        EXPECT_EQ(kGrid.inside(v), i >= 0 && i < 4 && j >= 0 && j < 3 && k >= 0 && k < 2);
      }
  // A point on a voxel's lower face belongs to it; just below, to the one before.
  EXPECT_EQ(kGrid.voxelOf(Vec3(-0.5, 2.0, 0.5)), Eigen::Vector3i(2, 0, 0));
  EXPECT_EQ(kGrid.voxelOf(Vec3(-0.5 - 1e-9, 2.0 - 1e-9, 0.5)), Eigen::Vector3i(1, -1, 0));
}

TEST(VoxelGrid, IsTheEsdfsGeometry) {
  std::vector<std::uint8_t> occ(kGrid.size(), 0);
  occ[kGrid.index({2, 1, 1})] = 1;
  const Esdf e = Esdf::fromOccupancy(kGrid.origin, kGrid.resolution, kGrid.dims, occ);
  EXPECT_EQ(e.grid().dims, kGrid.dims);
  EXPECT_TRUE(e.occupied({2, 1, 1}));
  EXPECT_EQ(e.index(2, 1, 1), kGrid.index({2, 1, 1}));
  EXPECT_NEAR(e.voxelDistance({0, 1, 1}), 2 * kGrid.resolution, 1e-6);
}

}  // namespace
}  // namespace tensegrone::world
