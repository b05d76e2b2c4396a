#include "tensegrone/verify/detail/polygon_check.hpp"

#include <cmath>

namespace tensegrone::verify {
namespace {

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a.x() - o.x()) * (b.y() - o.y()) - (a.y() - o.y()) * (b.x() - o.x());
}

int sign(double v) { return (v > 0.0) - (v < 0.0); }

bool onSegment(const Vec2& a, const Vec2& b, const Vec2& p) {
  return std::min(a.x(), b.x()) <= p.x() && p.x() <= std::max(a.x(), b.x()) &&
         std::min(a.y(), b.y()) <= p.y() && p.y() <= std::max(a.y(), b.y());
}

// Closed segments ab and cd share a point (orientation tests, touching included).
bool segmentsMeet(const Vec2& a, const Vec2& b, const Vec2& c, const Vec2& d) {
  const int d1 = sign(cross(c, d, a)), d2 = sign(cross(c, d, b));
  const int d3 = sign(cross(a, b, c)), d4 = sign(cross(a, b, d));
  if (d1 * d2 < 0 && d3 * d4 < 0) return true;
  return (d1 == 0 && onSegment(c, d, a)) || (d2 == 0 && onSegment(c, d, b)) ||
         (d3 == 0 && onSegment(a, b, c)) || (d4 == 0 && onSegment(a, b, d));
}

double signedArea(const std::vector<Vec2>& p) {
  double a = 0.0;
  for (std::size_t i = 0; i < p.size(); ++i) {
    const Vec2& u = p[i];
    const Vec2& v = p[(i + 1) % p.size()];
    a += u.x() * v.y() - v.x() * u.y();
  }
  return 0.5 * a;
}

// Adjacent edges (a, b) and (b, c) fold back onto each other.
bool foldsBack(const Vec2& a, const Vec2& b, const Vec2& c) {
  return cross(a, b, c) == 0.0 && (a - b).dot(c - b) > 0.0;
}

}  // namespace

std::string polygonProblem(const std::vector<Vec2>& p) {
  const std::size_t n = p.size();
  for (std::size_t i = 0; i < n; ++i) {
    if (p[i] == p[(i + 1) % n]) {
      return "degenerate polygon: vertex " + std::to_string((i + 1) % n) + " repeats vertex " +
             std::to_string(i);
    }
  }
  bool collinear = true;
  for (std::size_t k = 2; k < n; ++k) collinear = collinear && cross(p[0], p[1], p[k]) == 0.0;
  if (collinear) return "degenerate polygon: all its vertices lie on one line";
  for (std::size_t i = 0; i < n; ++i) {
    if (foldsBack(p[i], p[(i + 1) % n], p[(i + 2) % n])) {
      return "self-intersecting polygon: edges " + std::to_string(i) + " and " +
             std::to_string((i + 1) % n) + " overlap";
    }
    for (std::size_t j = i + 2; j < n; ++j) {
      if (i == 0 && j == n - 1) continue;  // adjacent through the closing edge
      if (segmentsMeet(p[i], p[i + 1], p[j], p[(j + 1) % n])) {
        return "self-intersecting polygon: edges " + std::to_string(i) + " and " +
               std::to_string(j) + " meet";
      }
    }
  }
  if (std::abs(signedArea(p)) < 1e-9) return "degenerate polygon: its area is zero";
  return "";
}

}  // namespace tensegrone::verify
