#pragma once
// Guide paths pulled tight before any leg is planned (an addition to the paper, after
// Fast-Planner's path shortening of each topological path): the roadmap's polylines run between
// random guards and bridges, often metres past the corner they turn around.
#include "tensegrone/core/guide_path.hpp"
#include "tensegrone/roadmap/visibility.hpp"

namespace tensegrone::roadmap {

/// How far apart the points of a polyline are set before each shortcut round, and how many rounds.
struct ShorteningOptions {
  double spacing = 0.5;  ///< m
  int rounds = 3;
};

/// One leg's polyline shortened within its mode's free space: the points are set at most
/// options.spacing apart, then from each kept point the farthest point still joined to it by a
/// clear link is kept next (line-of-sight shortcuts); each round repeats this on the result
/// (string pulling: the kept points slide towards the corners). A roll leg's links are roll links
/// on its surface (ModeVisibility::link: the body sphere with the rolling clearance, the footprint
/// supported). A fly leg keeps its points outside the free air (the resting points and the
/// climbs of its takeoff and landing) and shortens each run of free-air points with fly links.
/// Never longer than the input; its first and last points stay.
Polyline shortenLeg(const ModeVisibility& visibility, const GuideLeg& leg,
                    const ShorteningOptions& options = {});

/// Every leg shortened (mode switches stay where they are), the legs' and the path's costs
/// recomputed by the energy model; each leg's roadmap polyline is kept in
/// GuideLeg::roadmap_polyline.
GuidePath shortenGuidePath(const ModeVisibility& visibility, const GuidePath& path,
                           const ShorteningOptions& options = {});

}  // namespace tensegrone::roadmap
