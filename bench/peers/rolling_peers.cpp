// Peers of the rolling planner (docs/benchmarks.md "## Rolling peers"): on the same forest and city
// legs as bench_rolling (bench/peers/rolling_legs.hpp), side by side in one run:
//  - ours: RollingPlanner (stage 1 SST over primitives + stage 2 takeoff-face search);
//  - OMPL 1.5 control::SST driven by the same primitives as a discrete control set: state = (x, y,
//    heading) x contact face (+ a zero-weight roll counter), control = an index into the face's
//    primitive instances, the propagator applies the primitive with our exact model and marks the
//    state invalid when our collision/support model rejects a swept roll; goal = within the
//    tolerance AND on a takeoff face; cost = rolls. One run per leg for the whole time limit (of
//    thread CPU time), reported at its first solution and at the limit;
//  - a regular-hexagon lattice A*: the body as a regular icosahedron with the same face graph
//    rolling on a triangle lattice (centres on a honeycomb, fixed step), cells blocked by a
//    bounding-sphere clearance test; its roll sequence is executed in the exact model, which gives
//    its end-point error and success;
//  - a restricted-transition unfolded-icosahedron Dijkstra (icosahedron_dijkstra.hpp): the true
//    face triangles unfolded on the ground, Δ→Λ and Λ→Δ rolls only, states merged per face on
//    0.1 m cells, a conservative bounding-ball sweep; executed in the exact model like the lattice.
// Prints one markdown table: per world and leg, success %, median/p95 plan time (thread CPU and
// wall), rolls, rolls / ours, and the lattice's and the unfolding's end-point error. A self-check
// of the unfolding runs first (aborts with a message when it fails).
// Run: peer_rolling_peers [time_limit_s = 1] [seeds = 20] [lattice step / L, 0 = the mean roll
// travel] [nosst = skip the SST peer] [unfolded cell m = 0.1]. PEER_DEBUG=1 prints SST's tree
// size, the lattice's and the unfolding's error after their first rolls and the unfolded search's
// expansions to stderr. Figures: docs/benchmarks.md "## Rolling peers". One header per peer:
// ompl_sst_peer.hpp, hex_lattice_peer.hpp, unfolded_peer.hpp (with the self-checks); what they
// share (ours, the measurement, the execution in the exact model) is peer_runs.hpp.
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <string>
#include <vector>

#include "hex_lattice_peer.hpp"
#include "ompl_sst_peer.hpp"
#include "peer_runs.hpp"
#include "unfolded_peer.hpp"

