// Exact signed distances of the four shapes. Flat-topped shapes are extrusions of a footprint F
// over [z0, z1]: outside, the distance is |(d_F, d_I)| over the positive parts; inside, max(d_F,
// d_I).
#include "tensegrone/world/shapes.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tensegrone/world/detail/footprint.hpp"

namespace tensegrone::world {
namespace detail {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

/// Closest point on segment ab to q.
Vec2 closestOnSegment(const Vec2& a, const Vec2& b, const Vec2& q) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  if (len2 <= 0.0) return a;
  const double t = std::clamp((q - a).dot(ab) / len2, 0.0, 1.0);
  return a + t * ab;
}

double cross(const Vec2& a, const Vec2& b) { return a.x() * b.y() - a.y() * b.x(); }

/// Segment-segment distance in the plane (0 when they meet).
double segmentGap(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const double d1 = cross(b - a, c - a), d2 = cross(b - a, d - a);
  const double d3 = cross(d - c, a - c), d4 = cross(d - c, b - c);
  if (((d1 > 0 && d2 < 0) || (d1 < 0 && d2 > 0)) && ((d3 > 0 && d4 < 0) || (d3 < 0 && d4 > 0))) {
    return 0.0;
  }
  return std::min({(closestOnSegment(c, d, a) - a).norm(), (closestOnSegment(c, d, b) - b).norm(),
                   (closestOnSegment(a, b, c) - c).norm(), (closestOnSegment(a, b, d) - d).norm()});
}

/// Even-odd crossing test.
bool insidePolygon(const std::vector<Vec2>& poly, const Vec2& q) {
  bool in = false;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > q.y()) != (b.y() > q.y())) {
      const double x = a.x() + (q.y() - a.y()) * (b.x() - a.x()) / (b.y() - a.y());
      if (q.x() < x) in = !in;
    }
  }
  return in;
}

Planar rectangleDistance(const Vec2& half, const Vec2& q) {
  const Vec2 a = q.cwiseAbs() - half;
  Planar out;
  if (a.x() > 0.0 || a.y() > 0.0) {
    out.closest = q.cwiseMax(-half).cwiseMin(half);
    out.distance = (q - out.closest).norm();
  } else {
    out.closest = q;
    if (a.x() > a.y()) {
      out.closest.x() = std::copysign(half.x(), q.x());
    } else {
      out.closest.y() = std::copysign(half.y(), q.y());
    }
    out.distance = std::max(a.x(), a.y());
  }
  return out;
}

Planar boxFootprint(const Obstacle& o, const Rotation2& r, const Vec2& xy) {
  const Vec2 d = xy - o.center.head<2>();
  const Vec2 local(r.c * d.x() + r.s * d.y(), -r.s * d.x() + r.c * d.y());
  Planar out = rectangleDistance(0.5 * o.size.head<2>(), local);
  const Vec2 l = out.closest;
  out.closest = o.center.head<2>() + Vec2(r.c * l.x() - r.s * l.y(), r.s * l.x() + r.c * l.y());
  return out;
}

Planar circleFootprint(const Vec2& center, double radius, const Vec2& xy) {
  const Vec2 d = xy - center;
  const double n = d.norm();
  const Vec2 dir = n > 0.0 ? Vec2(d / n) : Vec2(1.0, 0.0);
  return {n - radius, center + radius * dir};
}

DistanceResult sphereDistance(const Obstacle& o, const Vec3& p) {
  const Vec3 d = p - o.center;
  const double n = d.norm();
  const Vec3 dir = n > 0.0 ? Vec3(d / n) : Vec3(1.0, 0.0, 0.0);
  return {n - o.radius, o.center + o.radius * dir};
}

/// Combines the footprint's distance with the z interval's (exact for a vertical extrusion).
DistanceResult extrude(const Planar& f, const Vec3& p, double z0, double z1) {
  const double dz = std::max(z0 - p.z(), p.z() - z1);
  const double zc = std::clamp(p.z(), z0, z1);
  DistanceResult out;
  if (f.distance > 0.0 && dz > 0.0) {
    out.distance = std::hypot(f.distance, dz);
    out.closest = Vec3(f.closest.x(), f.closest.y(), zc);
  } else if (f.distance > 0.0 || (dz <= 0.0 && f.distance >= dz)) {
    out.distance = f.distance;
    out.closest = Vec3(f.closest.x(), f.closest.y(), p.z());
  } else if (dz > 0.0) {
    out.distance = dz;
    out.closest = Vec3(p.x(), p.y(), zc);
  } else {
    out.distance = dz;
    out.closest = Vec3(p.x(), p.y(), (p.z() - z0 < z1 - p.z()) ? z0 : z1);
  }
  return out;
}

}  // namespace

