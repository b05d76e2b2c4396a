#include "tensegrone/generate/layout.hpp"

#include <algorithm>
#include <cmath>

namespace tensegrone::generate {
namespace {

double pointSegmentDistance(const Vec2& p, const Vec2& a, const Vec2& b) {
  const Vec2 ab = b - a;
  const double len2 = ab.squaredNorm();
  const double t = len2 > 0.0 ? std::clamp((p - a).dot(ab) / len2, 0.0, 1.0) : 0.0;
  return (a + t * ab - p).norm();
}

double polylineDistance(const Vec2& p, const std::vector<Vec2>& line) {
  if (line.size() == 1) return (p - line[0]).norm();
  double d = INFINITY;
  for (std::size_t i = 0; i + 1 < line.size(); ++i) {
    d = std::min(d, pointSegmentDistance(p, line[i], line[i + 1]));
  }
  return d;
}

}  // namespace

std::pair<Vec2, double> footprintCircle(const Obstacle& o) {
  if (o.type == ShapeType::kBox) return {o.center.head<2>(), 0.5 * o.size.head<2>().norm()};
  if (o.type != ShapeType::kPrism) return {o.center.head<2>(), o.radius};
  Vec2 c = Vec2::Zero();
  for (const Vec2& p : o.polygon) c += p;
  c /= static_cast<double>(o.polygon.size());
  double r = 0.0;
  for (const Vec2& p : o.polygon) r = std::max(r, (p - c).norm());
  return {c, r};
}

void Layout::keepClear(std::vector<Vec2> polyline, double half_width) {
  keep_.push_back(KeepClear{std::move(polyline), half_width});
}

void Layout::protectTop(int k) {
  const auto [c, r] = footprintCircle(s_.world.obstacles[k]);
  keepClear({c}, r);
}

bool Layout::fits(const Obstacle& o) const {
  const auto [c, r] = footprintCircle(o);
  for (const KeepClear& k : keep_) {
    if (polylineDistance(c, k.polyline) - r < k.half_width) return false;
  }
  return true;
}

void Layout::scatter(int count, const std::function<Obstacle()>& draw) {
  int placed = 0;
  for (int tries = 0; placed < count && tries < 50 * count; ++tries) {
    Obstacle o = draw();
    if (!fits(o)) continue;
    s_.world.obstacles.push_back(std::move(o));
    ++placed;
  }
}

Vec2 Layout::randomCentre(double margin) {
  const Aabb& b = s_.world.bounds;
  // Draws in named locals, last coordinate first: argument order is unspecified in C++ and the
  // same seed must give the same plan from every compiler (gcc's order kept, goldens unchanged).
  const double y = rng_.uniform(b.min.y() + margin, b.max.y() - margin);
  const double x = rng_.uniform(b.min.x() + margin, b.max.x() - margin);
  return Vec2(x, y);
}

Obstacle Layout::box(double wmin, double wmax, double hmin, double hmax) {
  Obstacle o;
  o.type = ShapeType::kBox;
  const double h = rng_.uniform(hmin, hmax);  // last first: see randomCentre
  const double wy = rng_.uniform(wmin, wmax);
  const double wx = rng_.uniform(wmin, wmax);
  o.size = Vec3(wx, wy, h);
  o.yaw_deg = std::floor(rng_.uniform(0.0, 90.0));
  const Vec2 c = randomCentre(0.5 * o.size.head<2>().norm());
  o.center = Vec3(c.x(), c.y(), s_.world.bounds.min.z() + 0.5 * o.size.z());
  o.top_rollable = true;
  return o;
}

const Obstacle& Layout::placePlateau(double wmin, double wmax, double hmin, double hmax,
                                     double away) {
  Obstacle o = box(wmin, wmax, hmin, hmax);
  while ((o.center.head<2>() - s_.start.position).norm() < away) {
    o = box(wmin, wmax, hmin, hmax);
  }
  s_.world.obstacles.push_back(o);
  return s_.world.obstacles.back();
}

Obstacle Layout::tree(double rmin, double rmax) {
  Obstacle o;
  o.type = ShapeType::kCylinder;
  o.radius = rng_.uniform(rmin, rmax);
  const Vec2 c = randomCentre(o.radius);
  o.center = Vec3(c.x(), c.y(), 0.0);
  o.z_min = s_.world.bounds.min.z();
  o.z_max = s_.world.bounds.max.z();
  return o;
}

Obstacle Layout::building(double wmin, double wmax, double hmin, double hmax) {
  if (rng_.uniform01() < 0.7) return box(wmin, wmax, hmin, hmax);
  // A star-shaped prism: vertices at increasing angles around its centre, so it is simple.
  Obstacle o;
  o.type = ShapeType::kPrism;
  const double r = 0.5 * rng_.uniform(wmin, wmax);
  const int k = 5 + static_cast<int>(rng_.uniformInt(3));
  const Vec2 c = randomCentre(r);
  for (int i = 0; i < k; ++i) {
    const double a = 2.0 * kPi * (i + rng_.uniform(-0.3, 0.3)) / k;
    const double ri = r * rng_.uniform(0.5, 1.0);
    o.polygon.push_back(c + ri * Vec2(std::cos(a), std::sin(a)));
  }
  o.z_min = s_.world.bounds.min.z();
  o.z_max = o.z_min + rng_.uniform(hmin, hmax);
  o.top_rollable = true;
  return o;
}

Vec2 Layout::pointOnTop(const Obstacle& b, double margin) {
  const double hx = std::max(0.0, 0.5 * b.size.x() - margin);
  const double hy = std::max(0.0, 0.5 * b.size.y() - margin);
  const double ly = rng_.uniform(-hy, hy);  // last first: see randomCentre
  const double lx = rng_.uniform(-hx, hx);
  const Vec2 local(lx, ly);
  const double yaw = deg2rad(b.yaw_deg);
  return b.center.head<2>() + Eigen::Rotation2Dd(yaw) * local;
}

}  // namespace tensegrone::generate