namespace tensegrone::bench {
namespace {

struct Column {
  const char* name;
  std::vector<Run> runs;
};

void printRow(const char* world, int length, const Column& col, const std::vector<Run>& ours,
              bool executed) {
  std::vector<double> cpu, wall, rolls, ratio, error;
  int solved = 0, planned = 0, swept_valid = 0, only_peer = 0;
  for (std::size_t i = 0; i < col.runs.size(); ++i) {
    const Run& r = col.runs[i];
    cpu.push_back(r.cpu_ms);
    wall.push_back(r.wall_ms);
    solved += r.ok ? 1 : 0;
    only_peer += r.ok && !ours[i].ok ? 1 : 0;
    swept_valid += r.swept_valid ? 1 : 0;
    if (!r.planned) continue;
    ++planned;
    error.push_back(r.end_error);
    rolls.push_back(r.rolls);
    if (ours[i].ok) ratio.push_back(static_cast<double>(r.rolls) / ours[i].rolls);
  }
  const double n = static_cast<double>(col.runs.size());
  const auto pct = [n](int k) { return n > 0 ? 100.0 * k / n : 0.0; };
  std::printf("| %s %d m | %s | %zu | %.0f %% (%d) | %.1f / %.1f | %.1f / %.1f | %.0f | ", world,
              length, col.name, col.runs.size(), pct(solved), only_peer, percentile(cpu, 0.5),
              percentile(cpu, 0.95), percentile(wall, 0.5), percentile(wall, 0.95),
              percentile(rolls, 0.5));
  if (ratio.empty())
    std::printf("— |");
  else
    std::printf("%.2f (%.2f), %zu legs |", percentile(ratio, 0.5), percentile(ratio, 0.95),
                ratio.size());
  // Errors under 5 mm in scientific notation (the unfolding's are rounding only).
  const auto metres = [](double e) {
    std::printf(std::isfinite(e) && e < 0.005 ? "%.1e" : "%.2f", e);
  };
  if (executed) {
    std::printf(" ");
    metres(percentile(error, 0.5));
    std::printf(" / ");
    metres(percentile(error, 0.95));
    std::printf("; planned %.0f %%, swept rolls valid %.0f %% |\n", pct(planned), pct(swept_valid));
  } else
    std::printf(" — |\n");
}

struct Options {
  double time_limit_s = 1.0;
  int seeds = 20;
  double lattice_step_over_l = 0.0;  ///< 0 = the mean roll travel
  bool sst = true;                   ///< false: ours and the lattice only ("nosst")
  double unfolded_cell_m = 0.1;      ///< the unfolded Dijkstra's merging cell
};

double latticeStep(const Tensegrity& t, const Options& opt) {
  return opt.lattice_step_over_l > 0 ? opt.lattice_step_over_l * t.rodLength() : meanRollTravel(t);
}

void runRow(bool city, int length, const Options& opt) {
  const Tensegrity t(0.8, 45.0);
  const TensegritySpec spec;
  const PrimitiveLibrary library = PrimitiveLibrary::geometric(t, spec.roll_s);
  const double step = latticeStep(t, opt);
  std::vector<Run> ours;
  Column first{"OMPL SST, first solution", {}}, budget{"OMPL SST, at the limit", {}},
      lattice{"hex lattice A*", {}}, unfolded{"unfolded Dijkstra (Δ↔Λ only)", {}},
      unfolded_exact{"unfolded Dijkstra, exact roll test (diagnostic)", {}};
  for (int seed = 1; seed <= opt.seeds; ++seed) {
    const auto s = static_cast<std::uint64_t>(seed);
    const world::World w(rollingWorld(city, s));
    LegContext c{w, t, spec, library, {}, {}, opt.time_limit_s};
    if (!rollingLeg(w, t, length, s, &c.leg)) continue;
    c.goal.xy = c.leg.goal;
    c.goal.tolerance = kTolerance;
    c.goal.faces = t.takeoffFaceIndices(spec);
    ours.push_back(runOurs(c, s));
    if (opt.sst) {
      SstPeer sst(c);
      first.runs.emplace_back();
      budget.runs.emplace_back();
      sst.run(opt.time_limit_s, &first.runs.back(), &budget.runs.back());
    }
    lattice.runs.push_back(runLattice(c, step));
    unfolded.runs.push_back(runUnfolded(c, opt.unfolded_cell_m, false));
    unfolded_exact.runs.push_back(runUnfolded(c, opt.unfolded_cell_m, true));
  }
  const char* name = city ? "city" : "forest";
  printRow(name, length, Column{"ours (RollingPlanner)", ours}, ours, false);
  if (opt.sst) {
    printRow(name, length, first, ours, false);
    printRow(name, length, budget, ours, false);
  }
  printRow(name, length, lattice, ours, true);
  printRow(name, length, unfolded, ours, true);
  printRow(name, length, unfolded_exact, ours, true);
  std::fflush(stdout);
}

}  // namespace
}  // namespace tensegrone::bench

int main(int argc, char** argv) {
  tensegrone::bench::Options opt;
  if (argc > 1) opt.time_limit_s = std::atof(argv[1]);
  if (argc > 2) opt.seeds = std::atoi(argv[2]);
  if (argc > 3) opt.lattice_step_over_l = std::atof(argv[3]);
  if (argc > 4) opt.sst = std::string(argv[4]) != "nosst";
  if (argc > 5) opt.unfolded_cell_m = std::atof(argv[5]);
  ompl::msg::setLogLevel(ompl::msg::LOG_NONE);
  ompl::RNG::setSeed(1);
  const tensegrone::Tensegrity t(0.8, 45.0);
  {
    const tensegrone::TensegritySpec spec;
    const auto lib = tensegrone::PrimitiveLibrary::geometric(t, spec.roll_s);
    tensegrone::bench::checkUnfolding(t, lib);
    tensegrone::bench::checkEmptyPlane(t, spec, lib);
    for (const double apex : {31.89, 45.0, 48.19})  // the prototype, simulation, equilibrium
      tensegrone::bench::checkDiscrete(tensegrone::Tensegrity(0.8, apex), opt.unfolded_cell_m);
  }
  const double step = tensegrone::bench::latticeStep(t, opt);
  std::printf(
      "Rolling peers: time limit %.3f s, seeds 1-%d, tolerance %.1f m, rod 0.8 m, apex 45°, "
      "lattice step %.4f m (%.4f L), unfolded cell %.3f m. success = the plan holds in the exact "
      "model; times: thread CPU and wall ms over all legs; (k) = legs solved that ours did not "
      "solve; rolls (median) and rolls / ours (median (p95)) over the legs both planned (lattice "
      "and unfolding: their own plans); end-point error m (planned vs. executed in the exact "
      "model), median / p95 over their plans\n",
      opt.time_limit_s, opt.seeds, tensegrone::bench::kTolerance, step, step / t.rodLength(),
      opt.unfolded_cell_m);
  std::printf(
      "| world, leg | planner | legs | success | CPU ms median / p95 | wall ms median / p95 | "
      "rolls median | rolls / ours | end error m; planned; swept rolls valid |\n"
      "|---|---|---|---|---|---|---|---|---|\n");
  for (const bool city : {false, true})
    for (const int length : {5, 20, 40}) tensegrone::bench::runRow(city, length, opt);
  return 0;
}
