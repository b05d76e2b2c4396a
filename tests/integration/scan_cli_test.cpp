// tensegrone scan: the cloud and OctoMap it writes read back, the surfaces it lists are the
// scenario's tops, and a scan that sees nothing is bad input.
#include <gtest/gtest.h>

#include <filesystem>

#include "run_command.hpp"
#include "tensegrone/io/map_read.hpp"

namespace {

namespace fs = std::filesystem;

TEST(ScanCli, WritesACloudAndAnOctomapThatReadBack) {
  const fs::path dir =
      fs::temp_directory_path() / ("tensegrone-scan-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string cloud = (dir / "plateau.ply").string(), tree = (dir / "plateau.bt").string();
  const auto r = tensegrone::testing::runCommand(
      std::string(TENSEGRONE_CLI) + " scan " + TENSEGRONE_SOURCE_DIR +
      "/scenarios/plateau.yaml --view 20,20,7.5 --view 9,21,5 --step-deg 1 --max-range 12 "
      "--resolution 0.2 --cloud " +
      cloud + " --octomap " + tree);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("map 0        height   2.00"), std::string::npos)
      << r.output;  // the small box's top
  EXPECT_NE(r.output.find("map 1        height   4.00"), std::string::npos)
      << r.output;  // the plateau
  const tensegrone::MapData pts = tensegrone::io::readMapFile(cloud);
  EXPECT_NE(r.output.find("scan: " + std::to_string(pts.points.size()) + " points"),
            std::string::npos);
  if (tensegrone::io::haveOctomap()) {
    const tensegrone::MapData cells = tensegrone::io::readMapFile(tree);
    EXPECT_DOUBLE_EQ(cells.resolution, 0.2);
    EXPECT_GT(cells.cells.size(), 1000u);
    // info --map reads it back over the same bounds: the plateau's top again (to the cell: no
    // points).
    const auto info = tensegrone::testing::runCommand(std::string(TENSEGRONE_CLI) + " info " +
                                                      TENSEGRONE_SOURCE_DIR +
                                                      "/scenarios/plateau.yaml --map " + tree);
    ASSERT_EQ(info.code, 0) << info.output;
    EXPECT_NE(info.output.find("known octree leaves"), std::string::npos) << info.output;
    EXPECT_NE(info.output.find("map 1        height   4.100"), std::string::npos) << info.output;
  }
  const auto lie = tensegrone::testing::runCommand(
      std::string(TENSEGRONE_CLI) + " info " + TENSEGRONE_SOURCE_DIR +
      "/scenarios/plateau.yaml --map " + TENSEGRONE_SOURCE_DIR +
      "/tests/data/maps/lie_points_ascii.pcd");
  EXPECT_EQ(lie.code, 2) << lie.output;
  EXPECT_NE(lie.output.find("the header says 6 points, the data holds 4"), std::string::npos)
      << lie.output;
  const auto blind = tensegrone::testing::runCommand(std::string(TENSEGRONE_CLI) + " scan " +
                                                     TENSEGRONE_SOURCE_DIR +
                                                     "/scenarios/plateau.yaml --view 50,1,1");
  EXPECT_EQ(blind.code, 2) << blind.output;
  EXPECT_NE(blind.output.find("the scan saw nothing"), std::string::npos);
  fs::remove_all(dir);
}

}  // namespace
