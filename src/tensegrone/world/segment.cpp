// Exact segment-versus-obstacle tests. Every shape reduces to segments against axis-aligned boxes
// (a box in its yawed frame, a prism's side faces as zero-width boxes in each edge's frame), except
// the sphere (point-segment distance) and the cylinder (certified convex minimisation).
#include "tensegrone/world/detail/segment.hpp"

#include <algorithm>
#include <cmath>

#include "tensegrone/world/detail/footprint.hpp"

namespace tensegrone::world::detail {
namespace {

double pointBoxDistanceSquared(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).squaredNorm();
}

/// A distance keeps the clearance: at least it, or, with clearance 0, strictly outside.
bool keeps(double distance, double clearance) {
  return clearance > 0.0 ? distance >= clearance : distance > 0.0;
}
bool keepsSquared(double squared, double clearance) {
  return clearance > 0.0 ? squared >= clearance * clearance : squared > 0.0;
}

/// The box's yawed frame: x along the box's first side, origin at its centre.
Vec3 toBoxFrame(const PreparedObstacle& o, const Vec3& p) {
  const Vec3 d = p - o.obstacle().center;
  const double c = o.cosYaw(), s = o.sinYaw();
  return {c * d.x() + s * d.y(), -s * d.x() + c * d.y(), d.z()};
}

bool boxClear(const PreparedObstacle& o, const Vec3& a, const Vec3& b, double clearance) {
  const Vec3 la = toBoxFrame(o, a), lb = toBoxFrame(o, b);
  const Vec3 h = 0.5 * o.obstacle().size;
  if (segmentMissesBox(la, lb, -h, h, clearance)) return true;
  return keepsSquared(segmentBoxDistanceSquared(la, lb, -h, h), clearance);
}

bool sphereClear(const PreparedObstacle& o, const Vec3& a, const Vec3& b, double clearance) {
  const Vec3 d = b - a;
  const Vec3& c = o.obstacle().center;
  const double len2 = d.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((c - a).dot(d) / len2, 0.0, 1.0) : 0.0;
  return keeps((a + t * d - c).norm() - o.obstacle().radius, clearance);
}

/// The t range where the segment's height lies in [z0, z1], intersected with [0, 1]; false when
/// empty.
bool heightRange(const Vec3& a, const Vec3& b, double z0, double z1, double& t0, double& t1) {
  const double dz = b.z() - a.z();
  if (dz == 0.0) {
    t0 = 0.0;
    t1 = 1.0;
    return a.z() >= z0 && a.z() <= z1;
  }
  const double u = (z0 - a.z()) / dz, v = (z1 - a.z()) / dz;
  t0 = std::max(0.0, std::min(u, v));
  t1 = std::min(1.0, std::max(u, v));
  return t0 <= t1;
}

// A prism is the union over its outline's edges of vertical rectangles (edge x [z0, z1]) plus its
// caps: the distance outside is the least over the rectangles, or the height above (below) the cap
// when the point stands over the footprint. Where the segment's height is within the clearance of
// [z0, z1] it crosses the outline only nearer than the clearance to a rectangle, so, once every
// rectangle is far enough, that part lies wholly over or wholly beside the footprint.
bool prismClear(const PreparedObstacle& o, const Vec3& a, const Vec3& b, double clearance) {
  const std::vector<Vec2>& poly = o.obstacle().polygon;
  const double z0 = o.zBottom(), z1 = o.zTop();
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 edge = poly[i] - poly[j];
    const double length = edge.norm();
    if (length <= 0.0) continue;
    const Vec2 e = edge / length;
    const auto local = [&](const Vec3& p) {
      const Vec2 q = p.head<2>() - poly[j];
      return Vec3(e.dot(q), e.x() * q.y() - e.y() * q.x(), p.z());
    };
    const Vec3 la = local(a), lb = local(b);
    const Vec3 lo(0.0, 0.0, z0), hi(length, 0.0, z1);
    if (segmentMissesBox(la, lb, lo, hi, clearance)) continue;
    if (!keepsSquared(segmentBoxDistanceSquared(la, lb, lo, hi), clearance)) return false;
  }
  double t0 = 0.0, t1 = 0.0;
  if (!heightRange(a, b, z0 - clearance, z1 + clearance, t0, t1)) return true;
  const Vec3 mid = a + 0.5 * (t0 + t1) * (b - a);
  return polygonSignedDistance(poly, mid.head<2>()).distance > 0.0;
}

