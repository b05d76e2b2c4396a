// The shortening post-pass and the closed-form look-ahead against independent oracles: the exact
// reference search's optimum (no valid path can beat it), every roll re-checked by the collision
// model, and a brute-force look-ahead through the library's trigonometric apply().
#include "tensegrone/rolling/detail/shortcut.hpp"
#include "tensegrone/core/random.hpp"

#include <gtest/gtest.h>

#include <functional>
#include <limits>
#include <tuple>

#include "rolled_paths.hpp"
#include "rolling_test_worlds.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {
namespace {

using testing::cylinder;

/// The optimal face sequence with a detour (a roll onto another neighbour and back) before every
/// fourth roll: a valid but wasteful path into the goal region (detours that collide are left out).
RolledPath wastefulPath(const RollSpace& space, const SearchResult& optimum) {
  RolledPath p;
  p.states.push_back(optimum.states[0]);
  const auto roll = [&](int face) {
    PlanarState next;
    if (!space.step(p.states.back(), face, &next)) return false;
    p.states.push_back(next);
    p.primitives.push_back(
        toString(space.tensegrity().findRoll(p.states[p.states.size() - 2].face, face)->kind));
    return true;
  };
  for (std::size_t i = 1; i < optimum.states.size(); ++i) {
    const int from = p.states.back().face;
    if (i % 4 == 1)
      for (const Neighbour& nb : space.tensegrity().neighbours(from)) {
        if (nb.face == optimum.states[i].face) continue;
        if (roll(nb.face)) {
          if (!roll(from)) return {};
          break;
        }
      }
    if (!roll(optimum.states[i].face)) return {};
  }
  return p;
}

void expectValidPath(const RollSpace& space, const RolledPath& p, const RollGoal& goal) {
  testing::expectValidPath(space, p);
  EXPECT_TRUE(goal.reached(p.states.back()));
}

WorldSpec twoPillars() {
  WorldSpec spec;
  spec.bounds = {Vec3(0, 0, 0), Vec3(14, 8, 4)};
  spec.obstacles = {cylinder(5, 4.3, 0.6), cylinder(8, 3.2, 0.5)};
  return spec;
}

/// The setting of the pass tests: two pillars across a 14 x 8 m yard, the exact optimum from
/// (1.5, 4) into 0.5 m around (11, 4) (on a takeoff face, or any) and a wasteful path along it.
struct WastefulYard {
  const world::World w{twoPillars()};
  const Tensegrity t{0.8, 45.0};
  const TensegritySpec ts;
  const PrimitiveLibrary lib = PrimitiveLibrary::fromSpec(t, ts);
  const RollingCollision collision{w, t, kGround, ts.clearance};
  const RollSpace space{t, lib, collision};
  const RollBound bound{t, lib};
  RollGoal goal;
  PlanarState start;
  SearchResult optimum;
  int best = 0;
  RolledPath input;

