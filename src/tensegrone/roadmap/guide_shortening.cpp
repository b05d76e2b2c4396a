#include "tensegrone/roadmap/guide_shortening.hpp"

#include <algorithm>
#include <cmath>
#include <functional>

namespace tensegrone::roadmap {
namespace {

using Visible = std::function<bool(const Vec3&, const Vec3&)>;

/// The polyline with points added so that consecutive points are at most `spacing` apart.
Polyline densified(const Polyline& p, double spacing) {
  Polyline out;
  if (p.empty()) return out;
  out.push_back(p.front());
  for (std::size_t i = 1; i < p.size(); ++i) {
    const int n = std::max(1, static_cast<int>(std::ceil((p[i] - p[i - 1]).norm() / spacing)));
    for (int k = 1; k <= n; ++k) out.push_back(p[i - 1] + (p[i] - p[i - 1]) * (double(k) / n));
  }
  return out;
}

/// Greedy line-of-sight shortcuts: from each kept point, the last point of the run of points
/// it sees one after another. A point that sees its successor only through the old segment keeps
/// that segment (the input's links are clear by construction).
Polyline shortcuts(const Polyline& p, const Visible& visible) {
  if (p.size() <= 2) return p;
  Polyline out{p.front()};
  std::size_t anchor = 0;
  for (std::size_t j = anchor + 2; j < p.size(); ++j) {
    if (visible(p[anchor], p[j])) continue;
    anchor = j - 1;
    out.push_back(p[anchor]);
  }
  out.push_back(p.back());
  return out;
}

/// String pulling by corner cutting: each interior point v between a and b becomes the two points
/// v + s (a - v) and v + s (b - v) with the largest s (bisection, at most 0.9) whose joining link
/// is clear (both parts of the old links are); the cut points settle against the obstacles' corners
/// over the rounds.
Polyline cutCorners(const Polyline& p, const Visible& visible, int steps) {
  if (p.size() <= 2) return p;
  Polyline out{p.front()};
  for (std::size_t i = 1; i + 1 < p.size(); ++i) {
    const Vec3 a = out.back(), b = p[i + 1], v = p[i];
    double lo = 0.0, hi = 0.9;
    for (int k = 0; k < steps; ++k) {
      const double mid = k == 0 ? hi : 0.5 * (lo + hi);
      if (visible(v + mid * (a - v), v + mid * (b - v))) {
        lo = mid;
        if (k == 0) break;  // the whole cut is clear
      } else {
        hi = mid;
      }
    }
    if (lo <= 0.0) {
      out.push_back(v);
      continue;
    }
    out.push_back(v + lo * (a - v));
    out.push_back(v + lo * (b - v));
  }
  out.push_back(p.back());
  return out;
}

Polyline pulled(const Polyline& p, const Visible& visible, const ShorteningOptions& o) {
  Polyline best = p;
  for (int round = 0; round < o.rounds; ++round) {
    Polyline next = shortcuts(densified(best, o.spacing), visible);
    next = shortcuts(cutCorners(next, visible, o.cut_steps), visible);
    const double gain = polylineLength(best) - polylineLength(next);
    if (gain <= 0.0) break;
    best = std::move(next);
    if (gain < o.min_gain * polylineLength(best)) break;
  }
  return best;
}

}  // namespace

Polyline shortenLeg(const ModeVisibility& v, const GuideLeg& leg, const ShorteningOptions& o) {
  const Polyline& p = leg.polyline;
  if (p.size() <= 2) return p;
  if (leg.mode == Mode::kRoll) {
    const SurfaceId s = leg.surface;
    return pulled(
        p, [&](const Vec3& a, const Vec3& b) { return v.link(a, s, b, s).has_value(); }, o);
  }
  const Visible air = [&](const Vec3& a, const Vec3& b) {
    const auto l = v.link(a, kAir, b, kAir);
    return l && l->kind == LinkKind::kFly;
  };
  // Runs of free-air points are shortened; the points between them (resting points, climbs that
  // touch a support) stay.
  Polyline out;
  Polyline run;
  const auto flush = [&] {
    const Polyline s = pulled(run, air, o);
    out.insert(out.end(), s.begin(), s.end());
    run.clear();
  };
  for (const Vec3& q : p) {
    if (v.airFree(q)) {
      run.push_back(q);
      continue;
    }
    flush();
    out.push_back(q);
  }
  flush();
  return polylineLength(out) < polylineLength(p) ? out : p;
}

GuidePath shortenGuidePath(const ModeVisibility& v, const GuidePath& path,
                           const ShorteningOptions& o) {
  GuidePath out = path;
  out.cost = 0.0;
  const EnergyModel& energy = v.query().energy;
  for (GuideLeg& leg : out.legs) {
    leg.roadmap_polyline = leg.polyline;
    leg.polyline = shortenLeg(v, leg, o);
    // The switch costs (takeoff, landing) stay; the travel is costed anew.
    const LinkKind kind = leg.mode == Mode::kRoll ? LinkKind::kRoll : LinkKind::kFly;
    leg.cost +=
        travelCost(kind, leg.polyline, energy) - travelCost(kind, leg.roadmap_polyline, energy);
    out.cost += leg.cost;
  }
  return out;
}

}  // namespace tensegrone::roadmap
