#include "tensegrone/roadmap/uvd.hpp"

#include <algorithm>
#include <cmath>

namespace tensegrone::roadmap {
namespace {

// Number of steps of size `delta` that cover [0, 1] (at least one).
int stepsOf(double delta) { return std::max(1, static_cast<int>(std::ceil(1.0 / delta - 1e-9))); }

}  // namespace

Vec3 pointAtFraction(const Polyline& polyline, double s) {
  const double total = polylineLength(polyline);
  if (total <= 0.0 || polyline.size() == 1) return polyline.front();
  double remaining = std::clamp(s, 0.0, 1.0) * total;
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const double piece = (polyline[i] - polyline[i - 1]).norm();
    if (remaining <= piece && piece > 0.0) {
      return polyline[i - 1] + (polyline[i] - polyline[i - 1]) * (remaining / piece);
    }
    remaining -= piece;
  }
  return polyline.back();
}

// Alg. 4 (UVD Able), lines 6-13.
bool uvdDeformable(const Polyline& path1, const Polyline& path2, const FreeMargin& free,
                   double delta_t, double delta_c) {
  const int nt = stepsOf(delta_t);
  const int nc = stepsOf(delta_c);
  // The check lines in the middle of the paths are the likeliest to be blocked: test them first
  // (the answer does not depend on the order).
  for (int k = 0; k <= nt; ++k) {
    const int i = (nt / 2 + k) % (nt + 1);
    const double t = static_cast<double>(i) / nt;
    const Vec3 a = pointAtFraction(path1, t);
    const Vec3 b = pointAtFraction(path2, t);
    const double step = (b - a).norm() / nc;  // distance between consecutive points of the line
    for (int j = 0; j <= nc;) {
      const double margin = free(a + (b - a) * (static_cast<double>(j) / nc));
      if (margin < 0.0) return false;
      if (step <= 0.0) break;  // the check line is a single point
      j += 1 + static_cast<int>(std::min(margin / step, static_cast<double>(nc)));
    }
  }
  return true;
}

}  // namespace tensegrone::roadmap
