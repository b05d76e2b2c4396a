// Stage 2 (the takeoff-face search, Alg. 10) on its own: it ends on a required face within the
// tolerance, inside its information ellipse, never in fewer rolls than the exhaustive optimum or
// the face graph's distance (both computed here by brute force).
#include "tensegrone/rolling/detail/takeoff_search.hpp"

#include <gtest/gtest.h>

#include <deque>

#include "rolled_paths.hpp"
#include "rolling_test_worlds.hpp"

namespace tensegrone::rolling {
namespace {

using testing::cylinder;
using testing::Leg;

/// Fewest rolls from `face` onto one of `faces` in the face graph (breadth-first over neighbours).
int faceGraphDistance(const Tensegrity& t, int face, const std::vector<int>& faces) {
  std::vector<int> dist(t.faces().size(), -1);
  std::deque<int> q{face};
  dist[face] = 0;
  while (!q.empty()) {
    const int f = q.front();
    q.pop_front();
    if (std::find(faces.begin(), faces.end(), f) != faces.end()) return dist[f];
    for (const Neighbour& nb : t.neighbours(f))
      if (dist[nb.face] < 0) {
        dist[nb.face] = dist[f] + 1;
        q.push_back(nb.face);
      }
  }
  return -1;
}

WorldSpec postsNearTheGoal() {
  return testing::postsWorld(Vec3(8, 6, 3), {cylinder(5.6, 3.9, 0.3), cylinder(5.9, 2.0, 0.3)});
}

TEST(TakeoffSearch, EndsOnARequiredFaceInsideTheEllipseNoShorterThanExhaustive) {
  const Leg leg(postsNearTheGoal());
  const RollGoal goal = leg.onTakeoffFace(Vec2(5.0, 3.0), 0.4);
  for (const double yaw : {0.0, 1.0, 2.5}) {
    const PlanarState start = leg.resting(Vec2(4.0, 2.8), yaw);
    ASSERT_FALSE(goal.reached(start));
    TakeoffOptions o;
    Rng rng(7);
    const TakeoffResult r = takeoffSearch(leg.space, start, goal, o, rng, Termination());
    ASSERT_TRUE(r.ok) << yaw;
    EXPECT_EQ(r.stopped_by, StopReason::kNone);
    EXPECT_LE(r.iterations, o.iterations);
    EXPECT_EQ(r.path.states[0].xy, start.xy);
    testing::expectValidPath(leg.space, r.path, false);
    EXPECT_TRUE(goal.reached(r.path.states.back()));
    EXPECT_TRUE(
        std::binary_search(goal.faces.begin(), goal.faces.end(), r.path.states.back().face));
    const double major = (start.xy - goal.xy).norm() + 2.0 * (goal.tolerance + o.ellipse_slack);
    for (const PlanarState& s : r.path.states)
      EXPECT_LE((s.xy - start.xy).norm() + (s.xy - goal.xy).norm(), major + 1e-12);
    EXPECT_GE(r.path.rolls(), faceGraphDistance(leg.t, start.face, goal.faces));
    const int best = testing::exhaustive(leg.space, start, goal, 6);
    EXPECT_GE(r.path.rolls(), best < 0 ? 7 : best) << yaw;
    // Same seed, same search.
    Rng again(7);
    const TakeoffResult r2 = takeoffSearch(leg.space, start, goal, o, again, Termination());
    EXPECT_EQ(r2.iterations, r.iterations);
    EXPECT_EQ(r2.path.rolls(), r.path.rolls());
  }
}

TEST(TakeoffSearch, StartOnAGoalFaceIsTheWholePath) {
  const Leg leg(postsNearTheGoal());
  const PlanarState start = leg.resting(Vec2(2, 2), 0.0, {0, 9, 10});
  const RollGoal goal = leg.onTakeoffFace(Vec2(2.1, 2), 0.4);
  ASSERT_TRUE(goal.reached(start));
  Rng rng(1);
  const TakeoffResult r = takeoffSearch(leg.space, start, goal, TakeoffOptions(), rng, {});
  ASSERT_TRUE(r.ok);
  EXPECT_EQ(r.path.rolls(), 0);
  EXPECT_EQ(r.iterations, 0);
}

TEST(TakeoffSearch, NoWayOutOfARingAndTheClock) {
  const Leg ring(testing::ringWorld());
  const PlanarState start = ring.resting(Vec2(3, 3));
  const RollGoal goal = ring.onTakeoffFace(Vec2(3, 5.3), 0.4);  // beyond the ring's north wall
  ASSERT_EQ(testing::exhaustive(ring.space, start, goal, 5), -1);
  TakeoffOptions o;
  o.iterations = 400;
  Rng rng(3);
  const TakeoffResult r = takeoffSearch(ring.space, start, goal, o, rng, {});
  EXPECT_FALSE(r.ok);
  EXPECT_EQ(r.stopped_by, StopReason::kBudget);
  EXPECT_LE(r.iterations, 400);
  EXPECT_GE(r.nodes, 1);

  const Leg leg(postsNearTheGoal());
  const TakeoffResult late =
      takeoffSearch(leg.space, leg.resting(Vec2(4.0, 2.8)), leg.onTakeoffFace(Vec2(5.0, 3.0)),
                    TakeoffOptions(), rng, testing::expired());
  EXPECT_FALSE(late.ok);
  EXPECT_EQ(late.stopped_by, StopReason::kDeadline);
  EXPECT_EQ(late.iterations, 0);
}

}  // namespace
}  // namespace tensegrone::rolling
