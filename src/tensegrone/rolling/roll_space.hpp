#pragma once
// What every rolling search steps through: planar states on one surface, moved by the primitive
// library's outcomes and checked by the collision and support model.
#include <cstdint>
#include <functional>
#include <unordered_map>
#include <vector>

#include "tensegrone/rolling/collision.hpp"
#include "tensegrone/tensegrity/primitives.hpp"

namespace tensegrone::rolling {

/// A goal region: within `tolerance` of `xy`, on one of `faces` (ascending indices; empty = any).
struct RollGoal {
  Vec2 xy = Vec2::Zero();
  double tolerance = 0.5;
  std::vector<int> faces;
  bool faceOk(int face) const;
  bool reached(const PlanarState& s) const;
  /// Ground distance still to cover: max(0, |xy - goal| - tolerance).
  double gap(const Vec2& p) const;
};

class RollSpace {
 public:
  RollSpace(const Tensegrity& t, const PrimitiveLibrary& lib, const RollingCollision& collision)
      : t_(t), lib_(lib), collision_(collision) {}

  const Tensegrity& tensegrity() const { return t_; }
  const PrimitiveLibrary& library() const { return lib_; }
  const RollingCollision& collision() const { return collision_; }
  Pose pose(const PlanarState& s) const;
  /// One roll: the library's outcome. Valid when the exact swept roll from the pose is clear and
  /// the end pose is supported (and, with a calibrated library, the calibrated end pose is valid
  /// too).
  bool step(const PlanarState& s, int to_face, PlanarState* out) const;
  /// A whole control (not thread-safe: one RollSpace per plan); `states` receives the state after
  /// each roll (when valid).
  bool apply(const PlanarState& s, const Control& c, std::vector<PlanarState>* states) const;

 private:
  const Tensegrity& t_;
  const PrimitiveLibrary& lib_;
  const RollingCollision& collision_;
  /// The exact state and target face of a roll (its doubles' bits).
  struct RollKey {
    std::uint64_t x, y, yaw;
    int face, to;
    bool operator==(const RollKey& o) const {
      return x == o.x && y == o.y && yaw == o.yaw && face == o.face && to == o.to;
    }
  };
  struct RollKeyHash {
    std::size_t operator()(const RollKey& k) const;
  };
  /// Verdicts of rolls already checked, by the exact state and target face: SST and stage 2 expand
  /// the same nodes again and again (lookup only, so no iteration order decides anything).
  mutable std::unordered_map<RollKey, bool, RollKeyHash> memo_;
  /// The pose of the state checked last: a search checks the rolls from one state in a row.
  mutable PlanarState last_state_{Vec2(std::nan(""), 0.0), 0.0, -1};
  mutable Pose last_pose_;
};

/// Lower bound on the rolls needed to cover a ground distance (docs/tensegrity.md "How fast rolling
/// can be"): the best distance of every roll sequence of up to K rolls, found exhaustively,
/// extended by subadditivity, dmax(qK + r) <= q dmax(K) + dmax(r).
class RollBound {
 public:
  RollBound(const Tensegrity& t, const PrimitiveLibrary& lib, int k = 7);
  /// Fewest rolls that can cover `distance`.
  int rolls(double distance) const;
  /// Best distance per roll over K rolls (the yardstick of the heuristic).
  double perRoll() const { return reach_.back() / static_cast<double>(reach_.size() - 1); }
  /// Largest distance any sequence of n <= K rolls reaches.
  double reach(int n) const { return reach_[n]; }

 private:
  std::vector<double> reach_;  ///< monotone envelope of dmax(0..K)
};

/// Receding-horizon primitive choice (the greedy StepDirec of Alg. 8 with a short look-ahead): for
/// each control from `s`, the lowest score(state, rolls so far) at any control boundary of the
/// control sequences of at most `horizon` rolls it begins (+inf for a control rolling straight back
/// onto `prev_face`). Controls compose in closed form (no trigonometry per step).
std::vector<double> lookaheadScores(const PrimitiveLibrary& lib, const PlanarState& s,
                                    int prev_face, int horizon,
                                    const std::function<double(const PlanarState&, int)>& score);
/// The control of lowest finite score not marked in `excluded` (ties: the first); -1 if none.
int bestControl(const std::vector<double>& scores, const std::vector<bool>& excluded);
/// bestControl(lookaheadScores(...), excluded).
int lookahead(const PrimitiveLibrary& lib, const PlanarState& s, int prev_face, int horizon,
              const std::vector<bool>& excluded,
              const std::function<double(const PlanarState&, int)>& score);

/// Fewest rolls from each face to a face of `faces` in the face graph (all zeros when empty).
std::vector<int> faceDistances(const Tensegrity& t, const std::vector<int>& faces);

}  // namespace tensegrone::rolling
