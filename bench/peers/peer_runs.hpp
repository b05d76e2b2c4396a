#pragma once
// What every rolling peer of rolling_peers.cpp shares: one leg's context, one run's measurement
// (thread CPU and wall time), ours (RollingPlanner) as the yardstick, and the execution of a
// peer's face sequence in the exact model.
#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <ctime>
#include <functional>
#include <limits>
#include <map>
#include <queue>
#include <string>
#include <tuple>
#include <vector>

#include "rolling_legs.hpp"
#include "tensegrone/rolling/roll_space.hpp"
#include "tensegrone/rolling/rolling_planner.hpp"

namespace tensegrone::bench {

inline constexpr double kTolerance = 0.5;

/// One planner on one leg.
struct Run {
  bool planned = false;  ///< the planner returned a plan (lattice, unfolding: their own plan)
  bool ok = false;       ///< ... and it holds in the exact model: valid rolls, goal, takeoff face
  bool swept_valid = false;  ///< lattice, unfolding: every executed roll valid in the exact model
  double cpu_ms = 0.0;
  double wall_ms = 0.0;
  int rolls = 0;
  double end_error = 0.0;  ///< lattice, unfolding: their end point vs. the exact model's, m
};

/// Thread CPU time and wall time since construction (the machine is shared: CPU is the fair one).
class Stopwatch {
 public:
  Stopwatch() : cpu0_(threadCpuMs()), wall0_(std::chrono::steady_clock::now()) {}
  double cpuMs() const { return threadCpuMs() - cpu0_; }
  void stop(Run* run) const {
    run->cpu_ms = cpuMs();
    run->wall_ms =
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - wall0_)
            .count();
  }

 private:
  static double threadCpuMs() {
    timespec ts{};
    clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
    return static_cast<double>(ts.tv_sec) * 1e3 + static_cast<double>(ts.tv_nsec) * 1e-6;
  }
  double cpu0_;
  std::chrono::steady_clock::time_point wall0_;
};

inline double percentile(std::vector<double> v, double p) {
  if (v.empty()) return std::numeric_limits<double>::quiet_NaN();
  std::sort(v.begin(), v.end());
  return v[std::min(v.size() - 1,
                    static_cast<std::size_t>(p * static_cast<double>(v.size() - 1) + 0.5))];
}

/// What every planner of one leg shares: the world, the body, the exact model, the goal.
struct LegContext {
  const world::World& world;
  const Tensegrity& t;
  const TensegritySpec& spec;
  const PrimitiveLibrary& library;
  RollingLeg leg;
  rolling::RollGoal goal;
  double time_limit_s = 1.0;
};

inline Run runOurs(const LegContext& c, std::uint64_t seed) {
  rolling::RollRequest req;
  req.start = c.leg.start;
  req.goal = c.leg.goal;
  req.tolerance = kTolerance;
  req.final_faces = c.t.takeoffFaces(c.spec);
  const rolling::RollingPlanner planner(c.world, c.t, c.spec, RollingSettings(), c.library);
  Rng rng(seed);
  Run run;
  const Stopwatch watch;
  const rolling::RollResult r = planner.plan(req, rng, Termination::afterSeconds(c.time_limit_s));
  watch.stop(&run);
  run.planned = run.ok = r.ok();
  run.rolls = r.rolls;
  return run;
}

/// Rolls onto a plan's faces from the start in the exact model (RollSpace::step, as RollingPlanner
/// does): success = every swept roll valid and the end within the tolerance on a takeoff face;
/// end_error = the planner's last centre vs. the exact end (kinematics only, also for sequences the
/// exact model rejects). PEER_DEBUG=1 prints the error after the first rolls and the last.
inline void execute(const LegContext& c, const char* name, const std::vector<int>& faces,
                    const std::vector<Vec2>& centres, Run* run) {
  const rolling::RollingCollision collision(c.world, c.t, kGround, c.spec.clearance);
  const rolling::RollSpace space(c.t, c.library, collision);
  PlanarState s = planarState(c.t, c.leg.start);
  run->swept_valid = true;
  for (std::size_t i = 0; i < faces.size(); ++i) {
    run->swept_valid = space.step(s, faces[i], &s) && run->swept_valid;
    if (std::getenv("PEER_DEBUG") != nullptr && (i < 3 || i + 1 == faces.size()))
      std::fprintf(stderr, "%s: after roll %zu, error %.3g m\n", name, i + 1,
                   (centres[i] - s.xy).norm());
  }
  run->planned = true;
  run->ok = run->swept_valid && c.goal.reached(s);
  run->rolls = static_cast<int>(faces.size());
  run->end_error = centres.empty() ? 0.0 : (centres.back() - s.xy).norm();
}

}  // namespace tensegrone::bench
