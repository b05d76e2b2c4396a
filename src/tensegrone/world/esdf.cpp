// Occupancy rasterized from the exact shapes, then the exact Euclidean distance transform of
// Felzenszwalb & Huttenlocher ("Distance Transforms of Sampled Functions", 2012): the lower
// envelope of parabolas along each axis in turn, over squared distances in voxel units.
#include "tensegrone/world/esdf.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tensegrone/world/detail/footprint.hpp"
#include "tensegrone/world/occupancy_map.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::world {
namespace {

constexpr float kFar = std::numeric_limits<float>::infinity();

/// Trilinear interpolation of voxel-centre values between the 8 centres around p, clamped to the
/// grid (the gradient is 0 along a clamped axis); next to an infinite value it returns that value
/// with a zero gradient.
template <class VoxelValue>
double trilinear(const VoxelGrid& grid, const VoxelValue& value, const Vec3& p, Vec3* gradient) {
  const Vec3& origin = grid.origin;
  const double res = grid.resolution;
  const Eigen::Vector3i& dims = grid.dims;
  Eigen::Vector3i i0;
  Vec3 t, dt;  // weights along each axis and d(weight)/dp
  for (int a = 0; a < 3; ++a) {
    const double u = (p[a] - origin[a]) / res - 0.5;
    const double uc = std::clamp(u, 0.0, dims[a] - 1.0);
    i0[a] = std::min(static_cast<int>(std::floor(uc)), std::max(dims[a] - 2, 0));
    t[a] = dims[a] > 1 ? uc - i0[a] : 0.0;
    dt[a] = (u == uc && dims[a] > 1) ? 1.0 / res : 0.0;
  }
  double c[2][2][2];
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy)
      for (int dx = 0; dx < 2; ++dx) {
        const Eigen::Vector3i v =
            (i0 + Eigen::Vector3i(dx, dy, dz)).cwiseMin(dims - Eigen::Vector3i::Ones());
        c[dz][dy][dx] = value(v);
        if (std::isinf(c[dz][dy][dx])) {  // no site in the region: no finite field to interpolate
          if (gradient) gradient->setZero();
          return c[dz][dy][dx];
        }
      }
  auto lerp = [](double a, double b, double w) { return a + (b - a) * w; };
  double cy[2][2], cz[2];
  for (int dz = 0; dz < 2; ++dz)
    for (int dy = 0; dy < 2; ++dy) cy[dz][dy] = lerp(c[dz][dy][0], c[dz][dy][1], t.x());
  for (int dz = 0; dz < 2; ++dz) cz[dz] = lerp(cy[dz][0], cy[dz][1], t.y());
  const double d = lerp(cz[0], cz[1], t.z());
  if (gradient) {
    double gx[2], gy[2];
    for (int dz = 0; dz < 2; ++dz) {
      gx[dz] = lerp(c[dz][0][1] - c[dz][0][0], c[dz][1][1] - c[dz][1][0], t.y());
      gy[dz] = cy[dz][1] - cy[dz][0];
    }
    *gradient = Vec3(lerp(gx[0], gx[1], t.z()) * dt.x(), lerp(gy[0], gy[1], t.z()) * dt.y(),
                     (cz[1] - cz[0]) * dt.z());
  }
  return d;
}

/// Scratch buffers of one 1-D transform.
struct Envelope {
  std::vector<int> v;     ///< parabola apexes of the lower envelope
  std::vector<float> z;   ///< boundaries between them
  std::vector<float> in;  ///< the line's input
  void resize(int n) {
    v.resize(n);
    z.resize(n + 1);
    in.resize(n);
  }
};

