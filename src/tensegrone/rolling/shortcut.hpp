#pragma once
// A post-pass that shortens a rolled path (an addition to the paper's two stages): the path is cut
// into windows of `shortcut_window` rolls, and the exact best-first search (reference_search.hpp)
// re-plans each window from where the new path stands to within `shortcut_radius` of the old
// path's window end (the last window: to the goal, on a required face). Every roll of the new path
// is checked like any other; the new path replaces the old one only when it has fewer rolls.
#include "tensegrone/core/settings.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/rolling/reference_search.hpp"
#include "tensegrone/rolling/sst.hpp"

namespace tensegrone::rolling {

struct ShortcutResult {
  RolledPath path;  ///< the shorter path, or the input when no shorter one was found
  bool improved = false;
  long expansions = 0;  ///< of all window searches
};

/// @pre path starts at a valid state and ends in `goal`. Within each window search's
/// settings.shortcut_max_expansions; stops (keeping the input) when `termination` expires.
ShortcutResult shortcut(const RollSpace& space, const RollBound& bound, const RolledPath& path,
                        const RollGoal& goal, const RollingSettings& settings,
                        const Termination& termination);

}  // namespace tensegrone::rolling
