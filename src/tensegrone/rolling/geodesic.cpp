#include "tensegrone/rolling/geodesic.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <queue>

#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::rolling {
namespace {

constexpr double kInf = std::numeric_limits<double>::infinity();

}  // namespace

GeodesicField::GeodesicField(const world::World& w, double radius, double min_top, double cell,
                             const Vec2& goal, double tolerance, double bounds_margin,
                             const Aabb* window)
    : origin_(w.bounds().min.head<2>()),
      cell_(cell),
      goal_(goal),
      reach_(tolerance + cell * std::sqrt(0.5)) {
  bottom_ = origin_;
  Vec2 upper = w.bounds().max.head<2>();
  if (window != nullptr) {
    origin_ = origin_.cwiseMax(window->min.head<2>());
    upper = upper.cwiseMin(window->max.head<2>()).cwiseMax(origin_);
  }
  const Vec2 extent = upper - origin_;
  nx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / cell)));
  ny_ = std::max(1, static_cast<int>(std::ceil(extent.y() / cell)));
  free_.assign(static_cast<std::size_t>(nx_) * ny_, -1);
  need_ = radius - cell * std::sqrt(0.5);
  if (bounds_margin > 0.0) side_need_ = bounds_margin - cell * std::sqrt(0.5);
  top_ = w.bounds().max.head<2>();
  // Buckets of kBucket m list the obstacles whose bounding box grown by `need` meets them; a
  // cell's verdict is computed on first use from its bucket.
  // What stands on the ground reaching `min_top`: its footprint distance is a lower bound on the
  // distance from any point above the ground below `min_top`.
  obstacles_ = w.standingFootprints(min_top);
  if (window != nullptr) {  // only what lies near the window: the buckets follow the leg
    const Vec2 lo = origin_ - Vec2::Constant(need_), hi = upper + Vec2::Constant(need_);
    obstacles_.erase(std::remove_if(obstacles_.begin(), obstacles_.end(),
                                    [&](const world::Footprint& f) {
                                      return (f.box.max.head<2>().array() < lo.array()).any() ||
                                             (f.box.min.head<2>().array() > hi.array()).any();
                                    }),
                     obstacles_.end());
  }
  bx_ = std::max(1, static_cast<int>(std::ceil(extent.x() / kBucket)));
  by_ = std::max(1, static_cast<int>(std::ceil(extent.y() / kBucket)));
  buckets_.assign(static_cast<std::size_t>(bx_) * by_, {});
  for (int k = 0; k < static_cast<int>(obstacles_.size()); ++k) {
    const Aabb& b = obstacles_[k].box;
    const auto bucket = [&](double v, double o, int n) {
      return std::clamp(static_cast<int>(std::floor((v - o) / kBucket)), 0, n - 1);
    };
    for (int j = bucket(b.min.y() - need_, origin_.y(), by_);
         j <= bucket(b.max.y() + need_, origin_.y(), by_); ++j)
      for (int i = bucket(b.min.x() - need_, origin_.x(), bx_);
           i <= bucket(b.max.x() + need_, origin_.x(), bx_); ++i)
        buckets_[i + bx_ * j].push_back(k);
  }
}

bool GeodesicField::isFree(int c) const {
  if (free_[c] < 0) {
    const Vec2 p = centre(c);
    const int i = std::min(bx_ - 1, static_cast<int>((p.x() - origin_.x()) / kBucket));
    const int j = std::min(by_ - 1, static_cast<int>((p.y() - origin_.y()) / kBucket));
    const double side =
        std::min({p.x() - bottom_.x(), p.y() - bottom_.y(), top_.x() - p.x(), top_.y() - p.y()});
    free_[c] = side_need_ < 0.0 || side >= side_need_ ? 1 : 0;
    if (free_[c] != 0)
      for (int k : buckets_[i + bx_ * j])
        if (obstacles_[k].signedDistance(p) < need_) {
          free_[c] = 0;
          break;
        }
  }
  return free_[c] != 0;
}

int GeodesicField::cellOf(const Vec2& p) const {
  const int i = std::clamp(static_cast<int>(std::floor((p.x() - origin_.x()) / cell_)), 0, nx_ - 1);
  const int j = std::clamp(static_cast<int>(std::floor((p.y() - origin_.y()) / cell_)), 0, ny_ - 1);
  return i + nx_ * j;
}

Vec2 GeodesicField::centre(int c) const {
  return origin_ + cell_ * Vec2(c % nx_ + 0.5, static_cast<double>(c / nx_) + 0.5);
}

