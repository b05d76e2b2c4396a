#include "tensegrone/rolling/quality_bound.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <map>
#include <mutex>
#include <utility>

#include "tensegrone/rolling/geodesic.hpp"
#include "tensegrone/rolling/roll_space.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/tensegrity/primitives.hpp"

namespace tensegrone::rolling {

double bestProgressPerRoll(const Tensegrity& t) {
  constexpr int kRolls = 14;
  static std::mutex mutex;
  static std::map<std::pair<double, double>, double> known;  // (apex, rod length) -> m per roll
  const std::pair<double, double> key{t.apexDeg(), t.rodLength()};
  const std::lock_guard<std::mutex> lock(mutex);
  const auto it = known.find(key);
  if (it != known.end()) return it->second;
  const RollBound bound(t, PrimitiveLibrary::geometric(t), kRolls);
  return known[key] = bound.reach(kRolls) / kRolls;
}

double groundGeodesic(const world::World& w, const Tensegrity& t, double clearance,
                      const Vec2& start, const Vec2& goal, double tolerance, double cell) {
  const double inner = innerRadius(t);
  const GeodesicField field(w, inner + clearance, t.boundingRadius(), cell, goal, tolerance, inner);
  if (!field.reaches(start)) return std::numeric_limits<double>::infinity();
  double length = 0.0;
  Vec2 at = start;
  for (const Vec2& corner : field.path(start)) {
    length += (corner - at).norm();
    at = corner;
  }
  return length + std::max(0.0, (goal - at).norm() - tolerance);
}

int rollsBound(double geodesic_bound_m, double progress_per_roll_m) {
  if (!std::isfinite(geodesic_bound_m)) return -1;
  return static_cast<int>(std::ceil(geodesic_bound_m / progress_per_roll_m - 1e-9));
}

double energyBound(const Scenario& s, double ground_geodesic_m) {
  const double inf = std::numeric_limits<double>::infinity();
  const EnergyModel& e = s.robot.energy;
  double never_flies = inf, flies = inf;
  if (s.robot.can_roll && s.goal.on == kGround) never_flies = e.roll_per_m * ground_geodesic_m;
  if (s.robot.can_fly) {
    const double per_m = s.robot.can_roll ? std::min(e.roll_per_m, e.fly_per_m) : e.fly_per_m;
    const double d = (s.goal.position.head<2>() - s.start.position).norm();
    flies = e.takeoff + (s.goal.on == kAir ? 0.0 : e.landing) + per_m * d;
  }
  return std::min(never_flies, flies);
}

}  // namespace tensegrone::rolling
