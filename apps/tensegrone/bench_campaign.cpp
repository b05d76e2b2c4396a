// Shards, threads and the merge of a benchmark campaign (docs/campaigns.md).
#include "bench_campaign.hpp"

#include <algorithm>
#include <atomic>
#include <exception>
#include <mutex>
#include <set>
#include <sstream>
#include <thread>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/files.hpp"

namespace tensegrone::cli::campaign {
namespace {

constexpr const char* kFormat = "tensegrone-bench-shard/1";

int toInt(const std::string& s, const std::string& what) {
  std::size_t used = 0;
  int v = 0;
  try {
    v = std::stoi(s, &used);
  } catch (const std::exception&) {
    used = 0;
  }
  if (used == 0 || used != s.size())
    throw InputError(what + ": expected an integer, got '" + s + "'");
  return v;
}

/// Splits one CSV line; a field in double quotes may hold commas (the writer never escapes quotes).
std::vector<std::string> splitCsv(const std::string& line) {
  std::vector<std::string> out;
  std::size_t i = 0;
  while (i <= line.size()) {
    if (i < line.size() && line[i] == '"') {
      const std::size_t close = line.find("\",", i + 1);
      const std::size_t end = close == std::string::npos ? line.size() - 1 : close;
      out.push_back(line.substr(i + 1, end - i - 1));
      i = end + 2;
    } else {
      const std::size_t comma = std::min(line.find(',', i), line.size());
      out.push_back(line.substr(i, comma - i));
      i = comma + 1;
    }
  }
  return out;
}

ShardHeader parseHeader(const std::string& line, const std::string& file) {
  const std::string where = file + ":1:1: ";
  std::istringstream in(line);
  std::string hash, format, token;
  in >> hash >> format;
  if (hash != "#" || format != kFormat) {
    throw InputError(where + "format: not a bench shard file (expected a first line '# " +
                     std::string(kFormat) + " ...', written by bench --shard)");
  }
  std::map<std::string, std::string> kv;
  while (in >> token) {
    const auto eq = token.find('=');
    if (eq != std::string::npos) kv[token.substr(0, eq)] = token.substr(eq + 1);
  }
  for (const char* key : {"suite", "seeds", "shard", "build", "settings"}) {
    if (!kv.count(key)) throw InputError(where + key + ": missing from the shard header");
  }
  ShardHeader h;
  h.suite = kv["suite"];
  h.seeds = kv["seeds"];
  h.build = kv["build"];
  h.settings = kv["settings"];
  try {
    h.shard = parseShard(kv["shard"]);
  } catch (const InputError& e) {
    throw InputError(where + "shard: " + e.what());
  }
  if (kv.count("peak_rss_mib")) h.peak_rss_mib = std::atof(kv["peak_rss_mib"].c_str());
  return h;
}

struct ShardFile {
  std::string path;
  ShardHeader header;
  std::string csv_header;
  std::vector<CsvRecord> rows;
};

ShardFile readShard(const std::string& path) {
  ShardFile f;
  f.path = path;
  const std::string text = io::readFile(path);
  const std::size_t eol = text.find('\n');
  if (text.empty()) throw InputError(path + ":1:1: format: empty file");
  f.header = parseHeader(text.substr(0, eol), path);
  const std::string rest = eol == std::string::npos ? "" : text.substr(eol + 1);
  f.csv_header = rest.substr(0, rest.find('\n'));
  f.rows = parseCsv(rest, path, 1);
  return f;
}

void requireSame(const ShardFile& a, const ShardFile& b, const char* field, const std::string& x,
                 const std::string& y) {
  if (x != y) {
    throw InputError(b.path + ":1:1: " + field + ": '" + y + "' differs from '" + x + "' in " +
                     a.path + " (shards of different campaigns)");
  }
}

}  // namespace

std::vector<CsvRecord> parseCsv(const std::string& text, const std::string& name,
                                int lines_before) {
  std::istringstream in(text);
  std::string header, line;
  const std::string head_at = name + ":" + std::to_string(lines_before + 1) + ":1: ";
  if (!std::getline(in, header) || header.rfind("seed,", 0) != 0) {
    throw InputError(head_at + "columns: expected the CSV header line 'seed,...'");
  }
  const std::vector<std::string> columns = splitCsv(header);
  std::vector<CsvRecord> rows;
  for (int n = lines_before + 2; std::getline(in, line); ++n) {
    CsvRecord r;
    r.where = name + ":" + std::to_string(n) + ":1";
    const std::vector<std::string> values = splitCsv(line);
    if (values.size() != columns.size()) {
      throw InputError(r.where + ": row: " + std::to_string(values.size()) +
                       " fields, the header has " + std::to_string(columns.size()));
    }
    for (std::size_t c = 0; c < columns.size(); ++c) r.fields[columns[c]] = values[c];
    r.line = line;
    rows.push_back(std::move(r));
  }
  return rows;
}

std::string settingValue(const std::string& settings, const std::string& key) {
  std::istringstream in(settings);
  for (std::string kv; std::getline(in, kv, ',');) {
    if (kv.rfind(key + "=", 0) == 0) return kv.substr(key.size() + 1);
  }
  return "";
}

Shard parseShard(const std::string& text) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) throw InputError("--shard: expected I/N, got '" + text + "'");
  Shard s;
  s.index = toInt(text.substr(0, slash), "--shard");
  s.count = toInt(text.substr(slash + 1), "--shard");
  if (s.count < 1 || s.index < 1 || s.index > s.count) {
    throw InputError("--shard: expected 1 <= I <= N in I/N, got '" + text + "'");
  }
  return s;
}

