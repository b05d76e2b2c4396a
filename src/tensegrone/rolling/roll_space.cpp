#include "tensegrone/rolling/roll_space.hpp"

#include "tensegrone/rolling/detail/lookahead.hpp"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <deque>
#include <limits>

namespace tensegrone::rolling {

bool RollGoal::faceOk(int face) const {
  return faces.empty() || std::binary_search(faces.begin(), faces.end(), face);
}

bool RollGoal::reached(const PlanarState& s) const {
  return (s.xy - xy).norm() <= tolerance && faceOk(s.face);
}

double RollGoal::gap(const Vec2& p) const { return std::max(0.0, (p - xy).norm() - tolerance); }

Pose RollSpace::pose(const PlanarState& s) const {
  return poseOf(t_, s, collision_.surface(), collision_.height());
}

namespace {

std::uint64_t bitsOf(double v) {
  std::uint64_t b = 0;
  std::memcpy(&b, &v, sizeof b);
  return b;
}

}  // namespace

std::size_t RollSpace::RollKeyHash::operator()(const RollKey& k) const {
  std::uint64_t h = k.x * 0x9E3779B97F4A7C15ULL;
  h = (h ^ (h >> 29) ^ k.y) * 0xBF58476D1CE4E5B9ULL;
  h = (h ^ (h >> 31) ^ k.yaw) * 0x94D049BB133111EBULL;
  h ^= static_cast<std::uint64_t>(k.face * 32 + k.to);
  return static_cast<std::size_t>(h ^ (h >> 32));
}

bool RollSpace::step(const PlanarState& s, int to_face, PlanarState* out) const {
  const PlanarState next = lib_.apply(s, to_face);  // `out` may alias `s`
  if (!lib_.hasRoll(s.face, to_face)) {             // lost on a damaged body: no search may use it
    *out = next;
    return false;
  }
  const RollKey key{bitsOf(s.xy.x()), bitsOf(s.xy.y()), bitsOf(s.yaw), s.face, to_face};
  const auto it = memo_.find(key);
  bool ok = false;
  if (it != memo_.end()) {
    ok = it->second;
  } else {
    const bool same =
        s.face == last_state_.face && s.xy == last_state_.xy && s.yaw == last_state_.yaw;
    if (!same) {
      last_state_ = s;
      last_pose_ = pose(s);
    }
    ok = collision_.rollValid(last_pose_, to_face);
    if (ok && lib_.calibrated()) ok = collision_.poseValid(pose(next));
    memo_.emplace(key, ok);
  }
  *out = next;
  return ok;
}

bool RollSpace::apply(const PlanarState& s, const Control& c,
                      std::vector<PlanarState>* states) const {
  PlanarState x = s;
  states->clear();
  for (int f : c.faces) {
    if (!step(x, f, &x)) return false;
    states->push_back(x);
  }
  return true;
}

// Exhaustive over every roll sequence of exactly n rolls from every face, n = 1..k, by
// branch and bound: a roll's displacement does not depend on where it starts (only on the face
// and, rotated, on the heading), so from a state at depth d the remaining n - d rolls add at most
// best[n - d]; a branch that cannot beat the best n-roll distance found so far is cut. Exact: the
// same maxima as the plain 6 x 3^n enumeration, which made k = 14 take seconds.
RollBound::RollBound(const Tensegrity& t, const PrimitiveLibrary& lib, int k) {
  std::vector<double> best(k + 1, 0.0);
  for (int n = 1; n <= k; ++n) {
    for (int f = 0; f < Tensegrity::kFaces; ++f) {
      std::vector<std::pair<PlanarState, int>> stack{{PlanarState{Vec2::Zero(), 0.0, f}, 0}};
      while (!stack.empty()) {
        const auto [s, depth] = stack.back();
        stack.pop_back();
        const double d = s.xy.norm();
        if (depth == n) {
          best[n] = std::max(best[n], d);
          continue;
        }
        // Cut only a branch that stays clearly below (1e-9 m: rounding cannot make it the maximum).
        if (depth > 0 && d + best[n - depth] < best[n] - 1e-9) continue;
        for (const Neighbour& nb : t.neighbours(s.face))
          stack.push_back({lib.apply(s, nb.face), depth + 1});
      }
    }
  }
  reach_.assign(k + 1, 0.0);
  for (int n = 1; n <= k; ++n) reach_[n] = std::max(reach_[n - 1], best[n]);
}

int RollBound::rolls(double distance) const {
  if (distance <= 0.0) return 0;
  const int k = static_cast<int>(reach_.size()) - 1;
  const double b = reach_[k];
  const long q0 = std::max(0L, static_cast<long>(distance / b) - 1);
  for (long n = q0 * k;; ++n) {
    const double bound = static_cast<double>(n / k) * b + reach_[n % k];
    if (bound >= distance) return static_cast<int>(n);
  }
}

std::vector<double> lookaheadScores(const PrimitiveLibrary& lib, const PlanarState& s,
                                    int prev_face, int horizon,
                                    const std::function<double(const PlanarState&, int)>& score) {
  return detail::lookaheadScores(lib, s, prev_face, horizon, score);
}

int bestControl(const std::vector<double>& scores, const std::vector<bool>& excluded) {
  int best = -1;
  for (int i = 0; i < static_cast<int>(scores.size()); ++i)
    if (!excluded[i] && scores[i] < std::numeric_limits<double>::infinity() &&
        (best < 0 || scores[i] < scores[best]))
      best = i;
  return best;
}

int lookahead(const PrimitiveLibrary& lib, const PlanarState& s, int prev_face, int horizon,
              const std::vector<bool>& excluded,
              const std::function<double(const PlanarState&, int)>& score) {
  return bestControl(lookaheadScores(lib, s, prev_face, horizon, score), excluded);
}

std::vector<int> faceDistances(const Tensegrity& t, const std::vector<int>& faces) {
  std::vector<int> d(Tensegrity::kFaces, faces.empty() ? 0 : -1);
  std::deque<int> queue;
  for (int f : faces) {
    d[f] = 0;
    queue.push_back(f);
  }
  while (!queue.empty()) {
    const int f = queue.front();
    queue.pop_front();
    for (const Neighbour& nb : t.neighbours(f))
      if (d[nb.face] < 0) {
        d[nb.face] = d[f] + 1;
        queue.push_back(nb.face);
      }
  }
  return d;
}

}  // namespace tensegrone::rolling
