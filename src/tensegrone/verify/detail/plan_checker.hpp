#pragma once
// The plan checker's state, shared by its rule groups (docs/verify.md): header and robot
// (plan_check.cpp), rolling (plan_check_roll.cpp), body clearance (plan_check_clearance.cpp),
// flights (plan_check_fly.cpp), goal and cost (plan_check_goal.cpp). Internal to verify.
#include <array>
#include <memory>
#include <string>
#include <vector>

#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/tensegrity/primitives.hpp"
#include "tensegrone/verify/plan_check.hpp"

namespace tensegrone::world {
class World;
}

namespace tensegrone::verify::detail {

inline constexpr double kCalibratedTolM = 1e-3;  // plan.md: calibrated steps agree within 1 mm

using Nodes = std::array<Vec3, 12>;

std::string fmt(double v);

/// The hull of the body derived here from the nodes by brute force: a triple is a face when every
/// other node lies on one side of its plane.
struct Hull {
  std::vector<FaceNodes> faces;
  bool valid = false;
};
Hull hullOf(const std::vector<Vec3>& nodes);

/// True when f and g share two nodes (written to *edge when given).
bool adjacent(const FaceNodes& f, const FaceNodes& g, std::array<int, 2>* edge);

struct Totals {
  double roll_length = 0.0, fly_length = 0.0, climb = 0.0, flight_time = 0.0, end_time = 0.0;
  int rolls = 0, flights = 0, landings = 0;
};

/// A fly segment's curve: position (order 0), velocity (1) or acceleration (2) at time t.
struct CurveEval {
  const FlySegment& f;
  Vec3 operator()(double t, int order) const {
    return evalUniformBspline(f.control_points, f.degree, f.knot_interval_s, t, order);
  }
};

class Checker {
 public:
  Checker(const Scenario& sc, const world::World& w, const Plan& plan, const VerifyOptions& opt)
      : sc_(sc), world_(w), plan_(plan), opt_(opt) {}

  std::vector<Violation> run();

 private:
  // header and robot (plan_check.cpp)
  void add(int seg, int step, const std::string& rule, const std::string& msg);
  bool checkHeader();
  Pose startPose() const;
  double surfaceHeight(SurfaceId id) const;
  Nodes worldNodes(const Quat& q, const Vec3& c) const;
  bool truthMode() const { return opt_.support_tol_m > 0.0; }
  /// Equal ids, or (truth mode) two ids naming the same rollable surface.
  bool sameSurface(SurfaceId a, SurfaceId b) const;
  /// The plane a roll segment's step 0 rests on: its contact nodes' mean height.
  double contactHeight(const RollStep& st) const;
  // rolling (plan_check_roll.cpp)
  Pose checkRoll(int seg, const RollSegment& r, Pose prev);
  /// How long the roll a -> b takes: the library's outcome (geometric: the robot's roll_s).
  double rollDuration(const RollStep& a, const RollStep& b) const;
  /// Step 0 of a roll segment is the pose the robot is in: the start, or where a flight landed.
  void checkSameRest(int seg, const RollStep& st, const Pose& prev, SurfaceId on);
  bool checkResting(int seg, int k, const Pose& p, double h);
  void checkRollStep(int seg, int k, const Pose& a, const Pose& b, double h);
  /// Calibrated libraries (plan.md): the step's nodes lie within 1 mm of the library's outcome
  /// composed in the previous pose's face frame (docs/primitives.md).
  bool matchesLibrary(int seg, int k, const Pose& a, const Pose& b, double h);
  void checkSweep(int seg, int k, const Pose& a, const Pose& b, double h,
                  const std::array<int, 2>& edge);
  // body clearance (plan_check_clearance.cpp)
  /// The hull of the nodes keeps the rolling clearance from every obstacle but its support and
  /// stays in the bounds. Faces are checked by Lipschitz subdivision: the distance field changes by
  /// at most the distance moved, so a triangle whose centroid is farther than clearance + its
  /// radius is clear.
  bool bodyClear(const Nodes& w, SurfaceId support, std::string* why) const;
  /// Exact shortcut: the hull lies in the ball about the nodes' mean reaching the farthest node,
  /// so a ball clear by the clearance makes every face and every obstacle-inside test pass.
  bool ballClear(const Nodes& w, SurfaceId support, double clearance) const;
  static Vec3 meanOf(const Nodes& w);
  bool insideHull(const Nodes& w, const Vec3& p) const;
  bool triangleClear(const Vec3& a, const Vec3& b, const Vec3& c, SurfaceId support,
                     double clearance, int depth) const;
  // flying (plan_check_fly.cpp)
  bool checkFly(int seg, const FlySegment& f, Pose* pose);
  void checkRestingEnds(int seg, const FlySegment& f, bool hover);
  void checkSamples(int seg, const FlySegment& f, double T, const CurveEval& eval);
  /// Take-off and landing corridors, clearance elsewhere, bounds, per-axis limits; arc length and
  /// climb.
  void checkFlightPath(int seg, const FlySegment& f, double T, const CurveEval& eval,
                       const Pose& start, SurfaceId landing, double landing_h, bool hover);
  // goal and cost (plan_check_goal.cpp)
  void checkGoal(const Pose& pose, bool at_rest);
  void checkCosts();

  const Scenario& sc_;
  const world::World& world_;
  const Plan& plan_;
  VerifyOptions opt_;
  std::vector<Violation> out_;
  Hull hull_;
  double node_radius_ = 0.0;
  std::vector<FaceNodes> takeoff_;
  Totals totals_;
  std::unique_ptr<Tensegrity> geometry_;
  std::unique_ptr<PrimitiveLibrary> library_;
};

}  // namespace tensegrone::verify::detail
