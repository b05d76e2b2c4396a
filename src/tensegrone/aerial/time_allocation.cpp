#include "tensegrone/aerial/time_allocation.hpp"

#include <algorithm>
#include <cmath>

namespace tensegrone::aerial {

double RestToRestProfile::duration() const {
  const double ramp = max_vel * max_vel / max_acc;  // distance to reach max_vel and brake again
  if (length >= ramp) return 2.0 * max_vel / max_acc + (length - ramp) / max_vel;
  return 2.0 * std::sqrt(length / max_acc);
}

double RestToRestProfile::distanceAt(double t) const {
  const double T = duration();
  t = std::clamp(t, 0.0, T);
  const double v_peak = std::min(max_vel, std::sqrt(length * max_acc));
  const double t_ramp = v_peak / max_acc;
  if (t <= t_ramp) return 0.5 * max_acc * t * t;
  if (t >= T - t_ramp) {
    const double left = T - t;
    return length - 0.5 * max_acc * left * left;
  }
  return 0.5 * max_acc * t_ramp * t_ramp + v_peak * (t - t_ramp);
}

double polylineLength(const std::vector<Vec3>& polyline) {
  double len = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) len += (polyline[i] - polyline[i - 1]).norm();
  return len;
}

Vec3 pointAtArcLength(const std::vector<Vec3>& polyline, double s) {
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const double seg = (polyline[i] - polyline[i - 1]).norm();
    if (s <= seg && seg > 0.0)
      return polyline[i - 1] + (polyline[i] - polyline[i - 1]) * (std::max(s, 0.0) / seg);
    s -= seg;
  }
  return polyline.back();
}

InitialControlPoints initialControlPoints(const std::vector<std::vector<Vec3>>& pieces, double dt,
                                          double max_vel, double max_acc) {
  InitialControlPoints out;
  out.points.assign(3, pieces.front().front());
  for (const auto& piece : pieces) {
    const RestToRestProfile profile{polylineLength(piece), max_vel, max_acc};
    const int steps = std::max(1, static_cast<int>(std::ceil(profile.duration() / dt - 1e-9)));
    const int first = static_cast<int>(out.points.size());
    for (int k = 1; k < steps; ++k)
      out.points.push_back(
          pointAtArcLength(piece, profile.distanceAt(profile.duration() * k / steps)));
    out.inner.emplace_back(first, static_cast<int>(out.points.size()) - 1);
    out.points.insert(out.points.end(), 3, piece.back());
  }
  return out;
}

double limitRatio(const std::vector<Vec3>& q, double dt, double max_vel, double max_acc) {
  double v = 0.0;
  double a = 0.0;
  for (std::size_t i = 0; i + 1 < q.size(); ++i)
    v = std::max(v, ((q[i + 1] - q[i]) / dt).cwiseAbs().maxCoeff());
  for (std::size_t i = 0; i + 2 < q.size(); ++i)
    a = std::max(a, ((q[i + 2] - 2.0 * q[i + 1] + q[i]) / (dt * dt)).cwiseAbs().maxCoeff());
  return std::max(v / max_vel, std::sqrt(a / max_acc));
}

}  // namespace tensegrone::aerial
