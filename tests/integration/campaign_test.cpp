// Benchmark campaigns (docs/campaigns.md): shards run through GNU parallel and merged give the rows
// of one single run (timing and memory columns aside), whatever the shards and threads; missing,
// repeated or mixed shards are bad input.
#include <gtest/gtest.h>
#include <unistd.h>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>
#include <vector>

#include "run_command.hpp"

namespace {

namespace fs = std::filesystem;
using tensegrone::testing::CommandRun;

std::string slurp(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

std::vector<std::string> split(const std::string& s, char by) {
  std::vector<std::string> out;
  std::stringstream in(s);
  for (std::string part; std::getline(in, part, by);) out.push_back(part);
  return out;
}

/// CSV rows without the columns that measure time or memory (those named *_ms or *_mib): what
/// must not depend on how the campaign was split.
std::vector<std::string> stableRows(const std::string& csv) {
  std::vector<std::string> lines = split(csv, '\n');
  if (lines.empty()) return {};
  const std::vector<std::string> columns = split(lines[0], ',');
  std::vector<std::string> out;
  for (const std::string& line : lines) {
    const std::vector<std::string> cells = split(line, ',');
    std::string kept;
    for (std::size_t c = 0; c < cells.size(); ++c) {
      const std::string& name = c < columns.size() ? columns[c] : "reason";
      const bool measured = name.size() > 3 && (name.rfind("_ms") == name.size() - 3 ||
                                                name.rfind("_mib") == name.size() - 4);
      if (!measured) kept += cells[c] + ';';
    }
    out.push_back(kept);
  }
  return out;
}

/// The Markdown summary's cells that do not measure time or memory: suite, seeds, solved, the
/// energy ratio, the two yardstick ratios, and the list of failed seeds.
std::vector<std::string> stableSummary(const std::string& md) {
  const std::vector<std::string> lines = split(md, '\n');
  std::vector<std::string> out;
  if (lines.size() < 3) return out;
  const std::vector<std::string> cells = split(lines[2], '|');
  for (const std::size_t c : {1, 2, 3, 10, 11, 12})
    out.push_back(c < cells.size() ? cells[c] : "?");
  for (std::size_t i = 3; i < lines.size(); ++i) out.push_back(lines[i]);
  return out;
}

struct Campaign : ::testing::Test {
  fs::path dir = fs::temp_directory_path() / ("tensegrone-campaign-" + std::to_string(::getpid()));
  // Generous: no plan may stop on the clock, so rows do not depend on the machine's load.
  const std::string settings = " --time-limit 60";
  void SetUp() override { fs::create_directories(dir); }
  void TearDown() override { fs::remove_all(dir); }
  CommandRun cli(const std::string& args) const {
    return tensegrone::testing::runCommand("cd " + dir.string() + " && " + TENSEGRONE_CLI + " " +
                                           args);
  }
  CommandRun script(const std::string& args) const {
    return tensegrone::testing::runCommand(
        "cd " + dir.string() + " && TENSEGRONE=" + TENSEGRONE_CLI + " " + TENSEGRONE_SOURCE_DIR +
        "/scripts/campaign-parallel.sh " + args);
  }
  std::string shard(int i, int n, const std::string& seeds, const std::string& extra = "") const {
    const CommandRun r = cli("bench plateau --seeds " + seeds + " --shard " + std::to_string(i) +
                             "/" + std::to_string(n) + settings + extra + " -o parts");
    EXPECT_EQ(r.code, 0) << r.output;
    return "parts/plateau.shard-" + std::to_string(i) + "-of-" + std::to_string(n) + ".csv";
  }
};

TEST_F(Campaign, GnuParallelShardsMergeToTheOneShardRun) {
  const CommandRun one = cli("bench plateau --seeds 1-7" + settings + " -o one");
  ASSERT_EQ(one.code, 0) << one.output;
  const CommandRun three = script("plateau 1-7 3 merged --jobs 2 --" + settings);
  ASSERT_EQ(three.code, 0) << three.output;
  std::ofstream(dir / "hosts") << ":\n";  // this machine as the only ssh login
  const CommandRun four = script("plateau 1-7 4 viassh --sshloginfile hosts --" + settings);
  ASSERT_EQ(four.code, 0) << four.output;
  const std::vector<std::string> rows = stableRows(slurp(dir / "one/plateau.csv"));
  ASSERT_EQ(rows.size(), 8u);  // header + seeds 1..7 in order
  EXPECT_EQ(rows[1].substr(0, 2), "1;");
  EXPECT_EQ(rows[7].substr(0, 2), "7;");
  EXPECT_EQ(stableRows(slurp(dir / "merged/plateau.csv")), rows);
  EXPECT_EQ(stableRows(slurp(dir / "viassh/plateau.csv")), rows);
  const std::vector<std::string> summary = stableSummary(slurp(dir / "one/plateau.md"));
  ASSERT_GE(summary.size(), 4u);
  EXPECT_EQ(summary[1], " 7 ");
  EXPECT_EQ(stableSummary(slurp(dir / "merged/plateau.md")), summary);
  EXPECT_EQ(stableSummary(slurp(dir / "viassh/plateau.md")), summary);
  EXPECT_FALSE(fs::exists(dir / "merged/plateau.csv.tmp~"));
}

/// The median of `v` as the summary prints it (%.3f; the middle two averaged for an even count).
std::string median3(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const double m = v.empty() ? 0.0 : (v[(v.size() - 1) / 2] + v[v.size() / 2]) / 2.0;
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.3f", m);
  return buf;
}

// The yardstick columns (rolls against the geodesic bound, energy against the obstacle-aware
// bound) survive the merge: the merged summary's medians are those of the one run's CSV rows.
TEST_F(Campaign, MergedSummaryKeepsTheYardsticks) {
  const CommandRun one = cli("bench city --seeds 1-4" + settings + " -o one");
  ASSERT_EQ(one.code, 0) << one.output;
  const CommandRun two = script("city 1-4 2 merged --" + settings);
  ASSERT_EQ(two.code, 0) << two.output;
  const std::vector<std::string> lines = split(slurp(dir / "one/city.csv"), '\n');
  ASSERT_EQ(lines.size(), 5u);
  const std::vector<std::string> columns = split(lines[0], ',');
  const auto col = [&](const char* name) {
    const auto at = std::find(columns.begin(), columns.end(), name);
    EXPECT_NE(at, columns.end()) << name;
    return at - columns.begin();
  };
  std::vector<double> rolls_ratio, energy_ratio;
  for (std::size_t i = 1; i < lines.size(); ++i) {
    const std::vector<std::string> c = split(lines[i], ',');
    const double bound = std::stod(c.at(col("rolls_geodesic_bound")));
    if (bound > 0) rolls_ratio.push_back(std::stod(c.at(col("rolls"))) / bound);
    energy_ratio.push_back(std::stod(c.at(col("energy"))) /
                           std::stod(c.at(col("energy_obstacle_bound"))));
  }
  ASSERT_FALSE(rolls_ratio.empty()) << "no city plan only rolled";
  for (const char* md : {"one/city.md", "merged/city.md"}) {
    const std::vector<std::string> cells = split(split(slurp(dir / md), '\n').at(2), '|');
    ASSERT_GT(cells.size(), 12u) << md;
    EXPECT_EQ(cells[11].substr(1, cells[11].find(' ', 1) - 1), median3(rolls_ratio)) << md;
    EXPECT_EQ(cells[12].substr(1, cells[12].find(' ', 1) - 1), median3(energy_ratio)) << md;
  }
  EXPECT_EQ(stableRows(slurp(dir / "merged/city.csv")), stableRows(slurp(dir / "one/city.csv")));
}

TEST_F(Campaign, SeedsAreDealtBySeedNotByOrder) {
  const auto seedsIn = [&](const std::string& file) {
    std::vector<std::string> seeds;
    const std::vector<std::string> lines = split(slurp(dir / file), '\n');
    for (std::size_t i = 2; i < lines.size(); ++i) seeds.push_back(split(lines[i], ',')[0]);
    return seeds;
  };
  EXPECT_EQ(seedsIn(shard(2, 3, "1-7")), (std::vector<std::string>{"1", "4", "7"}));
  EXPECT_EQ(seedsIn(shard(2, 3, "4-9")), (std::vector<std::string>{"4", "7"}));  // same seeds
  EXPECT_EQ(seedsIn(shard(3, 3, "1-7")), (std::vector<std::string>{"2", "5"}));
}

TEST_F(Campaign, ThreadsDoNotChangeTheRows) {
  const CommandRun a = cli("bench plateau --seeds 1-5 --jobs 1" + settings + " -o j1");
  const CommandRun b = cli("bench plateau --seeds 1-5 --jobs 3" + settings + " -o j3");
  ASSERT_EQ(a.code, 0) << a.output;
  ASSERT_EQ(b.code, 0) << b.output;
  EXPECT_EQ(stableRows(slurp(dir / "j3/plateau.csv")), stableRows(slurp(dir / "j1/plateau.csv")));
  // Each plan's heap peak is its own: three plans at once do not add up in any row.
  const auto heapOf = [&](const std::string& file) {
    const std::vector<std::string> lines = split(slurp(dir / file), '\n');
    const std::vector<std::string> columns = split(lines.at(0), ',');
    const auto col = std::find(columns.begin(), columns.end(), "peak_heap_mib") - columns.begin();
    std::vector<double> mib;
    for (std::size_t i = 1; i < lines.size(); ++i)
      mib.push_back(std::stod(split(lines[i], ',').at(col)));
    return mib;
  };
  const std::vector<double> one = heapOf("j1/plateau.csv"), three = heapOf("j3/plateau.csv");
  ASSERT_EQ(one.size(), 5u);
  ASSERT_EQ(three.size(), 5u);
  for (std::size_t i = 0; i < one.size(); ++i) {
    EXPECT_GT(one[i], 0.01) << "seed " << i + 1;
    EXPECT_NEAR(three[i], one[i], 0.05 * one[i]) << "seed " << i + 1;
  }
}

TEST_F(Campaign, MissingRepeatedOrMixedShardsAreBadInput) {
  const std::string s1 = shard(1, 3, "1-6"), s2 = shard(2, 3, "1-6"), s3 = shard(3, 3, "1-6");
  const auto merge = [&](const std::string& files) {
    return cli("bench merge " + files + " -o m");
  };
  CommandRun r = merge(s1 + " " + s3);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("shard: missing 2/3"), std::string::npos) << r.output;
  r = merge(s1 + " " + s2 + " " + s2 + " " + s3);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("2/3 given twice"), std::string::npos) << r.output;
  fs::rename(dir / s2, dir / "s2-of-1-6.csv");
  const std::string other_seeds = shard(2, 3, "1-9");
  r = merge(s1 + " " + other_seeds + " " + s3);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find(other_seeds + ":1:1: seeds: '1-9' differs from '1-6'"), std::string::npos)
      << r.output;
  const std::string other_settings = shard(2, 3, "1-6", " --improve 0");
  r = merge(s1 + " " + other_settings + " " + s3);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("settings: "), std::string::npos) << r.output;
  const std::string other_n = shard(2, 4, "1-6");
  r = merge(s1 + " " + other_n + " " + s3);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("shard: 'I/4' differs from 'I/3'"), std::string::npos) << r.output;
  // A shard cut short (an interrupted copy): its lost seed is named.
  std::string text = slurp(dir / s1);
  text.erase(text.rfind('\n', text.size() - 2) + 1);
  std::ofstream(dir / "cut.csv") << text;
  r = merge("cut.csv s2-of-1-6.csv " + s3);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("seed: 6 missing from shard 1/3"), std::string::npos) << r.output;
  ASSERT_EQ(cli("bench plateau --seeds 1-2" + settings + " -o whole").code, 0);
  r = merge("whole/plateau.csv");
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("whole/plateau.csv:1:1: format"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(dir / "m/plateau.csv"));  // nothing written on bad input
  std::ofstream(dir / "dup.csv") << slurp(dir / s1) << split(slurp(dir / s1), '\n').back() << '\n';
  r = merge("dup.csv s2-of-1-6.csv " + s3);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("dup.csv:5:1: seed: 6 appears twice"), std::string::npos) << r.output;
  EXPECT_EQ(merge(s1 + " s2-of-1-6.csv " + s3).code, 0);
  EXPECT_TRUE(fs::exists(dir / "m/plateau.csv"));
}

TEST_F(Campaign, BadShardOrJobsIsBadInput) {
  for (const char* bad : {"0/3", "4/3", "3", "a/b", "1/0", "2/3x"}) {
    const CommandRun r = cli(std::string("bench plateau --seeds 1-2 --shard ") + bad + " -o x");
    EXPECT_EQ(r.code, 2) << bad << ": " << r.output;
    EXPECT_NE(r.output.find("--shard"), std::string::npos) << r.output;
  }
  EXPECT_EQ(cli("bench plateau --seeds 1-2 --jobs 0 -o x").code, 2);
  EXPECT_FALSE(fs::exists(dir / "x"));
}

}  // namespace