/// The 1-D lower envelope of parabolas (q - p)^2 + f(p) over the finite f(p), in place on `line`
/// (stride apart). Infinite entries are no parabola at all.
void transform1d(float* line, int n, std::ptrdiff_t stride, Envelope& e) {
  int k = -1;
  for (int q = 0; q < n; ++q) {
    const float fq = line[q * stride];
    e.in[q] = fq;
    if (fq == kFar) continue;
    const float hq = fq + static_cast<float>(q) * q;
    float s = -kFar;
    while (k >= 0) {
      const int p = e.v[k];
      s = (hq - (e.in[p] + static_cast<float>(p) * p)) / (2.0f * static_cast<float>(q - p));
      if (s > e.z[k]) break;
      --k;
    }
    ++k;
    e.v[k] = q;
    e.z[k] = k == 0 ? -kFar : s;
  }
  if (k < 0) return;  // no site on this line: stays infinite
  e.z[k + 1] = kFar;
  int j = 0;
  for (int q = 0; q < n; ++q) {
    while (e.z[j + 1] < static_cast<float>(q)) ++j;
    const float d = static_cast<float>(q - e.v[j]);
    line[q * stride] = d * d + e.in[e.v[j]];
  }
}

/// Squared distance along x to the nearest site of the row (the first axis needs no envelope).
void rowDistance(float* row, int n) {
  float last = -kFar;
  for (int i = 0; i < n; ++i) {
    if (row[i] == 0.0f) last = static_cast<float>(i);
    row[i] = static_cast<float>(i) - last;
  }
  last = kFar;
  for (int i = n - 1; i >= 0; --i) {
    if (row[i] == 0.0f) last = static_cast<float>(i);
    row[i] = std::min(row[i], last - static_cast<float>(i));
    row[i] = row[i] * row[i];
  }
}

/// Squared voxel distance from every voxel of the box [lo, hi) to the nearest site, in place:
/// `f` holds 0 at sites and infinity elsewhere. Polls `stop` once per slab of each pass; false when
/// it fired (f is then partly transformed).
bool squaredTransform(std::vector<float>& f, const Eigen::Vector3i& dims, const Eigen::Vector3i& lo,
                      const Eigen::Vector3i& hi, const Termination& stop) {
  const std::ptrdiff_t sy = dims.x(), sz = static_cast<std::ptrdiff_t>(dims.x()) * dims.y();
  const Eigen::Vector3i n = hi - lo;
  Envelope e;
  e.resize(n.maxCoeff());
  auto at = [&](int i, int j, int k) { return f.data() + k * sz + j * sy + i; };
  for (int k = lo.z(); k < hi.z(); ++k) {
    if (stop.expired()) return false;
    for (int j = lo.y(); j < hi.y(); ++j) rowDistance(at(lo.x(), j, k), n.x());
  }
  for (int k = lo.z(); k < hi.z(); ++k) {
    if (stop.expired()) return false;
    for (int i = lo.x(); i < hi.x(); ++i) transform1d(at(i, lo.y(), k), n.y(), sy, e);
  }
  // Along z a whole row of x at a time is gathered into a small buffer, so lines are cache-local.
  std::vector<float> slab(static_cast<std::size_t>(n.x()) * n.z());
  for (int j = lo.y(); j < hi.y(); ++j) {
    if (stop.expired()) return false;
    for (int k = 0; k < n.z(); ++k) std::copy_n(at(lo.x(), j, lo.z() + k), n.x(), &slab[k * n.x()]);
    for (int i = 0; i < n.x(); ++i) transform1d(&slab[i], n.z(), n.x(), e);
    for (int k = 0; k < n.z(); ++k) std::copy_n(&slab[k * n.x()], n.x(), at(lo.x(), j, lo.z() + k));
  }
  return true;
}

/// Resizes `v` to `n` zeroes one slab at a time, polling `stop` between slabs: on a large grid the
/// first touch of fresh pages is itself a long step. False when `stop` fired.
template <class T>
bool zeroedPolled(std::vector<T>& v, std::size_t n, std::size_t slab, const Termination& stop) {
  v.clear();
  v.reserve(n);
  while (v.size() < n) {
    if (stop.expired()) return false;
    v.resize(std::min(n, v.size() + slab), T(0));
  }
  return true;
}

