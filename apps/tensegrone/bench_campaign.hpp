#pragma once
// Benchmark campaigns beyond one process (docs/campaigns.md): `--shard I/N` deals seeds to shards
// by seed (seed mod N), `--jobs K` plans seeds on K threads, and `bench merge` checks a complete,
// consistent set of shard files and combines their rows in seed order, as one run writes them.
#include <cstddef>
#include <functional>
#include <map>
#include <string>
#include <vector>

namespace tensegrone::cli::campaign {

/// Shard I of N (1 <= I <= N); 1/1 is the whole range.
struct Shard {
  int index = 1, count = 1;
  std::string str() const { return std::to_string(index) + "/" + std::to_string(count); }
};

/// Parses "I/N". @throws InputError naming --shard.
Shard parseShard(const std::string& text);

/// The seeds of [first, last] that shard `s` plans: those with seed mod N == I - 1, so a seed's
/// shard does not depend on the range's start or length.
std::vector<int> seedsOf(int first, int last, Shard s);

/// Calls work(i) for i in [0, n) on `jobs` threads (each i exactly once; work must touch only
/// its own slot), then progress(done) under a lock after each. The first exception is rethrown
/// once every thread stopped.
void forEachParallel(std::size_t n, int jobs, const std::function<void(std::size_t)>& work,
                     const std::function<void(std::size_t)>& progress);

/// What must agree across the shards of one campaign, and which shard a file holds.
struct ShardHeader {
  std::string suite, seeds, build, settings;
  Shard shard;
  double peak_rss_mib = 0.0;  ///< this shard's process peak (not compared)
};

/// The build's identity for the shard check: version, compiler and optimisation.
std::string buildId();

/// The first line of a shard file: "# tensegrone-bench-shard/1 suite=... seeds=... shard=I/N
/// build=... settings=... peak_rss_mib=...".
std::string headerLine(const ShardHeader& h);

/// The shard file's name in an output folder: SUITE.shard-I-of-N.csv.
std::string shardFileName(const std::string& suite, Shard s);

/// One CSV data row as column name -> text (quotes removed), with its line for messages.
struct CsvRecord {
  std::map<std::string, std::string> fields;
  std::string line;   ///< the row exactly as written
  std::string where;  ///< FILE:LINE:1
  const std::string& at(const std::string& column) const;
};

/// Parses CSV text (the header line "seed,..." first); messages name `name` and count lines
/// after `lines_before`. @throws InputError on a short or long row.
std::vector<CsvRecord> parseCsv(const std::string& text, const std::string& name,
                                int lines_before = 0);

/// The value of `key` in settings "k1=v1,k2=v2" ("" when absent).
std::string settingValue(const std::string& settings, const std::string& key);

/// The shards combined: the common header, the CSV header line and every row in seed order.
struct Merged {
  ShardHeader header;  ///< shard = 1/1, peak_rss_mib = the largest shard's
  std::string csv_header;
  std::vector<CsvRecord> rows;
};

/// Reads shard files and checks them: same format, suite, seeds, build, settings and N; each of
/// shards 1..N exactly once; each row's seed in its shard, every seed of the range present once.
/// @throws InputError naming FILE:LINE:COL and the field (missing, repeated or mixed shards).
Merged mergeShards(const std::vector<std::string>& files);

/// Merged CSV text: the header line and the rows' lines, as one run writes them.
std::string csvText(const Merged& m);

}  // namespace tensegrone::cli::campaign