// The signed distance to a convex shape is convex along a segment and |b - a|-Lipschitz in t:
// golden-section search keeps a bracket of the minimiser, and the least value found minus the
// Lipschitz constant times the bracket's width bounds the minimum from below.
bool cylinderClear(const PreparedObstacle& o, const Vec3& a, const Vec3& b, double clearance) {
  const Vec2 c = o.obstacle().center.head<2>();
  const Vec2 d2 = (b - a).head<2>();
  const double len2 = d2.squaredNorm();
  const double tr = len2 > 0.0 ? std::clamp((c - a.head<2>()).dot(d2) / len2, 0.0, 1.0) : 0.0;
  const double radial = (a.head<2>() + tr * d2 - c).norm() - o.obstacle().radius;
  if (keeps(radial, clearance)) return true;  // farther than that from the axis everywhere
  const Vec3 d = b - a;
  const double lipschitz = d.norm();
  const auto f = [&](double t) { return o.distance(a + t * d); };
  if (!keeps(f(0.0), clearance) || !keeps(f(1.0), clearance)) return false;
  constexpr double kGolden = 0.6180339887498949;
  double lo = 0.0, hi = 1.0;
  double x1 = hi - kGolden * (hi - lo), x2 = lo + kGolden * (hi - lo);
  double f1 = f(x1), f2 = f(x2);
  for (;;) {
    if (!keeps(f1, clearance) || !keeps(f2, clearance)) return false;
    const double slack = lipschitz * (hi - lo);
    if (keeps(std::min(f1, f2) - slack, clearance) || slack <= kSegmentTolerance) return true;
    if (f1 < f2) {
      hi = x2;
      x2 = x1;
      f2 = f1;
      x1 = hi - kGolden * (hi - lo);
      f1 = f(x1);
    } else {
      lo = x1;
      x1 = x2;
      f1 = f2;
      x2 = lo + kGolden * (hi - lo);
      f2 = f(x2);
    }
  }
}

}  // namespace

double segmentBoxDistanceSquared(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi) {
  const Vec3 d = b - a;
  double ts[8];
  int n = 0;
  ts[n++] = 0.0;
  for (int i = 0; i < 3; ++i) {
    if (d[i] == 0.0) continue;
    for (const double plane : {lo[i], hi[i]}) {
      const double t = (plane - a[i]) / d[i];
      if (!(t > 0.0 && t < 1.0)) continue;
      int k = n++;  // insertion keeps ts sorted (at most 8 entries)
      for (; ts[k - 1] > t; --k) ts[k] = ts[k - 1];
      ts[k] = t;
    }
  }
  ts[n++] = 1.0;
  double best = std::min(pointBoxDistanceSquared(a, lo, hi), pointBoxDistanceSquared(b, lo, hi));
  for (int k = 0; k + 1 < n; ++k) {
    const double t0 = ts[k], t1 = ts[k + 1];
    if (t1 <= t0) continue;
    // On this piece each coordinate is below, inside or above its range throughout: the squared
    // distance is a sum of squares of linear functions alpha + beta t.
    const Vec3 mid = a + 0.5 * (t0 + t1) * d;
    double quadratic = 0.0, linear = 0.0;  // sum beta^2, sum alpha beta
    for (int i = 0; i < 3; ++i) {
      if (mid[i] < lo[i]) {
        quadratic += d[i] * d[i];
        linear += (lo[i] - a[i]) * -d[i];
      } else if (mid[i] > hi[i]) {
        quadratic += d[i] * d[i];
        linear += (a[i] - hi[i]) * d[i];
      }
    }
    const double t = quadratic > 0.0 ? std::clamp(-linear / quadratic, t0, t1) : 0.5 * (t0 + t1);
    best = std::min(best, pointBoxDistanceSquared(a + t * d, lo, hi));
  }
  return best;
}

bool segmentMissesBox(const Vec3& a, const Vec3& b, const Vec3& lo, const Vec3& hi, double margin) {
  const Vec3 d = b - a;
  double t0 = 0.0, t1 = 1.0;
  for (int i = 0; i < 3; ++i) {
    const double l = lo[i] - margin, h = hi[i] + margin;
    if (d[i] == 0.0) {
      if (a[i] < l || a[i] > h) return true;
      continue;
    }
    const double u = (l - a[i]) / d[i], v = (h - a[i]) / d[i];
    t0 = std::max(t0, std::min(u, v));
    t1 = std::min(t1, std::max(u, v));
    if (t0 > t1) return true;
  }
  return false;
}

bool segmentClearOf(const PreparedObstacle& o, const Vec3& a, const Vec3& b, double clearance) {
  switch (o.obstacle().type) {
    case ShapeType::kBox:
      return boxClear(o, a, b, clearance);
    case ShapeType::kSphere:
      return sphereClear(o, a, b, clearance);
    case ShapeType::kCylinder:
      return cylinderClear(o, a, b, clearance);
    case ShapeType::kPrism:
      return prismClear(o, a, b, clearance);
  }
  return false;
}

}  // namespace tensegrone::world::detail
