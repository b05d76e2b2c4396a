#include "tensegrone/world/map_surfaces.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>

#include <Eigen/Dense>

#include "tensegrone/world/occupancy_map.hpp"

namespace tensegrone::world {
namespace {

struct TopCell {
  int i, j, k;
  double h;               // its height: median of its points, or the cell's centre without any
  std::vector<double> z;  // its points' heights
};

int find(std::vector<int>& parent, int a) {
  while (parent[static_cast<std::size_t>(a)] != a)
    a = parent[static_cast<std::size_t>(a)] =
        parent[static_cast<std::size_t>(parent[static_cast<std::size_t>(a)])];
  return a;
}

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  std::size_t n = v.size();
  return n % 2 ? v[n / 2] : 0.5 * (v[n / 2 - 1] + v[n / 2]);
}

// A robust height: the median of the points within `band` of the first median (the side walls'
// points in a top's rim cells fall outside it).
double robustHeight(const std::vector<double>& z, double band) {
  double m = median(z);
  std::vector<double> near;
  for (double v : z)
    if (std::abs(v - m) <= band) near.push_back(v);
  return near.empty() ? m : median(near);
}

// The widest disk centred on a cell centre that stays inside the cells (exact for the cells' union:
// the nearest cell outside is always next to a cell inside).
double widestDisk(const std::vector<Eigen::Vector2i>& cells, double res) {
  std::map<std::pair<int, int>, int> in;
  for (const auto& c : cells) in[{c.x(), c.y()}] = 1;
  std::map<std::pair<int, int>, int> rim;
  for (const auto& c : cells)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (!in.count({c.x() + dx, c.y() + dy})) rim[{c.x() + dx, c.y() + dy}] = 1;
  double best = 0.0;
  for (const auto& c : cells) {
    double d = std::numeric_limits<double>::infinity();
    for (const auto& [r, unused] : rim) {
      (void)unused;
      // Distance from the centre of c to the box of cell r, in cells.
      double dx = std::max(0.0, std::abs(r.first - c.x()) - 0.5),
             dy = std::max(0.0, std::abs(r.second - c.y()) - 0.5);
      d = std::min(d, std::hypot(dx, dy));
      if (d <= best / res) break;
    }
    best = std::max(best, d * res);
  }
  return best;
}

}  // namespace

