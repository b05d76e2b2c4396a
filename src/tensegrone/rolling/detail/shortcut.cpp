#include "tensegrone/rolling/detail/shortcut.hpp"

#include <algorithm>

namespace tensegrone::rolling {
namespace {

/// Appends a window's path (which starts at `out`'s last state), labelling each roll by its kind.
void append(const Tensegrity& t, const std::vector<PlanarState>& states, RolledPath* out) {
  for (std::size_t i = 1; i < states.size(); ++i) {
    out->states.push_back(states[i]);
    out->primitives.push_back(toString(t.findRoll(states[i - 1].face, states[i].face)->kind));
  }
}

}  // namespace

WindowedResult windowedSearch(const RollSpace& space, const RollBound& bound,
                              const PlanarState& start, const std::vector<Vec2>& waypoints,
                              double radius, const RollGoal& goal, const SearchOptions& window,
                              const Termination& termination, int max_skips, int max_rolls) {
  WindowedResult r;
  r.path.states.push_back(start);
  int skipped = 0;
  for (std::size_t k = 0; k <= waypoints.size(); ++k) {
    const bool last = k == waypoints.size();
    RollGoal sub = goal;
    if (!last) {
      sub.xy = waypoints[k];
      sub.tolerance = radius;
      sub.faces.clear();
    }
    const SearchResult w =
        referenceSearch(space, bound, r.path.states.back(), sub, window, termination);
    r.expansions += w.expansions;
    if (!w.ok) {
      if (last || ++skipped > max_skips || w.stopped_by == StopReason::kDeadline ||
          w.stopped_by == StopReason::kStopRequested)
        return r;
      continue;
    }
    skipped = 0;
    append(space.tensegrity(), w.states, &r.path);
    if (max_rolls > 0 && r.path.rolls() >= max_rolls) return r;
  }
  r.ok = true;
  return r;
}

ShortcutResult shortcut(const RollSpace& space, const RollBound& bound, const RolledPath& path,
                        const RollGoal& goal, const ShortcutOptions& options,
                        const Termination& termination) {
  ShortcutResult r;
  r.path = path;
  const int n = path.rolls();
  const int window = options.window;
  if (window <= 0 || n <= 1) return r;
  std::vector<Vec2> waypoints;
  for (int end = window; end < n; end += window) waypoints.push_back(path.states[end].xy);
  const WindowedResult w = windowedSearch(space, bound, path.states[0], waypoints, options.radius,
                                          goal, options.search, termination, 0, n);
  r.expansions = w.expansions;
  if (w.ok && w.path.rolls() < n) {
    r.improved = true;
    r.path = w.path;
  }
  return r;
}

namespace {

/// The stretch [i, i + stretch] (the last one ends at the path's end) wasting the most rolls over
/// its bound, or -1 when none wastes `min_excess`. Ties go to the earlier stretch.
int worstStretch(const RollBound& bound, const RolledPath& path, const ImproveOptions& o) {
  const int n = path.rolls();
  int worst = -1, worst_excess = o.min_excess - 1;
  for (int i = 0; i < n; i += std::max(1, o.stretch / 2)) {
    const int j = std::min(n, i + o.stretch);
    const int excess = (j - i) - bound.rolls((path.states[j].xy - path.states[i].xy).norm());
    if (excess > worst_excess) {
      worst = i;
      worst_excess = excess;
    }
    if (j == n) break;
  }
  return worst;
}

}  // namespace

ShortcutResult improveWorstStretch(const RollSpace& space, const RollBound& bound,
                                   const RolledPath& path, const RollGoal& goal,
                                   const ImproveOptions& o, const ShortcutOptions& windows,
                                   const Termination& termination) {
  ShortcutResult r;
  r.path = path;
  if (o.stretch <= 0 || windows.window <= 0) return r;
  for (int attempt = 0; attempt < o.attempts && !termination.expired(); ++attempt) {
    const RolledPath& cur = r.path;
    const int n = cur.rolls();
    const int i = worstStretch(bound, cur, o);
    if (i < 0) break;
    const int j = std::min(n, i + o.stretch);
    // The stretch as one window: into the goal when it ends the path, else near its end state.
    RollGoal sub = goal;
    if (j < n) {
      sub.xy = cur.states[j].xy;
      sub.tolerance = windows.radius;
      sub.faces.clear();
    }
    const SearchResult s = referenceSearch(space, bound, cur.states[i], sub, o.search, termination);
    r.expansions += s.expansions;
    if (!s.ok || static_cast<int>(s.states.size()) - 1 >= j - i) break;
    RolledPath next;
    next.states.assign(cur.states.begin(), cur.states.begin() + i + 1);
    next.primitives.assign(cur.primitives.begin(), cur.primitives.begin() + i);
    append(space.tensegrity(), s.states, &next);
    if (j < n) {  // the rest through the old path's states, as the post-pass
      std::vector<Vec2> waypoints;
      for (int k = j + windows.window; k < n; k += windows.window)
        waypoints.push_back(cur.states[k].xy);
      const int budget = n - next.rolls();  // fewer rolls than the old path, or give up
      const WindowedResult w =
          windowedSearch(space, bound, next.states.back(), waypoints, windows.radius, goal,
                         windows.search, termination, 0, budget);
      r.expansions += w.expansions;
      if (!w.ok || w.path.rolls() >= budget) break;
      append(space.tensegrity(), w.path.states, &next);
    }
    if (next.rolls() >= n) break;
    r.improved = true;
    r.path = std::move(next);
  }
  return r;
}

std::vector<Vec2> waypointsAlong(const std::vector<Vec2>& polyline, double spacing) {
  std::vector<Vec2> out;
  double next = spacing;  // arc length of the next waypoint
  double at = 0.0;
  for (std::size_t i = 1; i < polyline.size(); ++i) {
    const Vec2 d = polyline[i] - polyline[i - 1];
    const double len = d.norm();
    for (; next < at + len; next += spacing)
      out.push_back(polyline[i - 1] + d * ((next - at) / len));
    at += len;
  }
  // The last waypoint too close to the polyline's end adds nothing: the goal follows.
  if (!out.empty() && (out.back() - polyline.back()).norm() < 0.5 * spacing) out.pop_back();
  return out;
}

}  // namespace tensegrone::rolling
