// The geometry against docs/tensegrity.md's lists and tables (an oracle computed apart).
#include "tensegrone/tensegrity/geometry.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <functional>
#include <set>

#include "tensegrone/core/error.hpp"

namespace tensegrone {
namespace {

constexpr double kL = 0.8;

struct TableRow {
  double apex, base, tip_dl, tip_ll, travel_dl, travel_ll, height_d, height_l;
};
// tensegrity.md "The shape parameter"; lengths in units of L, angles in degrees.
const TableRow kTable[] = {
    {60.0, 0.618, 41.81, 41.81, 0.3568, 0.3568, 0.4671, 0.4671},
    {48.19, 0.500, 39.23, 53.13, 0.3137, 0.4472, 0.4330, 0.4472},
    {45.0, 0.469, 38.68, 55.94, 0.3038, 0.4690, 0.4241, 0.4416},
    {31.89, 0.342, 36.90, 66.69, 0.2686, 0.5497, 0.3874, 0.4177},
};

TEST(Geometry, HullFacesMatchTheDocumentsLists) {
  const std::set<FaceNodes> closed{{0, 4, 8}, {0, 9, 10}, {1, 2, 4}, {1, 3, 10},
                                   {2, 5, 6}, {3, 6, 11}, {5, 7, 8}, {7, 9, 11}};
  const std::set<FaceNodes> open{{0, 4, 10}, {0, 7, 8},  {0, 7, 9},  {1, 2, 6},
                                 {1, 3, 6},  {1, 4, 10}, {2, 4, 8},  {2, 5, 8},
                                 {3, 9, 10}, {3, 9, 11}, {5, 6, 11}, {5, 7, 11}};
  for (const TableRow& row : kTable) {
    const Tensegrity t(kL, row.apex);
    ASSERT_EQ(t.faces().size(), 20u);
    std::set<FaceNodes> got_closed, got_open;
    for (int f = 0; f < 20; ++f) (t.isClosed(f) ? got_closed : got_open).insert(t.faces()[f]);
    EXPECT_EQ(got_closed, closed) << row.apex;
    EXPECT_EQ(got_open, open) << row.apex;
  }
}

TEST(Geometry, EdgesAreCablesAndVirtualEdges) {
  const Tensegrity t(kL, 45.0);
  std::set<Edge> hull_edges;
  for (const auto& f : t.faces())
    for (int k = 0; k < 3; ++k)
      hull_edges.insert({std::min(f[k], f[(k + 1) % 3]), std::max(f[k], f[(k + 1) % 3])});
  EXPECT_EQ(hull_edges.size(), 30u);
  std::set<Edge> expected(Tensegrity::cables().begin(), Tensegrity::cables().end());
  expected.insert(Tensegrity::virtualEdges().begin(), Tensegrity::virtualEdges().end());
  EXPECT_EQ(hull_edges, expected);
  const auto& n = t.nodesBody();
  for (const Edge& e : Tensegrity::cables())
    EXPECT_NEAR((n[e[0]] - n[e[1]]).norm(), t.cableLength(), 1e-12);
  for (const Edge& e : Tensegrity::virtualEdges())
    EXPECT_NEAR((n[e[0]] - n[e[1]]).norm(), 2.0 * t.rodOffset(), 1e-12);
  for (const Edge& e : Tensegrity::rods()) EXPECT_NEAR((n[e[0]] - n[e[1]]).norm(), kL, 1e-12);
  // sin(apex/2) = s / c
  EXPECT_NEAR(std::sin(deg2rad(45.0) / 2.0), t.rodOffset() / t.cableLength(), 1e-12);
}

TEST(Geometry, AdjacencyAndRollKinds) {
  const Tensegrity t(kL, 45.0);
  EXPECT_EQ(t.rolls().size(), 60u);
  int dl = 0, ld = 0, ll = 0;
  for (const Roll& r : t.rolls()) {
    dl += r.kind == RollKind::kClosedToOpen;
    ld += r.kind == RollKind::kOpenToClosed;
    ll += r.kind == RollKind::kOpenToOpen;
    EXPECT_FALSE(t.isClosed(r.from) && t.isClosed(r.to));
    const Roll* back = t.findRoll(r.to, r.from);
    ASSERT_NE(back, nullptr);
    EXPECT_EQ(back->edge, r.edge);
  }
  EXPECT_EQ(dl, 24);
  EXPECT_EQ(ld, 24);
  EXPECT_EQ(ll, 12);
  for (int f = 0; f < 20; ++f)
    for (int k = 0; k < 3; ++k) {
      const Neighbour& nb = t.neighbours(f)[k];
      const auto& g = t.faces()[nb.face];
      // the shared edge is the one opposite node k, and the neighbour holds it
      EXPECT_EQ(std::count(nb.edge.begin(), nb.edge.end(), t.faces()[f][k]), 0);
      EXPECT_EQ(
          std::count(g.begin(), g.end(), nb.edge[0]) + std::count(g.begin(), g.end(), nb.edge[1]),
          2);
      EXPECT_EQ(Tensegrity::isCable(nb.edge[0], nb.edge[1]), t.isClosed(f) || t.isClosed(nb.face));
    }
  EXPECT_EQ(t.faceIndex({10, 0, 9}), t.faceIndex({0, 9, 10}));
  EXPECT_GE(t.faceIndex({0, 9, 10}), 0);
  EXPECT_EQ(t.faceIndex({0, 1, 2}), -1);
  EXPECT_EQ(t.faceIndex({0, 0, 12}), -1);
}

TEST(Geometry, ReproducesTheShapeTable) {
  for (const TableRow& row : kTable) {
    const Tensegrity t(kL, row.apex);
    SCOPED_TRACE(row.apex);
    EXPECT_NEAR(2.0 * t.rodOffset() / kL, row.base, 0.0006);
    for (const Roll& r : t.rolls()) {
      const bool ll = r.kind == RollKind::kOpenToOpen;
      EXPECT_NEAR(rad2deg(r.tip_angle), ll ? row.tip_ll : row.tip_dl, 0.006);
      EXPECT_NEAR(r.travel / kL, ll ? row.travel_ll : row.travel_dl, 0.00006);
    }
    for (int f = 0; f < 20; ++f)
      EXPECT_NEAR(t.centreHeight(f) / kL, t.isClosed(f) ? row.height_d : row.height_l, 0.00006);
    for (const Vec3& n : t.nodesBody()) EXPECT_NEAR(n.norm(), t.boundingRadius(), 1e-12);
  }
  EXPECT_NEAR(Tensegrity(kL, 48.19).boundingRadius() / kL, 0.559, 0.0006);
}

TEST(Geometry, StabilityMarginsAtEquilibrium) {
  const Tensegrity t(kL, 48.19);
  for (int f = 0; f < 20; ++f) {
    const auto m = t.stabilityMargins(f);
    for (int k = 0; k < 3; ++k) {
      const int a = t.faces()[f][(k + 1) % 3], b = t.faces()[f][(k + 2) % 3];
      const double want = t.isClosed(f) ? 0.177 : (Tensegrity::isCable(a, b) ? 0.137 : 0.224);
      EXPECT_NEAR(m[k] / kL, want, 0.0006) << f << " " << k;
    }
  }
}

TEST(Geometry, RestingPoseFollowsTheScenarioConvention) {
  const Tensegrity t(kL, 45.0);
  for (int f = 0; f < 20; ++f) {
    const double yaw = 0.3 * f - 2.0;
    const Pose p = t.restingPose(kGround, 1.5, t.faces()[f], Vec2(3.0, -2.0), yaw);
    const auto w = t.worldNodes(p);
    for (int k = 0; k < 3; ++k) EXPECT_NEAR(w[p.face[k]].z(), 1.5, 1e-12);
    for (int i = 0; i < 12; ++i) EXPECT_GE(w[i].z(), 1.5 - 1e-12);
    // centre projection = circumcentre of the contact triangle
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR((w[p.face[k]].head<2>() - Vec2(3.0, -2.0)).norm(),
                  (w[p.face[0]].head<2>() - Vec2(3.0, -2.0)).norm(), 1e-12);
    EXPECT_NEAR(wrapAngle(t.yawOf(p) - yaw), 0.0, 1e-12);
    const Vec3 d = w[p.face[0]] - p.center;
    EXPECT_NEAR(wrapAngle(std::atan2(d.y(), d.x()) - yaw), 0.0, 1e-12);
    EXPECT_GE(p.rotation.w(), 0.0);
    EXPECT_NEAR(p.center.z(), 1.5 + t.centreHeight(f), 1e-12);
  }
  EXPECT_THROW(t.restingPose(kGround, 0, {0, 1, 2}, Vec2::Zero(), 0), InternalError);
}

TEST(Geometry, TakeoffFaces) {
  const Tensegrity t(kL, 45.0);
  TensegritySpec spec;
  const auto faces = t.takeoffFaces(spec);
  ASSERT_EQ(faces.size(), 2u);
  EXPECT_EQ(faces[0], (FaceNodes{0, 9, 10}));
  EXPECT_EQ(faces[1], (FaceNodes{7, 9, 11}));
  spec.takeoff_faces = {{10, 4, 0}};
  EXPECT_EQ(t.takeoffFaces(spec), (std::vector<FaceNodes>{{0, 4, 10}}));
  spec.takeoff_faces = {{0, 1, 2}};
  EXPECT_THROW(t.takeoffFaces(spec), InputError);
  // Thrust along the body's -n of (0,9,10) with a small tilt singles out that face; a wide cone
  // more.
  const int f = t.faceIndex({0, 9, 10});
  spec.thrust_axis = -t.outwardNormal(f);
  spec.max_takeoff_tilt_deg = 1.0;
  EXPECT_EQ(t.takeoffFaces(spec), (std::vector<FaceNodes>{{0, 9, 10}}));
  spec.max_takeoff_tilt_deg = 180.0;
  EXPECT_EQ(t.takeoffFaceIndices(spec).size(), 20u);
  // An axis through a virtual edge's midpoint: the two open faces sharing it (the related design).
  const Vec3 mid = 0.5 * (t.nodesBody()[4] + t.nodesBody()[10]);
  spec.thrust_axis = -mid;
  spec.max_takeoff_tilt_deg = 30.0;
  EXPECT_EQ(t.takeoffFaces(spec), (std::vector<FaceNodes>{{0, 4, 10}, {1, 4, 10}}));
}

TEST(Geometry, RejectsBadShapes) {
  EXPECT_THROW(Tensegrity(0.0, 45.0), InputError);
  EXPECT_THROW(Tensegrity(0.8, 75.0), InputError);
  EXPECT_THROW(Tensegrity(0.8, 0.0), InputError);
}

/// Ground direction of a roll: the centre's displacement.
Vec2 rollDirection(const Tensegrity& t, const Pose& p, int to) {
  return t.roll(p, to).center.head<2>() - p.center.head<2>();
}
double signedAngle(const Vec2& a, const Vec2& b) {
  return std::atan2(a.x() * b.y() - a.y() * b.x(), a.dot(b));
}

// The body has mirror symmetries (the planes x = 0, y = 0, z = 0 map nodes onto nodes), so each
// arrival has a mirror twin: the document's signs hold up to that mirror. What does not depend on
// it: after a closed-to-open roll, the exit to a closed face turns 48.19 deg one way and the exit
// to an open face 65.91 deg the other way.
TEST(Geometry, HeadingChangesAtEquilibrium) {
  const Tensegrity t(kL, 48.19);
  for (const Roll& in : t.rolls()) {
    const Pose p0 = t.restingPose(kGround, 0.0, t.faces()[in.from], Vec2::Zero(), 0.7);
    const Pose p1 = t.roll(p0, in.to);
    const Vec2 d_in = p1.center.head<2>() - p0.center.head<2>();
    std::vector<std::pair<double, bool>> exits;  // (heading change deg, to a closed face)
    for (const Neighbour& nb : t.neighbours(in.to)) {
      if (nb.face == in.from) continue;
      exits.push_back(
          {rad2deg(signedAngle(d_in, rollDirection(t, p1, nb.face))), t.isClosed(nb.face)});
    }
    std::sort(exits.begin(), exits.end());
    ASSERT_EQ(exits.size(), 2u);
    if (t.isClosed(in.to)) {
      EXPECT_NEAR(exits[0].first, -60.0, 0.01);
      EXPECT_NEAR(exits[1].first, 60.0, 0.01);
    } else if (in.kind == RollKind::kClosedToOpen) {
      const auto& to_closed = exits[0].second ? exits[0] : exits[1];
      const auto& to_open = exits[0].second ? exits[1] : exits[0];
      EXPECT_TRUE(to_closed.second);
      EXPECT_FALSE(to_open.second);
      EXPECT_NEAR(std::abs(to_closed.first), 48.19, 0.01);
      EXPECT_NEAR(std::abs(to_open.first), 65.91, 0.01);
      EXPECT_LT(to_closed.first * to_open.first, 0.0);
    } else {
      EXPECT_NEAR(exits[0].first, -65.91, 0.01);
      EXPECT_NEAR(exits[1].first, 65.91, 0.01);
      EXPECT_TRUE(exits[0].second && exits[1].second);
    }
  }
}

/// Exhaustive: the largest straight-line distance of any N-roll sequence from any face, over N.
double bestPerRoll(const Tensegrity& t, int n) {
  double best = 0.0;
  std::function<void(const Pose&, const Vec2&, int)> dfs = [&](const Pose& p, const Vec2& o,
                                                               int left) {
    if (left == 0) {
      best = std::max(best, (p.center.head<2>() - o).norm());
      return;
    }
    for (const Neighbour& nb : t.neighbours(t.faceIndex(p.face)))
      dfs(t.roll(p, nb.face), o, left - 1);
  };
  for (int f = 0; f < 20; ++f) {
    const Pose p = t.restingPose(kGround, 0.0, t.faces()[f], Vec2::Zero(), 0.0);
    dfs(p, p.center.head<2>(), n);
  }
  return best / n;
}

TEST(Geometry, NRollBoundTable) {
  struct Row {
    double apex;
    double per_roll[4];  // N = 1, 2, 4, 8
  };
  const Row rows[] = {{48.19, {0.447, 0.321, 0.304, 0.300}},
                      {45.0, {0.469, 0.325, 0.302, 0.297}},
                      {31.89, {0.550, 0.337, 0.297, 0.289}}};
  const int ns[] = {1, 2, 4, 8};
  for (const Row& row : rows) {
    const Tensegrity t(kL, row.apex);
    for (int i = 0; i < 4; ++i)
      EXPECT_NEAR(bestPerRoll(t, ns[i]) / kL, row.per_roll[i], 0.0006)
          << row.apex << " N=" << ns[i];
  }
}

}  // namespace
}  // namespace tensegrone
