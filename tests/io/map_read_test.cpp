// Map file readers against small fixtures in tests/data/maps (made by hand, as PCL, PLY writers and
// OctoMap lay them out), lying headers included, and the writers read back.
#include <gmock/gmock.h>
#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>
#include <string>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/map_read.hpp"

namespace tensegrone::io {
namespace {

using ::testing::HasSubstr;

std::string fixture(const std::string& name) {
  return std::string(TENSEGRONE_SOURCE_DIR) + "/tests/data/maps/" + name;
}

// The message of the InputError reading `name` gives ("" when it reads).
std::string readError(const std::string& name) {
  try {
    readMapFile(fixture(name));
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(MapRead, PcdAsciiAndBinaryGiveTheSameFinitePoints) {
  for (const char* name : {"cloud_ascii.pcd", "cloud_binary.pcd"}) {
    MapData m = readMapFile(fixture(name));
    EXPECT_EQ(m.format, MapFormat::kPcd);
    ASSERT_EQ(m.points.size(), 3u) << name;  // the NaN point is dropped
    EXPECT_EQ(m.points[0], Vec3(1.0, 2.0, 3.0));
    EXPECT_EQ(m.points[1], Vec3(1.5, 2.5, 0.25));
    EXPECT_EQ(m.points[2], Vec3(4.0, 4.0, 0.5));
  }
}

TEST(MapRead, PlyAsciiWithFacesAndBinaryWithColours) {
  for (const char* name : {"cloud_ascii.ply", "cloud_binary.ply"}) {
    MapData m = readMapFile(fixture(name));
    ASSERT_EQ(m.points.size(), 3u) << name;
    EXPECT_NEAR((m.points[2] - Vec3(2.0, 1.0, 3.0)).norm(), 0.0, 1e-6) << name;
    EXPECT_NEAR((m.points[0] - Vec3(0.5, 0.5, 0.1)).norm(), 0.0, 1e-6) << name;
  }
}

TEST(MapRead, XyzSkipsCommentsAndReadsCommas) {
  MapData m = readMapFile(fixture("cloud.xyz"));
  ASSERT_EQ(m.points.size(), 3u);
  EXPECT_EQ(m.points[1], Vec3(1.5, 2.5, 0.75));
  EXPECT_THAT(readError("bad_number.xyz"), HasSubstr("bad_number.xyz:2:1: 'x3' is not a number"));
  EXPECT_THAT(readError("empty.xyz"), HasSubstr("empty.xyz: the cloud holds no finite point"));
}

TEST(MapRead, LyingCloudHeadersNameTheFileAndLine) {
  EXPECT_THAT(readError("lie_points_ascii.pcd"),
              HasSubstr("the header says 6 points, the data holds 4"));
  EXPECT_THAT(readError("lie_short_binary.pcd"),
              HasSubstr("lie_short_binary.pcd:11:1: the header says 4 records of 16 bytes, the "
                        "data has 48 bytes"));
  EXPECT_THAT(readError("lie_width.pcd"), HasSubstr("WIDTH x HEIGHT = 3 but POINTS = 4"));
  EXPECT_THAT(readError("no_z.pcd"), HasSubstr("the header has no field z"));
  EXPECT_THAT(readError("lie_count_binary.ply"),
              HasSubstr("the header says 5 records of 27 bytes of vertices"));
  EXPECT_THAT(readError("lie_count_ascii.ply"),
              HasSubstr("the header says 4 points, the data holds 3"));
}

TEST(MapRead, OctomapBinaryAndFullGiveTheirTwoLeaves) {
  if (!haveOctomap()) GTEST_SKIP() << "built without OctoMap";
  for (const char* name : {"two_cells.bt", "two_cells.ot"}) {
    MapData m = readMapFile(fixture(name));
    EXPECT_DOUBLE_EQ(m.resolution, 0.1) << name;
    ASSERT_EQ(m.cells.size(), 2u) << name;
    // Root child 7 then child 0 down to the leaves: keys 32768 and 32769 in x, i.e. cells at +0.05,
    // +0.15.
    int occupied = 0;
    for (const MapCell& c : m.cells) {
      EXPECT_NEAR(c.size, 0.1, 1e-6);
      EXPECT_NEAR(c.center.y(), 0.05, 1e-6);
      EXPECT_NEAR(c.center.z(), 0.05, 1e-6);
      if (c.occupancy > 0.5) {
        ++occupied;
        EXPECT_NEAR(c.center.x(), 0.05, 1e-6) << name;
      } else {
        EXPECT_NEAR(c.center.x(), 0.15, 1e-6) << name;
      }
    }
    EXPECT_EQ(occupied, 1) << name;
  }
}

TEST(MapRead, LyingOctomapHeadersAreCaughtBeforeOctomapReads) {
  EXPECT_THAT(readError("lie_size.bt"),
              HasSubstr("lie_size.bt:6:1: the header says size 25, the data holds 18 nodes"));
  EXPECT_THAT(readError("lie_size.ot"),
              HasSubstr("the header says size 17, the data holds 18 nodes"));
  EXPECT_THAT(readError("truncated.bt"), HasSubstr("the data ends inside the tree"));
  EXPECT_THAT(readError("trailing.bt"), HasSubstr("2 bytes follow the tree's data"));
  EXPECT_THAT(readError("too_deep.bt"), HasSubstr("deeper than OctoMap's 16 levels"));
  EXPECT_THAT(readError("color_tree.bt"), HasSubstr("id ColorOcTree: only OcTree maps are read"));
  EXPECT_THAT(readError("bad_res.bt"), HasSubstr("res must be a number"));
  EXPECT_THAT(readError("not_octomap.bt"),
              HasSubstr("not_octomap.bt:1:1: an OctoMap .bt file starts with"));
}

TEST(MapRead, FilesThatCannotBeReadAreBadInput) {
  EXPECT_THAT(readError("missing.pcd"), HasSubstr("missing.pcd: the map file does not exist"));
  EXPECT_THAT(readError("cloud.las"), HasSubstr("cloud.las: not a map file"));
  EXPECT_THAT(readError(""), HasSubstr("not a map file"));
  try {
    parseMap("", MapFormat::kPly, "x.ply");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_THAT(e.what(), HasSubstr("x.ply: the map file is empty"));
  }
}

TEST(MapRead, WrittenCloudsReadBack) {
  std::vector<Vec3> pts{{0.25, -1.5, 2.0}, {3.0, 4.0, 5.5}};
  std::string dir = testing::TempDir();
  for (const char* name : {"w.pcd", "w.ply", "w.xyz"})
    for (CloudEncoding e : {CloudEncoding::kAscii, CloudEncoding::kBinary}) {
      writePointCloud(dir + name, pts, e);
      MapData m = readMapFile(dir + name);
      ASSERT_EQ(m.points.size(), 2u) << name;
      EXPECT_EQ(m.points[0], pts[0]) << name;  // values exact in float
      EXPECT_EQ(m.points[1], pts[1]) << name;
    }
}

TEST(MapRead, WrittenOctomapReadsBackCellForCell) {
  if (!haveOctomap()) GTEST_SKIP() << "built without OctoMap";
  std::vector<MapCell> cells;
  for (int i = 0; i < 4; ++i)
    cells.push_back({Vec3(0.1 + 0.2 * i, 0.1, 0.3), 0.2, i % 2 ? 0.9 : 0.2});
  for (const char* name : {"w.bt", "w.ot"}) {
    std::string path = testing::TempDir() + name;
    writeOctomap(path, cells, 0.2);
    MapData m = readMapFile(path);
    ASSERT_EQ(m.cells.size(), 4u) << name;
    for (const MapCell& c : m.cells) {
      int i = static_cast<int>(std::lround((c.center.x() - 0.1) / 0.2));
      EXPECT_NEAR((c.center - cells[static_cast<std::size_t>(i)].center).norm(), 0.0, 1e-6);
      EXPECT_EQ(c.occupancy > 0.5, i % 2 == 1) << name;
    }
  }
}

// The top-down writer against a cell-by-cell oracle: a ball of occupied cells in a free box, read
// back leaf by leaf. Cubes wholly inside or outside the ball come out as single leaves larger than
// a cell, and every cell of the box is known exactly once.
TEST(MapRead, TopDownOctomapMatchesItsCellsAndIsPruned) {
  if (!haveOctomap()) GTEST_SKIP() << "built without OctoMap";
  const double res = 0.25;
  const Aabb region{Vec3(-2.0, -1.0, 0.0), Vec3(6.0, 5.0, 4.0)};
  const Vec3 ball(2.0, 2.0, 2.0);
  const double radius = 1.6;
  auto inside = [&](const Vec3& p) { return (p - ball).norm() < radius; };
  auto classify = [&](const Vec3& lo, const Vec3& hi) {
    const Vec3 c = 0.5 * (lo + hi);
    if (hi.x() - lo.x() < 1.5 * res) return inside(c) ? OctantState::kOccupied : OctantState::kFree;
    const double r = 0.5 * (hi - lo).norm(), d = (c - ball).norm() - radius;
    return d > r ? OctantState::kFree : d < -r ? OctantState::kOccupied : OctantState::kMixed;
  };
  for (const char* name : {"td.bt", "td.ot"}) {
    const std::string path = testing::TempDir() + name;
    writeOctomap(path, res, region, classify);
    const MapData m = readMapFile(path);
    std::size_t cells = 0, large = 0;
    for (const MapCell& c : m.cells) {
      const int n = static_cast<int>(std::lround(c.size / res));
      large += n > 1 ? 1 : 0;
      for (int i = 0; i < n; ++i)
        for (int j = 0; j < n; ++j)
          for (int k = 0; k < n; ++k) {
            const Vec3 p = c.center + res * (Vec3(i, j, k) - Vec3::Constant((n - 1) / 2.0));
            if (!region.contains(p)) continue;
            ++cells;
            EXPECT_EQ(c.occupancy > 0.5, inside(p)) << name << " at " << p.transpose();
          }
    }
    EXPECT_EQ(cells, 32u * 24u * 16u) << name;  // the region's cells, each once
    EXPECT_GT(large, 0u) << name;               // pruned: not one leaf per cell
    EXPECT_LT(m.cells.size(), cells / 2) << name;
  }
}

}  // namespace
}  // namespace tensegrone::io
