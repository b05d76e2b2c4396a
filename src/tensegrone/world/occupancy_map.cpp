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

// One origin's depth image (docs/maps.md, The seen volume): a bin per ray direction of a spinning
// LiDAR's pattern (azimuth from +x, elevation from straight down, `step` radians apart, bins
// centred on the step's multiples), each holding the nearest return's range.
class DepthImage {
 public:
  DepthImage(const Vec3& origin, double step)
      : o_(origin),
        step_(step),
        n_az_(std::max(1, static_cast<int>(std::lround(2.0 * kPi / step)))),
        n_el_(static_cast<int>(std::lround(kPi / step)) + 1),
        d_(static_cast<std::size_t>(n_az_) * static_cast<std::size_t>(n_el_), kEmpty) {}
  static constexpr float kEmpty = std::numeric_limits<float>::infinity();
  static constexpr double kPi = 3.14159265358979323846;
  /// The bin p looks through from the origin, and p's range; false at the origin itself.
  bool locate(const Vec3& p, int& ia, int& ie, double& r) const {
    const Vec3 v = p - o_;
    r = v.norm();
    if (!(r > 0.0)) return false;
    const double el = std::asin(std::clamp(v.z() / r, -1.0, 1.0));
    double az = std::atan2(v.y(), v.x());
    if (az < 0.0) az += 2.0 * kPi;
    ia = static_cast<int>(std::lround(az / step_)) % n_az_;
    ie = std::clamp(static_cast<int>(std::lround((el + 0.5 * kPi) / step_)), 0, n_el_ - 1);
    return true;
  }
  void add(const Vec3& p) {
    int ia = 0, ie = 0;
    double r = 0.0;
    if (!locate(p, ia, ie, r)) return;
    float& d = d_[index(ia, ie)];
    d = std::min(d, static_cast<float>(r));
  }
  float at(int ia, int ie) const {
    if (ie < 0 || ie >= n_el_) return kEmpty;
    return d_[index((ia + n_az_) % n_az_, ie)];
  }
  /// The bin's nearest return, or its eight neighbours' nearest when it has none (a lost return).
  double depth(int ia, int ie) const {
    double d = at(ia, ie);
    if (d != kEmpty) return d;
    for (int de = -1; de <= 1; ++de)
      for (int da = -1; da <= 1; ++da) d = std::min(d, static_cast<double>(at(ia + da, ie + de)));
    return d;
  }
  double elevation(int ie) const { return ie * step_ - 0.5 * kPi; }

 private:
  std::size_t index(int ia, int ie) const {
    return static_cast<std::size_t>(ie) * static_cast<std::size_t>(n_az_) +
           static_cast<std::size_t>(ia);
  }
  Vec3 o_;
  double step_;
  int n_az_, n_el_;
  std::vector<float> d_;
};

// A return this far behind the nearest one of its bin, seen from an origin, is hidden from it.
constexpr double kHiddenMargin = 0.5;  // m: beyond a bin's spread over the ground at grazing angles

// Which origin saw each point: the file's when it says; else the nearest origin from which the
// point is not hidden behind another return (every point's range from every origin goes into that
// origin's depth image: what an origin saw is at or before the nearest of them), the nearest
// origin when it is hidden from all. Nearest alone gives a point seen past a post by one origin
// to another behind the post, whose rays then clear the post and leave the first one's view empty.
std::vector<int> pointOrigins(const std::vector<Vec3>& pts, const std::vector<int>& origin_of_point,
                              const std::vector<Vec3>& origins, double step) {
  if (origins.empty()) return {};
  if (!origin_of_point.empty()) return origin_of_point;
  std::vector<DepthImage> images;
  if (origins.size() > 1) {
    for (const Vec3& o : origins) {
      images.emplace_back(o, step);
      for (const Vec3& p : pts) images.back().add(p);
    }
  }
  std::vector<int> out(pts.size(), 0);
  std::vector<std::pair<double, std::size_t>> order(origins.size());
  for (std::size_t i = 0; i < pts.size(); ++i) {
    for (std::size_t k = 0; k < origins.size(); ++k)
      order[k] = {(pts[i] - origins[k]).squaredNorm(), k};
    std::sort(order.begin(), order.end());
    out[i] = static_cast<int>(order[0].second);
    for (const auto& [d2, k] : order) {
      if (images.empty()) break;
      int ia = 0, ie = 0;
      double r = 0.0;
      if (!images[k].locate(pts[i], ia, ie, r)) continue;
      if (r <= images[k].at(ia, ie) + kHiddenMargin) {
        out[i] = static_cast<int>(k);
        break;
      }
    }
  }
  return out;
}

