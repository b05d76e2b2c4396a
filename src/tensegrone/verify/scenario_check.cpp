#include "tensegrone/verify/scenario_check.hpp"

#include <algorithm>
#include <cstdio>

#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/tensegrity/primitives.hpp"
#include "tensegrone/verify/detail/polygon_check.hpp"
#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::verify {
namespace {

constexpr double kTol = 1e-9;

void sortByMark(std::vector<Fault>& faults);
constexpr int kFaceSubdivisions = 16;

class Checker {
 public:
  Checker(const Scenario& s, const world::World& w, const Tensegrity& t) : s_(s), w_(w), t_(t) {}

  std::vector<Fault> run() {
    checkTakeoffFaces();
    checkStart();
    checkGoal();
    sortByMark(faults_);
    checkLibrary();
    return std::move(faults_);
  }

 private:
  void fault(const std::string& path, const std::string& message) {
    const auto [line, column] = s_.source.find(path);
    faults_.push_back(Fault{s_.source.file, line, column, path, message});
  }
  static std::string surfaceName(SurfaceId on) {
    if (on >= kMapSurfaceBase) return "the map's top " + std::to_string(on - kMapSurfaceBase);
    return on == kGround ? "the ground" : "the top of obstacle " + std::to_string(on);
  }
  // The surface component and its height for an `on` value of the file (ground or obstacle index).
  std::pair<SurfaceId, double> surfaceOf(SurfaceId on) const {
    if (on == kGround) return {kGround, w_.groundHeight()};
    const SurfaceId id = on >= kMapSurfaceBase ? on : w_.surfaceOfObstacle(on);
    const world::Surface* surf = w_.surface(id);
    return {id, surf ? surf->height : w_.groundHeight()};
  }

