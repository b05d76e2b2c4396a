#include "tensegrone/roadmap/uvd.hpp"

#include <algorithm>
#include <cmath>

namespace tensegrone::roadmap {
namespace {

// Number of steps of size `delta` that cover [0, 1] (at least one).
int stepsOf(double delta) { return std::max(1, static_cast<int>(std::ceil(1.0 / delta - 1e-9))); }

/// A polyline with its cumulative arc lengths, for repeated point-at-fraction look-ups.
class ArcLength {
 public:
  explicit ArcLength(const Polyline& polyline) : polyline_(polyline), at_(polyline.size(), 0.0) {
    for (std::size_t i = 1; i < polyline.size(); ++i)
      at_[i] = at_[i - 1] + (polyline[i] - polyline[i - 1]).norm();
  }
  /// As pointAtFraction.
  Vec3 pointAt(double s) const {
    const double total = at_.back();
    if (total <= 0.0 || polyline_.size() == 1) return polyline_.front();
    const double length = std::clamp(s, 0.0, 1.0) * total;
    const auto it = std::lower_bound(at_.begin() + 1, at_.end(), length);
    if (it == at_.end()) return polyline_.back();
    const std::size_t i = static_cast<std::size_t>(it - at_.begin());
    const double piece = at_[i] - at_[i - 1];
    if (piece <= 0.0) return polyline_[i];
    return polyline_[i - 1] + (polyline_[i] - polyline_[i - 1]) * ((length - at_[i - 1]) / piece);
  }

 private:
  const Polyline& polyline_;
  std::vector<double> at_;
};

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

bool sampledLineFree(const Vec3& a, const Vec3& b, const FreeMargin& free, double delta_c) {
  const int nc = stepsOf(delta_c);
  const double step = (b - a).norm() / nc;  // distance between consecutive points of the line
  for (int j = 0; j <= nc;) {
    const double margin = free(a + (b - a) * (static_cast<double>(j) / nc));
    if (margin < 0.0) return false;
    if (step <= 0.0) break;  // the check line is a single point
    j += 1 + static_cast<int>(std::min(margin / step, static_cast<double>(nc)));
  }
  return true;
}

// Alg. 4 (UVD Able), lines 6-13.
bool uvdDeformableByLines(const Polyline& path1, const Polyline& path2, const CheckLine& line_free,
                          double delta_t) {
  const int nt = stepsOf(delta_t);
  const ArcLength arc1(path1);
  const ArcLength arc2(path2);
  // The check lines in the middle of the paths are the likeliest to be blocked: test them first
  // (the answer does not depend on the order).
  for (int k = 0; k <= nt; ++k) {
    const double t = static_cast<double>((nt / 2 + k) % (nt + 1)) / nt;
    if (!line_free(arc1.pointAt(t), arc2.pointAt(t))) return false;
  }
  return true;
}

bool uvdDeformable(const Polyline& path1, const Polyline& path2, const FreeMargin& free,
                   double delta_t, double delta_c) {
  const auto line_free = [&](const Vec3& a, const Vec3& b) {
    return sampledLineFree(a, b, free, delta_c);
  };
  return uvdDeformableByLines(path1, path2, line_free, delta_t);
}

}  // namespace tensegrone::roadmap