/// Marks the voxels whose centres lie inside obstacle o (an extrusion: column by column).
void rasterize(const Obstacle& o, const VoxelGrid& grid, std::vector<std::uint8_t>& occ) {
  const Vec3& origin = grid.origin;
  const double res = grid.resolution;
  const Eigen::Vector3i& dims = grid.dims;
  const Aabb b = boundingBox(o);
  auto first = [&](double x, int a) {  // first centre index >= x
    return static_cast<int>(std::clamp(std::ceil((x - origin[a]) / res - 0.5), 0.0, 1.0 * dims[a]));
  };
  const Eigen::Vector3i lo(first(b.min.x(), 0), first(b.min.y(), 1), first(b.min.z(), 2));
  const Eigen::Vector3i hi(first(b.max.x(), 0), first(b.max.y(), 1), first(b.max.z(), 2));
  const detail::Rotation2 rot = detail::Rotation2::of(o);
  const double z0 = detail::zBottom(o), z1 = detail::zTop(o);
  for (int j = lo.y(); j <= std::min(hi.y(), dims.y() - 1); ++j) {
    for (int i = lo.x(); i <= std::min(hi.x(), dims.x() - 1); ++i) {
      const Vec2 xy = origin.head<2>() + Vec2(i + 0.5, j + 0.5) * res;
      if (o.type != ShapeType::kSphere && detail::footprintDistance(o, rot, xy).distance >= 0.0) {
        continue;
      }
      for (int k = lo.z(); k <= std::min(hi.z(), dims.z() - 1); ++k) {
        const Vec3 c(xy.x(), xy.y(), origin.z() + (k + 0.5) * res);
        const bool in = o.type == ShapeType::kSphere ? (c - o.center).norm() < o.radius
                                                     : (c.z() > z0 && c.z() < z1);
        if (in) occ[grid.index({i, j, k})] = 1;
      }
    }
  }
}

}  // namespace

bool World::markOccupied(const VoxelGrid& grid, std::vector<std::uint8_t>& occ,
                         const Termination& stop) const {
  Aabb covered;
  covered.min = grid.origin;
  covered.max = grid.origin + grid.dims.cast<double>() * grid.resolution;
  for (int k : obstaclesInBox(covered)) {
    if (stop.expired()) return false;
    rasterize(shapes()[k], grid, occ);
  }
  if (const OccupancyMap* m = map()) {
    for (int k = 0; k < grid.dims.z(); ++k) {
      if (stop.expired()) return false;
      for (int j = 0; j < grid.dims.y(); ++j)
        for (int i = 0; i < grid.dims.x(); ++i) {
          const Vec3 p = grid.centerOf({i, j, k});
          const Eigen::Vector3i c = m->cellOf(p);
          if (m->blocked(c.x(), c.y(), c.z()) && p.z() < m->blockedBox(c.x(), c.y(), c.z()).max.z())
            occ[grid.index({i, j, k})] = 1;
        }
    }
  }
  return true;
}

Esdf::Esdf(const World& world, const Aabb& region, double resolution, const Termination& stop)
    : grid_{region.min, resolution, Eigen::Vector3i::Zero()} {
  const Vec3 n = (region.max - region.min) / resolution;
  Eigen::Vector3i& dims = grid_.dims;
  for (int a = 0; a < 3; ++a) dims[a] = std::max(1, static_cast<int>(std::ceil(n[a] - 1e-9)));
  const std::size_t slab = static_cast<std::size_t>(dims.x()) * dims.y();
  if (!zeroedPolled(occ_, slab * dims.z(), slab, stop)) {
    complete_ = false;
    return;
  }
  if (!world.markOccupied(grid_, occ_, stop)) {
    complete_ = false;
    return;
  }
  computeDistances(stop);
}

Esdf Esdf::fromOccupancy(const Vec3& origin, double resolution, const Eigen::Vector3i& dims,
                         const std::vector<std::uint8_t>& occupied) {
  Esdf e;
  e.grid_ = VoxelGrid{origin, resolution, dims};
  e.occ_ = occupied;
  e.computeDistances(Termination());
  return e;
}