std::vector<MapSurface> findSurfaces(const OccupancyMap& map, const MapSurfaceSettings& st) {
  const Eigen::Vector3i n = map.dims();
  const double res = map.resolution();
  auto occupied = [&](int i, int j, int k) { return map.state(i, j, k) == CellState::kOccupied; };
  // Free above: not an obstacle, so known free, or unknown when the air policy calls it free.
  auto freeAbove = [&](int i, int j, int k) { return k + 1 < n.z() && !map.blocked(i, j, k + 1); };
  // Top cells by column; ground cells (lowest layer) apart.
  std::vector<TopCell> tops;
  std::map<std::size_t, int> top_at;  // cell index -> tops[]
  std::vector<int> ground_cols;
  auto cellIndex = [&](int i, int j, int k) {
    return (static_cast<std::size_t>(k) * static_cast<std::size_t>(n.y()) +
            static_cast<std::size_t>(j)) *
               static_cast<std::size_t>(n.x()) +
           static_cast<std::size_t>(i);
  };
  for (int k = 0; k < n.z(); ++k)
    for (int j = 0; j < n.y(); ++j)
      for (int i = 0; i < n.x(); ++i) {
        if (!occupied(i, j, k) || !freeAbove(i, j, k)) continue;
        if (k == 0) {
          ground_cols.push_back(i + j * n.x());
          continue;
        }
        top_at[cellIndex(i, j, k)] = static_cast<int>(tops.size());
        tops.push_back({i, j, k, map.origin().z() + (k + 0.5) * res, {}});
      }
  // Points: a top's come from its cell and the one below (a top at a cell boundary spreads over
  // two).
  std::map<int, std::vector<double>> ground_z;
  std::vector<char> is_ground(static_cast<std::size_t>(n.x()) * static_cast<std::size_t>(n.y()), 0);
  for (int c : ground_cols) is_ground[static_cast<std::size_t>(c)] = 1;
  std::vector<double> all_ground;
  // The ground's height from columns whose eight neighbours are ground too: walls' lowest points
  // scatter into the columns beside them.
  auto interiorGround = [&](int i, int j) {
    for (int dj = -1; dj <= 1; ++dj)
      for (int di = -1; di <= 1; ++di) {
        int a = i + di, b = j + dj;
        if (a < 0 || b < 0 || a >= n.x() || b >= n.y() ||
            !is_ground[static_cast<std::size_t>(a + b * n.x())])
          return false;
      }
    return true;
  };
  for (const Vec3& p : map.points()) {
    Eigen::Vector3i c = map.cellOf(p);
    if (c.x() < 0 || c.y() < 0 || c.x() >= n.x() || c.y() >= n.y()) continue;
    if (c.z() <= 0) {
      if (interiorGround(c.x(), c.y())) all_ground.push_back(p.z());
      continue;
    }
    for (int k : {c.z(), c.z() + 1}) {
      if (k >= n.z()) continue;
      auto it = top_at.find(cellIndex(c.x(), c.y(), k));
      if (it != top_at.end()) tops[static_cast<std::size_t>(it->second)].z.push_back(p.z());
    }
  }
  for (TopCell& t : tops)
    if (!t.z.empty()) t.h = robustHeight(t.z, st.step_m);
  std::vector<MapSurface> out;
  if (!ground_cols.empty()) {
    MapSurface g;
    g.id = kGround;
    g.height = all_ground.empty() ? map.origin().z() : robustHeight(all_ground, st.step_m);
    g.points = static_cast<int>(all_ground.size());
    g.cells = ground_cols;
    g.area = static_cast<double>(ground_cols.size()) * res * res;
    g.box = map.bounds();
    g.box.min.z() = g.box.max.z() = g.height;
    out.push_back(g);
  }
  // Components: 4-neighbours within one layer of each other whose heights differ by at most step_m.
  std::vector<int> parent(tops.size());
  std::iota(parent.begin(), parent.end(), 0);
  for (std::size_t a = 0; a < tops.size(); ++a) {
    const TopCell& t = tops[a];
    for (auto [di, dj] : {std::pair{1, 0}, std::pair{0, 1}})
      for (int dk = -1; dk <= 1; ++dk) {
        int i = t.i + di, j = t.j + dj, k = t.k + dk;
        if (i >= n.x() || j >= n.y() || k < 1 || k >= n.z()) continue;
        auto it = top_at.find(cellIndex(i, j, k));
        if (it == top_at.end() ||
            std::abs(tops[static_cast<std::size_t>(it->second)].h - t.h) > st.step_m)
          continue;
        parent[static_cast<std::size_t>(find(parent, it->second))] =
            find(parent, static_cast<int>(a));
      }
  }
  std::map<int, std::vector<std::size_t>> comps;  // by root; members in grid order
  for (std::size_t a = 0; a < tops.size(); ++a)
    comps[find(parent, static_cast<int>(a))].push_back(a);
  std::vector<std::vector<std::size_t>> ordered;
  for (auto& [root, members] : comps) ordered.push_back(members);
  std::sort(ordered.begin(), ordered.end(),
            [](const auto& x, const auto& y) { return x.front() < y.front(); });
  int label = 0;
  for (const auto& members : ordered) {
    std::vector<Eigen::Vector2i> cols;
    std::vector<double> z;
    Eigen::MatrixXd A(static_cast<Eigen::Index>(members.size()), 3);
    Eigen::VectorXd h(static_cast<Eigen::Index>(members.size()));
    for (std::size_t r = 0; r < members.size(); ++r) {
      const TopCell& t = tops[members[r]];
      cols.emplace_back(t.i, t.j);
      z.insert(z.end(), t.z.begin(), t.z.end());
      A.row(static_cast<Eigen::Index>(r)) << (t.i + 0.5) * res, (t.j + 0.5) * res, 1.0;
      h[static_cast<Eigen::Index>(r)] = t.h;
    }
    double radius = widestDisk(cols, res);
    if (radius < st.min_radius_m) continue;
    Eigen::Vector3d plane = A.colPivHouseholderQr().solve(h);
    if (std::atan(std::hypot(plane.x(), plane.y())) > st.max_slope_deg * std::acos(-1.0) / 180.0)
      continue;
    MapSurface s;
    s.id = label++;
    s.height = z.empty() ? h.mean() : robustHeight(z, st.step_m);
    s.points = static_cast<int>(z.size());
    s.radius = radius;
    s.area = static_cast<double>(cols.size()) * res * res;
    s.box.min = Vec3::Constant(std::numeric_limits<double>::infinity());
    s.box.max = -s.box.min;
    for (const auto& c : cols) {
      Vec3 lo = map.origin() + res * Vec3(c.x(), c.y(), 0.0);
      s.box.min = s.box.min.cwiseMin(lo);
      s.box.max = s.box.max.cwiseMax(lo + Vec3(res, res, 0.0));
      s.cells.push_back(c.x() + c.y() * n.x());
    }
    s.box.min.z() = s.box.max.z() = s.height;
    out.push_back(s);
  }
  return out;
}

}  // namespace tensegrone::world
