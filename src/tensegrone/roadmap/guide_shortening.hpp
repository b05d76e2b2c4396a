#pragma once
// Guide paths pulled tight before any leg is planned (an addition to the paper, after
// Fast-Planner's path shortening of each topological path): the roadmap's polylines run between
// random guards and bridges, often metres past the corner they turn around.
#include "tensegrone/core/guide_path.hpp"
#include "tensegrone/roadmap/visibility.hpp"

namespace tensegrone::roadmap {

/// How far apart the points of a polyline are set before each shortcut round, and how many rounds.
struct ShorteningOptions {
  double spacing = 0.5;    ///< m
  int rounds = 8;          ///< at most
  int cut_steps = 6;       ///< bisection steps of a corner cut
  double min_gain = 1e-3;  ///< a round shortening the path by less than this share is the last
};

/// One leg's polyline shortened within its mode's free space, in rounds: the points are set at
/// most options.spacing apart, then from each kept point the last of the run of points it joins by
/// clear links is kept next (line-of-sight shortcuts), then each kept point's corner is cut as deep
/// as the cut stays clear (string pulling: the points settle against the obstacles' corners), then
/// the shortcuts again; until a round gains less than options.min_gain. A roll leg's links are roll
/// links on its surface (ModeVisibility::link: the body sphere with the rolling clearance, the
/// footprint supported). A fly leg keeps its points outside the free air (the resting points and
/// the climbs of its takeoff and landing) and shortens each run of free-air points with fly links.
/// Never longer than the input; its first and last points stay.
Polyline shortenLeg(const ModeVisibility& visibility, const GuideLeg& leg,
                    const ShorteningOptions& options = {});

/// Every leg shortened (mode switches stay where they are), the legs' and the path's costs
/// recomputed by the energy model; each leg's roadmap polyline is kept in
/// GuideLeg::roadmap_polyline.
GuidePath shortenGuidePath(const ModeVisibility& visibility, const GuidePath& path,
                           const ShorteningOptions& options = {});

}  // namespace tensegrone::roadmap
