#include "tensegrone/generate/generate.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/generate/layout.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/verify/scenario_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::generate {
namespace {

constexpr double kRollHalfWidth = 1.2;  // m: the body's bounding radius (0.44 m) plus room to roll
constexpr double kFlightMargin = 0.3;   // m: beyond bounding radius + aerial clearance
constexpr int kMaxAttempts = 20;

/// What every family shares: the default robot, start on the ground on a takeoff face.
Scenario baseScenario(const std::string& name, std::uint64_t seed, const Vec3& size) {
  Scenario s;
  s.name = name + "-seed-" + std::to_string(seed);
  s.world.bounds = Aabb{Vec3::Zero(), size};
  s.start.face = {0, 9, 10};
  s.planner.seed = seed;
  return s;
}

class FamilyBuilder {
 public:
  FamilyBuilder(Scenario& s, Witness& w, Rng& rng) : s_(s), w_(w), rng_(rng), layout_(s, rng) {
    const Tensegrity t(s.robot.tensegrity);
    radius_ = t.boundingRadius();
    flight_radius_ = radius_ + s.robot.aerial.clearance + kFlightMargin;
    w_.roll_half_width = kRollHalfWidth;
    w_.flight_margin = kFlightMargin;
  }

  // Rolls on the ground along a polyline; obstacles keep off it.
  void rollLeg(std::vector<Vec2> points, SurfaceId on = kGround, double height = 0.0) {
    if (on == kGround) layout_.keepClear(points, kRollHalfWidth);
    Witness::Leg leg;
    leg.on = on;
    for (const Vec2& p : points) leg.points.push_back(Vec3(p.x(), p.y(), height + radius_));
    w_.legs.push_back(leg);
  }
  // Flies straight up from `a`, across at `cruise` (above every obstacle) and down onto `b`.
  void flightLeg(const Vec2& a, double za, const Vec2& b, double zb, double cruise) {
    layout_.keepClear({a}, flight_radius_);
    layout_.keepClear({b}, flight_radius_);
    Witness::Leg leg;
    leg.fly = true;
    leg.points = {Vec3(a.x(), a.y(), za + radius_), Vec3(a.x(), a.y(), cruise),
                  Vec3(b.x(), b.y(), cruise), Vec3(b.x(), b.y(), zb + radius_)};
    w_.legs.push_back(leg);
  }
  /// The centre height of a flight that clears obstacles up to `top`.
  double cruiseOver(double top) const { return top + flight_radius_; }
  Vec2 randomPoint(double margin) {
    const Aabb& b = s_.world.bounds;
    const double y = rng_.uniform(b.min.y() + margin, b.max.y() - margin);  // y first: gcc's order
    const double x = rng_.uniform(b.min.x() + margin, b.max.x() - margin);  // on every compiler
    return Vec2(x, y);
  }
  Layout& layout() { return layout_; }
  Rng& rng() { return rng_; }
  Scenario& scenario() { return s_; }

