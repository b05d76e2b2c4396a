#include "tensegrone/core/bspline.hpp"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tensegrone {

UniformBspline::UniformBspline(std::vector<Vec3> control_points, double knot_interval, int degree)
    : q_(std::move(control_points)), dt_(knot_interval), p_(degree) {
  if (p_ < 1 || p_ > 15 || !(dt_ > 0.0) || static_cast<int>(q_.size()) <= p_)
    throw std::invalid_argument(
        "UniformBspline: needs 1 <= degree <= 15, dt > 0 and more points than degree");
}

int UniformBspline::basis(double t, double* values) const {
  t = std::clamp(t, 0.0, duration());
  const int s = std::min(p_ + static_cast<int>(std::floor(t / dt_)), size() - 1);
  // Cox-de Boor (eq. 8) as the triangular table over the span's non-zero functions.
  double left[16];
  double right[16];
  values[0] = 1.0;
  for (int j = 1; j <= p_; ++j) {
    left[j] = t - knot(s + 1 - j);
    right[j] = knot(s + j) - t;
    double saved = 0.0;
    for (int r = 0; r < j; ++r) {
      const double temp = values[r] / (right[r + 1] + left[j - r]);
      values[r] = saved + right[r + 1] * temp;
      saved = left[j - r] * temp;
    }
    values[j] = saved;
  }
  return s;
}

Vec3 UniformBspline::evaluate(double t) const {
  double n[16];
  const int s = basis(t, n);
  Vec3 p = Vec3::Zero();
  for (int r = 0; r <= p_; ++r) p += n[r] * q_[s - p_ + r];
  return p;
}

UniformBspline UniformBspline::derivative() const {
  if (p_ < 2) throw std::invalid_argument("UniformBspline::derivative: degree must be >= 2");
  std::vector<Vec3> d(q_.size() - 1);
  for (std::size_t i = 0; i + 1 < q_.size(); ++i) d[i] = (q_[i + 1] - q_[i]) / dt_;  // eq. 13
  return UniformBspline(std::move(d), dt_, p_ - 1);
}

double coxDeBoor(int i, int k, double t, int p, double dt, int n) {
  const auto knot = [&](int j) { return (j - p) * dt; };
  if (k == 0) {
    if (t == knot(n)) return i == n - 1 ? 1.0 : 0.0;  // the last span is closed
    return (knot(i) <= t && t < knot(i + 1)) ? 1.0 : 0.0;
  }
  // eq. 8 (uniform knots: no zero denominators).
  return (t - knot(i)) / (knot(i + k) - knot(i)) * coxDeBoor(i, k - 1, t, p, dt, n) +
         (knot(i + k + 1) - t) / (knot(i + k + 1) - knot(i + 1)) *
             coxDeBoor(i + 1, k - 1, t, p, dt, n);
}

std::vector<FlySample> denseSamples(const UniformBspline& curve, double max_step) {
  const UniformBspline vel = curve.derivative();
  const UniformBspline acc = vel.derivative();
  const double T = curve.duration();
  const int steps = std::max(1, static_cast<int>(std::ceil(T / max_step - 1e-9)));
  std::vector<FlySample> out(steps + 1);
  for (int k = 0; k <= steps; ++k) {
    const double t = (k == steps) ? T : k * (T / steps);
    out[k] = FlySample{t, curve.evaluate(t), vel.evaluate(t), acc.evaluate(t)};
  }
  return out;
}

}  // namespace tensegrone