Rotation2 Rotation2::of(const Obstacle& o) {
  if (o.type != ShapeType::kBox || o.yaw_deg == 0.0) return {};
  const double a = deg2rad(o.yaw_deg);
  return {std::cos(a), std::sin(a)};
}

double zBottom(const Obstacle& o) {
  switch (o.type) {
    case ShapeType::kBox:
      return o.center.z() - 0.5 * o.size.z();
    case ShapeType::kSphere:
      return o.center.z() - o.radius;
    default:
      return o.z_min;
  }
}

double zTop(const Obstacle& o) {
  switch (o.type) {
    case ShapeType::kBox:
      return o.center.z() + 0.5 * o.size.z();
    case ShapeType::kSphere:
      return o.center.z() + o.radius;
    default:
      return o.z_max;
  }
}

Planar polygonSignedDistance(const std::vector<Vec2>& poly, const Vec2& q) {
  Planar out;
  double best = kInf;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2 c = closestOnSegment(poly[j], poly[i], q);
    const double d2 = (c - q).squaredNorm();
    if (d2 < best) {
      best = d2;
      out.closest = c;
    }
  }
  out.distance = std::sqrt(best);
  if (insidePolygon(poly, q)) out.distance = -out.distance;
  return out;
}

Planar footprintDistance(const Obstacle& o, const Rotation2& r, const Vec2& xy) {
  switch (o.type) {
    case ShapeType::kBox:
      return boxFootprint(o, r, xy);
    case ShapeType::kCylinder:
      return circleFootprint(o.center.head<2>(), o.radius, xy);
    default:
      return polygonSignedDistance(o.polygon, xy);
  }
}

DistanceResult signedDistance(const Obstacle& o, const Rotation2& r, const Vec3& p) {
  if (o.type == ShapeType::kSphere) return sphereDistance(o, p);
  return extrude(footprintDistance(o, r, p.head<2>()), p, zBottom(o), zTop(o));
}

std::vector<Vec2> boxCorners(const Obstacle& o) {
  const Rotation2 r = Rotation2::of(o);
  const Vec2 h = 0.5 * o.size.head<2>();
  std::vector<Vec2> out;
  for (const Vec2& l :
       {Vec2(-h.x(), -h.y()), Vec2(h.x(), -h.y()), Vec2(h.x(), h.y()), Vec2(-h.x(), h.y())}) {
    out.push_back(o.center.head<2>() + Vec2(r.c * l.x() - r.s * l.y(), r.s * l.x() + r.c * l.y()));
  }
  return out;
}

void footprintRow(const Obstacle& o, double y, std::vector<std::pair<double, double>>& out) {
  if (o.type == ShapeType::kSphere) return;
  if (o.type == ShapeType::kCylinder) {
    const double dy = y - o.center.y();
    if (std::abs(dy) >= o.radius) return;
    const double w = std::sqrt(o.radius * o.radius - dy * dy);
    out.emplace_back(o.center.x() - w, o.center.x() + w);
    return;
  }
  const std::vector<Vec2> corners = o.type == ShapeType::kBox ? boxCorners(o) : std::vector<Vec2>{};
  const std::vector<Vec2>& poly = o.type == ShapeType::kBox ? corners : o.polygon;
  std::vector<double> xs;
  for (std::size_t i = 0, j = poly.size() - 1; i < poly.size(); j = i++) {
    const Vec2& a = poly[i];
    const Vec2& b = poly[j];
    if ((a.y() > y) != (b.y() > y)) {
      xs.push_back(a.x() + (y - a.y()) * (b.x() - a.x()) / (b.y() - a.y()));
    }
  }
  std::sort(xs.begin(), xs.end());
  for (std::size_t i = 0; i + 1 < xs.size(); i += 2) out.emplace_back(xs[i], xs[i + 1]);
}

std::pair<double, double> footprintYRange(const Obstacle& o) {
  const Aabb b = boundingBox(o);
  return {b.min.y(), b.max.y()};
}

double footprintGap(const Obstacle& a, const Obstacle& b) {
  if (a.type == ShapeType::kCylinder && b.type == ShapeType::kCylinder) {
    return std::max(0.0, (a.center - b.center).head<2>().norm() - a.radius - b.radius);
  }
  if (b.type == ShapeType::kCylinder) return footprintGap(b, a);
  const std::vector<Vec2> pb = b.type == ShapeType::kBox ? boxCorners(b) : b.polygon;
  if (a.type == ShapeType::kCylinder) {
    return std::max(0.0, polygonSignedDistance(pb, a.center.head<2>()).distance - a.radius);
  }
  const std::vector<Vec2> pa = a.type == ShapeType::kBox ? boxCorners(a) : a.polygon;
  if (insidePolygon(pb, pa[0]) || insidePolygon(pa, pb[0])) return 0.0;
  double gap = kInf;
  for (std::size_t i = 0, j = pa.size() - 1; i < pa.size(); j = i++) {
    for (std::size_t k = 0, l = pb.size() - 1; k < pb.size(); l = k++) {
      gap = std::min(gap, segmentGap(pa[j], pa[i], pb[l], pb[k]));
    }
  }
  return gap;
}

}  // namespace detail

