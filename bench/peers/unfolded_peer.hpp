#pragma once
// Rolling peer: the restricted-transition unfolded-icosahedron Dijkstra (icosahedron_dijkstra.hpp)
// executed in the exact model, and the self-checks of the unfolding rolling_peers.cpp runs first
// (each aborts with a message when it fails).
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

#include "icosahedron_dijkstra.hpp"
#include "peer_runs.hpp"

namespace tensegrone::bench {

constexpr long kUnfoldedMaxStates = 4000000;

/// Plans over the unfolded footprints, then executes its face sequence in the exact model. With
/// `exact_test` (a diagnostic) the search tests each roll with the exact swept model
/// (RollingCollision::rollValid) instead of the conservative ball sweep.
inline Run runUnfolded(const LegContext& c, double cell_m, bool exact_test) {
  Run run;
  const Stopwatch watch;
  const UnfoldedClearance ball(c.world, c.t, c.spec.clearance);
  const rolling::RollingCollision exact(c.world, c.t, kGround, c.spec.clearance);
  const double z = c.world.groundHeight();
  const auto roll_free = [&](const Footprint& from, int k, const Footprint& to) {
    if (!exact_test) return ball.rollFree(from, k, to);
    return exact.rollValid(poseOf(c.t, planarOf(from), kGround, z), to.face);
  };
  const UnfoldedPlan plan =
      unfoldedDijkstra(c.t, roll_free, c.world.bounds(), footprintOf(c.t, c.leg.start), c.goal,
                       cell_m, kUnfoldedMaxStates, Termination::afterSeconds(c.time_limit_s));
  watch.stop(&run);
  if (std::getenv("PEER_DEBUG") != nullptr)
    std::fprintf(stderr, "unfolded%s: %ld expansions, %s\n", exact_test ? " (exact test)" : "",
                 plan.expansions, plan.ok ? "planned" : (plan.exhausted ? "exhausted" : "stopped"));
  if (plan.ok) execute(c, "unfolded", plan.faces, plan.centres, &run);
  return run;
}

inline void require(bool ok, const char* what) {
  if (ok) return;
  std::fprintf(stderr, "peer_rolling_peers self-check failed: %s\n", what);
  std::abort();
}

/// The roll at step i of a test sequence: the first allowed slot from i mod 3 on, never straight
/// back onto the previous face.
inline int testSlot(const Tensegrity& t, int face, int prev_face, int i) {
  for (int j = 0; j < 3; ++j) {
    const int k = (i + j) % 3;
    const int to = t.neighbours(face)[k].face;
    if (to != prev_face && transitionAllowed(t, face, to)) return k;
  }
  return -1;
}

/// On an empty plane, without merging: 200 allowed rolls from a closed and from an open face; the
/// unfolded footprints equal the exact kinematics' (Tensegrity::roll) contact nodes, and their
/// planar states the library's outcomes (RollSpace::step, what the execution uses), to 1e-9.
inline void checkUnfolding(const Tensegrity& t, const PrimitiveLibrary& lib) {
  for (const FaceNodes start : {FaceNodes{0, 9, 10}, FaceNodes{0, 4, 10}}) {
    Pose exact = t.restingPose(kGround, 0.0, start, Vec2(3.0, -2.0), 0.7);
    Footprint f = footprintOf(t, exact);
    PlanarState outcome = planarState(t, exact);
    int prev = -1;
    for (int i = 0; i < 200; ++i) {
      const int k = testSlot(t, f.face, prev, i);
      require(k >= 0, "an allowed roll from every face");
      prev = f.face;
      const Footprint next = unfold(t, f, k);
      exact = t.roll(exact, next.face);
      outcome = lib.apply(outcome, next.face);
      f = next;
      const Footprint truth = footprintOf(t, exact);
      for (int m = 0; m < 3; ++m)
        require((truth.v[m] - f.v[m]).norm() < 1e-9, "unfolded node = exact kinematics' node");
      const PlanarState p = planarOf(f);
      require((p.xy - outcome.xy).norm() < 1e-9 && std::abs(wrapAngle(p.yaw - outcome.yaw)) < 1e-9,
              "unfolded centre and yaw = the library's outcome");
    }
  }
  int allowed = 0;
  for (const Roll& r : t.rolls()) allowed += transitionAllowed(t, r.from, r.to) ? 1 : 0;
  require(allowed == 48, "the restricted set drops exactly the 12 Λ→Λ rolls");
}

/// On an empty plane, every footprint of up to 30 allowed rolls from a closed face (run at three
/// apex angles, rod 0.8 m): the restricted unfolding is discrete, 60 orientations (face, yaw) in
/// all, and two different footprints on one face lie farther apart than a merging cell's diagonal,
/// so merging never joins two of them.
inline void checkDiscrete(const Tensegrity& t, double cell_m) {
  std::map<std::tuple<long, long, int, long>, Footprint> seen;
  std::vector<Footprint> layer{
      footprintOf(t, t.restingPose(kGround, 0.0, {0, 9, 10}, Vec2::Zero(), 0.0))};
  const auto key = [](const Footprint& f) {
    const PlanarState p = planarOf(f);
    return std::make_tuple(std::lround(p.xy.x() * 1e6), std::lround(p.xy.y() * 1e6), f.face,
                           std::lround(wrapAngle(p.yaw) * 1e6));
  };
  for (int depth = 0; depth < 30; ++depth) {
    std::vector<Footprint> next;
    for (const Footprint& f : layer)
      for (int k = 0; k < 3; ++k)
        if (transitionAllowed(t, f.face, t.neighbours(f.face)[k].face)) {
          const Footprint n = unfold(t, f, k);
          if (seen.emplace(key(n), n).second) next.push_back(n);
        }
    layer.swap(next);
  }
  std::map<std::pair<int, long>, int> orientations;
  std::vector<std::vector<Vec2>> by_face(Tensegrity::kFaces);
  for (const auto& [k, f] : seen) {
    orientations[{f.face, std::lround(wrapAngle(planarOf(f).yaw) * 1e4)}] = 1;
    by_face[f.face].push_back(circumcentre(f));
  }
  require(orientations.size() == 60, "the restricted unfolding has 60 orientations");
  for (const std::vector<Vec2>& centres : by_face)
    for (std::size_t i = 0; i < centres.size(); ++i)
      for (std::size_t j = i + 1; j < centres.size(); ++j) {
        const double d = (centres[i] - centres[j]).norm();
        require(d < 1e-6 || d > std::sqrt(2.0) * cell_m, "merging never joins two footprints");
      }
}

/// On an empty 40 x 40 m plane: a 6 m leg is planned, and its plan executed in the exact model
/// holds (every swept roll valid, the goal reached) and ends where the unfolding says, to 1e-9 m.
inline void checkEmptyPlane(const Tensegrity& t, const TensegritySpec& spec,
                            const PrimitiveLibrary& lib) {
  WorldSpec ws;
  ws.bounds = {Vec3(0, 0, 0), Vec3(40, 40, 5)};
  const world::World w(ws);
  LegContext c{w, t, spec, lib, {}, {}, 1.0};
  c.leg.start = t.restingPose(kGround, 0.0, {0, 9, 10}, Vec2(10, 10), 0.3);
  c.leg.goal = Vec2(15, 13.3);
  c.goal = {c.leg.goal, kTolerance, t.takeoffFaceIndices(spec)};
  const Run run = runUnfolded(c, 0.1, false);
  require(run.planned && run.ok && run.swept_valid, "the empty-plane leg is planned and holds");
  require(run.end_error < 1e-9, "the executed end = the unfolding's end");
}

}  // namespace tensegrone::bench
