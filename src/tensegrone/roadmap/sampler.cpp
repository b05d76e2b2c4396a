#include "tensegrone/roadmap/sampler.hpp"

#include <algorithm>
#include <cmath>

#include "tensegrone/world/world.hpp"

namespace tensegrone::roadmap {
namespace {

// A uniform point of the disk of radius r, by rejection from its square (no trigonometry, so the
// stream of draws is the same on every build).
Vec2 uniformInDisk(Rng& rng, double r) {
  for (;;) {
    const double dy = rng.uniform(-1.0, 1.0);  // y first: gcc's order, on every compiler
    const double dx = rng.uniform(-1.0, 1.0);
    const Vec2 d(dx, dy);
    if (d.squaredNorm() <= 1.0) return r * d;
  }
}

bool nearBox(const Aabb& box, const Vec2& xy, double margin) {
  return xy.x() >= box.min.x() - margin && xy.x() <= box.max.x() + margin &&
         xy.y() >= box.min.y() - margin && xy.y() <= box.max.y() + margin;
}

}  // namespace

LabeledSampler::LabeledSampler(const ModeVisibility& visibility, double theta_local)
    : visibility_(visibility), theta_local_(theta_local) {}

std::pair<double, double> LabeledSampler::heights() const {
  const world::World& world = visibility_.world();
  const Aabb& b = world.bounds();
  const RoadmapQuery& query = visibility_.query();
  // A robot that cannot fly keeps no air sample: its draws are made only in the layer that can
  // give a surface sample (an addition to Alg. 1; a maze's ground got 5x the samples).
  double z_lo = b.min.z(), z_hi = b.max.z();
  if (!query.can_fly && !world.surfaces().empty()) {
    z_lo = z_hi = world.surfaces().front().height;
    for (const world::Surface& s : world.surfaces()) {
      z_lo = std::min(z_lo, s.height);
      z_hi = std::max(z_hi, s.height);
    }
    z_lo = std::max(z_lo, b.min.z());
    z_hi = std::min(z_hi + theta_local_, b.max.z());
  }
  return {z_lo, z_hi};
}

// Alg. 1, lines 3-16.
void LabeledSampler::draw(Rng& rng, std::vector<LabeledSample>& out) const {
  const Aabb& b = visibility_.world().bounds();
  const auto [z_lo, z_hi] = heights();
  // Draws in named locals, last coordinate first: argument order is unspecified in C++ and the
  // same seed must give the same plan from every compiler (gcc's order kept, goldens unchanged).
  const double z = rng.uniform(z_lo, z_hi);
  const double y = rng.uniform(b.min.y(), b.max.y());
  const double x = rng.uniform(b.min.x(), b.max.x());
  const Vec3 p(x, y, z);
  label(rng, p, out);
}

void LabeledSampler::draw(Rng& rng, std::vector<LabeledSample>& out,
                          const RoadmapRegion& region) const {
  if (region.whole_world) return draw(rng, out);
  const Aabb& b = visibility_.world().bounds();
  // Uniform in the corridor: (s, t) uniform in the rectangle [-w, L + w] x [-w, w] along and
  // across the axis, kept when inside the corridor (its round ends) and the bounds.
  const Vec2 d = region.b - region.a;
  const double length = d.norm();
  const Vec2 u = length > 0.0 ? Vec2(d / length) : Vec2(1.0, 0.0);
  const Vec2 v(-u.y(), u.x());
  const double w = region.half_width;
  for (int i = 0; i < kRegionTries; ++i) {
    const double t = rng.uniform(-w, w);
    const double s = rng.uniform(-w, length + w);
    const Vec2 xy = region.a + s * u + t * v;
    if (xy.x() < b.min.x() || xy.x() > b.max.x() || xy.y() < b.min.y() || xy.y() > b.max.y() ||
        !region.contains(xy))
      continue;
    const auto [z_lo, z_hi] = heights();
    label(rng, Vec3(xy.x(), xy.y(), rng.uniform(z_lo, z_hi)), out);
    return;
  }
}

void LabeledSampler::label(Rng& rng, const Vec3& p, std::vector<LabeledSample>& out) const {
  const world::World& world = visibility_.world();
  const RoadmapQuery& query = visibility_.query();
  if (query.can_roll) {
    const std::vector<world::Surface>& surfaces = world.surfaces();
    const auto offer = [&](const world::Surface& s) {
      const double above = p.z() - s.height;
      if (above < 0.0 || above >= theta_local_) return;
      if (!nearBox(s.box, p.head<2>(), theta_local_)) return;          // no offset could reach it
      const Vec2 xy = p.head<2>() + uniformInDisk(rng, theta_local_);  // planeProj, line 7
      const Vec3 q(xy.x(), xy.y(), s.height + query.centre_height);
      if (visibility_.surfaceFree(s.id, q)) out.push_back({q, s.id});  // lines 8-10
    };
    // The surfaces near p from the grid, in the same (ascending) order as a scan of them all:
    // the same draws, without a cost per surface of the world.
    if (theta_local_ <= ModeVisibility::kSurfaceGridMargin) {
      visibility_.surfaceGrid().forEachNear(p.head<2>(), [&](int i) { offer(surfaces[i]); });
    } else {
      for (const world::Surface& s : surfaces) offer(s);
    }
  }
  if (query.can_fly && visibility_.airFree(p)) out.push_back({p, kAir});  // lines 13-15
}

}  // namespace tensegrone::roadmap
