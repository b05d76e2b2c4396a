#include "tensegrone/rolling/shortcut.hpp"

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

ShortcutResult shortcut(const RollSpace& space, const RollBound& bound, const RolledPath& path,
                        const RollGoal& goal, const RollingSettings& settings,
                        const Termination& termination) {
  ShortcutResult r;
  r.path = path;
  const int n = path.rolls();
  const int window = settings.shortcut_window;
  if (window <= 0 || n <= 1) return r;
  RollingSettings s = settings;
  s.reference_resolution_m = settings.shortcut_resolution_m;
  s.reference_resolution_deg = settings.shortcut_resolution_deg;
  s.reference_max_expansions = settings.shortcut_max_expansions;
  RolledPath out;
  out.states.push_back(path.states[0]);
  for (int end = window;; end += window) {
    const bool last = end >= n;
    RollGoal sub = goal;
    if (!last) {
      sub.xy = path.states[end].xy;
      sub.tolerance = settings.shortcut_radius;
      sub.faces.clear();
    }
    const SearchResult w = referenceSearch(space, bound, out.states.back(), sub, s, termination);
    r.expansions += w.expansions;
    if (!w.ok) return r;
    append(space.tensegrity(), w.states, &out);
    if (out.rolls() >= n) return r;  // no shorter already
    if (last) break;
  }
  r.improved = true;
  r.path = std::move(out);
  return r;
}

}  // namespace tensegrone::rolling