// A cloud's known cells at the resolution, through OctoMap's ray casting when origins are known
// (point i from origin `origin_of[i]`).
// Each cell goes to `out` as the tree yields it: a list of them all (millions of leaves at 0.1 m)
// would be the largest thing the map ever holds.
template <class Out>
void cloudCells(const std::vector<Vec3>& pts, const std::vector<int>& origin_of,
                const MapSettings& s, const std::string& file, Out&& out) {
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
    for (std::size_t i = 0; i < pts.size(); ++i)
      clouds[static_cast<std::size_t>(origin_of[i])].push_back(p3(pts[i]));
    for (std::size_t o = 0; o < clouds.size(); ++o)
      tree.insertPointCloud(clouds[o], p3(s.sensor_origins[o]), s.max_range_m, false, true);
  }
  for (auto it = tree.begin_leafs(), end = tree.end_leafs(); it != end; ++it)
    out(MapCell{Vec3(it.getX(), it.getY(), it.getZ()), it.getSize(), it->getOccupancy()});
#else
  (void)origin_of;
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
    out(MapCell{c, s.resolution_m, 0.97});
  }
#endif
  (void)file;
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
  const std::vector<int> seen_by =
      pointOrigins(inside, origins, s.sensor_origins, s.sensor_step_deg * DepthImage::kPi / 180.0);
  const auto apply = [&m, &s](const MapCell& c) {
    CellState st = c.occupancy > s.occupied_threshold ? CellState::kOccupied
                   : c.occupancy <= s.free_threshold  ? CellState::kFree
                                                      : CellState::kUnknown;
    int side = std::max(1, static_cast<int>(std::lround(c.size / m.res_)));
    Eigen::Vector3i lo;
    for (int a = 0; a < 3; ++a)
      lo[a] = static_cast<int>(std::lround((c.center[a] - 0.5 * c.size - m.origin_[a]) / m.res_));
    Eigen::Vector3i from = lo.cwiseMax(0),
                    to = (lo + Eigen::Vector3i::Constant(side)).cwiseMin(m.dims_);
    if ((from.array() >= to.array()).any()) return;
    for (int k = from.z(); k < to.z(); ++k)
      for (int j = from.y(); j < to.y(); ++j) {
        CellState* row = m.state_.data() + m.index(from.x(), j, k);
        std::fill(row, row + (to.x() - from.x()), st);
      }
  };
  if (data.isCloud())
    cloudCells(inside, seen_by, s, data.file, apply);
  else
    for (const MapCell& c : data.cells) apply(c);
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
  if (data.isCloud() && !s.sensor_origins.empty()) m.carveSeenVolume(inside, seen_by, s);
  m.points_ = std::move(inside);
  m.finish(s.unknown_is_free);
  return m;
}