void Esdf::computeDistances(const Termination& stop) {
  const Eigen::Vector3i& dims = grid_.dims;
  const std::size_t n = occ_.size();
  if (!zeroedPolled(dist_, n, std::max<std::size_t>(1, n / std::max(1, dims.z())), stop)) {
    complete_ = false;
    return;
  }
  Eigen::Vector3i lo = dims, hi = Eigen::Vector3i::Zero();
  for (int k = 0; k < dims.z(); ++k)
    for (int j = 0; j < dims.y(); ++j)
      for (int i = 0; i < dims.x(); ++i) {
        if (!occ_[index(i, j, k)]) continue;
        lo = lo.cwiseMin(Eigen::Vector3i(i, j, k));
        hi = hi.cwiseMax(Eigen::Vector3i(i + 1, j + 1, k + 1));
      }
  const float r = static_cast<float>(grid_.resolution);
  // Inside first: the distance to the nearest free centre. That centre lies within the occupied
  // voxels' box grown by one voxel (clamping a farther free centre onto that box's shell brings it
  // nearer), so this transform runs over that box only; its results are kept for occupied voxels.
  std::vector<float> inside;
  const bool any = (hi.array() > lo.array()).all();
  if (any) {
    lo = (lo.array() - 1).max(0);
    hi = (hi.array() + 1).min(dims.array());
    for (int k = lo.z(); k < hi.z(); ++k)
      for (int j = lo.y(); j < hi.y(); ++j)
        for (int i = lo.x(); i < hi.x(); ++i)
          dist_[index(i, j, k)] = occ_[index(i, j, k)] ? kFar : 0.0f;
    if (!squaredTransform(dist_, dims, lo, hi, stop)) {
      complete_ = false;
      return;
    }
    for (int k = lo.z(); k < hi.z(); ++k)
      for (int j = lo.y(); j < hi.y(); ++j)
        for (int i = lo.x(); i < hi.x(); ++i)
          if (occ_[index(i, j, k)]) inside.push_back(-std::sqrt(dist_[index(i, j, k)]) * r);
  }
  // Outside: the distance to the nearest occupied centre.
  for (std::size_t v = 0; v < n; ++v) dist_[v] = occ_[v] ? 0.0f : kFar;
  if (!squaredTransform(dist_, dims, Eigen::Vector3i::Zero(), dims, stop)) {
    complete_ = false;
    return;
  }
  for (std::size_t v = 0; v < n; ++v) dist_[v] = std::sqrt(dist_[v]) * r;
  if (!any) return;
  std::size_t next = 0;
  for (int k = lo.z(); k < hi.z(); ++k)
    for (int j = lo.y(); j < hi.y(); ++j)
      for (int i = lo.x(); i < hi.x(); ++i)
        if (occ_[index(i, j, k)]) dist_[index(i, j, k)] = inside[next++];
}

double Esdf::distance(const Vec3& p, Vec3* gradient) const {
  return trilinear(
      grid_, [this](const Eigen::Vector3i& v) { return voxelDistance(v); }, p, gradient);
}

LazyDistanceField::LazyDistanceField(const World& world, const Vec3& origin, double resolution,
                                     const Eigen::Vector3i& dims, double cap)
    : world_(&world), grid_{origin, resolution, dims}, cap_(cap) {}

double LazyDistanceField::voxelDistance(const Eigen::Vector3i& v) const {
  // A key for any voxel, inside the grid or not (21 bits per axis, offset so negatives fit).
  const auto key = [](int a) { return static_cast<std::size_t>(a + (1 << 20)) & 0x1fffff; };
  const std::size_t k = (key(v.z()) << 42) | (key(v.y()) << 21) | key(v.x());
  const auto [it, inserted] = cache_.try_emplace(k, 0.0);
  if (inserted) {
    it->second = std::min(world_->signedDistanceUpTo(grid_.centerOf(v), cap_), cap_);
  }
  return it->second;
}

double LazyDistanceField::distance(const Vec3& p, Vec3* gradient) const {
  return trilinear(
      grid_, [this](const Eigen::Vector3i& v) { return voxelDistance(v); }, p, gradient);
}

}  // namespace tensegrone::world
