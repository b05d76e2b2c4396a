// tensegrone bench SUITE --seeds A-B: plans every generated scenario of a suite, verifies each
// plan, and reports success, time per phase (median, p95), energy against a lower bound and peak
// memory.
#include <sys/resource.h>
#include <unistd.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <map>
#include <sstream>

#include "bench_campaign.hpp"
#include "command.hpp"
#include "heap_meter.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/core/stopwatch.hpp"
#include "tensegrone/generate/generate.hpp"
#include "tensegrone/io/enum_text.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/planner/joint_planner.hpp"
#include "tensegrone/rolling/quality_bound.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/verify/plan_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::cli {
namespace {

struct BenchArgs {
  std::string suite, seeds = "1-100", out_dir = "bench-results";
  double time_limit = 1.0;
  int improve = PlannerSettings().improve_attempts;
  std::string shard;  ///< "I/N" (docs/campaigns.md); empty: the whole range
  int jobs = 1;
  double region_margin = RoadmapSettings().region_margin_m;  ///< planner.roadmap.region_margin_m
  double roadmap_time = RoadmapSettings().max_time_s;        ///< planner.roadmap.max_time_s
};

struct Row {
  int seed = 0;
  bool solved = false, valid = false;
  std::string reason;
  PlanTiming t;
  double wall_ms = 0.0, cpu_ms = 0.0, energy = 0.0, lower_bound = 0.0, heap_mib = 0.0;
  int rolls = 0, flights = 0;
  // Obstacle-aware yardsticks (rolling/quality_bound.hpp): -1 / 0 where they do not apply.
  int rolls_bound = -1;
  double energy_bound = 0.0;
  double roll_s = 0.0, flight_s = 0.0;  ///< the plan's time rolling and flying
  /// What ended the run and its roadmap (docs/plan.md): "budget" (and "stall" for the roadmap)
  /// when the count budgets did, "deadline" when a wall-clock limit did.
  std::string stopped_by, roadmap_stopped_by;
};

/// The paper's prototype on one charge (docs/energy.md, Endurance): about half an hour of rolling
/// or about 3 minutes of hovering.
constexpr double kPaperRollS = 1800.0, kPaperHoverS = 180.0;

/// Plans beyond those figures: rolling alone, flying alone, and both together on one charge (each
/// mode's share of its figure summed).
struct EnduranceCount {
  int roll = 0, flight = 0, charge = 0;
};

EnduranceCount beyondPaper(const std::vector<Row>& rows) {
  EnduranceCount c;
  for (const Row& r : rows) {
    if (!r.valid) continue;
    c.roll += r.roll_s > kPaperRollS;
    c.flight += r.flight_s > kPaperHoverS;
    c.charge += r.roll_s / kPaperRollS + r.flight_s / kPaperHoverS > 1.0;
  }
  return c;
}

std::pair<int, int> parseSeeds(const std::string& s) {
  const auto dash = s.find('-');
  try {
    if (dash == std::string::npos) return {std::stoi(s), std::stoi(s)};
    return {std::stoi(s.substr(0, dash)), std::stoi(s.substr(dash + 1))};
  } catch (const std::exception&) {
    throw InputError("--seeds: expected A-B or N, got '" + s + "'");
  }
}

/// No plan can cost less than the straight line at the cheapest allowed mode's price.
double energyLowerBound(const Scenario& sc) {
  const Vec3 a(sc.start.position.x(), sc.start.position.y(), 0.0);
  const Vec3 b(sc.goal.position.x(), sc.goal.position.y(), 0.0);
  const double d = (a - b).norm();
  const auto& e = sc.robot.energy;
  double per_m = std::numeric_limits<double>::infinity();
  if (sc.robot.can_roll) per_m = std::min(per_m, e.roll_per_m);
  if (sc.robot.can_fly) per_m = std::min(per_m, e.fly_per_m);
  const double fixed = sc.robot.can_roll ? 0.0 : e.takeoff;
  return d * per_m + fixed;
}

double quantile(std::vector<double> v, double q) {
  if (v.empty()) return 0.0;
  std::sort(v.begin(), v.end());
  const double pos = q * (v.size() - 1);
  const std::size_t lo = static_cast<std::size_t>(std::floor(pos));
  const std::size_t hi = std::min(v.size() - 1, lo + 1);
  return v[lo] + (pos - lo) * (v[hi] - v[lo]);
}

constexpr double kBoundCell = 0.05;     ///< m: the geodesic bound's cell (its default)
constexpr double kMaxBoundCells = 5e7;  ///< beyond this the bound's fill is not built

double peakRssMiB() {
  rusage u{};
  getrusage(RUSAGE_SELF, &u);
  return u.ru_maxrss / 1024.0;
}

Row runOne(const std::string& suite, int seed, double time_limit, int improve, double region_margin,
           double roadmap_time) {
  Row row;
  row.seed = seed;
  Scenario sc = generate::generateScenario(suite, static_cast<std::uint64_t>(seed)).scenario;
  sc.planner.time_limit_s = time_limit;
  sc.planner.improve_attempts = improve;
  sc.planner.roadmap.region_margin_m = region_margin;
  sc.planner.roadmap.max_time_s = roadmap_time;
  row.lower_bound = energyLowerBound(sc);
  // The planner runs on this one thread: its CPU time is steadier than wall time on a busy machine.
  const Stopwatch watch;
  heap_meter::restart();  // this plan's own peak, whatever other threads hold
  const Termination limit = Termination::afterSeconds(time_limit);  // the world build counts too
  planner::JointPlanner jp(sc);
  const planner::PlanOutcome out = jp.plan(limit);
  row.wall_ms = watch.ms();
  row.cpu_ms = watch.cpuMs();
  row.t = out.plan.timing;
  row.solved = out.solved();
  row.reason = out.reason;
  row.stopped_by = io::toText(out.plan.stopped_by);
  row.roadmap_stopped_by = io::toText(out.roadmap.stopped_by);
  if (out.solved()) {
    const auto v = verify::verifyPlan(sc, jp.world(), out.plan);
    row.valid = v.empty();
    if (!row.valid) row.reason = "invalid: " + v.front().str();
    row.energy = out.plan.cost.energy;
    row.rolls = out.plan.cost.rolls;
    row.flights = out.plan.cost.flights;
    // The plan's clock advances only while rolling or flying (docs/plan.md).
    for (const Segment& seg : out.plan.segments) {
      if (seg.mode() != Mode::kFly) continue;
      const FlySegment& f = seg.fly();
      row.flight_s += (static_cast<double>(f.control_points.size()) - f.degree) * f.knot_interval_s;
    }
    row.roll_s = std::max(0.0, out.plan.cost.duration_s - row.flight_s);
    const Tensegrity t(sc.robot.tensegrity);
    // The geodesic's flood fill covers the whole ground at 5 cm: beyond kMaxBoundCells (the
    // kilometre worlds: 2e8 cells and more) the straight line stands in, a weaker bound that
    // still holds, and the rolls' bound is left out.
    const Vec2 extent = (sc.world.bounds.max - sc.world.bounds.min).head<2>() / kBoundCell;
    const bool fill = extent.x() * extent.y() <= kMaxBoundCells;
    const double straight =
        std::max(0.0, (sc.goal.position.head<2>() - sc.start.position).norm() - sc.goal.tolerance);
    const double geodesic =
        fill ? rolling::groundGeodesic(jp.world(), t, sc.robot.tensegrity.clearance,
                                       sc.start.position, sc.goal.position.head<2>(),
                                       sc.goal.tolerance, kBoundCell)
             : straight;
    if (fill && row.flights == 0 && sc.goal.on == kGround)
      row.rolls_bound = rolling::rollsBound(geodesic, rolling::bestProgressPerRoll(t));
    row.energy_bound = rolling::energyBound(sc, geodesic);
  }
  row.heap_mib = heap_meter::peakMiB();
  return row;
}

void progress(int done, int total) {
  if (!isatty(STDERR_FILENO)) return;
  const int width = 40, fill = total > 0 ? done * width / total : width;
  std::cerr << "\r[" << std::string(fill, '#') << std::string(width - fill, ' ') << "] " << done
            << "/" << total << std::flush;
  if (done == total) std::cerr << '\n';
}

std::string csvOf(const std::vector<Row>& rows) {
  std::ostringstream s;
  s.precision(6);
  s << "seed,solved,valid,world_ms,roadmap_ms,rolling_ms,aerial_ms,total_ms,wall_ms,energy,energy_"
       "lower_bound,"
       "rolls,flights,cpu_ms,rolls_geodesic_bound,energy_obstacle_bound,roll_time_s,flight_time_s,"
       "peak_heap_mib,stopped_by,roadmap_stopped_by,reason\n";
  for (const Row& r : rows) {
    s << r.seed << ',' << r.solved << ',' << r.valid << ',' << r.t.world << ',' << r.t.roadmap
      << ',' << r.t.rolling << ',' << r.t.aerial << ',' << r.t.total << ',' << r.wall_ms << ','
      << r.energy << ',' << r.lower_bound << ',' << r.rolls << ',' << r.flights << ',' << r.cpu_ms
      << ',' << r.rolls_bound << ',' << r.energy_bound << ',' << r.roll_s << ',' << r.flight_s
      << ',' << r.heap_mib << ',' << r.stopped_by << ',' << r.roadmap_stopped_by << ",\""
      << r.reason << "\"\n";
  }
  return s.str();
}

std::string markdownOf(const std::string& suite, const std::vector<Row>& rows, double time_limit,
                       double rss) {
  std::vector<double> world, roadmap, rolling, aerial, total, cpu, ratio, over, rolls_ratio,
      energy_ratio;
  int ok = 0;
  double heap = 0.0;
  for (const Row& r : rows) {
    heap = std::max(heap, r.heap_mib);
    over.push_back(std::max(0.0, r.wall_ms - 1000.0 * time_limit));
    if (!r.valid) continue;
    ++ok;
    world.push_back(r.t.world);
    roadmap.push_back(r.t.roadmap);
    rolling.push_back(r.t.rolling);
    aerial.push_back(r.t.aerial);
    total.push_back(r.t.total);
    cpu.push_back(r.cpu_ms);
    if (r.lower_bound > 0) ratio.push_back(r.energy / r.lower_bound);
    if (r.rolls_bound > 0) rolls_ratio.push_back(static_cast<double>(r.rolls) / r.rolls_bound);
    if (r.energy_bound > 0 && std::isfinite(r.energy_bound))
      energy_ratio.push_back(r.energy / r.energy_bound);
  }
  char buf[1024];
  std::ostringstream s;
  std::snprintf(
      buf, sizeof buf,
      "| suite | seeds | solved and valid | total ms median / p95 | CPU ms median / p95 | world | "
      "roadmap | rolling | "
      "aerial "
      "(medians, ms) | energy / lower bound (median) | rolls / geodesic bound median / p95 (plans "
      "that only roll, n) | energy / obstacle-aware bound median / p95 | wall past the limit, max "
      "ms | peak RSS MiB | peak heap per plan, max MiB |\n"
      "|---|---|---|---|---|---|---|---|---|---|---|---|---|---|---|\n"
      "| %s | %zu | %.1f %% | %.2f / %.2f | %.2f / %.2f | %.2f | %.2f | %.2f | %.2f | %.3f | "
      "%.3f / %.3f (%zu) | %.3f / %.3f | %.1f | %.0f | %.1f |\n",
      suite.c_str(), rows.size(), rows.empty() ? 0.0 : 100.0 * ok / rows.size(),
      quantile(total, 0.5), quantile(total, 0.95), quantile(cpu, 0.5), quantile(cpu, 0.95),
      quantile(world, 0.5), quantile(roadmap, 0.5), quantile(rolling, 0.5), quantile(aerial, 0.5),
      quantile(ratio, 0.5), quantile(rolls_ratio, 0.5), quantile(rolls_ratio, 0.95),
      rolls_ratio.size(), quantile(energy_ratio, 0.5), quantile(energy_ratio, 0.95),
      over.empty() ? 0.0 : *std::max_element(over.begin(), over.end()), rss, heap);
  s << buf;
  const EnduranceCount e = beyondPaper(rows);
  s << "\nBeyond the paper's endurance (" << kPaperRollS / 60 << " min rolling, "
    << kPaperHoverS / 60 << " min hovering; of " << ok << " valid plans): " << e.roll
    << " roll longer, " << e.flight << " fly longer, " << e.charge
    << " exceed one charge (the two shares summed)\n";
  // A plan a wall-clock limit ended depends on the machine's speed (docs/plan.md).
  std::map<std::string, int> plans, roadmaps;
  for (const Row& r : rows) {
    ++plans[r.stopped_by];
    ++roadmaps[r.roadmap_stopped_by];
  }
  const auto counts = [](const std::map<std::string, int>& m) {
    std::string t;
    for (const auto& [what, n] : m) t += (t.empty() ? "" : ", ") + std::to_string(n) + " " + what;
    return t;
  };
  s << "\nStopped by (of " << rows.size() << " plans): " << counts(plans)
    << "; their roadmaps: " << counts(roadmaps) << "\n";
  for (const Row& r : rows) {
    if (!r.valid) s << "\n- seed " << r.seed << ": " << (r.reason.empty() ? "failed" : r.reason);
  }
  s << '\n';
  return s.str();
}

/// Rows read back from the CSV, so that one run and a merge of shards summarise the same numbers.
std::vector<Row> rowsOf(const std::vector<campaign::CsvRecord>& records) {
  std::vector<Row> rows;
  for (const campaign::CsvRecord& c : records) {
    const auto num = [&](const char* col) { return std::atof(c.at(col).c_str()); };
    Row r;
    r.seed = std::atoi(c.at("seed").c_str());
    r.solved = c.at("solved") == "1";
    r.valid = c.at("valid") == "1";
    r.t.world = num("world_ms");
    r.t.roadmap = num("roadmap_ms");
    r.t.rolling = num("rolling_ms");
    r.t.aerial = num("aerial_ms");
    r.t.total = num("total_ms");
    r.wall_ms = num("wall_ms");
    r.energy = num("energy");
    r.lower_bound = num("energy_lower_bound");
    r.rolls = std::atoi(c.at("rolls").c_str());
    r.flights = std::atoi(c.at("flights").c_str());
    r.cpu_ms = num("cpu_ms");
    r.rolls_bound = std::atoi(c.at("rolls_geodesic_bound").c_str());
    r.energy_bound = num("energy_obstacle_bound");
    r.roll_s = num("roll_time_s");
    r.flight_s = num("flight_time_s");
    r.heap_mib = num("peak_heap_mib");
    r.stopped_by = c.at("stopped_by");
    r.roadmap_stopped_by = c.at("roadmap_stopped_by");
    r.reason = c.at("reason");
    rows.push_back(r);
  }
  return rows;
}

int runBench(const BenchArgs& args) {
  const auto [first, last] = parseSeeds(args.seeds);
  if (first > last || first < 0) throw InputError("--seeds: empty range '" + args.seeds + "'");
  if (args.jobs < 1) throw InputError("--jobs: expected at least 1 thread");
  (void)generate::generateScenario(args.suite,
                                   static_cast<std::uint64_t>(first));  // fails early on a bad name
  const campaign::Shard shard =
      args.shard.empty() ? campaign::Shard{} : campaign::parseShard(args.shard);
  const std::vector<int> seeds = campaign::seedsOf(first, last, shard);
  std::vector<Row> rows(seeds.size());
  campaign::forEachParallel(
      seeds.size(), args.jobs,
      [&](std::size_t i) {
        rows[i] = runOne(args.suite, seeds[i], args.time_limit, args.improve, args.region_margin,
                         args.roadmap_time);
      },
      [&](std::size_t done) { progress(static_cast<int>(done), static_cast<int>(seeds.size())); });
  std::filesystem::create_directories(args.out_dir);
  const std::string csv = csvOf(rows);
  const std::string md =
      markdownOf(args.suite, rowsOf(campaign::parseCsv(csv, args.suite + ".csv")), args.time_limit,
                 peakRssMiB());
  if (args.shard.empty()) {
    io::writeFileAtomically(args.out_dir + "/" + args.suite + ".csv", csv);
    io::writeFileAtomically(args.out_dir + "/" + args.suite + ".md", md);
  } else {
    std::ostringstream settings;
    settings << "time_limit=" << args.time_limit << ",improve=" << args.improve
             << ",region_margin=" << args.region_margin;
    // Only when changed: shard files of the default settings keep their header.
    if (args.roadmap_time != RoadmapSettings().max_time_s)
      settings << ",roadmap_time=" << args.roadmap_time;
    const campaign::ShardHeader h{args.suite,
                                  std::to_string(first) + "-" + std::to_string(last),
                                  campaign::buildId(),
                                  settings.str(),
                                  shard,
                                  peakRssMiB()};
    io::writeFileAtomically(args.out_dir + "/" + campaign::shardFileName(args.suite, shard),
                            campaign::headerLine(h) + csv);
  }
  std::cout << md;
  return kExitOk;
}

/// tensegrone bench merge FILES... -o OUT: OUT/SUITE.csv and OUT/SUITE.md as one run writes them.
int runMerge(const std::vector<std::string>& files, const std::string& out_dir) {
  const campaign::Merged m = campaign::mergeShards(files);
  const double time_limit =
      std::atof(campaign::settingValue(m.header.settings, "time_limit").c_str());
  const std::string md =
      markdownOf(m.header.suite, rowsOf(m.rows), time_limit, m.header.peak_rss_mib);
  std::filesystem::create_directories(out_dir);
  io::writeFileAtomically(out_dir + "/" + m.header.suite + ".csv", campaign::csvText(m));
  io::writeFileAtomically(out_dir + "/" + m.header.suite + ".md", md);
  std::cout << md;
  return kExitOk;
}

const bool registered = registerCommand(
    {"bench", "Plan and verify a generated suite over seeds; write CSV and Markdown results",
     [](CLI::App& sub) {
       auto args = std::make_shared<BenchArgs>();
       sub.add_option("suite", args->suite,
                      "forest | city | wall | plateau | maze | scale-10 | scale-100 | scale-1000 | "
                      "scale-10000 | site");
       sub.add_option("--seeds", args->seeds, "Seed range A-B (default 1-100)");
       sub.add_option("--time-limit", args->time_limit, "Seconds per plan (default 1)")
           ->check(CLI::PositiveNumber);
       sub.add_option("-o,--out-dir", args->out_dir, "Folder for SUITE.csv and SUITE.md");
       sub.add_option("--improve", args->improve,
                      "Anytime: further guide paths tried after the first plan (default 3)")
           ->check(CLI::NonNegativeNumber);
       sub.add_option("--region-margin", args->region_margin,
                      "The roadmap's query region: the corridor's half width round the trip, m (0: "
                      "automatic, 20 m for a trip local to its world; < 0: the whole world)");
       sub.add_option("--roadmap-time", args->roadmap_time,
                      "The roadmap's wall-clock net, s (planner.roadmap.max_time_s; default 0.5)")
           ->check(CLI::PositiveNumber);
       sub.add_option("--shard", args->shard,
                      "Plan only shard I of N: the seeds with seed mod N = I-1");
       sub.add_option("-j,--jobs", args->jobs, "Threads planning seeds at once (default 1)")
           ->check(CLI::PositiveNumber);
       auto files = std::make_shared<std::vector<std::string>>();
       auto merge_out = std::make_shared<std::string>("bench-results");
       CLI::App* merge =
           sub.add_subcommand("merge", "Combine bench --shard files into SUITE.csv and SUITE.md");
       merge->add_option("files", *files, "Shard files SUITE.shard-I-of-N.csv")->required();
       merge->add_option("-o,--out-dir", *merge_out, "Folder for SUITE.csv and SUITE.md");
       return [args, files, merge_out, merge]() {
         if (merge->parsed()) return runMerge(*files, *merge_out);
         if (args->suite.empty())
           throw InputError("bench: SUITE is required (or bench merge FILES...)");
         return runBench(*args);
       };
     }});

}  // namespace
}  // namespace tensegrone::cli