 private:
  Scenario& s_;
  Witness& w_;
  Rng& rng_;
  Layout layout_;
  double radius_ = 0.0;
  double flight_radius_ = 0.0;
};

// forest: 40x40x5 m, 60 vertical cylinders r 0.3-1.0 m, ground corner to ground corner.
void forest(FamilyBuilder& f) {
  Scenario& s = f.scenario();
  s.start.position = Vec2(2, 2);
  s.goal.position = Vec3(38, 38, 0);
  f.rollLeg({s.start.position, f.randomPoint(10), Vec2(38, 38)});
  f.layout().scatter(60, [&f] { return f.layout().tree(0.3, 1.0); });
}

// city: 40x40x8 m, 30 boxes/prisms 1-8 m wide, 0.5-6 m tall with rollable tops; a third of the
// goals on a top (reached by a flight), the others on the ground beyond a clear corridor.
void cityObstacles(FamilyBuilder& f, int count, double max_height) {
  f.layout().scatter(count,
                     [&f, max_height] { return f.layout().building(1.0, 8.0, 0.5, max_height); });
}

void city(FamilyBuilder& f) {
  Scenario& s = f.scenario();
  const double side = s.world.bounds.max.x();
  s.start.position = Vec2(2, 2);
  if (f.rng().uniform01() < 1.0 / 3.0) {
    const Obstacle& top = f.layout().placePlateau(4.0, 8.0, 1.5, 6.0, 12.0);
    const Vec2 goal = top.center.head<2>();
    s.goal.position = Vec3(goal.x(), goal.y(), 0);
    s.goal.on = 0;
    f.flightLeg(s.start.position, 0.0, goal, top.center.z() + top.size.z() / 2, f.cruiseOver(6.0));
    f.layout().protectTop(0);
  } else {
    s.goal.position = Vec3(side - 2, side - 2, 0);
    f.rollLeg({s.start.position, f.randomPoint(8), Vec2(side - 2, side - 2)});
  }
  cityObstacles(f, 30 - static_cast<int>(s.world.obstacles.size()), 6.0);
}

// wall: a city (tops up to 5 m) split by a 6 m wall across the map at x = 20; the goal lies
// beyond it, so a flight is forced: roll to the wall, fly over, roll on.
void wall(FamilyBuilder& f) {
  Scenario& s = f.scenario();
  Obstacle w;
  w.type = ShapeType::kBox;
  w.center = Vec3(20, 20, 3);
  w.size = Vec3(0.6, 40, 6);
  s.world.obstacles.push_back(w);
  s.start.position = Vec2(2, f.rng().uniform(2, 38));
  s.goal.position = Vec3(38, f.rng().uniform(2, 38), 0);
  const Vec2 a(17, f.rng().uniform(6, 34));
  const Vec2 b(23, f.rng().uniform(6, 34));
  f.rollLeg({s.start.position, a});
  f.flightLeg(a, 0.0, b, 0.0, f.cruiseOver(6.0));
  f.rollLeg({b, s.goal.position.head<2>()});
  cityObstacles(f, 30, 5.0);
}

// plateau: one to three tall boxes with rollable tops; the goal is on the first one's top: fly
// onto its centre, then roll to the goal.
void plateau(FamilyBuilder& f) {
  Scenario& s = f.scenario();
  s.start.position = Vec2(2, 2);
  const int count = 1 + static_cast<int>(f.rng().uniformInt(3));
  const Obstacle top = f.layout().placePlateau(5.0, 9.0, 3.0, 5.0, 14.0);
  const double height = top.center.z() + top.size.z() / 2;
  const Vec2 centre = top.center.head<2>();
  const Vec2 goal = f.layout().pointOnTop(top, kRollHalfWidth + 0.3);
  s.goal.position = Vec3(goal.x(), goal.y(), 0);
  s.goal.on = 0;
  f.flightLeg(s.start.position, 0.0, centre, height, f.cruiseOver(5.0));
  f.rollLeg({centre, goal}, 0, height);
  f.layout().protectTop(0);
  f.layout().scatter(count - 1, [&f] { return f.layout().building(5.0, 9.0, 3.0, 5.0); });
}

// maze: 30x20x5 m, rolling only; two walls across the yard at x = 10 and x = 20, each with a gap
// 2.8-3.4 m wide at a random offset, the first gap in one half of the width and the second in the
// other (staggered); a few posts between them; opposite corners. The witness rolls through both
// gaps' centres.
void mazeWall(Scenario& s, double x, double gap_y, double gap) {
  const double top = s.world.bounds.max.y();
  const double lo = gap_y - gap / 2, hi = gap_y + gap / 2;
  for (const auto& [a, b] : {std::pair<double, double>{0.0, lo}, {hi, top}}) {
    if (b - a < 0.05) continue;
    Obstacle w;
    w.type = ShapeType::kBox;
    w.center = Vec3(x, (a + b) / 2, 1.5);
    w.size = Vec3(0.4, b - a, 3.0);
    s.world.obstacles.push_back(w);
  }
}

void maze(FamilyBuilder& f) {
  Scenario& s = f.scenario();
  s.robot.can_fly = false;
  const bool low_first = f.rng().uniform01() < 0.5;
  s.start.position = Vec2(2, low_first ? 18 : 2);
  s.goal.position = Vec3(28, low_first ? 2 : 18, 0);
  Vec2 gaps[2];
  for (int k = 0; k < 2; ++k) {
    const double gap = f.rng().uniform(2.8, 3.4);
    // Wall k's gap in the half away from where the path comes from: the first wall's gap opposite
    // the start's side, the second's opposite the first's.
    const bool low = (k == 0) != low_first;
    const double y = low ? f.rng().uniform(1.7, 8.0) : f.rng().uniform(12.0, 18.3);
    mazeWall(s, 10.0 + 10.0 * k, y, gap);
    gaps[k] = Vec2(10.0 + 10.0 * k, y);
  }
  f.rollLeg({s.start.position, gaps[0], gaps[1], s.goal.position.head<2>()});
  f.layout().scatter(8, [&f] { return f.layout().tree(0.2, 0.5); });
}

// scale-N: N city obstacles, the world grown to keep the city's density (30 per 1600 m^2) and its
// 8 m height; opposite corners.
void scale(FamilyBuilder& f, int n) {
  Scenario& s = f.scenario();
  const double side = s.world.bounds.max.x();
  s.start.position = Vec2(2, 2);
  s.goal.position = Vec3(side - 2, side - 2, 0);
  f.rollLeg({s.start.position, f.randomPoint(side / 4), f.randomPoint(side / 4),
             Vec2(side - 2, side - 2)});
  cityObstacles(f, n, 6.0);
}

// site: a 2 x 2 km site of 50,000 city obstacles, 8 m high, and a local trip: start anywhere, the
// goal 100-500 m away in any direction (docs/suites.md). The witness rolls through one point off
// the straight line, up to a quarter of the trip to either side.
constexpr double kSiteSide = 2000.0;
constexpr int kSiteObstacles = 50000;

void site(FamilyBuilder& f) {
  Scenario& s = f.scenario();
  const double margin = 20.0;
  s.start.position = f.randomPoint(margin);
  const Aabb& b = s.world.bounds;
  Vec2 goal;
  for (;;) {
    const double d = f.rng().uniform(100.0, 500.0);  // named locals: see randomPoint
    const double heading = f.rng().uniform(0.0, 2.0 * kPi);
    goal = s.start.position + d * Vec2(std::cos(heading), std::sin(heading));
    if (goal.x() >= b.min.x() + margin && goal.x() <= b.max.x() - margin &&
        goal.y() >= b.min.y() + margin && goal.y() <= b.max.y() - margin)
      break;
  }
  s.goal.position = Vec3(goal.x(), goal.y(), 0);
  const Vec2 along = goal - s.start.position;
  const Vec2 normal(-along.y(), along.x());
  const double side = f.rng().uniform(-0.25, 0.25);
  Vec2 via = s.start.position + 0.5 * along + side * normal;
  via =
      via.cwiseMax(Vec2::Constant(b.min.x() + margin)).cwiseMin(Vec2::Constant(b.max.x() - margin));
  f.rollLeg({s.start.position, via, goal});
  cityObstacles(f, kSiteObstacles, 6.0);
}

int scaleCount(const std::string& family) {
  if (family == "scale-10") return 10;
  if (family == "scale-100") return 100;
  if (family == "scale-1000") return 1000;
  if (family == "scale-10000") return 10000;
  return 0;
}

double centimetres(double v) { return std::round(v * 100.0) / 100.0; }

// Numbers rounded to 1 cm keep the files readable; the witness margins absorb the change.
void roundToCentimetres(Scenario& s) {
  for (Obstacle& o : s.world.obstacles) {
    o.center = o.center.unaryExpr(&centimetres);
    o.size = o.size.unaryExpr(&centimetres);
    o.radius = centimetres(o.radius);
    o.z_min = centimetres(o.z_min);
    o.z_max = centimetres(o.z_max);
    for (Vec2& p : o.polygon) p = p.unaryExpr(&centimetres);
  }
  s.start.position = s.start.position.unaryExpr(&centimetres);
  s.goal.position = s.goal.position.unaryExpr(&centimetres);
}

Generated attempt(const std::string& family, std::uint64_t seed, std::uint64_t stream) {
  Rng rng(seed, stream);
  const int n = scaleCount(family);
  const double side = n > 0 ? centimetres(40.0 * std::sqrt(n / 30.0)) : 40.0;
  const Vec3 size = family == "maze"   ? Vec3(30, 20, 5)
                    : family == "site" ? Vec3(kSiteSide, kSiteSide, 8.0)
                                       : Vec3(side, side, family == "forest" ? 5.0 : 8.0);
  Generated g{baseScenario(family, seed, size), {}};
  FamilyBuilder f(g.scenario, g.witness, rng);
  if (family == "forest") forest(f);
  if (family == "city") city(f);
  if (family == "wall") wall(f);
  if (family == "plateau") plateau(f);
  if (family == "maze") maze(f);
  if (family == "site") site(f);
  if (n > 0) scale(f, n);
  roundToCentimetres(g.scenario);
  return g;
}

std::string point(const Vec3& p) {
  std::ostringstream o;
  o.precision(4);
  o << "(" << p.x() << ", " << p.y() << ", " << p.z() << ")";
  return o.str();
}

}  // namespace