DistanceResult signedDistance(const Obstacle& o, const Vec3& p) {
  return detail::signedDistance(o, detail::Rotation2::of(o), p);
}

PreparedObstacle::PreparedObstacle(const Obstacle& o)
    : o_(o), z0_(detail::zBottom(o)), z1_(detail::zTop(o)) {
  const detail::Rotation2 r = detail::Rotation2::of(o);
  c_ = r.c;
  s_ = r.s;
}

DistanceResult PreparedObstacle::signedDistance(const Vec3& p) const {
  return detail::signedDistance(o_, detail::Rotation2{c_, s_}, p);
}

// The branches of extrude() without the closest point: outside both the footprint and the z range
// the distance is their hypotenuse, else the larger of the two.
double PreparedObstacle::distance(const Vec3& p) const {
  double f = 0.0;
  switch (o_.type) {
    case ShapeType::kSphere:
      return (p - o_.center).norm() - o_.radius;
    case ShapeType::kCylinder:
      f = (p.head<2>() - o_.center.head<2>()).norm() - o_.radius;
      break;
    case ShapeType::kBox: {
      const Vec2 d = p.head<2>() - o_.center.head<2>();
      const Vec2 a = Vec2(c_ * d.x() + s_ * d.y(), -s_ * d.x() + c_ * d.y()).cwiseAbs() -
                     0.5 * o_.size.head<2>();
      f = (a.x() > 0.0 || a.y() > 0.0) ? a.cwiseMax(0.0).norm() : std::max(a.x(), a.y());
      break;
    }
    case ShapeType::kPrism:
      f = detail::polygonSignedDistance(o_.polygon, p.head<2>()).distance;
      break;
  }
  const double dz = std::max(z0_ - p.z(), p.z() - z1_);
  return (f > 0.0 && dz > 0.0) ? std::hypot(f, dz) : std::max(f, dz);
}

Aabb boundingBox(const Obstacle& o) {
  Aabb b;
  b.min.z() = detail::zBottom(o);
  b.max.z() = detail::zTop(o);
  if (o.type == ShapeType::kSphere || o.type == ShapeType::kCylinder) {
    b.min.head<2>() = o.center.head<2>().array() - o.radius;
    b.max.head<2>() = o.center.head<2>().array() + o.radius;
    return b;
  }
  if (o.type == ShapeType::kBox) {
    const detail::Rotation2 r = detail::Rotation2::of(o);
    const Vec2 h = 0.5 * o.size.head<2>();
    const Vec2 e(std::abs(r.c) * h.x() + std::abs(r.s) * h.y(),
                 std::abs(r.s) * h.x() + std::abs(r.c) * h.y());
    b.min.head<2>() = o.center.head<2>() - e;
    b.max.head<2>() = o.center.head<2>() + e;
    return b;
  }
  b.min.head<2>() = o.polygon.front();
  b.max.head<2>() = o.polygon.front();
  for (const Vec2& v : o.polygon) {
    b.min.head<2>() = b.min.head<2>().cwiseMin(v);
    b.max.head<2>() = b.max.head<2>().cwiseMax(v);
  }
  return b;
}

double topHeight(const Obstacle& o) {
  if (o.type == ShapeType::kSphere) return std::numeric_limits<double>::quiet_NaN();
  return detail::zTop(o);
}

double footprintSignedDistance(const Obstacle& o, const Vec2& xy) {
  if (o.type == ShapeType::kSphere) return detail::kInf;
  return detail::footprintDistance(o, detail::Rotation2::of(o), xy).distance;
}

double footprintArea(const Obstacle& o) {
  switch (o.type) {
    case ShapeType::kBox:
      return o.size.x() * o.size.y();
    case ShapeType::kCylinder:
      return kPi * o.radius * o.radius;
    case ShapeType::kSphere:
      return 0.0;
    case ShapeType::kPrism:
      break;
  }
  double twice = 0.0;  // shoelace formula
  for (std::size_t i = 0, j = o.polygon.size() - 1; i < o.polygon.size(); j = i++) {
    twice += detail::cross(o.polygon[j], o.polygon[i]);
  }
  return 0.5 * std::abs(twice);
}

}  // namespace tensegrone::world