// The seen volume (docs/maps.md, Unknown space): OctoMap clears only the cells its rays cross, and
// far from a sensor its rays are farther apart than a cell (at 0.5 deg and 15 m, 13 cm across and,
// on the ground, 1.3 m along), which leaves the air between them unknown. Per origin, a depth image
// with one bin per ray direction (bins of sensor_step_deg centred on its multiples, a spinning
// LiDAR's pattern) keeps the nearest return per bin; an unknown cell is free when its farthest
// point lies a cell (the margin for range noise up to res / 3) nearer than the return of the bin
// its centre looks through (an empty bin: the nearest of its eight neighbours; none: no ray went
// there, the cell stays unknown, unless `no_return: free` says such a direction of the field of
// view saw nothing within max_range_m).
void OccupancyMap::carveSeenVolume(const std::vector<Vec3>& pts, const std::vector<int>& seen_by,
                                   const MapSettings& s) {
  const double pi = DepthImage::kPi, step = s.sensor_step_deg * pi / 180.0;
  const double reach = res_ * (std::sqrt(3.0) / 2.0 + 1.0);  // the cell's far corner + margin
  const double el_lo = s.min_elevation_deg * pi / 180.0, el_hi = s.max_elevation_deg * pi / 180.0;
  for (std::size_t o = 0; o < s.sensor_origins.size(); ++o) {
    const Vec3& org = s.sensor_origins[o];
    DepthImage image(org, step);
    double farthest = 0.0;
    // Every return lies on a surface, so from any origin the nearest return in a bin bounds what
    // that origin's ray saw: all of them go into every origin's image (an origin's own returns
    // alone would leave its far field to the origins nearer to it).
    bool saw = false;
    for (std::size_t i = 0; i < pts.size(); ++i) {
      image.add(pts[i]);
      farthest = std::max(farthest, (pts[i] - org).norm());
      saw = saw || static_cast<std::size_t>(seen_by[i]) == o;
    }
    if (!saw) continue;  // an origin that saw nothing tells nothing
    const bool sky = s.no_return_free && s.max_range_m > 0.0;
    if (sky) farthest = s.max_range_m;
    if (s.max_range_m > 0.0) farthest = std::min(farthest, s.max_range_m);
    // Only cells that could lie in front of a return: within `farthest` of the origin.
    Eigen::Vector3i lo = cellOf(org - Vec3::Constant(farthest)).cwiseMax(0),
                    hi = (cellOf(org + Vec3::Constant(farthest)) + Eigen::Vector3i::Ones())
                             .cwiseMin(dims_);
    for (int k = lo.z(); k < hi.z(); ++k)
      for (int j = lo.y(); j < hi.y(); ++j)
        for (int i = lo.x(); i < hi.x(); ++i) {
          CellState& st = state_[index(i, j, k)];
          if (st != CellState::kUnknown) continue;
          const Aabb box = cellBox(i, j, k);
          int ia = 0, ie = 0;
          double r = 0.0;
          if (!image.locate(0.5 * (box.min + box.max), ia, ie, r)) continue;
          if (r + reach > farthest || r < res_) continue;
          double d = image.depth(ia, ie);
          // no_return: free: a direction of the field of view that returned nothing, nor did
          // its neighbours, saw nothing within the range.
          const double el = image.elevation(ie);
          if (d == DepthImage::kEmpty && sky && el >= el_lo - 1e-9 && el <= el_hi + 1e-9)
            d = farthest;
          if (d != DepthImage::kEmpty && r + reach <= d) st = CellState::kFree;
        }
  }
}

