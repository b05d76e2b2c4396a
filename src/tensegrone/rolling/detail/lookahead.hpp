#pragma once
// Internal: the receding-horizon look-ahead of roll_space.hpp as a template over the score, so the
// searches that call it once per primitive step (stage 1's StepDirec) inline their score instead
// of calling it through std::function at every control boundary. Same arithmetic, same results.
#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

#include "tensegrone/tensegrity/primitives.hpp"

namespace tensegrone::rolling::detail {

/// A planar state with the cos and sin of its yaw, advanced by whole controls in closed form.
struct Frame {
  PlanarState state;
  double c = 1.0, s = 0.0;
};

inline Frame advance(const Frame& f, const Control& u) {
  const Vec2& d = u.displacement;
  Frame out;
  out.state.xy = f.state.xy + Vec2(f.c * d.x() - f.s * d.y(), f.s * d.x() + f.c * d.y());
  out.state.yaw = wrapAngle(f.state.yaw + u.heading_change);
  out.state.face = u.faces.back();
  out.c = f.c * u.cos_heading - f.s * u.sin_heading;
  out.s = f.s * u.cos_heading + f.c * u.sin_heading;
  return out;
}

inline int faceBefore(const Control& u, int from) {
  return u.faces.size() > 1 ? u.faces[u.faces.size() - 2] : from;
}

template <class Score>
double bestContinuation(const PrimitiveLibrary& lib, const Frame& f, int prev_face, int rolls,
                        int horizon, const Score& score) {
  double best = score(f.state, rolls);
  for (const Control& u : lib.controls(f.state.face)) {
    const int n = rolls + static_cast<int>(u.faces.size());
    if (n > horizon || u.faces[0] == prev_face) continue;
    best = std::min(
        best, bestContinuation(lib, advance(f, u), faceBefore(u, f.state.face), n, horizon, score));
  }
  return best;
}

/// lookaheadScores (roll_space.hpp) with the score inlined.
template <class Score>
std::vector<double> lookaheadScores(const PrimitiveLibrary& lib, const PlanarState& s,
                                    int prev_face, int horizon, const Score& score) {
  const auto& controls = lib.controls(s.face);
  std::vector<double> out(controls.size(), std::numeric_limits<double>::infinity());
  const Frame f{s, std::cos(s.yaw), std::sin(s.yaw)};
  for (std::size_t i = 0; i < controls.size(); ++i) {
    const Control& u = controls[i];
    if (u.faces[0] == prev_face) continue;
    const int n = static_cast<int>(u.faces.size());
    out[i] =
        bestContinuation(lib, advance(f, u), faceBefore(u, s.face), n, std::max(horizon, n), score);
  }
  return out;
}

}  // namespace tensegrone::rolling::detail