std::vector<int> seedsOf(int first, int last, Shard s) {
  std::vector<int> seeds;
  for (int seed = first; seed <= last; ++seed) {
    if (seed % s.count == s.index - 1) seeds.push_back(seed);
  }
  return seeds;
}

void forEachParallel(std::size_t n, int jobs, const std::function<void(std::size_t)>& work,
                     const std::function<void(std::size_t)>& progress) {
  std::atomic<std::size_t> next{0};
  std::atomic<bool> failed{false};
  std::mutex lock;
  std::size_t done = 0;
  std::exception_ptr error;
  const auto worker = [&]() {
    for (std::size_t i; !failed && (i = next++) < n;) {
      try {
        work(i);
      } catch (...) {
        const std::lock_guard<std::mutex> g(lock);
        if (!error) error = std::current_exception();
        failed = true;
        return;
      }
      const std::lock_guard<std::mutex> g(lock);
      progress(++done);
    }
  };
  const std::size_t threads = std::min<std::size_t>(std::max(jobs, 1), std::max<std::size_t>(n, 1));
  std::vector<std::thread> pool;
  for (std::size_t t = 1; t < threads; ++t) pool.emplace_back(worker);
  worker();  // this thread is one of the K
  for (auto& t : pool) t.join();
  if (error) std::rethrow_exception(error);
}

std::string buildId() {
  std::string id = std::string(TENSEGRONE_VERSION) + "," + __VERSION__;
#ifdef NDEBUG
  id += ",release";
#else
  id += ",debug";
#endif
  std::replace(id.begin(), id.end(), ' ', '_');
  return id;
}

std::string headerLine(const ShardHeader& h) {
  std::ostringstream s;
  s << "# " << kFormat << " suite=" << h.suite << " seeds=" << h.seeds << " shard=" << h.shard.str()
    << " build=" << h.build << " settings=" << h.settings << " peak_rss_mib=" << h.peak_rss_mib
    << '\n';
  return s.str();
}

std::string shardFileName(const std::string& suite, Shard s) {
  return suite + ".shard-" + std::to_string(s.index) + "-of-" + std::to_string(s.count) + ".csv";
}

const std::string& CsvRecord::at(const std::string& column) const {
  const auto it = fields.find(column);
  if (it == fields.end()) throw InputError(where + ": " + column + ": no such column");
  return it->second;
}

Merged mergeShards(const std::vector<std::string>& files) {
  if (files.empty()) throw InputError("bench merge: no shard files given");
  std::vector<ShardFile> shards;
  for (const std::string& f : files) shards.push_back(readShard(f));
  const ShardFile& first = shards.front();
  const int n = first.header.shard.count;
  std::map<int, const ShardFile*> by_index;
  for (const ShardFile& s : shards) {
    requireSame(first, s, "suite", first.header.suite, s.header.suite);
    requireSame(first, s, "seeds", first.header.seeds, s.header.seeds);
    requireSame(first, s, "build", first.header.build, s.header.build);
    requireSame(first, s, "settings", first.header.settings, s.header.settings);
    requireSame(first, s, "shard", "I/" + std::to_string(n),
                "I/" + std::to_string(s.header.shard.count));
    requireSame(first, s, "columns", first.csv_header, s.csv_header);
    const auto [it, fresh] = by_index.emplace(s.header.shard.index, &s);
    if (!fresh) {
      throw InputError(s.path + ":1:1: shard: " + s.header.shard.str() + " given twice (also " +
                       it->second->path + ")");
    }
  }
  std::string missing;
  for (int i = 1; i <= n; ++i) {
    if (!by_index.count(i)) missing += (missing.empty() ? "" : ", ") + Shard{i, n}.str();
  }
  if (!missing.empty()) {
    throw InputError(first.path + ":1:1: shard: missing " + missing + " of the campaign of " +
                     first.header.suite + " seeds " + first.header.seeds);
  }
  const auto dash = first.header.seeds.find('-');
  const int lo = toInt(first.header.seeds.substr(0, dash), first.path + ":1:1: seeds");
  const int hi = dash == std::string::npos
                     ? lo
                     : toInt(first.header.seeds.substr(dash + 1), first.path + ":1:1: seeds");
  Merged m;
  m.header = first.header;
  m.header.shard = Shard{};
  m.csv_header = first.csv_header;
  std::map<int, const CsvRecord*> by_seed;
  for (const ShardFile& s : shards) {
    m.header.peak_rss_mib = std::max(m.header.peak_rss_mib, s.header.peak_rss_mib);
    for (const CsvRecord& r : s.rows) {
      const int seed = toInt(r.at("seed"), r.where + ": seed");
      const std::vector<int> own = seedsOf(seed, seed, s.header.shard);
      if (own.empty() || seed < lo || seed > hi) {
        throw InputError(r.where + ": seed: " + std::to_string(seed) + " is not in shard " +
                         s.header.shard.str() + " of seeds " + s.header.seeds);
      }
      if (!by_seed.emplace(seed, &r).second) {
        throw InputError(r.where + ": seed: " + std::to_string(seed) + " appears twice");
      }
    }
  }
  for (int seed = lo; seed <= hi; ++seed) {
    if (!by_seed.count(seed)) {
      const Shard owner{seed % n + 1, n};
      throw InputError(by_index.at(owner.index)->path + ":1:1: seed: " + std::to_string(seed) +
                       " missing from shard " + owner.str() + " (an interrupted run?)");
    }
  }
  for (const auto& [seed, r] : by_seed) m.rows.push_back(*r);
  return m;
}

std::string csvText(const Merged& m) {
  std::string s = m.csv_header + '\n';
  for (const CsvRecord& r : m.rows) s += r.line + '\n';
  return s;
}

}  // namespace tensegrone::cli::campaign
