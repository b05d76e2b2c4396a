#include "tensegrone/aerial/detail/front_end.hpp"

#include <algorithm>
#include <cmath>

#include "tensegrone/aerial/bresenham.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::aerial {
namespace {

VoxelGrid gridOver(const Aabb& box, double res) {
  const Vec3 n = (box.size() / res).array().ceil().max(1.0);
  return VoxelGrid{box.min, res, n.cast<int>()};
}

}  // namespace

Aabb legBox(const world::World& world, const LegFrame& f, const std::vector<Vec3>& guide,
            double margin) {
  Aabb box{f.start.cwiseMin(f.end), f.start.cwiseMax(f.end)};
  for (const Vec3& p : {f.climb_top, f.descent_top})
    box.min = box.min.cwiseMin(p), box.max = box.max.cwiseMax(p);
  for (const Vec3& p : guide) box.min = box.min.cwiseMin(p), box.max = box.max.cwiseMax(p);
  box.min = (box.min.array() - margin).matrix().cwiseMax(f.bounds.min);
  box.max = (box.max.array() + margin).matrix().cwiseMin(f.bounds.max);
  const Aabb column{Vec3(box.min.x(), box.min.y(), f.bounds.min.z()),
                    Vec3(box.max.x(), box.max.y(), f.bounds.max.z())};
  // -inf when nothing stands in the column: box.max.z() is kept.
  box.max.z() = std::max(box.max.z(), world.topIn(column) + f.R + margin);
  box.max.z() = std::min(box.max.z(), f.bounds.max.z());
  return box;
}

LegField makeField(const world::World& world, const Aabb& box, const LegFrame& f,
                   const AerialSettings& settings) {
  LegField out;
  out.grid = gridOver(box, settings.resolution);
  if (settings.collision != CollisionMethod::kEsdf) return out;
  // Exact up to every margin the back end asks for (d_min grows by 2 resolutions in retries).
  const double cap = f.R + settings.d_min + 4.0 * settings.resolution;
  out.lazy = std::make_unique<world::LazyDistanceField>(world, out.grid.origin, out.grid.resolution,
                                                        out.grid.dims, cap);
  return out;
}

DistanceField LegField::distance() const {
  if (lazy) return [l = lazy.get()](const Vec3& p, Vec3* g) { return l->distance(p, g); };
  return {};
}

FreeSpace::FreeSpace(const world::World& world, const LegField& field, const LegFrame& f)
    : world_(world), field_(field), f_(f) {}

bool FreeSpace::operator()(const Voxel& v) const {
  const std::size_t i = field_.grid.index(v);
  if (const std::uint8_t* known = cache_.find(i)) return *known != 0;
  const bool free = decide(v);
  cache_.tryEmplace(i, free ? 1 : 0);
  return free;
}

bool FreeSpace::decide(const Voxel& v) const {
  const Vec3 c = field_.grid.centerOf(v);
  if (boundaryDistance(f_, c, nullptr) <= 0.0) return false;
  if (field_.lazy) return field_.lazy->voxelDistance(v) > f_.R;  // exact at the centre (cap > R)
  return world_.signedDistanceUpTo(c, f_.R + 1e-3) > f_.R;
}

std::vector<Vec3> keyPoints(const VoxelGrid& grid, const FreeVoxel& free, const AstarResult& a,
                            const LegFrame& f) {
  std::vector<Vec3> keys;
  for (int i : longestVisiblePath(grid, free, a.voxels)) keys.push_back(grid.centerOf(a.voxels[i]));
  keys.front() = f.climb_top;
  if (!a.truncated) keys.back() = f.descent_top;
  if (keys.size() == 1) keys.push_back(keys.front());
  return keys;
}

std::string astarFailure(const std::string& reason) {
  if (reason == "start not free") return "no free space above the take-off point";
  return reason;
}

}  // namespace tensegrone::aerial
