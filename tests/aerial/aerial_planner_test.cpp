#include "tensegrone/aerial/aerial_planner.hpp"

#include <gtest/gtest.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <cstdio>
#include <memory>

#include "tensegrone/core/bspline.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::aerial {
namespace {

constexpr double kRestHeight =
    0.4241 * 0.8;  // centre height on a closed face (tensegrity.md, L = 0.8)
const AerialRobot kRobot{AerialLimits{2.0, 2.0, 0.2, 180.0}, 0.559 * 0.8};

Obstacle cylinder(double x, double y, double r, double h) {
  Obstacle o;
  o.type = ShapeType::kCylinder;
  o.center = Vec3(x, y, 0);
  o.radius = r;
  o.z_min = 0;
  o.z_max = h;
  return o;
}

Obstacle box(double x, double y, double sx, double sy, double h, double yaw) {
  Obstacle o;
  o.type = ShapeType::kBox;
  o.center = Vec3(x, y, h / 2);
  o.size = Vec3(sx, sy, h);
  o.yaw_deg = yaw;
  o.top_rollable = true;
  return o;
}

/// A random forest (cylinders) or city (boxes with rollable tops) in 24 x 24 x 8 m.
WorldSpec randomWorld(Rng& rng, bool city) {
  WorldSpec w;
  w.bounds = Aabb{Vec3(0, 0, 0), Vec3(24, 24, 8)};
  const int n = city ? 12 : 25;
  for (int i = 0; i < n; ++i) {
    const double x = rng.uniform(2, 22), y = rng.uniform(2, 22);
    if (city)
      w.obstacles.push_back(box(x, y, rng.uniform(1.5, 5), rng.uniform(1.5, 5), rng.uniform(0.5, 6),
                                rng.uniform(0, 90)));
    else
      w.obstacles.push_back(cylinder(x, y, rng.uniform(0.3, 1.0), rng.uniform(2, 5)));
  }
  return w;
}

/// True when the vertical column above a resting centre is clear of everything but its support.
bool columnClear(const world::World& w, const Vec3& rest, SurfaceId support) {
  const double R = kRobot.bounding_radius + kRobot.limits.clearance;
  for (double dz = 0; dz <= 1.5; dz += 0.1)
    if (w.signedDistance(rest + Vec3(0, 0, dz), support) < R + 0.3) return false;
  return true;
}

/// A resting centre on the ground or on a wide enough top, with its support height.
bool randomRest(Rng& rng, const world::World& w, Vec3& rest, double& support_z) {
  for (int tries = 0; tries < 200; ++tries) {
    const int k = static_cast<int>(rng.uniformInt(w.shapes().size() + 3)) - 3;
    if (k >= 0) {
      const Obstacle& o = w.shapes()[k];
      if (o.type != ShapeType::kBox || std::min(o.size.x(), o.size.y()) < 2.5) continue;
      support_z = o.center.z() + o.size.z() / 2;
      rest = Vec3(o.center.x(), o.center.y(), support_z + kRestHeight);
      const SurfaceId s = w.surfaceAt(Vec3(rest.x(), rest.y(), support_z));
      if (s != kAir && columnClear(w, rest, s)) return true;
    } else {
      support_z = 0;
      rest = Vec3(rng.uniform(1.5, 22.5), rng.uniform(1.5, 22.5), kRestHeight);
      if (columnClear(w, rest, kGround)) return true;
    }
  }
  return false;
}

struct Leg {
  AerialRequest request;
  bool valid = false;
};

Leg randomLeg(Rng& rng, const world::World& w) {
  Leg leg;
  AerialRequest& r = leg.request;
  if (!randomRest(rng, w, r.start, r.start_support_z)) return leg;
  r.hover_goal = rng.uniform01() < 0.25;
  for (int tries = 0; tries < 100; ++tries) {
    if (r.hover_goal) {
      r.end = Vec3(rng.uniform(2, 22), rng.uniform(2, 22), rng.uniform(1.5, 6.5));
      if (w.signedDistance(r.end) < 1.0) continue;
    } else if (!randomRest(rng, w, r.end, r.end_support_z)) {
      return leg;
    }
    if ((r.end - r.start).head<2>().norm() < 8.0) continue;
    if (rng.uniform01() < 0.5)
      r.guide = {r.start, Vec3(r.start.x(), r.start.y(), 7.0), Vec3(r.end.x(), r.end.y(), 7.0),
                 r.end};
    leg.valid = true;
    return leg;
  }
  return leg;
}

/// The independent oracle: plan.md's rules checked on the curve itself by dense sampling with exact
/// shapes.
void expectValidFlight(const world::World& w, const AerialRequest& req, const AerialResult& res,
                       const std::string& tag) {
  const FlySegment& s = res.segment;
  ASSERT_EQ(s.degree, 3) << tag;
  const UniformBspline curve(s.control_points, s.knot_interval_s, 3);
  const UniformBspline vel = curve.derivative(), acc = vel.derivative();
  const double T = curve.duration();
  const double r = kRobot.bounding_radius, R = r + kRobot.limits.clearance;
  const AerialLimits& lim = kRobot.limits;
  EXPECT_LE(T, lim.max_flight_s) << tag;
  EXPECT_LT((curve.evaluate(0) - req.start).norm(), 1e-9) << tag;
  EXPECT_LT((curve.evaluate(T) - req.end).norm(), 1e-9) << tag;
  for (double t : {0.0, T}) {
    EXPECT_LT(vel.evaluate(t).norm(), 1e-9) << tag;
    EXPECT_LT(acc.evaluate(t).norm(), 1e-9) << tag;
  }
  const SurfaceId s0 = w.surfaceAt(Vec3(req.start.x(), req.start.y(), req.start_support_z));
  const SurfaceId s1 =
      req.hover_goal ? kAir : w.surfaceAt(Vec3(req.end.x(), req.end.y(), req.end_support_z));
  const int n = static_cast<int>(std::ceil(T / 0.005));
  std::vector<Vec3> p(n + 1);
  for (int k = 0; k <= n; ++k) p[k] = curve.evaluate(T * k / n);
  int rise_end = 0;  // samples [0, rise_end) are the take-off, (fall_begin, n] the landing
  while (rise_end <= n && p[rise_end].z() < req.start_support_z + R) ++rise_end;
  int fall_begin = n;
  while (!req.hover_goal && fall_begin >= 0 && p[fall_begin].z() < req.end_support_z + R)
    --fall_begin;
  int violations = 0;
  for (int k = 0; k <= n && violations < 3; ++k) {
    const Vec3& q = p[k];
    bool ok;
    if (k < rise_end || k > fall_begin) {
      const Vec3& rest = k < rise_end ? req.start : req.end;
      ok = (q - rest).head<2>().norm() <= 0.01 + 1e-12 &&
           w.signedDistance(q, k < rise_end ? s0 : s1) >= r - 1e-9;
    } else {
      ok = w.signedDistance(q) >= R - 1e-6 && q.z() >= R - 1e-6 && (q.array() - r >= -1e-9).all() &&
           (q.array() + r <= w.bounds().max.array() + 1e-9).all();
    }
    const Vec3 v = vel.evaluate(T * k / n), a = acc.evaluate(T * k / n);
    ok = ok && v.cwiseAbs().maxCoeff() <= 1.02 * lim.max_vel &&
         a.cwiseAbs().maxCoeff() <= 1.02 * lim.max_acc;
    if (!ok) {
      ++violations;
      ADD_FAILURE() << tag << " violation at t = " << T * k / n << " p = " << q.transpose()
                    << " dist = " << w.signedDistance(q) << " v = " << v.transpose()
                    << " a = " << a.transpose();
    }
  }
  ASSERT_GE(s.samples.size(), 2u) << tag;
  EXPECT_DOUBLE_EQ(s.samples.back().t, T);
  for (std::size_t i = 0; i < s.samples.size(); ++i) {
    if (i > 0) {
      EXPECT_LE(s.samples[i].t - s.samples[i - 1].t, 0.05 + 1e-12) << tag;
    }
    EXPECT_LT((s.samples[i].p - curve.evaluate(s.samples[i].t)).norm(), 1e-6) << tag;
    EXPECT_LT((s.samples[i].v - vel.evaluate(s.samples[i].t)).norm(), 1e-6) << tag;
  }
  EXPECT_GE(res.length_m, (req.end - req.start).norm() - 1e-6) << tag;
}

void runRandomLegs(CollisionMethod collision, int worlds, double min_success) {
  Rng rng(collision == CollisionMethod::kEsdf ? 2026 : 77);
  AerialSettings settings;
  settings.collision = collision;
  int planned = 0, solved = 0;
  for (int i = 0; i < worlds; ++i) {
    const bool city = i % 2 == 1;
    const world::World w(randomWorld(rng, city));
    const Leg leg = randomLeg(rng, w);
    if (!leg.valid) continue;
    ++planned;
    const AerialResult res = planFlight(w, leg.request, kRobot, settings, Termination());
    const std::string tag = std::string(collision == CollisionMethod::kEsdf ? "esdf" : "guided") +
                            (city ? " city " : " forest ") + std::to_string(i);
    if (!res.ok()) {
      std::printf("%s not solved: %s\n", tag.c_str(),
                  res.reason.c_str());  // the rate below decides
      continue;
    }
    ++solved;
    EXPECT_EQ(res.status, PlannerStatus::kExactSolution) << tag;
    expectValidFlight(w, leg.request, res, tag);
  }
  EXPECT_GE(planned, worlds * 8 / 10);
  EXPECT_GE(solved, min_success * planned) << solved << " of " << planned;
}

TEST(PlanFlight, RandomForestAndCityWorldsEsdf) {
  runRandomLegs(CollisionMethod::kEsdf, 200, 0.97);
}

TEST(PlanFlight, RandomForestAndCityWorldsGuided) {
  runRandomLegs(CollisionMethod::kGuided, 40, 0.9);
}

/// A 20 x 10 x 8 m room with the given obstacles, and a ground-to-ground leg across it at y = 5.
WorldSpec room(std::vector<Obstacle> obstacles) {
  WorldSpec spec;
  spec.bounds = Aabb{Vec3(0, 0, 0), Vec3(20, 10, 8)};
  spec.obstacles = std::move(obstacles);
  return spec;
}
AerialRequest acrossRoom() {
  AerialRequest req;
  req.start = Vec3(3, 5, kRestHeight);
  req.end = Vec3(17, 5, kRestHeight);
  return req;
}

//  Side view (x right, z up): a 5 m wall between start S and landing E; bounds 8 m high.
//        ..........
//        ....##....
//        ....##....
//      S ....##.... E
TEST(PlanFlight, FliesOverAWallAndLands) {
  const world::World w(room({box(10, 5, 1, 10, 5, 0)}));
  const AerialRequest req = acrossRoom();
  const AerialResult res = planFlight(w, req, kRobot, AerialSettings(), Termination());
  ASSERT_TRUE(res.ok()) << res.reason;
  EXPECT_TRUE(res.used_lazy_field);
  expectValidFlight(w, req, res, "wall");
  EXPECT_GT(res.climb_m, 5.0 + 0.64 - kRestHeight);  // over the wall with clearance
  EXPECT_GT(res.length_m, 14.0);
  EXPECT_GE(res.key_points.size(), 4u);
}

TEST(PlanFlight, DeterministicForTheSameInput) {
  Rng rng(5);
  const world::World w(randomWorld(rng, true));
  const Leg leg = randomLeg(rng, w);
  ASSERT_TRUE(leg.valid);
  const AerialResult a = planFlight(w, leg.request, kRobot, AerialSettings(), Termination());
  const AerialResult b = planFlight(w, leg.request, kRobot, AerialSettings(), Termination());
  ASSERT_EQ(a.ok(), b.ok());
  EXPECT_EQ(a.segment.control_points, b.segment.control_points);
  EXPECT_EQ(a.segment.knot_interval_s, b.segment.knot_interval_s);
}

TEST(PlanFlight, EndInsideAnObstacleIsTruncated) {
  const world::World w(room({box(15, 5, 4, 4, 6, 0)}));
  AerialRequest req = acrossRoom();
  req.end = Vec3(15, 5, 3.0);
  req.hover_goal = true;
  const AerialResult res = planFlight(w, req, kRobot, AerialSettings(), Termination());
  ASSERT_TRUE(res.ok()) << res.reason;
  EXPECT_EQ(res.status, PlannerStatus::kApproximateSolution);
  EXPECT_NE(res.reason.find("truncated"), std::string::npos);
  const Vec3 last = res.segment.control_points.back();
  EXPECT_GE(w.signedDistance(last), kRobot.bounding_radius + kRobot.limits.clearance);
  EXPECT_LT(last.x(), 13.0);  // on the approach, before the box's face at x = 13
  EXPECT_LT(res.segment.samples.back().v.norm(), 1e-9);
}

TEST(PlanFlight, ReportsNoPathAndFlightTimeLimit) {
  const world::World walled(room({box(10, 5, 1, 10, 8, 0)}));  // a wall as high as the bounds
  const AerialRequest req = acrossRoom();
  const AerialResult blocked = planFlight(walled, req, kRobot, AerialSettings(), Termination());
  EXPECT_FALSE(blocked.ok());
  EXPECT_EQ(blocked.status, PlannerStatus::kNoSolution);
  EXPECT_EQ(blocked.reason, "no free path");

  const world::World open(room({}));
  AerialRobot slow = kRobot;
  slow.limits.max_flight_s = 3.0;  // 14 m at <= 2 m/s needs more than 7 s
  const AerialResult late = planFlight(open, req, slow, AerialSettings(), Termination());
  EXPECT_FALSE(late.ok());
  EXPECT_EQ(late.reason, "flight exceeds max_flight_s");
  EXPECT_EQ(late.astar_expansions, 0);  // the straight line at top speed already outlasts it
  // The straight line fits, the climb, the descent and the curve's ramps do not: known after the
  // A*.
  slow.limits.max_flight_s = (req.end - req.start).norm() / slow.limits.max_vel + 0.5;
  const AerialResult later = planFlight(open, req, slow, AerialSettings(), Termination());
  EXPECT_EQ(later.reason, "flight exceeds max_flight_s");
  EXPECT_GT(later.astar_expansions, 0);
  slow.limits.max_flight_s = 60.0;
  const AerialResult fine = planFlight(open, req, slow, AerialSettings(), Termination());
  ASSERT_TRUE(fine.ok()) << fine.reason;
  expectValidFlight(open, req, fine, "open");
}

/// A clock that moves 1 ms forward each time it is read: a Termination on it expires after a
/// known number of polls, whatever the machine's speed.
Termination expiresAfterPolls(int polls) {
  const auto t0 = Termination::Clock::time_point{};
  auto reads = std::make_shared<int>(0);
  return Termination(t0 + std::chrono::milliseconds(polls),
                     [t0, reads] { return t0 + std::chrono::milliseconds(++*reads); });
}

TEST(PlanFlight, ADeadlineStopsTheLegWithTimeLimit) {
  const world::World w(room({box(10, 5, 1, 10, 5, 0)}));
  const AerialRequest req = acrossRoom();
  for (int polls : {1, 3, 10, 20}) {  // within the A* and the optimizer
    const AerialResult res = planFlight(w, req, kRobot, AerialSettings(), expiresAfterPolls(polls));
    EXPECT_FALSE(res.ok()) << polls;
    EXPECT_EQ(res.reason, "time limit") << polls;
    EXPECT_EQ(res.status, PlannerStatus::kTimeout) << polls;
  }
  // Polled often enough, never expiring: the same leg plans.
  EXPECT_TRUE(planFlight(w, req, kRobot, AerialSettings(), expiresAfterPolls(1 << 30)).ok());
}

//  Top view: a 200 x 200 m field, a 6 m wall across the diagonal; the leg's box would hold
//  ~4e7 voxels at 0.2 m (an ESDF over it would not fit in memory); the lazy exact field computes
//  only the voxels asked about.
TEST(PlanFlight, ALegWithABoxOfMillionsOfVoxelsFliesOnTheLazyField) {
  WorldSpec spec;
  spec.bounds = Aabb{Vec3(0, 0, 0), Vec3(200, 200, 8)};
  spec.obstacles.push_back(box(100, 100, 2, 60, 6, 45));
  const world::World w(spec);
  AerialRequest req;
  req.start = Vec3(3, 3, kRestHeight);
  req.end = Vec3(197, 197, kRestHeight);
  AerialRobot robot = kRobot;
  robot.limits.max_flight_s = 600.0;
  const AerialResult res = planFlight(w, req, robot, AerialSettings(), Termination());
  ASSERT_TRUE(res.ok()) << res.reason;
  EXPECT_TRUE(res.used_lazy_field);
  expectValidFlight(w, req, res, "field");
  EXPECT_GT(res.climb_m, 6.0 + 0.64 - kRestHeight);  // over the wall with clearance
}

}  // namespace
}  // namespace tensegrone::aerial
