#pragma once
// B-spline trajectory optimization (paper Sec. 4.1.3, eq. 11-13): smoothness, collision and
// per-axis feasibility over the control points, minimized by L-BFGS with analytic gradients.
#include <functional>
#include <string>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/termination.hpp"

namespace tensegrone::aerial {

/// eq. 12: F(x, y) = (x - y)^2 when x <= y, else 0; dF/dx into *dx when given.
double penalty(double x, double y, double* dx = nullptr);

/// f_s of eq. 11: sum over i of |Q_{i+1} - 2 Q_i + Q_{i-1}|^2; adds its gradient to grad (same size
/// as q).
double smoothnessCost(const std::vector<Vec3>& q, std::vector<Vec3>& grad);

/// f_v + f_a of eq. 11 with the derivative control points of eq. 13: per axis mu,
/// F(v_max^2, Qdot_{i,mu}^2) + F(a_max^2, Qddot_{i,mu}^2); adds its gradient to grad.
double feasibilityCost(const std::vector<Vec3>& q, double dt, double max_vel, double max_acc,
                       std::vector<Vec3>& grad);

/// Configuration-space distance at q (metres of margin beyond the inflated radius; negative in
/// collision) and its gradient.
using DistanceField = std::function<double(const Vec3& q, Vec3* gradient)>;

/// One term of f_c for the control point of index i: cost, gradient added to *grad.
using PointCollisionCost = std::function<double(int i, const Vec3& q, Vec3* grad)>;

/// f_c of eq. 11 for one point: F(d(q), d_min).
PointCollisionCost esdfCollisionCost(DistanceField d, double d_min);

/// A guide pair for the ESDF-free collision term (paper Fig. 10b, after EGO-Planner): control point
/// `index` should lie on the free side of the plane through `anchor` (a point of the collision-free
/// A* path) with normal `direction` (unit, from the colliding point towards the anchor).
struct GuideAnchor {
  int index = 0;
  Vec3 anchor = Vec3::Zero();
  Vec3 direction = Vec3::UnitX();
};
/// Sum over the point's anchors of F((q - anchor) . direction, 0). @pre anchors sorted by index
PointCollisionCost guidedCollisionCost(std::vector<GuideAnchor> anchors);

struct OptimizerWeights {
  double lambda_s = 1.0;
  double lambda_c = 10.0;
  double lambda_d = 1.0;
  double max_vel = 2.0;
  double max_acc = 2.0;
};

/// eq. 11 over all control points: lambda_s f_s + lambda_c sum_{i in [first, last]} f_c(i) +
/// lambda_d (f_v + f_a), with the gradient (same size as q).
double trajectoryCost(const std::vector<Vec3>& q, int first_free, int last_free, double dt,
                      const OptimizerWeights& w, const PointCollisionCost& collision,
                      std::vector<Vec3>& grad);

struct OptimizeResult {
  std::vector<Vec3> control_points;  ///< the best iterate seen
  double cost = 0.0;
  double initial_cost = 0.0;
  int evaluations = 0;
  std::string stopped;  ///< "converged", "iterations", "line search: ..." or "time limit"
};

/// Minimizes eq. 11 over the control points first_free ... last_free (the others are the fixed
/// start and end states) with L-BFGS (LBFGS++), at most max_iterations iterations; keeps the best
/// iterate when the solver throws or `stop` expires. @pre 0 <= first_free <= last_free < q.size()
OptimizeResult optimizeTrajectory(const std::vector<Vec3>& q, int first_free, int last_free,
                                  double dt, const OptimizerWeights& w,
                                  const PointCollisionCost& collision, int max_iterations,
                                  const Termination& stop);

}  // namespace tensegrone::aerial