std::string Witness::describe() const {
  std::string s;
  for (const Leg& leg : legs) {
    if (!s.empty()) s += "; ";
    s += leg.fly ? "fly"
                 : (leg.on == kGround ? "roll on ground" : "roll on top " + std::to_string(leg.on));
    for (std::size_t i = 0; i < leg.points.size(); ++i)
      s += (i ? " -> " : " ") + point(leg.points[i]);
  }
  return s;
}

const std::vector<std::string>& familyNames() {
  static const std::vector<std::string> names = {
      "forest",   "city",      "wall",       "plateau",     "maze",
      "scale-10", "scale-100", "scale-1000", "scale-10000", "site"};
  return names;
}

Generated generateScenario(const std::string& family, std::uint64_t seed) {
  const auto& names = familyNames();
  if (std::find(names.begin(), names.end(), family) == names.end()) {
    std::string all;
    for (const auto& n : names) all += (all.empty() ? "" : ", ") + n;
    throw InputError("unknown scenario family '" + family + "' (families: " + all + ")");
  }
  // A layout that breaks a scenario rule (rare: an obstacle that leaves too little room) is
  // redrawn from the next stream of the same seed, so the result still depends on the seed alone.
  for (std::uint64_t stream = 0; stream < kMaxAttempts; ++stream) {
    Generated g = attempt(family, seed, stream);
    const world::World world(g.scenario.world);
    if (verify::checkScenario(g.scenario, world).empty()) return g;
  }
  throw std::runtime_error("generate: no valid " + family + " layout for seed " +
                           std::to_string(seed));
}

}  // namespace tensegrone::generate
