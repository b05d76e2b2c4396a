#include "tensegrone/aerial/guided_astar.hpp"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <limits>
#include <queue>
#include "tensegrone/aerial/bresenham.hpp"
#include "tensegrone/core/flat_index_map.hpp"

namespace tensegrone::aerial {
namespace {

struct OpenEntry {
  double f;
  std::uint64_t order;
  std::size_t index;
  bool operator>(const OpenEntry& o) const { return f != o.f ? f > o.f : order > o.order; }
};

struct Neighbour {
  Voxel offset;
  double length;  // in voxels
};

std::vector<Neighbour> neighbours26() {
  std::vector<Neighbour> out;
  for (int dz = -1; dz <= 1; ++dz)
    for (int dy = -1; dy <= 1; ++dy)
      for (int dx = -1; dx <= 1; ++dx)
        if (dx != 0 || dy != 0 || dz != 0)
          out.push_back(
              {Voxel(dx, dy, dz), std::sqrt(static_cast<double>(dx * dx + dy * dy + dz * dz))});
  return out;
}

Voxel voxelAt(const VoxelGrid& grid, std::size_t index) {
  const int nx = grid.dims.x();
  const int ny = grid.dims.y();
  const int i = static_cast<int>(index % nx);
  const int j = static_cast<int>((index / nx) % ny);
  const int k = static_cast<int>(index / (static_cast<std::size_t>(nx) * ny));
  return Voxel(i, j, k);
}

/// The search's per-voxel state, only for the voxels it touched (a few thousand of a grid's ~10^6):
/// looked up, never iterated, so the order of the map decides nothing.
struct NodeState {
  float g = std::numeric_limits<float>::infinity();
  std::int64_t parent = -1;
  bool closed = false;
};
using SearchState = FlatIndexMap<NodeState>;

std::vector<Voxel> tracePath(const VoxelGrid& grid, const SearchState& s, std::size_t goal) {
  std::vector<Voxel> path;
  for (std::int64_t i = static_cast<std::int64_t>(goal); i >= 0;
       i = s.find(static_cast<std::size_t>(i))->parent)
    path.push_back(voxelAt(grid, static_cast<std::size_t>(i)));
  std::reverse(path.begin(), path.end());
  return path;
}

}  // namespace

double distanceToPolyline(const Vec3& p, const std::vector<Vec3>& polyline) {
  if (polyline.empty()) return std::numeric_limits<double>::infinity();
  double best = (p - polyline.front()).norm();
  for (std::size_t i = 0; i + 1 < polyline.size(); ++i) {
    const Vec3 ab = polyline[i + 1] - polyline[i];
    const double len2 = ab.squaredNorm();
    const double u = len2 > 0.0 ? std::clamp((p - polyline[i]).dot(ab) / len2, 0.0, 1.0) : 0.0;
    best = std::min(best, (p - (polyline[i] + u * ab)).norm());
  }
  return best;
}

Voxel lastSafeVoxel(const VoxelGrid& grid, const FreeVoxel& free, const Voxel& start,
                    const Voxel& goal) {
  Voxel safe = start;
  visitBresenham(goal, start, [&](const Voxel& v) {
    if (grid.inside(v) && free(v)) {
      safe = v;
      return false;
    }
    return true;
  });
  return safe;
}

AstarResult guidedAstar(const VoxelGrid& grid, const FreeVoxel& free, const Voxel& start,
                        const Voxel& goal, const std::vector<Vec3>& guide,
                        const AstarSettings& settings, const Termination& stop) {
  AstarResult result;
  if (!grid.inside(start) || !free(start)) {
    result.reason = "start not free";
    return result;
  }
  result.goal = goal;
  if (!grid.inside(goal) || !free(goal)) {
    result.goal = lastSafeVoxel(grid, free, start, goal);
    result.truncated = true;
  }
  const Vec3 goal_p = grid.centerOf(result.goal);
  const std::vector<Vec3> guide_line =
      guide.size() >= 2 ? guide : std::vector<Vec3>{grid.centerOf(start), goal_p};
  const auto heuristic = [&](const Voxel& v) {  // eq. 2-4 without g
    const Vec3 c = grid.centerOf(v);
    return settings.epsilon1 * (c - goal_p).norm() +
           settings.epsilon2 * distanceToPolyline(c, guide_line);
  };

  static const std::vector<Neighbour> kNeighbours = neighbours26();
  SearchState s;
  std::priority_queue<OpenEntry, std::vector<OpenEntry>, std::greater<OpenEntry>> open;
  std::uint64_t order = 0;
  const std::size_t start_i = grid.index(start);
  const std::size_t goal_i = grid.index(result.goal);
  s[start_i].g = 0.0f;
  open.push({heuristic(start), order++, start_i});
  while (!open.empty()) {
    const OpenEntry top = open.top();
    open.pop();
    NodeState& node = s[top.index];
    if (node.closed) continue;
    if (top.index == goal_i) {
      result.found = true;
      result.voxels = tracePath(grid, s, goal_i);
      return result;
    }
    if (result.expansions >= settings.max_expansions) {
      result.reason = "expansion budget";
      return result;
    }
    if ((result.expansions & 255) == 0 && stop.expired()) {
      result.reason = "time limit";
      return result;
    }
    ++result.expansions;
    node.closed = true;
    const float g_here = node.g;
    const Voxel v = voxelAt(grid, top.index);
    for (const Neighbour& n : kNeighbours) {
      const Voxel w = v + n.offset;
      if (!grid.inside(w)) continue;
      const std::size_t wi = grid.index(w);
      const float g = g_here + static_cast<float>(n.length * grid.resolution);
      const NodeState* found = s.find(wi);
      if (found != nullptr && (found->closed || g >= found->g)) continue;
      if (!free(w)) continue;
      NodeState& next = s[wi];
      next.g = g;
      next.parent = static_cast<std::int64_t>(top.index);
      open.push({g + heuristic(w), order++, wi});
    }
  }
  result.reason = "no free path";
  return result;
}

}  // namespace tensegrone::aerial