void OccupancyMap::finish(bool unknown_is_free) {
  // Row by row with strides: this runs over every cell of the grid (10^8 for 200 x 200 x 20 m at
  // 0.2 m), so no per-cell index arithmetic.
  const std::size_t nx = static_cast<std::size_t>(dims_.x()), sy = nx,
                    sz = nx * static_cast<std::size_t>(dims_.y());
  blocked_.resize(state_.size());
  for (std::size_t c = 0; c < state_.size(); ++c)
    blocked_[c] =
        state_[c] == CellState::kOccupied || (state_[c] == CellState::kUnknown && !unknown_is_free)
            ? 1
            : 0;
  // The lowest layer holds the ground's returns: a cell there is an obstacle only under one.
  if (dims_.z() > 1)
    std::copy(blocked_.begin() + static_cast<std::ptrdiff_t>(sz),
              blocked_.begin() + static_cast<std::ptrdiff_t>(2 * sz), blocked_.begin());
  else
    std::fill(blocked_.begin(), blocked_.end(), std::uint8_t{0});
  // Interior cells (all six neighbours blocked, inside the grid) marked 2: from outside the
  // blocked union its nearest point, and where a segment from outside first meets it, lie on a
  // face of a cell that is not interior, so distance and segment queries skip them. Neighbours
  // are tested for != 0: a row's cells marked 2 before it are still blocked.
  for (int k = 1; k + 1 < dims_.z(); ++k)
    for (int j = 1; j + 1 < dims_.y(); ++j) {
      std::uint8_t* row = blocked_.data() + index(0, j, k);
      // The neighbouring rows as pointers of their own (row[i - sy] would wrap an unsigned index).
      const std::uint8_t *south = row - sy, *north = row + sy, *below = row - sz, *above = row + sz;
      for (std::size_t i = 1; i + 1 < nx; ++i)
        if (row[i] && row[i - 1] && row[i + 1] && south[i] && north[i] && below[i] && above[i])
          row[i] = 2;
    }
  std::size_t nb = static_cast<std::size_t>(blocks_.prod());
  block_blocked_.assign(nb, 0);
  block_open_.assign(nb, 0);
  block_lo_.assign(nb, Eigen::Vector3i::Constant(std::numeric_limits<int>::max()));
  block_hi_.assign(nb, Eigen::Vector3i::Constant(std::numeric_limits<int>::min()));
  blocked_count_ = 0;
  for (int k = 0; k < dims_.z(); ++k)
    for (int j = 0; j < dims_.y(); ++j) {
      const std::uint8_t* row = blocked_.data() + index(0, j, k);
      const std::size_t brow =
          (static_cast<std::size_t>(k / kBlock) * static_cast<std::size_t>(blocks_.y()) +
           static_cast<std::size_t>(j / kBlock)) *
          static_cast<std::size_t>(blocks_.x());
      for (int i0 = 0; i0 < dims_.x(); i0 += kBlock) {
        const int i1 = std::min(i0 + kBlock, dims_.x());
        int count = 0, lo = i1, hi = i0;
        for (int i = i0; i < i1; ++i)
          if (row[i] != 0) {
            ++count;
            lo = std::min(lo, i);
            hi = i + 1;
          }
        const std::size_t b = brow + static_cast<std::size_t>(i0 / kBlock);
        block_blocked_[b] += static_cast<std::uint32_t>(count);
        block_open_[b] += static_cast<std::uint32_t>(i1 - i0 - count);
        blocked_count_ += static_cast<std::size_t>(count);
        if (count > 0) {
          block_lo_[b] = block_lo_[b].cwiseMin(Eigen::Vector3i(lo, j, k));
          block_hi_[b] = block_hi_[b].cwiseMax(Eigen::Vector3i(hi, j + 1, k + 1));
        }
      }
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

Aabb OccupancyMap::blockedBox(int i, int j, int k) const {
  Aabb box = cellBox(i, j, k);
  if (cap_layer_.empty() || i < 0 || j < 0 || i >= dims_.x() || j >= dims_.y()) return box;
  const std::size_t c = static_cast<std::size_t>(i) + static_cast<std::size_t>(dims_.x()) * j;
  if (k <= cap_layer_[c])
    box.max.z() = std::min(box.max.z(), std::max(box.min.z(), static_cast<double>(cap_[c])));
  return box;
}

void OccupancyMap::capColumn(int i, int j, int layer, double h) {
  if (i < 0 || j < 0 || i >= dims_.x() || j >= dims_.y()) return;
  const std::size_t n = static_cast<std::size_t>(dims_.x()) * dims_.y();
  if (cap_layer_.empty()) {
    cap_.assign(n, std::numeric_limits<float>::infinity());
    cap_layer_.assign(n, -1);
  }
  const std::size_t c = static_cast<std::size_t>(i) + static_cast<std::size_t>(dims_.x()) * j;
  // Rounded up to a float: the cap never lies below the height asked for.
  float f = static_cast<float>(h);
  if (static_cast<double>(f) < h) f = std::nextafter(f, std::numeric_limits<float>::infinity());
  cap_[c] = f;
  cap_layer_[c] = static_cast<std::int16_t>(std::clamp(layer, -1, 32767));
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
    // Blocked targets: only the box of the block's blocked cells; open ones: the whole block.
    Eigen::Vector3i c0(bx * kBlock, by * kBlock, bz * kBlock);
    Eigen::Vector3i c1 = ((Eigen::Vector3i(bx, by, bz).array() + 1) * kBlock).min(dims_.array());
    if (target) c0 = block_lo_[b], c1 = block_hi_[b];
    c0.z() = std::max(c0.z(), floor);
    if (c0.z() >= c1.z()) return;
    if (boxDistance(p, origin_ + res_ * c0.cast<double>(), origin_ + res_ * c1.cast<double>()) >=
        best)
      return;
    // Only the cells within `best` of p along every axis can be nearer.
    const auto cell = [&](double x, int a) {
      return static_cast<int>(std::clamp(std::floor((x - origin_[a]) / res_), -1.0, 1e9));
    };
    if (std::isfinite(best))
      for (int a = 0; a < 3; ++a) {
        c0[a] = std::max(c0[a], cell(p[a] - best, a));
        c1[a] = std::min(c1[a], cell(p[a] + best, a) + 1);
      }
    for (int k = c0.z(); k < c1.z(); ++k)
      for (int j = c0.y(); j < c1.y(); ++j) {
        const std::uint8_t* row = blocked_.data() + index(0, j, k);
        // Interior cells only when their layer is the floor (the cells below are left out).
        const std::uint8_t skip = target && k > floor ? 2 : 255;
        for (int i = c0.x(); i < c1.x(); ++i) {
          if ((row[i] != 0) != target || row[i] == skip) continue;
          Aabb box = target ? blockedBox(i, j, k) : cellBox(i, j, k);
          best = std::min(best, boxDistance(p, box.min, box.max));
        }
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
  if (c.z() < floor || !blocked(c.x(), c.y(), c.z()) ||
      p.z() >= blockedBox(c.x(), c.y(), c.z()).max.z())
    return nearest(p, true, max_dist, floor);
  // Inside: the distance to the nearest cell that is not blocked, the grid's outside included,
  // and to the cap of p's own cell.
  Vec3 lo = origin_, hi = origin_ + res_ * dims_.cast<double>();
  double out = std::min((p - lo).minCoeff(), (hi - p).minCoeff());
  const double cap = blockedBox(c.x(), c.y(), c.z()).max.z();
  if (cap < cellBox(c.x(), c.y(), c.z()).max.z()) out = std::min(out, cap - p.z());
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
  // An end inside a blocked cell is not clear (the interior cells skipped below are met only from
  // inside).
  for (const Vec3* e : {&a, &b}) {
    const Eigen::Vector3i c = cellOf(*e);
    if (c.z() >= floor && blocked(c.x(), c.y(), c.z()) &&
        e->z() <= blockedBox(c.x(), c.y(), c.z()).max.z())
      return false;
  }
  // A cell whose face lies on the box's still touches it (clearance 0: not clear).
  const Eigen::Vector3i lo_cell = cellOf(lo) - Eigen::Vector3i::Ones(),
                        hi_cell = cellOf(hi) + Eigen::Vector3i::Ones();
  for (int bz = b0.z(); bz <= b1.z(); ++bz)
    for (int by = b0.y(); by <= b1.y(); ++by)
      for (int bx = b0.x(); bx <= b1.x(); ++bx) {
        std::size_t blk = (static_cast<std::size_t>(bz) * static_cast<std::size_t>(blocks_.y()) +
                           static_cast<std::size_t>(by)) *
                              static_cast<std::size_t>(blocks_.x()) +
                          static_cast<std::size_t>(bx);
        if (block_blocked_[blk] == 0 || (bz + 1) * kBlock <= floor) continue;
        // The box of the block's blocked cells, then only its cells that meet the segment's box
        // grown by the clearance.
        Eigen::Vector3i t0 = block_lo_[blk];
        t0.z() = std::max(t0.z(), floor);
        const Eigen::Vector3i t1 = block_hi_[blk];
        if (t0.z() >= t1.z()) continue;
        if (detail::segmentMissesBox(a, b, origin_ + res_ * t0.cast<double>(),
                                     origin_ + res_ * t1.cast<double>(), clearance))
          continue;
        const Eigen::Vector3i c0 = t0.cwiseMax(lo_cell), c1 = t1.cwiseMin(hi_cell);
        for (int k = c0.z(); k < c1.z(); ++k)
          for (int j = c0.y(); j < c1.y(); ++j) {
            const std::uint8_t* row = blocked_.data() + index(0, j, k);
            const std::uint8_t skip = k > floor ? 2 : 255;
            for (int i = c0.x(); i < c1.x(); ++i) {
              if (row[i] == 0 || row[i] == skip) continue;
              Aabb box = blockedBox(i, j, k);
              double d2 = detail::segmentBoxDistanceSquared(a, b, box.min, box.max);
              if (d2 == 0.0 || d2 < c2) return false;
            }
          }
      }
  return true;
}

}  // namespace tensegrone::world
