// The start and goal blocks of a scenario file (docs/scenario.md).
#include <climits>

#include "tensegrone/io/detail/scenario_reader.hpp"
#include "tensegrone/io/scenario_yaml.hpp"

namespace tensegrone::io::detail {

bool ScenarioReader::readFace(const YNode& n, FaceNodes& out) {
  if (!r_.list(n, 3, 3)) return false;
  FaceNodes f{};
  bool ok = true;
  for (int i = 0; i < 3; ++i) {
    long long v = 0;
    ok = r_.integer(n.items[i], 0, 11, v) && ok;
    f[i] = static_cast<int>(v);
  }
  if (!ok) return false;
  out = f;  // whether it is a face of the hull is verify::checkScenario's rule

  return true;
}

bool ScenarioReader::readOn(const YNode& n, bool allow_air, SurfaceId& out) {
  long long k = 0;
  if (n.kind == Kind::kScalar && !n.quoted && n.value == "ground") return out = kGround, true;
  if (allow_air && n.kind == Kind::kScalar && !n.quoted && n.value == "air") {
    return out = kAir, true;
  }
  if (n.kind == Kind::kScalar && !n.quoted && n.value == "map") {
    if (!s_.world.map) {
      r_.fault(n, "on: map names the map's top under the position, but the world has no map");
      return false;
    }
    return out = kMapTopUnder, true;
  }
  const bool integral = n.kind == Kind::kScalar && !n.quoted && !n.value.empty() &&
                        n.value.find_first_not_of("0123456789") == std::string::npos;
  if (!integral) {
    r_.fault(n, std::string("must be ground") + (allow_air ? ", air" : "") +
                    ", map or an obstacle index, got " + describe(n));
    return false;
  }
  // Which obstacle it names, and whether that one has a rollable top, is verify's rule.
  if (!r_.integer(n, 0, INT_MAX, k)) return false;
  out = static_cast<SurfaceId>(k);
  return true;
}

void ScenarioReader::readStart(const YNode& n) {
  StartSpec& st = s_.start;
  Fields f(r_, n);
  if (const YNode* v = f.require("position")) r_.vec2(*v, st.position);
  if (const YNode* v = f.get("on")) readOn(*v, false, st.on);
  if (const YNode* v = f.get("face")) readFace(*v, st.face);
  if (const YNode* v = f.get("yaw_deg")) r_.coordinate(*v, st.yaw_deg);
  f.finish();
}

void ScenarioReader::readGoal(const YNode& n) {
  GoalSpec& g = s_.goal;
  Fields f(r_, n);
  if (const YNode* v = f.get("on")) readOn(*v, true, g.on);
  if (const YNode* v = f.require("position")) readGoalPosition(*v);
  if (const YNode* v = f.get("tolerance")) r_.positive(*v, g.tolerance);
  if (const YNode* v = f.get("face")) readGoalFace(*v);
  f.finish();
}

void ScenarioReader::readGoalPosition(const YNode& n) {
  GoalSpec& g = s_.goal;
  const bool air = g.on == kAir;
  if (air) {
    if (!r_.vec3(n, g.position)) return;
  } else {
    Vec2 p = Vec2::Zero();
    if (n.kind == Kind::kSeq && n.items.size() == 3) {
      r_.fault(n, "a goal on a surface takes [x, y] (a hover goal needs on: air), got 3 items");
      return;
    }
    if (!r_.vec2(n, p)) return;
    g.position = Vec3(p.x(), p.y(), s_.world.bounds.min.z());
  }
}

void ScenarioReader::readGoalFace(const YNode& n) {
  GoalSpec& g = s_.goal;
  if (n.kind == Kind::kScalar && !n.quoted && (n.value == "any" || n.value == "takeoff")) {
    g.face_requirement = n.value == "any" ? FaceRequirement::kAny : FaceRequirement::kTakeoff;
    return;
  }
  if (n.kind != Kind::kSeq) {
    r_.fault(n, "must be any, takeoff or a node triple, got " + describe(n));
    return;
  }
  if (readFace(n, g.face)) g.face_requirement = FaceRequirement::kFace;
}

}  // namespace tensegrone::io::detail
