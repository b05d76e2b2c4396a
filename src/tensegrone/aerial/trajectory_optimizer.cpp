#include "tensegrone/aerial/trajectory_optimizer.hpp"

#include <LBFGS.h>

#include <algorithm>
#include <limits>
#include <stdexcept>

namespace tensegrone::aerial {
namespace {

/// Thrown from inside the objective to stop L-BFGS when the termination expires.
struct Stopped {};

/// F(bound^2, x^2) for one derivative component x, with d/dx.
double boundPenalty(double x, double bound, double* dx) {
  double dpen = 0.0;
  const double c = penalty(bound * bound, x * x, &dpen);
  // F(b, y) = (b - y)^2 for b <= y: dF/dy = -dF/db; y = x^2.
  *dx = -dpen * 2.0 * x;
  return c;
}

}  // namespace

double penalty(double x, double y, double* dx) {
  if (x > y) {
    if (dx) *dx = 0.0;
    return 0.0;
  }
  if (dx) *dx = 2.0 * (x - y);
  return (x - y) * (x - y);
}

double smoothnessCost(const std::vector<Vec3>& q, std::vector<Vec3>& grad) {
  double cost = 0.0;
  for (std::size_t i = 1; i + 1 < q.size(); ++i) {
    const Vec3 acc = q[i + 1] - 2.0 * q[i] + q[i - 1];
    cost += acc.squaredNorm();
    grad[i + 1] += 2.0 * acc;
    grad[i] -= 4.0 * acc;
    grad[i - 1] += 2.0 * acc;
  }
  return cost;
}

double feasibilityCost(const std::vector<Vec3>& q, double dt, double max_vel, double max_acc,
                       std::vector<Vec3>& grad) {
  double cost = 0.0;
  for (std::size_t i = 0; i + 1 < q.size(); ++i) {
    const Vec3 v = (q[i + 1] - q[i]) / dt;  // eq. 13
    for (int mu = 0; mu < 3; ++mu) {
      double d = 0.0;
      cost += boundPenalty(v[mu], max_vel, &d);
      grad[i + 1][mu] += d / dt;
      grad[i][mu] -= d / dt;
    }
  }
  for (std::size_t i = 0; i + 2 < q.size(); ++i) {
    const Vec3 a = (q[i + 2] - 2.0 * q[i + 1] + q[i]) / (dt * dt);  // eq. 13
    for (int mu = 0; mu < 3; ++mu) {
      double d = 0.0;
      cost += boundPenalty(a[mu], max_acc, &d);
      const double s = d / (dt * dt);
      grad[i + 2][mu] += s;
      grad[i + 1][mu] -= 2.0 * s;
      grad[i][mu] += s;
    }
  }
  return cost;
}

PointCollisionCost esdfCollisionCost(DistanceField d, double d_min) {
  return [d = std::move(d), d_min](int, const Vec3& q, Vec3* grad) {
    Vec3 g = Vec3::Zero();
    const double dist = d(q, &g);
    double dpen = 0.0;
    const double c = penalty(dist, d_min, &dpen);  // F(d(Q_i), d_min), eq. 11
    *grad += dpen * g;
    return c;
  };
}

PointCollisionCost guidedCollisionCost(std::vector<GuideAnchor> anchors) {
  return [anchors = std::move(anchors)](int i, const Vec3& q, Vec3* grad) {
    const auto first = std::lower_bound(anchors.begin(), anchors.end(), i,
                                        [](const GuideAnchor& a, int k) { return a.index < k; });
    double cost = 0.0;
    for (auto it = first; it != anchors.end() && it->index == i; ++it) {
      double dpen = 0.0;
      cost += penalty((q - it->anchor).dot(it->direction), 0.0, &dpen);
      *grad += dpen * it->direction;
    }
    return cost;
  };
}

double trajectoryCost(const std::vector<Vec3>& q, int first_free, int last_free, double dt,
                      const OptimizerWeights& w, const PointCollisionCost& collision,
                      std::vector<Vec3>& grad) {
  grad.assign(q.size(), Vec3::Zero());
  std::vector<Vec3> g(q.size(), Vec3::Zero());
  double cost = w.lambda_s * smoothnessCost(q, g);
  for (std::size_t i = 0; i < q.size(); ++i) grad[i] += w.lambda_s * g[i];
  g.assign(q.size(), Vec3::Zero());
  cost += w.lambda_d * feasibilityCost(q, dt, w.max_vel, w.max_acc, g);
  for (std::size_t i = 0; i < q.size(); ++i) grad[i] += w.lambda_d * g[i];
  if (collision) {
    for (int i = first_free; i <= last_free; ++i) {
      Vec3 gc = Vec3::Zero();
      cost += w.lambda_c * collision(i, q[i], &gc);
      grad[i] += w.lambda_c * gc;
    }
  }
  return cost;
}

OptimizeResult optimizeTrajectory(const std::vector<Vec3>& q, int first_free, int last_free,
                                  double dt, const OptimizerWeights& w,
                                  const PointCollisionCost& collision, int max_iterations,
                                  const Termination& stop) {
  OptimizeResult out;
  out.control_points = q;
  const int m = last_free - first_free + 1;
  std::vector<Vec3> work = q;
  std::vector<Vec3> grad;
  out.cost = out.initial_cost = trajectoryCost(work, first_free, last_free, dt, w, collision, grad);
  if (m <= 0 || max_iterations <= 0) {
    out.stopped = "iterations";
    return out;
  }
  const auto objective = [&](const Eigen::VectorXd& x, Eigen::VectorXd& gx) {
    if (stop.expired()) throw Stopped{};
    for (int k = 0; k < m; ++k) work[first_free + k] = x.segment<3>(3 * k);
    const double f = trajectoryCost(work, first_free, last_free, dt, w, collision, grad);
    for (int k = 0; k < m; ++k) gx.segment<3>(3 * k) = grad[first_free + k];
    ++out.evaluations;
    if (f < out.cost) {  // keep the best iterate: the solver may throw later
      out.cost = f;
      out.control_points = work;
    }
    return f;
  };
  LBFGSpp::LBFGSParam<double>
      param;  // the solver holds it by reference: it lives through minimize()
  param.m = 8;
  param.epsilon = 1e-6;
  param.epsilon_rel = 1e-6;
  param.past = 3;
  param.delta = 1e-6;
  param.max_iterations = max_iterations;
  param.max_linesearch = 40;
  LBFGSpp::LBFGSSolver<double, LBFGSpp::LineSearchBacktracking> solver(param);
  Eigen::VectorXd x(3 * m);
  for (int k = 0; k < m; ++k) x.segment<3>(3 * k) = q[first_free + k];
  double fx = 0.0;
  try {
    const int iterations = solver.minimize(objective, x, fx);
    out.stopped = iterations >= max_iterations ? "iterations" : "converged";
  } catch (const Stopped&) {
    out.stopped = "time limit";
  } catch (const std::exception& e) {
    out.stopped = std::string("line search: ") + e.what();
  }
  return out;
}

}  // namespace tensegrone::aerial