  explicit WastefulYard(bool takeoff_goal) {
    goal.xy = Vec2(11, 4);
    goal.tolerance = 0.5;
    if (takeoff_goal)
      for (const FaceNodes& f : t.takeoffFaces(ts)) goal.faces.push_back(t.faceIndex(f));
    std::sort(goal.faces.begin(), goal.faces.end());
    start = planarState(t, t.restingPose(kGround, 0.0, {0, 9, 10}, Vec2(1.5, 4), 0.3));
    optimum = referenceSearch(space, bound, start, goal, {}, Termination());
    best = static_cast<int>(optimum.states.size()) - 1;
    input = wastefulPath(space, optimum);
  }
  std::tuple<const RollSpace&, const RollBound&, const RollGoal&, const PlanarState&, int,
             const RolledPath&>
  view() const {
    return {space, bound, goal, start, best, input};
  }
};

TEST(Shortcut, ShortensAWastefulPathNeverBelowTheOptimum) {
  const WastefulYard y(true);
  ASSERT_TRUE(y.optimum.ok);
  ASSERT_TRUE(y.goal.reached(y.input.states.back()));
  const auto& [space, bound, goal, start, best, input] = y.view();
  ASSERT_GT(input.rolls(), best + 5);  // there is something to gain

  ShortcutOptions s;
  const ShortcutResult r = shortcut(space, bound, input, goal, s, Termination());
  EXPECT_TRUE(r.improved);
  EXPECT_LT(r.path.rolls(), input.rolls());
  EXPECT_GE(r.path.rolls(), best);
  EXPECT_LE(r.path.rolls(), best + 3) << "input " << input.rolls();
  expectValidPath(space, r.path, goal);
  EXPECT_EQ(r.path.states[0].xy, start.xy);

  // Off: the input comes back unchanged.
  s.window = 0;
  const ShortcutResult off = shortcut(space, bound, input, goal, s, Termination());
  EXPECT_FALSE(off.improved);
  EXPECT_EQ(off.path.rolls(), input.rolls());
}

// The improvement pass on the same wasteful path: the worst stretch re-planned by the exact search,
// the rest by windows; fewer rolls, never below the optimum, valid, the same result twice.
TEST(Shortcut, ImprovementPassReplansTheWorstStretchNeverBelowTheOptimum) {
  const WastefulYard y(false);
  ASSERT_TRUE(y.optimum.ok);
  ASSERT_TRUE(y.goal.reached(y.input.states.back()));
  const auto& [space, bound, goal, start, best, input] = y.view();

  ImproveOptions o;
  const ShortcutResult r =
      improveWorstStretch(space, bound, input, goal, o, ShortcutOptions(), Termination());
  EXPECT_TRUE(r.improved);
  EXPECT_LT(r.path.rolls(), input.rolls());
  EXPECT_GE(r.path.rolls(), best);
  expectValidPath(space, r.path, goal);
  EXPECT_EQ(r.path.states[0].xy, start.xy);
  EXPECT_GT(r.expansions, 0);
  const ShortcutResult again =
      improveWorstStretch(space, bound, input, goal, o, ShortcutOptions(), Termination());
  EXPECT_EQ(again.path.primitives, r.path.primitives);
  EXPECT_EQ(again.expansions, r.expansions);

  o.stretch = 0;
  const ShortcutResult off =
      improveWorstStretch(space, bound, input, goal, o, ShortcutOptions(), Termination());
  EXPECT_FALSE(off.improved);
  EXPECT_EQ(off.path.rolls(), input.rolls());
  // A path with no stretch wasting min_excess rolls is left alone.
  o = ImproveOptions();
  o.min_excess = 1000;
  EXPECT_FALSE(
      improveWorstStretch(space, bound, input, goal, o, ShortcutOptions(), Termination()).improved);
}

// Keeping whichever is better: under every budget of the stretch's search and of the windows
// after it (from one expansion, where both fail, to the defaults), the kept path never has more
// rolls than the input, is the input itself when nothing better was found, and is otherwise valid
// and never below the exact optimum.
TEST(Shortcut, ImprovementPassKeepsTheBetterPathUnderEveryBudget) {
  const WastefulYard y(false);
  ASSERT_TRUE(y.optimum.ok);
  ASSERT_TRUE(y.goal.reached(y.input.states.back()));
  const auto& [space, bound, goal, start, best, input] = y.view();
  int kept = 0, improved = 0;
  for (const int stretch_budget : {1, 10, 100, 10000}) {
    for (const int window_budget : {1, 20, 6000}) {
      ImproveOptions o;
      o.min_excess = 1;
      o.search.max_expansions = stretch_budget;
      ShortcutOptions windows;
      windows.search.max_expansions = window_budget;
      const ShortcutResult r =
          improveWorstStretch(space, bound, input, goal, o, windows, Termination());
      EXPECT_LE(r.path.rolls(), input.rolls()) << stretch_budget << " / " << window_budget;
      if (!r.improved) {
        ++kept;
        EXPECT_EQ(r.path.primitives, input.primitives);
        ASSERT_EQ(r.path.states.size(), input.states.size());
        for (std::size_t i = 0; i < input.states.size(); ++i)
          EXPECT_EQ(r.path.states[i].xy, input.states[i].xy);
        continue;
      }
      ++improved;
      EXPECT_LT(r.path.rolls(), input.rolls());
      EXPECT_GE(r.path.rolls(), best);
      expectValidPath(space, r.path, goal);
    }
  }
  // Both outcomes occur, so both branches were checked.
  EXPECT_GT(kept, 0);
  EXPECT_GT(improved, 0);
}

TEST(Lookahead, ClosedFormMatchesTrigonometricBruteForce) {
  const Tensegrity t(0.8, 45.0);
  const PrimitiveLibrary lib = PrimitiveLibrary::fromSpec(t, TensegritySpec());
  const Vec2 target(1.3, -0.7);
  const auto score = [&](const PlanarState& x, int rolls) {
    return (x.xy - target).norm() + 0.01 * rolls + 0.001 * x.face;
  };
  // Brute force: every control sequence through apply(state, face), roll by roll.
  std::function<double(const PlanarState&, int, int, int)> brute =
      [&](const PlanarState& x, int prev, int rolls, int horizon) {
        double best = score(x, rolls);
        for (const Control& c : lib.controls(x.face)) {
          const int n = rolls + static_cast<int>(c.faces.size());
          if (n > horizon || c.faces[0] == prev) continue;
          PlanarState y = x;
          for (int f : c.faces) y = lib.apply(y, f);
          const int before = c.faces.size() > 1 ? c.faces[c.faces.size() - 2] : x.face;
          best = std::min(best, brute(y, before, n, horizon));
        }
        return best;
      };
  Rng rng(3);
  for (int trial = 0; trial < 40; ++trial) {
    const PlanarState s{Vec2(rng.uniform(-1, 1), rng.uniform(-1, 1)), rng.uniform(-kPi, kPi),
                        static_cast<int>(rng.uniformInt(Tensegrity::kFaces))};
    const int prev = t.neighbours(s.face)[rng.uniformInt(3)].face;
    const std::vector<double> got = lookaheadScores(lib, s, prev, 4, score);
    const auto& controls = lib.controls(s.face);
    ASSERT_EQ(got.size(), controls.size());
    for (std::size_t i = 0; i < controls.size(); ++i) {
      if (controls[i].faces[0] == prev) {
        EXPECT_EQ(got[i], std::numeric_limits<double>::infinity());
        continue;
      }
      PlanarState y = s;
      for (int f : controls[i].faces) y = lib.apply(y, f);
      const int n = static_cast<int>(controls[i].faces.size());
      const int before = n > 1 ? controls[i].faces[n - 2] : s.face;
      EXPECT_NEAR(got[i], brute(y, before, n, std::max(4, n)), 1e-9) << trial << " " << i;
    }
    std::vector<bool> excluded(controls.size(), false);
    const int b = bestControl(got, excluded);
    ASSERT_GE(b, 0);
    for (std::size_t i = 0; i < got.size(); ++i) EXPECT_LE(got[b], got[i]);
    excluded[b] = true;
    const int second = bestControl(got, excluded);
    EXPECT_NE(second, b);
  }
}

TEST(Shortcut, WaypointsAlongAPolyline) {
  const std::vector<Vec2> l{Vec2(0, 0), Vec2(3, 0), Vec2(3, 2)};
  const std::vector<Vec2> w = waypointsAlong(l, 1.0);
  const std::vector<Vec2> expected{Vec2(1, 0), Vec2(2, 0), Vec2(3, 0), Vec2(3, 1)};
  ASSERT_EQ(w.size(), expected.size());
  for (std::size_t i = 0; i < w.size(); ++i) EXPECT_LT((w[i] - expected[i]).norm(), 1e-12) << i;
  // A last waypoint within half a spacing of the end is dropped (the goal follows).
  EXPECT_EQ(waypointsAlong(l, 1.2).size(), 3u);  // 1.2, 2.4, 3.6; 4.8 is 0.2 from the end
  EXPECT_TRUE(waypointsAlong({Vec2(0, 0), Vec2(0.5, 0)}, 1.0).empty());
}

}  // namespace
}  // namespace tensegrone::rolling
