// The verifier's own evaluation of the plan's B-spline (plan.md's knot convention), by de Boor's
// algorithm, written apart from the aerial planner's so that a bug there cannot hide here.
#include <algorithm>
#include <cmath>

#include "tensegrone/verify/plan_check.hpp"

namespace tensegrone::verify {
namespace {

Vec3 deBoor(const std::vector<Vec3>& q, int p, double dt, double t) {
  const int n = static_cast<int>(q.size());
  const auto knot = [&](int j) { return (j - p) * dt; };
  // Span k with t_k <= t < t_{k+1}, k in [p, n - 1] (the last span closed).
  int k = p + static_cast<int>(std::floor(t / dt));
  k = std::clamp(k, p, n - 1);
  std::vector<Vec3> d(q.begin() + (k - p), q.begin() + (k + 1));
  for (int r = 1; r <= p; ++r) {
    for (int j = p; j >= r; --j) {
      const double lo = knot(j + k - p), hi = knot(j + 1 + k - r);
      const double alpha = (t - lo) / (hi - lo);
      d[j] = (1.0 - alpha) * d[j - 1] + alpha * d[j];
    }
  }
  return d[p];
}

}  // namespace

Vec3 evalUniformBspline(const std::vector<Vec3>& control, int degree, double dt, double t,
                        int order) {
  std::vector<Vec3> q = control;
  int p = degree;
  // The derivative of a uniform B-spline is one with control points (Q_{i+1} - Q_i) / dt, degree p
  // - 1, and the same knot convention t_j = (j - (p - 1)) dt (eq. 13).
  for (int o = 0; o < order; ++o) {
    if (p == 0) return Vec3::Zero();
    std::vector<Vec3> d(q.size() - 1);
    for (std::size_t i = 0; i + 1 < q.size(); ++i) d[i] = (q[i + 1] - q[i]) / dt;
    q = std::move(d);
    --p;
  }
  if (static_cast<int>(q.size()) <= p) return Vec3::Zero();
  const double end = (static_cast<int>(control.size()) - degree) * dt;
  return deBoor(q, p, dt, std::clamp(t, 0.0, end));
}

double flightDuration(const FlySegment& fly) {
  return (static_cast<double>(fly.control_points.size()) - fly.degree) * fly.knot_interval_s;
}

}  // namespace tensegrone::verify
