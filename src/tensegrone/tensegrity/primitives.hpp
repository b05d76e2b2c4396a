#pragma once
// The motion-primitive library U = {u_DL, u_LD, u_LL, u_DLD} (paper Sec. 4.2.1, eq. 14; Sec. 6):
// each primitive is a sequence of roll kinds; from a given face it has concrete instances (which
// neighbour to roll to), each with its outcome in the contact face's frame. Outcomes are derived
// from the geometry by default or loaded from a calibration file (docs/primitives.md).
#include <string>
#include <utility>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/pose.hpp"
#include "tensegrone/core/primitive_data.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone {

/// A resting state on a plane: the centre's projection, the pose's yaw (scenario.md) and the face.
struct PlanarState {
  Vec2 xy = Vec2::Zero();
  double yaw = 0.0;
  int face = 0;
};

/// One directed roll's outcome in the from-face's frame (origin at the centre's projection, x along
/// the yaw direction, y to its left seen from above).
struct RollOutcome {
  int from = -1;
  int to = -1;
  Vec2 displacement = Vec2::Zero();
  double heading_change = 0.0;  ///< rad: yaw after minus yaw before, wrapped
  double duration_s = 1.0;
  double energy = 0.0;  ///< relative units; geometric default: the centre's ground travel in m
};

/// A primitive: a named sequence of roll kinds, e.g. "DLD" = closed -> open -> closed.
struct Primitive {
  std::string name;
  std::vector<RollKind> kinds;
};

/// One primitive applied from one face through specific neighbours: its composed outcome.
struct Control {
  int primitive = 0;                 ///< index into PrimitiveLibrary::primitives()
  std::vector<int> faces;            ///< the faces rolled onto, in order (the last is the end face)
  Vec2 displacement = Vec2::Zero();  ///< in the start face's frame
  double heading_change = 0.0;
  double cos_heading = 1.0;  ///< cos and sin of heading_change (look-ahead searches compose them)
  double sin_heading = 0.0;
  double duration_s = 0.0;
  double energy = 0.0;
  double travel = 0.0;  ///< sum of the centre's ground travel over the rolls
};

class PrimitiveLibrary {
 public:
  /// The paper's four primitives with outcomes of the exact rolls of `t`; each roll lasts roll_s.
  static PrimitiveLibrary geometric(const Tensegrity& t, double roll_s = 1.0);
  /// A calibrated library from a file's contents as io read them (docs/primitives.md): checks
  /// that every roll entry names two adjacent faces of `t`, once.
  /// @throws InputError naming the file's line and column for each fault.
  static PrimitiveLibrary fromData(const Tensegrity& t, const PrimitiveData& data, double roll_s);
  /// "geometric" gives geometric(); a file gives fromData(spec.primitives_data).
  /// @throws InternalError when a file is named but its data was not read (io reads it).
  static PrimitiveLibrary fromSpec(const Tensegrity& t, const TensegritySpec& spec);
  /// A calibration document holding every roll's outcome (io::parsePrimitives reads it back).
  std::string toJson() const;

  bool calibrated() const { return calibrated_; }
  const std::vector<Primitive>& primitives() const { return primitives_; }
  /// The outcome of the roll from -> to. @pre the faces are adjacent.
  const RollOutcome& outcome(int from, int to) const;
  /// Every instance of every primitive applicable from `face`, in a fixed order.
  const std::vector<Control>& controls(int face) const { return controls_[face]; }

  /// The state after one roll (the library's outcome composed in the state's frame).
  PlanarState apply(const PlanarState& s, int to_face) const;
  /// The state after a whole control.
  PlanarState apply(const PlanarState& s, const Control& c) const;
  /// A copy without the controls that make any of the directed rolls `lost` (face indices
  /// from, to), and whose hasRoll refuses them: the library of a damaged body (docs/execute.md,
  /// Faults).
  PrimitiveLibrary withoutRolls(const std::vector<std::pair<int, int>>& lost) const;
  /// False for a roll withoutRolls removed (every search that steps roll by roll asks). @pre the
  /// faces are adjacent.
  bool hasRoll(int from, int to) const { return removed_.empty() || !removed_[slot(from, to)]; }
  /// Largest centre travel of any single roll (for bounds and heuristics).
  double maxRollTravel() const;

 private:
  PrimitiveLibrary() = default;
  void buildControls(const Tensegrity& t);
  int slot(int from, int to) const;

  bool calibrated_ = false;
  std::vector<Primitive> primitives_;
  std::vector<RollOutcome> outcomes_;  ///< 60, ordered like Tensegrity::rolls()
  std::vector<std::array<int, 3>> neighbour_faces_;
  std::vector<std::vector<Control>> controls_;
  std::vector<FaceNodes> faces_;
  std::vector<bool> removed_;  ///< by slot; empty: none removed
};

/// A state's resting pose (the inverse of planarState).
Pose poseOf(const Tensegrity& t, const PlanarState& s, SurfaceId surface, double height);
/// The planar state of a resting pose.
PlanarState planarState(const Tensegrity& t, const Pose& p);

}  // namespace tensegrone
