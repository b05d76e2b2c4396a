#include "tensegrone/world/occupancy_map.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <map>
#include <string>

#include "tensegrone/core/error.hpp"
#include "tensegrone/world/detail/segment.hpp"
#ifdef TENSEGRONE_HAVE_OCTOMAP
#include <octomap/OcTree.h>
#endif

namespace tensegrone::world {
namespace {

constexpr int kBlock = 8;  // cells per block side: the distance search skips empty blocks whole
constexpr double kDefaultResolution = 0.1;  // m: a cloud's cells when resolution_m is not given
constexpr std::size_t kMaxCells = std::size_t{1} << 32;

[[noreturn]] void fail(const std::string& file, const std::string& message) {
  throw InputError({Fault{file, 0, 0, "world.map", message}});
}

double boxDistance(const Vec3& p, const Vec3& lo, const Vec3& hi) {
  return (lo - p).cwiseMax(p - hi).cwiseMax(0.0).norm();
}

// A cloud's known cells at the resolution, through OctoMap's ray casting when origins are known.
std::vector<MapCell> cloudCells(const std::vector<Vec3>& pts,
                                const std::vector<int>& origin_of_point, const MapSettings& s,
                                const std::string& file) {
  std::vector<MapCell> cells;
#ifdef TENSEGRONE_HAVE_OCTOMAP
  octomap::OcTree tree(s.resolution_m);
  auto p3 = [](const Vec3& v) {
    return octomap::point3d(static_cast<float>(v.x()), static_cast<float>(v.y()),
                            static_cast<float>(v.z()));
  };
  if (s.sensor_origins.empty()) {
    for (const Vec3& p : pts) tree.updateNode(p3(p), true, true);
    tree.updateInnerOccupancy();
  } else {
    std::vector<octomap::Pointcloud> clouds(s.sensor_origins.size());
    for (std::size_t i = 0; i < pts.size(); ++i) {
      std::size_t o = 0;
      if (!origin_of_point.empty()) {
        o = static_cast<std::size_t>(origin_of_point[i]);
      } else {
        for (std::size_t k = 1; k < s.sensor_origins.size(); ++k)
          if ((pts[i] - s.sensor_origins[k]).squaredNorm() <
              (pts[i] - s.sensor_origins[o]).squaredNorm())
            o = k;
      }
      clouds[o].push_back(p3(pts[i]));
    }
    for (std::size_t o = 0; o < clouds.size(); ++o)
      tree.insertPointCloud(clouds[o], p3(s.sensor_origins[o]), s.max_range_m, false, true);
  }
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    cells.push_back({Vec3(it.getX(), it.getY(), it.getZ()), it.getSize(), it->getOccupancy()});
#else
  (void)origin_of_point;
  if (!s.sensor_origins.empty())
    fail(file, "sensor origins need OctoMap (liboctomap-dev), not in this build");
  std::map<std::array<long, 3>, int> seen;  // ordered: the cells come out in a defined order
  for (const Vec3& p : pts) {
    std::array<long, 3> k{};
    for (int a = 0; a < 3; ++a)
      k[static_cast<std::size_t>(a)] = static_cast<long>(std::floor(p[a] / s.resolution_m));
    seen[k] = 1;
  }
  for (const auto& [k, unused] : seen) {
    (void)unused;
    Vec3 c = (Vec3(k[0], k[1], k[2]) + Vec3::Constant(0.5)) * s.resolution_m;
    cells.push_back({c, s.resolution_m, 0.97});
  }
#endif
  (void)file;
  return cells;
}

}  // namespace

OccupancyMap OccupancyMap::fromData(const MapData& data, const Aabb& bounds, const MapSettings& s,
                                    const std::vector<int>& origin_of_point) {
  OccupancyMap m;
  m.bounds_ = bounds;
  if (!(s.occupied_threshold > 0.0 && s.occupied_threshold < 1.0 && s.free_threshold > 0.0 &&
        s.free_threshold <= s.occupied_threshold))
    fail(data.file, "thresholds need 0 < free_threshold <= occupied_threshold < 1");
  if (!data.isCloud() && !(data.resolution > 0.0))
    throw InternalError("OccupancyMap: an octree without resolution");
  if (!origin_of_point.empty() && origin_of_point.size() != data.points.size())
    throw InternalError("OccupancyMap: origin_of_point has another length than the cloud");
  for (int o : origin_of_point)
    if (o < 0 || static_cast<std::size_t>(o) >= s.sensor_origins.size())
      throw InternalError("OccupancyMap: a point's origin index is out of range");
  if (data.isCloud()) {
    m.res_ = s.resolution_m > 0.0 ? s.resolution_m : kDefaultResolution;
    if (!(m.res_ >= 0.005 && m.res_ <= 10.0))
      fail(data.file, "resolution_m must be in [0.005, 10]");
  } else {
    m.res_ = data.resolution;
    if (s.resolution_m > 0.0 && std::abs(s.resolution_m - data.resolution) > 1e-9 * data.resolution)
      fail(data.file, "resolution_m " + std::to_string(s.resolution_m) +
                          " differs from the octree's " + std::to_string(data.resolution) +
                          " (leave it out to take the file's)");
  }
  for (int a = 0; a < 3; ++a) {
    m.origin_[a] = std::floor(bounds.min[a] / m.res_ + 1e-9) * m.res_;
    m.dims_[a] =
        std::max(2, static_cast<int>(std::ceil((bounds.max[a] - m.origin_[a]) / m.res_ - 1e-9)));
    m.blocks_[a] = (m.dims_[a] + kBlock - 1) / kBlock;
  }
  std::size_t n = static_cast<std::size_t>(m.dims_.x()) * static_cast<std::size_t>(m.dims_.y()) *
                  static_cast<std::size_t>(m.dims_.z());
  if (n > kMaxCells) fail(data.file, "the bounds hold more than 2^32 cells at this resolution");
  m.state_.assign(n, CellState::kUnknown);
  std::vector<int> origins;
  std::vector<Vec3> inside;
  // Points a cell beyond the bounds still count: the ground's returns lie a little below it.
  const Aabb grown{bounds.min - Vec3::Constant(m.res_), bounds.max + Vec3::Constant(m.res_)};
  for (std::size_t i = 0; i < data.points.size(); ++i) {
    if (!grown.contains(data.points[i])) continue;
    inside.push_back(data.points[i]);
    if (!origin_of_point.empty()) origins.push_back(origin_of_point[i]);
  }
  if (data.isCloud() && inside.empty())
    fail(data.file, "no point of the cloud lies inside the world's bounds");
  std::vector<MapCell> cells =
      data.isCloud() ? cloudCells(inside, origins, s, data.file) : data.cells;
  for (const MapCell& c : cells) {
    CellState st = c.occupancy > s.occupied_threshold ? CellState::kOccupied
                   : c.occupancy <= s.free_threshold  ? CellState::kFree
                                                      : CellState::kUnknown;
    int side = std::max(1, static_cast<int>(std::lround(c.size / m.res_)));
    Eigen::Vector3i lo;
    for (int a = 0; a < 3; ++a)
      lo[a] = static_cast<int>(std::lround((c.center[a] - 0.5 * c.size - m.origin_[a]) / m.res_));
    Eigen::Vector3i from = lo.cwiseMax(0),
                    to = (lo + Eigen::Vector3i::Constant(side)).cwiseMin(m.dims_);
    for (int k = from.z(); k < to.z(); ++k)
      for (int j = from.y(); j < to.y(); ++j)
        for (int i = from.x(); i < to.x(); ++i) m.state_[m.index(i, j, k)] = st;
  }
  // A static world: a cell holding a return is occupied, whatever rays from other viewpoints passed
  // through it (they graze a top's cell layer on their way to the top's far side).
  // The ground's returns just below the grid count in its lowest layer (else the columns whose
  // returns all fell below would not be ground, and the ground's height would come out high).
  for (const Vec3& p : inside) {
    Eigen::Vector3i c = m.cellOf(p);
    c.z() = std::max(c.z(), 0);
    if ((c.array() >= 0).all() && (c.array() < m.dims_.array()).all())
      m.state_[m.index(c.x(), c.y(), c.z())] = CellState::kOccupied;
  }
  if (!data.isCloud() && std::all_of(m.state_.begin(), m.state_.end(),
                                     [](CellState c) { return c == CellState::kUnknown; }))
    fail(data.file, "no known cell of the octree lies inside the world's bounds");
  m.points_ = std::move(inside);
  m.finish(s.unknown_is_free);
  return m;
}

std::size_t OccupancyMap::index(int i, int j, int k) const {
  return (static_cast<std::size_t>(k) * static_cast<std::size_t>(dims_.y()) +
          static_cast<std::size_t>(j)) *
             static_cast<std::size_t>(dims_.x()) +
         static_cast<std::size_t>(i);
}

CellState OccupancyMap::state(int i, int j, int k) const {
  if (i < 0 || j < 0 || k < 0 || i >= dims_.x() || j >= dims_.y() || k >= dims_.z())
    return CellState::kFree;
  return state_[index(i, j, k)];
}

bool OccupancyMap::blocked(int i, int j, int k) const {
  if (i < 0 || j < 0 || k < 0 || i >= dims_.x() || j >= dims_.y() || k >= dims_.z()) return false;
  return blocked_[index(i, j, k)] != 0;
}

void OccupancyMap::finish(bool unknown_is_free) {
  blocked_.assign(state_.size(), 0);
  auto obstacle = [&](std::size_t c) {
    return state_[c] == CellState::kOccupied ||
           (state_[c] == CellState::kUnknown && !unknown_is_free);
  };
  for (int k = 1; k < dims_.z(); ++k)
    for (int j = 0; j < dims_.y(); ++j)
      for (int i = 0; i < dims_.x(); ++i)
        blocked_[index(i, j, k)] = obstacle(index(i, j, k)) ? 1 : 0;
  // The lowest layer holds the ground's returns: a cell there is an obstacle only under one.
  for (int j = 0; j < dims_.y(); ++j)
    for (int i = 0; i < dims_.x(); ++i)
      blocked_[index(i, j, 0)] = dims_.z() > 1 ? blocked_[index(i, j, 1)] : 0;
  std::size_t nb = static_cast<std::size_t>(blocks_.prod());
  block_blocked_.assign(nb, 0);
  block_open_.assign(nb, 0);
  blocked_count_ = 0;
  for (int k = 0; k < dims_.z(); ++k)
    for (int j = 0; j < dims_.y(); ++j)
      for (int i = 0; i < dims_.x(); ++i) {
        std::size_t b =
            (static_cast<std::size_t>(k / kBlock) * static_cast<std::size_t>(blocks_.y()) +
             static_cast<std::size_t>(j / kBlock)) *
                static_cast<std::size_t>(blocks_.x()) +
            static_cast<std::size_t>(i / kBlock);
        bool blk = blocked_[index(i, j, k)] != 0;
        (blk ? block_blocked_ : block_open_)[b] += 1;
        blocked_count_ += blk ? 1 : 0;
      }
}

Eigen::Vector3i OccupancyMap::cellOf(const Vec3& p) const {
  Eigen::Vector3i c;
  for (int a = 0; a < 3; ++a) {
    double g = std::floor((p[a] - origin_[a]) / res_);
    c[a] = static_cast<int>(std::clamp(g, -1e9, 1e9));
  }
  return c;
}

Aabb OccupancyMap::cellBox(int i, int j, int k) const {
  Vec3 lo = origin_ + res_ * Vec3(i, j, k);
  return Aabb{lo, lo + Vec3::Constant(res_)};
}

// The least distance from p to a cell whose blocked flag is `target`, or `best` when none is
// nearer: blocks in growing Chebyshev shells around p's block; a shell k lies at least (k - 1)
// blocks away.
double OccupancyMap::nearest(const Vec3& p, bool target, double best, int floor) const {
  const std::vector<std::uint32_t>& count = target ? block_blocked_ : block_open_;
  Eigen::Vector3i c = cellOf(p), pb;
  for (int a = 0; a < 3; ++a)
    pb[a] = static_cast<int>(std::floor(static_cast<double>(c[a]) / kBlock));
  int kmax = 0;
  for (int a = 0; a < 3; ++a)
    kmax = std::max({kmax, std::abs(pb[a]), std::abs(blocks_[a] - 1 - pb[a])});
  const double block_m = kBlock * res_;
  auto visit = [&](int bx, int by, int bz) {
    if (bx < 0 || by < 0 || bz < 0 || bx >= blocks_.x() || by >= blocks_.y() || bz >= blocks_.z())
      return;
    std::size_t b = (static_cast<std::size_t>(bz) * static_cast<std::size_t>(blocks_.y()) +
                     static_cast<std::size_t>(by)) *
                        static_cast<std::size_t>(blocks_.x()) +
                    static_cast<std::size_t>(bx);
    if (count[b] == 0 || (bz + 1) * kBlock <= floor) return;
    Vec3 lo = origin_ + block_m * Vec3(bx, by, bz);
    if (boxDistance(p, lo, lo + Vec3::Constant(block_m)) >= best) return;
    for (int k = std::max(bz * kBlock, floor); k < std::min(dims_.z(), (bz + 1) * kBlock); ++k)
      for (int j = by * kBlock; j < std::min(dims_.y(), (by + 1) * kBlock); ++j)
        for (int i = bx * kBlock; i < std::min(dims_.x(), (bx + 1) * kBlock); ++i) {
          if ((blocked_[index(i, j, k)] != 0) != target) continue;
          Aabb box = cellBox(i, j, k);
          best = std::min(best, boxDistance(p, box.min, box.max));
        }
  };
  for (int k = 0; k <= kmax; ++k) {
    if ((k - 1) * block_m >= best) break;
    for (int dz = -k; dz <= k; ++dz)
      for (int dy = -k; dy <= k; ++dy) {
        bool face = std::abs(dz) == k || std::abs(dy) == k;
        for (int dx = -k; dx <= k; dx += face ? 1 : std::max(1, 2 * k))
          visit(pb.x() + dx, pb.y() + dy, pb.z() + dz);
      }
  }
  return best;
}

double OccupancyMap::signedDistance(const Vec3& p, double max_dist, int floor) const {
  Eigen::Vector3i c = cellOf(p);
  if (c.z() < floor || !blocked(c.x(), c.y(), c.z())) return nearest(p, true, max_dist, floor);
  // Inside: the distance to the nearest cell that is not blocked, the grid's outside included.
  Vec3 lo = origin_, hi = origin_ + res_ * dims_.cast<double>();
  double out = std::min((p - lo).minCoeff(), (hi - p).minCoeff());
  // Blocked cells below the floor still count as blocked here: the depth may come out larger,
  // never the sign. Not capped by max_dist: a negative result is below it and must be exact (solid
  // blocks are skipped by their counts, so a deep point stays cheap).
  return -nearest(p, false, out, 0);
}

bool OccupancyMap::segmentClear(const Vec3& a, const Vec3& b, double clearance, int floor) const {
  clearance = std::max(0.0, clearance);
  const double block_m = kBlock * res_;
  Vec3 lo = a.cwiseMin(b) - Vec3::Constant(clearance),
       hi = a.cwiseMax(b) + Vec3::Constant(clearance);
  Eigen::Vector3i b0, b1;
  for (int ax = 0; ax < 3; ++ax) {
    b0[ax] = std::max(0, static_cast<int>(std::floor((lo[ax] - origin_[ax]) / block_m)));
    b1[ax] =
        std::min(blocks_[ax] - 1, static_cast<int>(std::floor((hi[ax] - origin_[ax]) / block_m)));
  }
  const double c2 = clearance * clearance;
  for (int bz = b0.z(); bz <= b1.z(); ++bz)
    for (int by = b0.y(); by <= b1.y(); ++by)
      for (int bx = b0.x(); bx <= b1.x(); ++bx) {
        std::size_t blk = (static_cast<std::size_t>(bz) * static_cast<std::size_t>(blocks_.y()) +
                           static_cast<std::size_t>(by)) *
                              static_cast<std::size_t>(blocks_.x()) +
                          static_cast<std::size_t>(bx);
        if (block_blocked_[blk] == 0 || (bz + 1) * kBlock <= floor) continue;
        Vec3 blo = origin_ + block_m * Vec3(bx, by, bz);
        if (detail::segmentMissesBox(a, b, blo, blo + Vec3::Constant(block_m), clearance)) continue;
        for (int k = std::max(bz * kBlock, floor); k < std::min(dims_.z(), (bz + 1) * kBlock); ++k)
          for (int j = by * kBlock; j < std::min(dims_.y(), (by + 1) * kBlock); ++j)
            for (int i = bx * kBlock; i < std::min(dims_.x(), (bx + 1) * kBlock); ++i) {
              if (blocked_[index(i, j, k)] == 0) continue;
              Aabb box = cellBox(i, j, k);
              double d2 = detail::segmentBoxDistanceSquared(a, b, box.min, box.max);
              if (d2 == 0.0 || d2 < c2) return false;
            }
      }
  return true;
}

std::vector<MapCell> OccupancyMap::knownCells() const {
  std::vector<MapCell> out;
  for (int k = 0; k < dims_.z(); ++k)
    for (int j = 0; j < dims_.y(); ++j)
      for (int i = 0; i < dims_.x(); ++i) {
        CellState s = state_[index(i, j, k)];
        if (s == CellState::kUnknown) continue;
        Aabb box = cellBox(i, j, k);
        out.push_back({0.5 * (box.min + box.max), res_, s == CellState::kOccupied ? 0.97 : 0.12});
      }
  return out;
}

}  // namespace tensegrone::world
