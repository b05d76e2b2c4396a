// Distance from a point to the boundary of a union of footprints (for World::diskOnSurface).
// The union's boundary is made of the pieces of each footprint's outline that no other footprint
// covers. Each outline element (polygon edge or circle) is split where it meets another outline,
// and a piece is boundary when the point just outside its middle lies in no other footprint.
#include "tensegrone/world/detail/union_boundary.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tensegrone/world/detail/footprint.hpp"

namespace tensegrone::world::detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();
/// How far outside a piece its cover is tested: above the 1e-6 m at which footprints touch, so a
/// seam between touching tops counts as covered.
constexpr double kOutside = 2e-6;

struct Outline {
  bool circle = false;
  Vec2 center = Vec2::Zero();
  double radius = 0.0;
  std::vector<Vec2> poly;  ///< counter-clockwise
};

Outline outlineOf(const Obstacle& o) {
  Outline out;
  if (o.type == ShapeType::kCylinder) {
    out.circle = true;
    out.center = o.center.head<2>();
    out.radius = o.radius;
    return out;
  }
  out.poly = o.type == ShapeType::kBox ? boxCorners(o) : o.polygon;
  double twice = 0.0;
  for (std::size_t i = 0, j = out.poly.size() - 1; i < out.poly.size(); j = i++) {
    twice += out.poly[j].x() * out.poly[i].y() - out.poly[j].y() * out.poly[i].x();
  }
  if (twice < 0.0) std::reverse(out.poly.begin(), out.poly.end());
  return out;
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Parameters t in (0, 1) where segment a + t (b - a) meets outline o (crossings, touching
/// vertices).
void segmentSplits(const Vec2& a, const Vec2& b, const Outline& o, std::vector<double>& ts) {
  const Vec2 d = b - a;
  if (o.circle) {
    const Vec2 f = a - o.center;
    const double A = d.squaredNorm(), B = 2 * f.dot(d), C = f.squaredNorm() - o.radius * o.radius;
    const double disc = B * B - 4 * A * C;
    if (disc < 0 || A <= 0) return;
    for (double s : {-1.0, 1.0}) ts.push_back((-B + s * std::sqrt(disc)) / (2 * A));
    return;
  }
  for (std::size_t i = 0, j = o.poly.size() - 1; i < o.poly.size(); j = i++) {
    const Vec2 c = o.poly[j], e = o.poly[i] - o.poly[j];
    const double den = cross(d, e);
    if (den != 0.0) {
      const double t = cross(c - a, e) / den, u = cross(c - a, d) / den;
      if (u >= 0 && u <= 1) ts.push_back(t);
    }
    if (d.squaredNorm() > 0) ts.push_back((o.poly[i] - a).dot(d) / d.squaredNorm());  // vertices
  }
}

/// Angles where circle (c, r) meets outline o.
void circleSplits(const Vec2& c, double r, const Outline& o, std::vector<double>& th) {
  auto angleOf = [&](const Vec2& p) { th.push_back(std::atan2(p.y() - c.y(), p.x() - c.x())); };
  if (o.circle) {
    const Vec2 d = o.center - c;
    const double n = d.norm();
    if (n <= 0 || n > r + o.radius || n < std::abs(r - o.radius)) return;
    const double a = (r * r - o.radius * o.radius + n * n) / (2 * n);
    const double h = std::sqrt(std::max(0.0, r * r - a * a));
    const Vec2 m = c + a * d / n, perp(-d.y() / n, d.x() / n);
    angleOf(m + h * perp);
    angleOf(m - h * perp);
    return;
  }
  Outline self;
  self.circle = true;
  self.center = c;
  self.radius = r;
  for (std::size_t i = 0, j = o.poly.size() - 1; i < o.poly.size(); j = i++) {
    std::vector<double> ts;
    segmentSplits(o.poly[j], o.poly[i], self, ts);
    for (double t : ts)
      if (t >= 0 && t <= 1) angleOf(o.poly[j] + t * (o.poly[i] - o.poly[j]));
  }
}

bool coveredByOthers(const std::vector<const Obstacle*>& fps, std::size_t self, const Vec2& q) {
  for (std::size_t k = 0; k < fps.size(); ++k) {
    if (k != self && footprintDistance(*fps[k], Rotation2::of(*fps[k]), q).distance <= 0.0)
      return true;
  }
  return false;
}

Vec2 closestOnSegment(const Vec2& a, const Vec2& b, const Vec2& q) {
  const Vec2 d = b - a;
  const double l2 = d.squaredNorm();
  return l2 > 0 ? Vec2(a + std::clamp((q - a).dot(d) / l2, 0.0, 1.0) * d) : a;
}

double polygonPieces(const std::vector<const Obstacle*>& fps, const std::vector<Outline>& outl,
                     std::size_t i, const Vec2& q) {
  double best = kInf;
  const std::vector<Vec2>& p = outl[i].poly;
  for (std::size_t e = 0; e < p.size(); ++e) {
    const Vec2 a = p[e], b = p[(e + 1) % p.size()];
    const Vec2 out = Vec2((b - a).y(), -(b - a).x()).normalized();  // right of a CCW edge
    std::vector<double> ts{0.0, 1.0};
    for (std::size_t k = 0; k < outl.size(); ++k)
      if (k != i) segmentSplits(a, b, outl[k], ts);
    std::sort(ts.begin(), ts.end());
    for (std::size_t s = 0; s + 1 < ts.size(); ++s) {
      const double t0 = std::max(ts[s], 0.0), t1 = std::min(ts[s + 1], 1.0);
      if (t1 <= t0) continue;
      const Vec2 mid = a + 0.5 * (t0 + t1) * (b - a);
      if (coveredByOthers(fps, i, mid + kOutside * out)) continue;
      best = std::min(best, (closestOnSegment(a + t0 * (b - a), a + t1 * (b - a), q) - q).norm());
    }
  }
  return best;
}

double circlePieces(const std::vector<const Obstacle*>& fps, const std::vector<Outline>& outl,
                    std::size_t i, const Vec2& q) {
  const Vec2 c = outl[i].center;
  const double r = outl[i].radius;
  std::vector<double> th{-kPi, kPi};
  for (std::size_t k = 0; k < outl.size(); ++k)
    if (k != i) circleSplits(c, r, outl[k], th);
  std::sort(th.begin(), th.end());
  const double q_angle = std::atan2(q.y() - c.y(), q.x() - c.x());
  double best = kInf;
  for (std::size_t s = 0; s + 1 < th.size(); ++s) {
    const double a0 = th[s], a1 = th[s + 1];
    if (a1 <= a0) continue;
    const double am = 0.5 * (a0 + a1);
    if (coveredByOthers(fps, i, c + (r + kOutside) * Vec2(std::cos(am), std::sin(am)))) continue;
    if (q_angle >= a0 && q_angle <= a1) {
      best = std::min(best, std::abs((q - c).norm() - r));
    } else {
      for (double a : {a0, a1})
        best = std::min(best, (c + r * Vec2(std::cos(a), std::sin(a)) - q).norm());
    }
  }
  return best;
}

}  // namespace

double distanceToUnionBoundary(const std::vector<const Obstacle*>& fps, const Vec2& q) {
  std::vector<Outline> outl;
  for (const Obstacle* o : fps) outl.push_back(outlineOf(*o));
  double best = kInf;
  for (std::size_t i = 0; i < fps.size(); ++i) {
    best = std::min(
        best, outl[i].circle ? circlePieces(fps, outl, i, q) : polygonPieces(fps, outl, i, q));
  }
  return best;
}

}  // namespace tensegrone::world::detail
