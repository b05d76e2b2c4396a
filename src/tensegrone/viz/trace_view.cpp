#include "tensegrone/viz/trace_view.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>

#include "tensegrone/core/error.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::viz {
namespace {

using Json = nlohmann::ordered_json;

/// Rounded to 0.1 mm (or 1e-5 for unit quaternions): plenty for a picture, and a small page.
double round(double v, double scale = 1e4) { return std::round(v * scale) / scale; }
Json vec(const Vec3& v) { return Json::array({round(v.x()), round(v.y()), round(v.z())}); }
Json face(const FaceNodes& f) { return Json::array({f[0], f[1], f[2]}); }

Json legsJson(const RunTrace& r) {
  Json legs = Json::array();
  for (const LegVerdict& l : r.legs)
    legs.push_back({{"segment", l.segment},
                    {"verdict", toString(l.verdict)},
                    {"end_error_m", l.end_error_m},
                    {"reason", l.reason}});
  return legs;
}

Json rollsJson(const RunTrace& r) {
  Json rolls = Json::array();
  for (const RollRecord& s : r.rolls) {
    const MeasuredPose& m = s.measured;
    FaceNodes a = s.planned_face, b = m.face;
    std::sort(a.begin(), a.end());
    std::sort(b.begin(), b.end());
    rolls.push_back({{"segment", s.segment},
                     {"step", s.step},
                     {"t", m.t},
                     {"planned", vec(s.planned_center)},
                     {"measured", vec(m.center)},
                     {"planned_yaw_deg", s.planned_yaw_deg},
                     {"measured_yaw_deg", m.yaw_deg},
                     {"planned_face", face(s.planned_face)},
                     {"measured_face", m.face_known ? face(m.face) : Json(nullptr)},
                     {"same_face", m.face_known && a == b},
                     {"error_m", round((m.center - s.planned_center).norm())}});
  }
  return rolls;
}

Json othersJson(const RunTrace& r, Json& contacts) {
  Json flights = Json::array();
  for (const FlightRecord& f : r.flights)
    flights.push_back({{"segment", f.segment},
                       {"landed", vec(f.landed.center)},
                       {"max_tracking_error_m", f.max_tracking_error_m},
                       {"rms_tracking_error_m", f.rms_tracking_error_m}});
  contacts = Json::array();
  for (const ContactRecord& c : r.unexpected_contacts)
    contacts.push_back(
        {{"t", c.t}, {"obstacle", c.obstacle}, {"part", c.part}, {"where", vec(c.where)}});
  return flights;
}

}  // namespace

std::vector<TracePose> tracePoses(const std::vector<MeasuredPose>& path, const TensegritySpec& spec,
                                  FaceNodes start_face) {
  const Tensegrity body(spec);
  FaceNodes known = start_face;
  for (const MeasuredPose& p : path)  // before the first known face, the first one measured
    if (p.face_known && body.faceIndex(p.face) >= 0) {
      known = p.face;
      break;
    }
  std::vector<TracePose> out;
  out.reserve(path.size());
  for (const MeasuredPose& p : path) {
    if (p.face_known && body.faceIndex(p.face) >= 0) known = p.face;
    const Pose rest = body.restingPose(kGround, 0.0, known, p.center.head<2>(), deg2rad(p.yaw_deg));
    out.push_back({p.t, p.center, rest.rotation});
  }
  return out;
}

std::string traceViewJson(const Trace& trace, int run, const Scenario& scenario,
                          const std::string& file_label) {
  const int runs = static_cast<int>(trace.runs.size());
  if (run < 1 || run > runs)
    throw InputError(
        std::vector<Fault>{{file_label, 0, 0, "runs",
                            "holds " + std::to_string(runs) + " run" + (runs == 1 ? "" : "s") +
                                ", no run " + std::to_string(run) + " (--run)"}});
  const RunTrace& r = trace.runs[run - 1];
  Json t = Json::array(), centre = Json::array(), rotation = Json::array();
  for (const TracePose& p : tracePoses(r.path, scenario.robot.tensegrity, scenario.start.face)) {
    t.push_back(round(p.t));
    for (int k = 0; k < 3; ++k) centre.push_back(round(p.center[k]));
    for (double q : {p.rotation.w(), p.rotation.x(), p.rotation.y(), p.rotation.z()})
      rotation.push_back(round(q, 1e5));
  }
  Json params = Json::object();
  for (const auto& [name, value] : r.parameters) params[name] = value;
  Json contacts;
  Json flights = othersJson(r, contacts);
  Json out = {{"scenario", trace.scenario},
              {"perturb", trace.perturb},
              {"run", r.run},
              {"runs", runs},
              {"seed", r.seed},
              {"parameters", params},
              {"verdict", toString(r.verdict)},
              {"reason", r.reason},
              {"end_error_m", r.end_error_m},
              {"rolled_m", r.rolled_m},
              {"sim_s", r.sim_s},
              {"success_rate", trace.summary.success_rate},
              {"legs", legsJson(r)},
              {"rolls", rollsJson(r)},
              {"flights", flights},
              {"contacts", contacts},
              {"path", {{"t", t}, {"center", centre}, {"rotation", rotation}}}};
  return out.dump();
}

}  // namespace tensegrone::viz
