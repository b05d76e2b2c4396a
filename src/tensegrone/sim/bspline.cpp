// De Boor's algorithm on the plan's knots t_j = (j - p) dt; a derivative is the uniform B-spline of
// degree p - 1 over the differences (Q_{i+1} - Q_i) / dt (docs/plan.md, paper eq. 13).
#include "tensegrone/sim/bspline.hpp"

#include <algorithm>
#include <cmath>
#include <vector>

namespace tensegrone::sim {

double flightDuration(const FlySegment& fly) {
  return (static_cast<double>(fly.control_points.size()) - fly.degree) * fly.knot_interval_s;
}

Vec3 flightCurve(const FlySegment& fly, double t, int order) {
  const double dt = fly.knot_interval_s;
  t = std::clamp(t, 0.0, flightDuration(fly));
  std::vector<Vec3> q = fly.control_points;
  int p = fly.degree;
  for (int o = 0; o < order; ++o) {
    if (p == 0 || q.size() < 2) return Vec3::Zero();
    for (std::size_t i = 0; i + 1 < q.size(); ++i) q[i] = (q[i + 1] - q[i]) / dt;
    q.pop_back();
    --p;
  }
  const int n = static_cast<int>(q.size());
  if (n <= p) return Vec3::Zero();
  // The derivative's curve keeps the parameter: its knots are t_j = (j - p') dt with p' = p here,
  // shifted by the o orders removed, so its span index is floor(t / dt) + p as well.
  const int k = std::clamp(p + static_cast<int>(std::floor(t / dt)), p, n - 1);
  std::vector<Vec3> d(q.begin() + (k - p), q.begin() + (k + 1));
  const auto knot = [&](int j) { return (j - p) * dt; };
  for (int r = 1; r <= p; ++r)
    for (int j = p; j >= r; --j) {
      const double lo = knot(j + k - p), hi = knot(j + 1 + k - r);
      const double a = (t - lo) / (hi - lo);
      d[j] = (1.0 - a) * d[j - 1] + a * d[j];
    }
  return d[p];
}

}  // namespace tensegrone::sim
