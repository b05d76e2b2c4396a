#include "tensegrone/verify/scenario_check.hpp"

#include <algorithm>

#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::verify {
namespace {

constexpr double kTol = 1e-9;
constexpr int kFaceSubdivisions = 16;

class Checker {
 public:
  Checker(const Scenario& s, const world::World& w, const Tensegrity& t) : s_(s), w_(w), t_(t) {}

  std::vector<Fault> run() {
    checkTakeoffFaces();
    checkStart();
    checkGoal();
    std::stable_sort(faults_.begin(), faults_.end(), [](const Fault& a, const Fault& b) {
      return std::make_pair(a.line, a.column) < std::make_pair(b.line, b.column);
    });
    return std::move(faults_);
  }

 private:
  void fault(const std::string& path, const std::string& message) {
    const auto [line, column] = s_.source.find(path);
    faults_.push_back(Fault{s_.source.file, line, column, path, message});
  }
  static std::string surfaceName(SurfaceId on) {
    return on == kGround ? "the ground" : "the top of obstacle " + std::to_string(on);
  }
  // The surface component and its height for an `on` value of the file (ground or obstacle index).
  std::pair<SurfaceId, double> surfaceOf(SurfaceId on) const {
    if (on == kGround) return {kGround, w_.groundHeight()};
    const SurfaceId id = w_.surfaceOfObstacle(on);
    const world::Surface* surf = w_.surface(id);
    return {id, surf ? surf->height : w_.groundHeight()};
  }

  void checkTakeoffFaces() {
    const TensegritySpec& spec = s_.robot.tensegrity;
    if (!s_.robot.can_fly || !spec.thrust_axis) return;
    if (t_.takeoffFaces(spec).empty()) {
      fault("robot.tensegrity.thrust_axis",
            "no face is a takeoff face within max_takeoff_tilt_deg of this thrust axis");
    }
  }

  void checkStart() {
    const StartSpec& st = s_.start;
    if (st.on == kGround && !s_.world.ground_rollable) {
      fault("start.on", "the ground is not rollable (world.ground: none)");
      return;
    }
    const auto [id, height] = surfaceOf(st.on);
    const Pose pose = t_.restingPose(id, height, st.face, st.position, deg2rad(st.yaw_deg));
    const auto nodes = t_.worldNodes(pose);
    checkStartInBounds(nodes);
    checkStartSupported(nodes, id, st.on);
    if (!bodyClear(t_, w_, nodes, 0.0, id)) {
      fault("start", "the resting body collides with an obstacle");
    }
    checkFlyingOnlyStartFace();
  }
  void checkStartInBounds(const std::array<Vec3, 12>& nodes) {
    const Aabb& b = w_.bounds();
    for (const Vec3& p : nodes) {
      if ((p.array() < b.min.array() - kTol).any() || (p.array() > b.max.array() + kTol).any()) {
        fault("start.position", "the resting body reaches outside world.bounds");
        return;
      }
    }
  }
  void checkStartSupported(const std::array<Vec3, 12>& nodes, SurfaceId id, SurfaceId on) {
    for (int k : s_.start.face) {
      if (!w_.onSurface(id, nodes[k].head<2>())) {
        fault("start.position", "the resting body is not supported: contact node " +
                                    std::to_string(k) + " lies off " + surfaceName(on));
        return;
      }
    }
  }
  void checkFlyingOnlyStartFace() {
    if (s_.robot.can_roll || !s_.robot.can_fly) return;
    const auto takeoff = t_.takeoffFaces(s_.robot.tensegrity);
    const FaceNodes f = canonicalFace(s_.start.face);
    if (std::find(takeoff.begin(), takeoff.end(), f) == takeoff.end()) {
      fault("start.face", "a flying-only robot must start on a takeoff face, and [" +
                              std::to_string(f[0]) + ", " + std::to_string(f[1]) + ", " +
                              std::to_string(f[2]) + "] is not one");
    }
  }

  void checkGoal() {
    const GoalSpec& g = s_.goal;
    if (g.on == kAir) {
      int k = -1;
      if (w_.signedDistance(g.position, kAir, &k) <= 0.0) {
        fault("goal.position", "the hover goal lies inside obstacle " + std::to_string(k));
      }
      return;
    }
    if (g.on == kGround && !s_.world.ground_rollable) {
      fault("goal.on", "the ground is not rollable (world.ground: none)");
      return;
    }
    const auto [id, height] = surfaceOf(g.on);
    const Vec2 xy = g.position.head<2>();
    int k = -1;
    if (!w_.onSurface(id, xy)) {
      fault("goal.position", "lies on no part of " + surfaceName(g.on));
    } else if (w_.signedDistance(Vec3(xy.x(), xy.y(), height + 1e-3), id, &k) <= 0.0) {
      fault("goal.position", "lies on no part of " + surfaceName(g.on) + ": obstacle " +
                                 std::to_string(k) + " stands there");
    }
  }

  const Scenario& s_;
  const world::World& w_;
  const Tensegrity& t_;
  std::vector<Fault> faults_;
};

}  // namespace

bool bodyClear(const Tensegrity& tensegrity, const world::World& world,
               const std::array<Vec3, 12>& nodes, double clearance, SurfaceId ignore) {
  // Points on every hull face at barycentric steps of 1/16 (spacing below L/16 on every face).
  for (const FaceNodes& f : tensegrity.faces()) {
    const Vec3& a = nodes[f[0]];
    const Vec3& b = nodes[f[1]];
    const Vec3& c = nodes[f[2]];
    for (int i = 0; i <= kFaceSubdivisions; ++i) {
      for (int j = 0; i + j <= kFaceSubdivisions; ++j) {
        const double u = double(i) / kFaceSubdivisions, v = double(j) / kFaceSubdivisions;
        const Vec3 p = a + u * (b - a) + v * (c - a);
        if (world.signedDistanceUpTo(p, clearance + 1.0, ignore) < clearance - kTol) return false;
      }
    }
  }
  return true;
}

std::vector<Fault> checkScenario(const Scenario& scenario, const world::World& world,
                                 const Tensegrity& tensegrity) {
  return Checker(scenario, world, tensegrity).run();
}

std::vector<Fault> checkScenario(const Scenario& scenario, const world::World& world) {
  const Tensegrity t(scenario.robot.tensegrity);
  return checkScenario(scenario, world, t);
}

}  // namespace tensegrone::verify