template <class F>
void GeodesicField::neighbours(int c, F&& f) const {
  const int i = c % nx_, j = c / nx_;
  const double diagonal = cell_ * std::sqrt(2.0);
  for (int dj = -1; dj <= 1; ++dj)
    for (int di = -1; di <= 1; ++di) {
      const int a = i + di, b = j + dj;
      if ((di == 0 && dj == 0) || a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
      f(a + nx_ * b, di != 0 && dj != 0 ? diagonal : cell_);
    }
}

bool GeodesicField::source(int c) const {
  return isFree(c) && (centre(c) - goal_).norm() <= reach_;
}

/// Dijkstra over free cells, 8-connected, from every free cell meeting the goal disc.
void GeodesicField::flood() const {
  dist_.assign(free_.size(), kInf);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  for (int c = 0; c < static_cast<int>(free_.size()); ++c)
    if (source(c)) {
      dist_[c] = 0.0;
      open.push({0.0, c});
    }
  while (!open.empty()) {
    // Named copies, not structured bindings: lambdas may capture those only from C++20 on.
    const double d = open.top().first;
    const int c = open.top().second;
    open.pop();
    if (d > dist_[c]) continue;
    neighbours(c, [&](int n, double step) {
      const double nd = d + step;
      if (!isFree(n) || nd >= dist_[n]) return;
      dist_[n] = nd;
      open.push({nd, n});
    });
  }
}

double GeodesicField::gridDistance(const Vec2& p) const {
  if (dist_.empty()) flood();
  return dist_[cellOf(p)];
}

double GeodesicField::lowerBound(const Vec2& p) const {
  const double d = gridDistance(p);
  return d == kInf ? kInf : std::max(0.0, d * std::sqrt(0.5) - cell_);
}

bool GeodesicField::reaches(const Vec2& p) const { return gridDistance(p) < kInf; }

bool GeodesicField::visible(const Vec2& a, const Vec2& b) const {
  const int n = static_cast<int>((b - a).norm() / (0.5 * cell_)) + 1;
  for (int k = 0; k <= n; ++k)
    if (!isFree(cellOf(a + (b - a) * (static_cast<double>(k) / n)))) return false;
  return true;
}

std::vector<Vec2> GeodesicField::stringPull(const Vec2& p, const std::vector<int>& cells) const {
  std::vector<Vec2> out;
  Vec2 anchor = p;
  for (std::size_t k = 1; k < cells.size(); ++k)
    if (!visible(anchor, centre(cells[k]))) {
      anchor = centre(cells[k - 1]);
      out.push_back(anchor);
    }
  return out;
}

std::vector<Vec2> GeodesicField::path(const Vec2& p) const {
  if (!reaches(p)) return {};
  std::vector<int> cells{cellOf(p)};
  // Steepest descent: the neighbour of least distance until a source (distance 0).
  while (dist_[cells.back()] > 0.0) {
    const int c = cells.back(), i = c % nx_, j = c / nx_;
    int best = c;
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        const int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= nx_ || b >= ny_) continue;
        if (dist_[a + nx_ * b] < dist_[best]) best = a + nx_ * b;
      }
    if (best == c) break;
    cells.push_back(best);
  }
  return stringPull(p, cells);
}

std::vector<Vec2> GeodesicField::searchPath(const Vec2& p) const {
  const int start = cellOf(p);
  if (!isFree(start)) return {};
  // Octile distance to the goal less the sources' reach (a lower bound on the grid distance),
  // inflated by 0.1 % so that ties go to the cells nearer the goal (a path within 0.1 % of the
  // shortest, without expanding the whole diamond of equal f).
  const auto h = [&](int c) {
    const Vec2 d = (centre(c) - goal_).cwiseAbs();
    const double octile = std::max(d.x(), d.y()) + (std::sqrt(2.0) - 1.0) * std::min(d.x(), d.y());
    return 1.001 * std::max(0.0, octile - reach_ * std::sqrt(2.0));
  };
  std::vector<double> g(free_.size(), kInf);
  std::vector<int> parent(free_.size(), -1);
  using Item = std::pair<double, int>;
  std::priority_queue<Item, std::vector<Item>, std::greater<Item>> open;
  g[start] = 0.0;
  open.push({h(start), start});
  while (!open.empty()) {
    const double f = open.top().first;
    const int c = open.top().second;
    open.pop();
    if (f > g[c] + h(c) + 1e-12) continue;
    if (source(c)) {
      std::vector<int> cells;
      for (int k = c; k >= 0; k = parent[k]) cells.push_back(k);
      std::reverse(cells.begin(), cells.end());
      return stringPull(p, cells);
    }
    neighbours(c, [&](int n, double step) {
      const double ng = g[c] + step;
      if (!isFree(n) || ng >= g[n]) return;
      g[n] = ng;
      parent[n] = c;
      open.push({ng + h(n), n});
    });
  }
  return {};
}

double innerRadius(const Tensegrity& t) {
  double r = kInf;
  for (const FaceNodes& f : t.faces()) {
    const Vec3& a = t.nodesBody()[f[0]];
    const Vec3 n = (t.nodesBody()[f[1]] - a).cross(t.nodesBody()[f[2]] - a).normalized();
    r = std::min(r, std::abs(n.dot(a)));
  }
  return r;
}

}  // namespace tensegrone::rolling
