#pragma once
// Uniform B-spline of degree p for the body centre's flight (paper Sec. 4.1.3, eq. 8-10 and 13), on
// the knot convention of docs/plan.md: t_j = (j - p) dt, j = 0 ... n + p, defined on [0, (n - p)
// dt]. Evaluation only, in core so that every user of a plan reaches it; the optimization is
// aerial's.
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/plan.hpp"

namespace tensegrone {

class UniformBspline {
 public:
  /// @pre 1 <= degree <= 15, knot_interval > 0, control_points.size() > degree (else
  /// std::invalid_argument)
  UniformBspline(std::vector<Vec3> control_points, double knot_interval, int degree = 3);

  int degree() const { return p_; }
  double knotInterval() const { return dt_; }
  const std::vector<Vec3>& controlPoints() const { return q_; }
  int size() const { return static_cast<int>(q_.size()); }
  /// (n - p) dt: t = 0 at the first control point's span start.
  double duration() const { return (size() - p_) * dt_; }
  double knot(int j) const { return (j - p_) * dt_; }

  /// The span s with t in [t_s, t_{s+1}) (the last span closed; t clamped to the domain), and the
  /// Cox-de Boor values (eq. 8-9) N_{s-p, p}(t) ... N_{s, p}(t) in values[0 ... p]. @pre values has
  /// p + 1 slots
  int basis(double t, double* values) const;
  /// p(t) = sum Q_i N_{i,p}(t) (eq. 10).
  Vec3 evaluate(double t) const;
  /// The derivative curve: degree p - 1, control points (Q_{i+1} - Q_i) / dt (eq. 13), the same
  /// clock.
  /// @pre degree >= 2
  UniformBspline derivative() const;

 private:
  std::vector<Vec3> q_;
  double dt_;
  int p_;
};

/// The Cox-de Boor recursion itself (eq. 8-9) for N_{i,k}(t) on the knots t_j = (j - p) dt of a
/// spline with n control points (the last non-empty span closed): slow, a reference for tests.
double coxDeBoor(int i, int k, double t, int p, double dt, int n);

/// Samples (t, p, v, a) of a curve of degree >= 2 at t = 0, h, 2h, ... and at its end: no gap
/// exceeds max_step.
/// @pre max_step > 0
std::vector<FlySample> denseSamples(const UniformBspline& curve, double max_step);

}  // namespace tensegrone
