#pragma once
// Internal: windowed exact re-planning (an addition to the paper's two stages): the exact
// best-first search (reference_search.hpp) plans from waypoint to waypoint, each time to within a
// radius of the next one and at the end into the goal (on a required face). Two uses: the post-pass
// that shortens a rolled path (waypoints every `shortcut_window` rolls of it; the result replaces
// the path only when it has fewer rolls), and the fallback along the guide polyline when stage 1
// finds nothing.
#include <vector>

#include "tensegrone/core/termination.hpp"
#include "tensegrone/rolling/detail/rolled_path.hpp"
#include "tensegrone/rolling/reference_search.hpp"

namespace tensegrone::rolling {

struct WindowedResult {
  bool ok = false;
  RolledPath path;
  long expansions = 0;  ///< of all window searches
};

/// From `start` through the waypoints (each reached within `radius`; an unreachable waypoint is
/// skipped, at most `max_skips` in a row) into `goal`, each window searched with `window`;
/// `max_rolls` > 0 gives up once the path has that many rolls.
WindowedResult windowedSearch(const RollSpace& space, const RollBound& bound,
                              const PlanarState& start, const std::vector<Vec2>& waypoints,
                              double radius, const RollGoal& goal, const SearchOptions& window,
                              const Termination& termination, int max_skips = 0, int max_rolls = 0);

/// The post-pass's numbers (RollingSettings' shortcut_*).
struct ShortcutOptions {
  int window = 14;                        ///< rolls per re-planned window (0 = off)
  double radius = 0.7;                    ///< a window ends within this of the old path
  SearchOptions search{0.05, 5.0, 6000};  ///< per window search
};

struct ShortcutResult {
  RolledPath path;  ///< the shorter path, or the input when no shorter one was found
  bool improved = false;
  long expansions = 0;
};

/// The post-pass. @pre path starts at a valid state and ends in `goal`.
ShortcutResult shortcut(const RollSpace& space, const RollBound& bound, const RolledPath& path,
                        const RollGoal& goal, const ShortcutOptions& options,
                        const Termination& termination);

/// The improvement pass after the post-pass (an addition to the paper): not local like the
/// post-pass's windows. Stretches of `stretch` rolls (starting every stretch / 2 rolls) are scored
/// by their rolls over their own bound, RollBound::rolls of the straight distance between their
/// ends (a lower bound on their geodesic's); the worst, when it wastes at least `min_excess` rolls,
/// is re-planned as one window by the exact search with `search` (a larger budget than a post-pass
/// window's), then the rest of the path as the post-pass does (windows of the post-pass through
/// the old path's states). The result replaces the path only with fewer rolls; `attempts` rounds.
/// Budgets are expansions, so the result does not depend on the clock.
struct ImproveOptions {
  int stretch = 28;    ///< rolls (0 = off)
  int min_excess = 7;  ///< rolls (at 5 it cost forest 14 % of its CPU time for 0.3 % of its rolls)
  int attempts = 1;
  SearchOptions search{0.05, 5.0, 10000};
};

/// @pre path starts at a valid state and ends in `goal`.
ShortcutResult improveWorstStretch(const RollSpace& space, const RollBound& bound,
                                   const RolledPath& path, const RollGoal& goal,
                                   const ImproveOptions& options, const ShortcutOptions& windows,
                                   const Termination& termination);

/// Waypoints every `spacing` m of arc length along the polyline (its first point excluded, its last
/// point excluded: the goal follows).
std::vector<Vec2> waypointsAlong(const std::vector<Vec2>& polyline, double spacing);

}  // namespace tensegrone::rolling
