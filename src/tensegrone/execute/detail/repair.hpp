#pragma once
// The executive's planners and its own world (docs/execute.md, When it replans): the rest of a
// rolling leg with the rolling planner, the rest of the mission with the joint planner, both from
// the measured pose, both avoiding the lost rolls.
#include <map>
#include <memory>
#include <optional>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/plan.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/tensegrity/primitives.hpp"

namespace tensegrone::world {
class World;
}
namespace tensegrone::rolling {
class RollingPlanner;
class RollingCollision;
}  // namespace tensegrone::rolling

namespace tensegrone::execute::detail {

using RollKey = std::pair<FaceNodes, FaceNodes>;

FaceNodes sortedFace(FaceNodes f);
std::string faceText(const FaceNodes& f);
Pose poseOf(const RollStep& s, SurfaceId on);

/// Moves a flight's start onto the measured takeoff centre (by `offset`), the offset fading out
/// along the control points (the landing stays), and resamples the curve (docs/execute.md).
void moveFlightStart(FlySegment& f, const Vec3& offset);

/// The joint planner's deadline for a mission repair, s (also the robot's wait for it).
double missionDeadline(const Scenario& scenario);

/// The suspect faults (docs/execute.md, Faults): over the rolls commanded since some miss (the
/// best such start: a fault that comes late is not outweighed by the rolls made before it), each
/// fault library (its lost rolls, `lost[i]`) scores +1 for a roll it lists as lost that missed,
/// -1 for a roll it keeps that missed (a roll's misses count once: an intact body that cannot make
/// one roll at one place misses it again), and -1 for every landing of a roll it lists as lost.
/// The suspects are the libraries with the best score when it reaches `min_evidence`, else none;
/// of those, the ones with the fewest landings over the whole run of rolls they list as lost.
/// `outcomes`: every roll commanded, in order, and whether it missed its face.
std::vector<std::size_t> suspectFaults(const std::vector<std::set<RollKey>>& lost,
                                       const std::vector<std::pair<RollKey, bool>>& outcomes,
                                       int min_evidence);

struct LegRequest {
  SurfaceId on = kGround;
  Pose start;
  Vec2 goal = Vec2::Zero();
  double tolerance = 0.5;
  bool takeoff = false;          ///< end on a takeoff face
  std::vector<FaceNodes> faces;  ///< else, when not empty: end on one of these (the goal's face)
  /// The rest of the plan being repaired, the next planned step first: a local repair rejoins it
  /// a few rolls ahead before the whole leg is replanned (docs/execute.md, When it replans).
  std::vector<RollStep> ahead;
  double margin = 0.0;           ///< execution margin added to the rolling clearance
  double rejoin_m = 0.06;        ///< a rejoin ends this close to the planned step's centre
  double rejoin_yaw_deg = 12.0;  ///< and this close to its yaw
};

struct Repair {
  bool ok = false;
  std::string change;               ///< what changed, or why there is no repair
  std::vector<RollStep> steps;      ///< a leg repair: the new steps, step 0 = start
  std::vector<Segment> segments;    ///< a mission repair: the new rest of the mission
  bool with_margin = true;          ///< a leg repair planned with the execution margin
  int attempts = 0;                 ///< a whole-leg repair: the rolling planner's runs
  std::vector<std::string> failed;  ///< why each run before the last gave nothing usable
  std::string stages;               ///< the last run's stage counters (bench_execute prints them)
};

class Repairer {
 public:
  /// `avoid_unverified`: rolls whose command the gait search never saw land count as lost.
  Repairer(const Scenario& scenario, const GaitTable& gait, std::uint64_t seed,
           bool avoid_unverified);
  ~Repairer();

  /// The executive's world: the scenario's plus the obstacles seen so far.
  const world::World& world() const { return *known_; }
  void addObstacle(const Obstacle& o);  ///< takes effect at the next repair
  void loseRoll(const RollKey& roll) {
    const RollKey k{sortedFace(roll.first), sortedFace(roll.second)};
    failed_.insert(k);
    stale_ = lost_.insert(k).second || stale_;  // the next repair plans without it
  }
  /// From now on plans with a damaged body's library (docs/execute.md, A damaged body's library):
  /// its rolls' outcomes, with `lost` (its lost rolls, sorted faces) lost to every repair too.
  void useLibrary(const PrimitiveData& data, const std::set<RollKey>& lost);
  /// Back to the scenario's library (the rolls that failed meanwhile stay lost).
  void revertLibrary();
  bool damaged() const { return damaged_.has_value(); }
  /// The rolls lost because their commands kept missing (not the unverified ones).
  const std::set<RollKey>& failed() const { return failed_; }
  /// A roll it has no command for, or one it lost.
  bool usesLostRoll(const std::vector<RollStep>& steps) const;
  /// The exact roll from `from` onto `to` keeps the rolling clearance plus `margin` in the known
  /// world (the body is where it was measured, not where it was planned).
  bool rollClear(const Pose& from, const FaceNodes& to, double margin);

  /// A local rejoin of `request.ahead` (the exact search a few rolls ahead), else the whole leg.
  Repair leg(const LegRequest& request, double t);
  Repair mission(const Pose& start, double flight_s_left);

 private:
  void rebuild();
  Repair rejoin(const LegRequest& q, double t);
  const Scenario& sc_;
  Tensegrity body_;
  WorldSpec spec_;
  bool stale_ = false;
  std::unique_ptr<world::World> known_;
  PrimitiveLibrary library_;
  std::unique_ptr<rolling::RollingPlanner> rolling_;
  /// The known world's roll checks with the rolling clearance plus a margin.
  const rolling::RollingCollision& collision(SurfaceId on, double margin);
  std::map<std::pair<SurfaceId, double>, std::unique_ptr<rolling::RollingCollision>> collision_;
  std::set<RollKey> commands_, lost_, failed_;
  std::optional<PrimitiveData> damaged_;  ///< the library useLibrary switched to
  std::set<RollKey> intact_lost_;         ///< lost_ before it
  std::vector<FaceNodes> takeoff_;
  Rng rng_;
};

}  // namespace tensegrone::execute::detail
