// The plan checker (docs/verify.md), from the plan file, the scenario and the exact world geometry
// alone (no planning code): its run, the header and robot rules; the other rule groups are in
// plan_check_roll.cpp, plan_check_clearance.cpp, plan_check_fly.cpp and plan_check_goal.cpp.
#include "tensegrone/verify/plan_check.hpp"

#include <algorithm>
#include <cmath>
#include <set>
#include <sstream>

#include "tensegrone/verify/detail/endurance_check.hpp"
#include "tensegrone/verify/detail/plan_checker.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::verify {

std::string Violation::str() const {
  std::ostringstream s;
  if (segment >= 0) s << "segment " << segment;
  if (step >= 0) s << " step " << step;
  if (segment >= 0) s << ": ";
  s << rule << ": " << message;
  return s.str();
}

namespace detail {

std::string fmt(double v) {
  std::ostringstream s;
  s.precision(6);
  s << v;
  return s.str();
}

Hull hullOf(const std::vector<Vec3>& nodes) {
  Hull h;
  const int n = static_cast<int>(nodes.size());
  for (int a = 0; a < n; ++a) {
    for (int b = a + 1; b < n; ++b) {
      for (int c = b + 1; c < n; ++c) {
        const Vec3 normal = (nodes[b] - nodes[a]).cross(nodes[c] - nodes[a]);
        if (normal.norm() < 1e-12) continue;
        int above = 0, below = 0;
        for (int k = 0; k < n; ++k) {
          const double d = normal.normalized().dot(nodes[k] - nodes[a]);
          above += d > 1e-9;
          below += d < -1e-9;
        }
        if (above == 0 || below == 0) h.faces.push_back({a, b, c});
      }
    }
  }
  h.valid = h.faces.size() == 20;
  return h;
}

bool adjacent(const FaceNodes& f, const FaceNodes& g, std::array<int, 2>* edge) {
  int k = 0;
  for (int a : f) {
    if (std::find(g.begin(), g.end(), a) != g.end()) {
      if (k < 2 && edge != nullptr) (*edge)[k] = a;
      ++k;
    }
  }
  return k == 2;
}

std::vector<Violation> Checker::run() {
  if (!checkHeader()) return out_;
  Pose pose = startPose();
  bool at_rest = true;  // false after a flight that ended in a hover
  for (int i = 0; i < static_cast<int>(plan_.segments.size()); ++i) {
    const Segment& s = plan_.segments[i];
    if (!at_rest) {
      add(i, -1, "order", "nothing may follow a hover");
      break;
    }
    if (s.mode() == Mode::kRoll) {
      pose = checkRoll(i, s.roll(), pose);
    } else {
      at_rest = checkFly(i, s.fly(), &pose);
    }
  }
  checkGoal(pose, at_rest);
  checkCosts();
  return out_;
}

void Checker::add(int seg, int step, const std::string& rule, const std::string& msg) {
  out_.push_back(Violation{seg, step, rule, msg});
}

bool Checker::checkHeader() {
  // Truth mode: the digests name the map's scenario and file, not the truth's (docs/verify.md).
  if (!truthMode() && !sc_.sha256.empty() && plan_.scenario_sha256 != sc_.sha256) {
    add(-1, -1, "scenario", "scenario_sha256 does not match the scenario file");
  }
  const std::string map_sha256 = sc_.world.map ? sc_.world.map->sha256 : "";
  if (!truthMode() && plan_.map_sha256 != map_sha256) {
    add(-1, -1, "map",
        map_sha256.empty() ? "the plan has a map_sha256 but the scenario names no map file"
                           : "map_sha256 does not match the scenario's map file");
  }
  if (plan_.status != PlannerStatus::kExactSolution)
    add(-1, -1, "status", "status must be \"solved\"");
  if (plan_.stopped_by != StopReason::kBudget && plan_.stopped_by != StopReason::kDeadline) {
    add(-1, -1, "stopped_by", "must be \"budget\" or \"deadline\"");
  }
  const auto& r = plan_.robot;
  const auto& t = sc_.robot.tensegrity;
  if (std::abs(r.rod_length - t.rod_length) > 1e-12 ||
      std::abs(r.open_face_apex_deg - t.open_face_apex_deg) > 1e-12) {
    add(-1, -1, "robot", "rod_length / open_face_apex_deg differ from the scenario's robot");
  }
  if (r.nodes_body.size() != 12) {
    add(-1, -1, "robot", "nodes_body must hold 12 nodes");
    return false;
  }
  const Tensegrity geometry(t.rod_length, t.open_face_apex_deg);
  for (int i = 0; i < 12; ++i) {
    if ((r.nodes_body[i] - geometry.nodesBody()[i]).norm() > 1e-9) {
      add(-1, -1, "robot",
          "nodes_body[" + std::to_string(i) + "] is not the scenario robot's node");
    }
  }
  hull_ = hullOf(r.nodes_body);
  if (!hull_.valid) {
    add(-1, -1, "robot", "nodes_body do not form a 20-face hull");
    return false;
  }
  for (const auto& n : r.nodes_body) node_radius_ = std::max(node_radius_, n.norm());
  if (std::abs(r.bounding_radius - node_radius_) > 1e-9) {
    add(-1, -1, "robot", "bounding_radius must be the node sphere's radius " + fmt(node_radius_));
  }
  std::vector<FaceNodes> want = geometry.takeoffFaces(t), got;
  for (const auto& f : r.takeoff_faces) got.push_back(canonicalFace(f));
  std::sort(want.begin(), want.end());
  std::sort(got.begin(), got.end());
  if (want != got) add(-1, -1, "robot", "takeoff_faces differ from the scenario robot's");
  takeoff_ = want;
  if (r.primitives != t.primitives) {
    add(-1, -1, "robot", "primitives differs from the scenario robot's");
  }
  if (!t.primitives_sha256.empty() && r.primitives_sha256 != t.primitives_sha256) {
    add(-1, -1, "robot", "primitives_sha256 does not match the primitive library file");
  }
  geometry_ = std::make_unique<Tensegrity>(t.rod_length, t.open_face_apex_deg);
  // A calibrated library's outcomes are data (measured rolls), not planning code: steps are
  // compared with them (plan.md: within 1 mm). A faulty library throws InputError (exit 2).
  library_ = std::make_unique<PrimitiveLibrary>(PrimitiveLibrary::fromSpec(*geometry_, t));
  return out_.empty();
}

Pose Checker::startPose() const {
  const Tensegrity geometry(sc_.robot.tensegrity.rod_length,
                            sc_.robot.tensegrity.open_face_apex_deg);
  const auto& s = sc_.start;
  return geometry.restingPose(s.on, surfaceHeight(s.on), canonicalFace(s.face), s.position,
                              deg2rad(s.yaw_deg));
}

double Checker::surfaceHeight(SurfaceId id) const { return world_.surfaceHeight(id); }

bool Checker::sameSurface(SurfaceId a, SurfaceId b) const {
  if (a == b) return true;
  return truthMode() && world_.surface(a) != nullptr && world_.surface(a) == world_.surface(b);
}

double Checker::contactHeight(const RollStep& st) const {
  double z = 0.0;
  for (int i : st.face) {
    if (i < 0 || i >= static_cast<int>(plan_.robot.nodes_body.size())) return st.center.z();
    z += (st.rotation * plan_.robot.nodes_body[i] + st.center).z() / 3.0;
  }
  return z;
}

Nodes Checker::worldNodes(const Quat& q, const Vec3& c) const {
  Nodes w;
  for (int i = 0; i < 12; ++i) w[i] = q * plan_.robot.nodes_body[i] + c;
  return w;
}

}  // namespace detail

std::vector<Violation> verifyPlan(const Scenario& scenario, const world::World& world,
                                  const Plan& plan, const VerifyOptions& options) {
  std::vector<Violation> v = detail::Checker(scenario, world, plan, options).run();
  for (Violation& e : detail::checkEndurance(scenario, plan)) v.push_back(std::move(e));
  if (plan.executed) {
    // Measured motion (docs/verify.md, Executed plans): where the body was, not how an exact
    // roll or the planned curve would have put it.
    static const std::set<std::string> kept = {"scenario",
                                               "robot",
                                               "modes",
                                               "roll.surface",
                                               "roll.rotation",
                                               "roll.face",
                                               "roll.contact",
                                               "roll.support",
                                               "roll.clearance",
                                               "fly.bspline",
                                               "fly.clearance",
                                               "fly.max_flight_s",
                                               "fly.rest",
                                               "fly.takeoff-face",
                                               "order",
                                               "status",
                                               "goal"};
    v.erase(std::remove_if(v.begin(), v.end(),
                           [](const Violation& x) { return kept.count(x.rule) == 0; }),
            v.end());
  }
  return v;
}

}  // namespace tensegrone::verify