  // The library file's own faults, in its order, after the scenario's.
  void checkLibrary() {
    const TensegritySpec& spec = s_.robot.tensegrity;
    if (spec.primitives == "geometric" || !spec.primitives_data) return;
    try {
      (void)PrimitiveLibrary::fromData(t_, *spec.primitives_data, spec.roll_s);
    } catch (const InputError& e) {
      fault("robot.tensegrity.primitives",
            "names a faulty primitive library file: " + spec.primitives_data->file);
      faults_.insert(faults_.end(), e.faults().begin(), e.faults().end());
    }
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

void sortByMark(std::vector<Fault>& faults) {
  std::stable_sort(faults.begin(), faults.end(), [](const Fault& a, const Fault& b) {
    return std::make_pair(a.line, a.column) < std::make_pair(b.line, b.column);
  });
}

/// The rules between fields and sections, before any other (the shapes and the poses read the
/// fields they relate): each `on` names an obstacle of the world with a rollable top; the start
/// and the goal lie in the bounds; `on: air` only for a robot that can fly; a flying robot has
/// takeoff faces or a thrust axis, never both (docs/scenario.md, Faults).
std::vector<Fault> fieldFaults(const Scenario& s) {
  std::vector<Fault> faults;
  const auto fault = [&](const std::string& path, const std::string& message) {
    const auto [line, column] = s.source.find(path);
    faults.push_back(Fault{s.source.file, line, column, path, message});
  };
  const auto& obstacles = s.world.obstacles;
  const auto on = [&](const std::string& path, SurfaceId id) {
    if (id < 0) return;                 // the ground or the air
    if (id >= kMapSurfaceBase) return;  // a map top, resolved by position (resolveMapTops)
    const std::string name = std::to_string(id);
    if (static_cast<std::size_t>(id) >= obstacles.size()) {
      fault(path, "names obstacle " + name + ", but the world has " +
                      std::to_string(obstacles.size()) + " obstacles");
    } else if (!obstacles[id].top_rollable) {
      fault(path,
            "obstacle " + name + " (" + toString(obstacles[id].type) + ") has no rollable top");
    }
  };
  const auto inBounds = [&](const std::string& path, const Vec3& p, int axes) {
    const Aabb& b = s.world.bounds;
    for (int i = 0; i < axes; ++i) {
      if (p[i] < b.min[i] || p[i] > b.max[i]) {
        fault(path, "lies outside world.bounds");
        return;
      }
    }
  };
  on("start.on", s.start.on);
  inBounds("start.position", Vec3(s.start.position.x(), s.start.position.y(), 0.0), 2);
  on("goal.on", s.goal.on);
  inBounds("goal.position", s.goal.position, s.goal.on == kAir ? 3 : 2);
  if (s.goal.on == kAir && !s.robot.can_fly) {
    fault("goal.on", "on: air needs a robot that can fly, but modes has no fly");
  }
  const TensegritySpec& t = s.robot.tensegrity;
  const std::string takeoff = "robot.tensegrity.takeoff_faces";
  // A file that gives takeoff_faces (even empty) beside thrust_axis gives both.
  if (t.thrust_axis && (!t.takeoff_faces.empty() || s.source.marks.count(takeoff) > 0)) {
    fault("robot.tensegrity.thrust_axis", "give takeoff_faces or thrust_axis, not both");
  }
  if (s.robot.can_fly && !t.thrust_axis && t.takeoff_faces.empty()) {
    fault(takeoff, "must not be empty while the robot can fly (modes has fly)");
  }
  sortByMark(faults);
  return faults;
}

/// The rules every later one relies on (the world is built from the obstacles, poses from the
/// faces): each named face is a face of the body's hull, each prism's outline a simple polygon
/// with area, and no obstacle lies wholly outside the bounds (docs/scenario.md, Faults).
std::vector<Fault> shapeFaults(const Scenario& s, const Tensegrity& t) {
  std::vector<Fault> faults = fieldFaults(s);
  if (!faults.empty()) return faults;
  const auto fault = [&](const std::string& path, const std::string& message) {
    const auto [line, column] = s.source.find(path);
    faults.push_back(Fault{s.source.file, line, column, path, message});
  };
  const auto face = [&](const std::string& path, const FaceNodes& f) {
    if (t.faceIndex(f) >= 0) return;
    fault(path, "[" + std::to_string(f[0]) + ", " + std::to_string(f[1]) + ", " +
                    std::to_string(f[2]) + "] is not a face of the robot's hull");
  };
  const TensegritySpec& spec = s.robot.tensegrity;
  if (!spec.thrust_axis) {
    for (std::size_t i = 0; i < spec.takeoff_faces.size(); ++i) {
      face("robot.tensegrity.takeoff_faces[" + std::to_string(i) + "]", spec.takeoff_faces[i]);
    }
  }
  face("start.face", s.start.face);
  if (s.goal.face_requirement == FaceRequirement::kFace) face("goal.face", s.goal.face);
  const Aabb& bounds = s.world.bounds;
  for (std::size_t i = 0; i < s.world.obstacles.size(); ++i) {
    const Obstacle& o = s.world.obstacles[i];
    const std::string path = "world.obstacles[" + std::to_string(i) + "]";
    if (o.type == ShapeType::kPrism) {
      const std::string problem = polygonProblem(o.polygon);
      if (!problem.empty()) {
        fault(path + ".polygon", problem);
        continue;
      }
    }
    const Aabb b = world::boundingBox(o);
    if ((b.max.array() <= bounds.min.array()).any() ||
        (b.min.array() >= bounds.max.array()).any()) {
      fault(path, "lies wholly outside world.bounds");
    }
  }
  sortByMark(faults);
  return faults;
}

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
  std::vector<Fault> faults = shapeFaults(scenario, tensegrity);
  if (!faults.empty()) return faults;
  if (scenario.start.on == kMapTopUnder || scenario.goal.on == kMapTopUnder) {
    Scenario resolved = scenario;  // a Scenario built in code, its map tops named by position
    std::vector<Fault> faults = resolveMapTops(resolved, world);
    if (!faults.empty()) return faults;
    return Checker(resolved, world, tensegrity).run();
  }
  return Checker(scenario, world, tensegrity).run();
}

std::vector<Fault> resolveMapTops(Scenario& s, const world::World& w) {
  std::vector<Fault> faults;
  const auto resolve = [&](const std::string& path, SurfaceId& on, const Vec2& xy) {
    if (on != kMapTopUnder) return;
    const world::Surface* best = nullptr;
    for (const world::Surface& surf : w.surfaces()) {
      if (surf.id < kMapSurfaceBase || !w.onSurface(surf.id, xy)) continue;
      if (best == nullptr || surf.height > best->height) best = &surf;
    }
    if (best != nullptr) {
      on = best->id;
      return;
    }
    const auto [line, column] = s.source.find(path);
    char where[64];
    std::snprintf(where, sizeof where, "(%.3f, %.3f)", xy.x(), xy.y());
    faults.push_back(Fault{s.source.file, line, column, path,
                           std::string("on: map, but no rollable top was found in the map under ") +
                               where + " (tensegrone info lists the tops found)"});
  };
  resolve("start.on", s.start.on, s.start.position);
  resolve("goal.on", s.goal.on, s.goal.position.head<2>());
  return faults;
}

std::vector<Fault> checkScenario(const Scenario& scenario, const world::World& world) {
  const Tensegrity t(scenario.robot.tensegrity);
  return checkScenario(scenario, world, t);
}

std::vector<Fault> checkScenario(const Scenario& scenario) {
  const Tensegrity t(scenario.robot.tensegrity);
  std::vector<Fault> faults = shapeFaults(scenario, t);
  if (!faults.empty()) return faults;  // the world is built only from sound shapes
  return checkScenario(scenario, world::World(scenario.world), t);
}

std::vector<Fault> checkShapes(const Scenario& scenario) {
  return shapeFaults(scenario, Tensegrity(scenario.robot.tensegrity));
}

void requireValidScenario(const Scenario& scenario) {
  std::vector<Fault> faults = checkScenario(scenario);
  if (!faults.empty()) throw InputError(std::move(faults));
}

}  // namespace tensegrone::verify
