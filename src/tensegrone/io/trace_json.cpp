#include "tensegrone/io/trace_json.hpp"

#include <nlohmann/json.hpp>

#include "tensegrone/io/detail/json_tree.hpp"
#include "tensegrone/io/files.hpp"

namespace tensegrone::io {

using detail::JFields;
using detail::JNode;
using detail::JsonReader;
using detail::parseJsonTree;
namespace {

using Json = nlohmann::ordered_json;
constexpr double kBig = 1e9;  // a bound on times, distances and errors that no sane run passes

const Verdict kVerdicts[] = {Verdict::kReached,   Verdict::kOffTolerance,
                             Verdict::kWrongFace, Verdict::kUnexpectedContact,
                             Verdict::kUnstable,  Verdict::kTimeout};

Json vec(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }
Json face(const FaceNodes& f) { return Json::array({f[0], f[1], f[2]}); }
Json quantiles(const Quantiles& q) { return {{"median", q.median}, {"p95", q.p95}}; }

Json pose(const MeasuredPose& p) {
  return {{"t", p.t},
          {"center", vec(p.center)},
          {"yaw_deg", p.yaw_deg},
          {"face", p.face_known ? face(p.face) : Json(nullptr)}};
}

Json runJson(const RunTrace& r) {
  Json params = Json::object();
  for (const auto& [name, value] : r.parameters) params[name] = value;
  Json legs = Json::array();
  for (const LegVerdict& l : r.legs) {
    legs.push_back({{"segment", l.segment},
                    {"verdict", toString(l.verdict)},
                    {"end_error_m", l.end_error_m},
                    {"reason", l.reason}});
  }
  Json rolls = Json::array();
  for (const RollRecord& s : r.rolls) {
    rolls.push_back({{"segment", s.segment},
                     {"step", s.step},
                     {"planned",
                      {{"center", vec(s.planned_center)},
                       {"yaw_deg", s.planned_yaw_deg},
                       {"face", face(s.planned_face)}}},
                     {"measured", pose(s.measured)}});
  }
  Json flights = Json::array();
  for (const FlightRecord& f : r.flights) {
    flights.push_back({{"segment", f.segment},
                       {"max_tracking_error_m", f.max_tracking_error_m},
                       {"rms_tracking_error_m", f.rms_tracking_error_m},
                       {"landing_face", face(f.landing_face)},
                       {"landed", pose(f.landed)}});
  }
  Json contacts = Json::array();
  for (const ContactRecord& c : r.unexpected_contacts) {
    contacts.push_back(
        {{"t", c.t}, {"obstacle", c.obstacle}, {"part", c.part}, {"where", vec(c.where)}});
  }
  Json path = Json::array();
  for (const MeasuredPose& p : r.path) path.push_back(pose(p));
  return {{"run", r.run},
          {"seed", r.seed},
          {"parameters", params},
          {"verdict", toString(r.verdict)},
          {"reason", r.reason},
          {"end_error_m", r.end_error_m},
          {"rolled_m", r.rolled_m},
          {"sim_s", r.sim_s},
          {"steps", r.steps},
          {"legs", legs},
          {"rolls", rolls},
          {"flights", flights},
          {"unexpected_contacts", contacts},
          {"path", path}};
}

// Closed-loop runs add their replans (open-loop traces keep their bytes).
Json runJsonWithReplans(const RunTrace& r) {
  Json j = runJson(r);
  if (!r.closed_loop) return j;
  Json replans = Json::array();
  for (const ReplanRecord& p : r.replans)
    replans.push_back({{"t", p.t},
                       {"segment", p.segment},
                       {"why", p.why},
                       {"scope", p.scope},
                       {"planning_ms", p.planning_ms},
                       {"change", p.change},
                       {"ok", p.ok}});
  j["replans"] = replans;
  return j;
}

/// Strict reading of the trace's parts (every fault kept, with its mark).
class TraceReader {
 public:
  explicit TraceReader(JsonReader& r) : r_(r) {}

  void number(JFields& f, const char* key, double lo, double hi, double& out) {
    if (const JNode* v = f.require(key)) r_.number(*v, lo, hi, out);
  }
  void integer(JFields& f, const char* key, long long lo, long long hi, int& out) {
    if (const JNode* v = f.require(key)) r_.integer(*v, lo, hi, out);
  }
  void text(JFields& f, const char* key, std::string& out) {
    if (const JNode* v = f.require(key)) r_.text(*v, out);
  }
  void vec3(JFields& f, const char* key, Vec3& out) {
    if (const JNode* v = f.require(key)) r_.vec3(*v, out);
  }
  void face(JFields& f, const char* key, FaceNodes& out) {
    if (const JNode* v = f.require(key)) r_.face(*v, out);
  }
  void verdict(JFields& f, const char* key, Verdict& out) {
    const JNode* v = f.require(key);
    std::string name;
    if (v == nullptr || !r_.text(*v, name)) return;
    for (Verdict candidate : kVerdicts) {
      if (name == toString(candidate)) {
        out = candidate;
        return;
      }
    }
    std::string options;
    for (Verdict candidate : kVerdicts)
      options += std::string(options.empty() ? "" : ", ") + toString(candidate);
    r_.fault(*v, "must be one of " + options + ", got " + describe(*v));
  }
  template <class Item, class ReadItem>
  void list(JFields& f, const char* key, std::vector<Item>& out, ReadItem read) {
    const JNode* v = f.require(key);
    if (v == nullptr || !r_.array(*v, 0, 100000000)) return;
    for (const JNode& item : v->items) {
      JFields g(r_, item);
      if (!g.ok()) continue;
      Item x;
      read(g, x);
      g.finish();
      out.push_back(std::move(x));
    }
  }
  void pose(JFields& f, const char* key, MeasuredPose& out) {
    const JNode* v = f.require(key);
    if (v == nullptr) return;
    JFields g(r_, *v);
    if (!g.ok()) return;
    poseFields(g, out);
    g.finish();
  }
  void poseFields(JFields& g, MeasuredPose& p) {
    number(g, "t", 0.0, kBig, p.t);
    vec3(g, "center", p.center);
    number(g, "yaw_deg", -360.0, 360.0, p.yaw_deg);
    if (const JNode* v = g.require("face"); v && v->kind != JNode::Kind::kNull) {
      p.face_known = r_.face(*v, p.face);
    }
  }
  void quantiles(JFields& f, const char* key, Quantiles& q) {
    const JNode* v = f.require(key);
    if (v == nullptr) return;
    JFields g(r_, *v);
    if (!g.ok()) return;
    number(g, "median", 0.0, kBig, q.median);
    number(g, "p95", 0.0, kBig, q.p95);
    g.finish();
  }
  void run(JFields& f, RunTrace& t) {
    integer(f, "run", 1, 1000000000, t.run);
    if (const JNode* v = f.require("seed")) r_.unsignedInteger(*v, t.seed);
    if (const JNode* v = f.require("parameters")) {
      JFields g(r_, *v);
      for (std::size_t i = 0; g.ok() && i < v->keys.size(); ++i) {
        double x = 0.0;
        if (r_.number(*g.get(v->keys[i]), x)) t.parameters[v->keys[i]] = x;
      }
    }
    verdict(f, "verdict", t.verdict);
    text(f, "reason", t.reason);
    number(f, "end_error_m", 0.0, kBig, t.end_error_m);
    number(f, "rolled_m", 0.0, kBig, t.rolled_m);
    number(f, "sim_s", 0.0, kBig, t.sim_s);
    if (const JNode* v = f.require("steps")) {
      long long steps = 0;
      if (r_.integer(*v, 0, 1LL << 50, steps)) t.steps = static_cast<long>(steps);
    }
    list(f, "legs", t.legs, [this](JFields& g, LegVerdict& l) {
      integer(g, "segment", 0, 1000000000, l.segment);
      verdict(g, "verdict", l.verdict);
      number(g, "end_error_m", 0.0, kBig, l.end_error_m);
      text(g, "reason", l.reason);
    });
    list(f, "rolls", t.rolls, [this](JFields& g, RollRecord& s) {
      integer(g, "segment", 0, 1000000000, s.segment);
      integer(g, "step", 1, 1000000000, s.step);
      if (const JNode* v = g.require("planned")) {
        JFields p(r_, *v);
        if (p.ok()) {
          vec3(p, "center", s.planned_center);
          number(p, "yaw_deg", -360.0, 360.0, s.planned_yaw_deg);
          face(p, "face", s.planned_face);
          p.finish();
        }
      }
      pose(g, "measured", s.measured);
    });
    list(f, "flights", t.flights, [this](JFields& g, FlightRecord& x) {
      integer(g, "segment", 0, 1000000000, x.segment);
      number(g, "max_tracking_error_m", 0.0, kBig, x.max_tracking_error_m);
      number(g, "rms_tracking_error_m", 0.0, kBig, x.rms_tracking_error_m);
      face(g, "landing_face", x.landing_face);
      pose(g, "landed", x.landed);
    });
    list(f, "unexpected_contacts", t.unexpected_contacts, [this](JFields& g, ContactRecord& c) {
      number(g, "t", 0.0, kBig, c.t);
      integer(g, "obstacle", -1, 1000000000, c.obstacle);
      text(g, "part", c.part);
      vec3(g, "where", c.where);
    });
    list(f, "path", t.path, [this](JFields& g, MeasuredPose& p) { poseFields(g, p); });
    if (f.get("replans") != nullptr) {
      t.closed_loop = true;
      list(f, "replans", t.replans, [this](JFields& g, ReplanRecord& p) {
        number(g, "t", 0.0, kBig, p.t);
        integer(g, "segment", 0, 1000000000, p.segment);
        text(g, "why", p.why);
        text(g, "scope", p.scope);
        number(g, "planning_ms", 0.0, kBig, p.planning_ms);
        text(g, "change", p.change);
        if (const JNode* v = g.require("ok")) r_.boolean(*v, p.ok);
      });
    }
  }

 private:
  JsonReader& r_;
};

}  // namespace

std::string writeTraceJson(const Trace& t, bool with_timing) {
  Json runs = Json::array();
  for (const RunTrace& r : t.runs) runs.push_back(runJsonWithReplans(r));
  const TraceSummary& s = t.summary;
  Json j = {{"format", kTraceFormat},
            {"scenario", t.scenario},
            {"scenario_sha256", t.scenario_sha256},
            {"plan_sha256", t.plan_sha256},
            {"gait_sha256", t.gait_sha256},
            {"seed", t.seed},
            {"perturb", t.perturb},
            {"summary",
             {{"runs", s.runs},
              {"success_rate", s.success_rate},
              {"end_error_m", quantiles(s.end_error_m)},
              {"roll_center_error_m", quantiles(s.roll_center_error_m)},
              {"roll_yaw_error_deg", quantiles(s.roll_yaw_error_deg)},
              {"error_per_10m_rolled_m", quantiles(s.error_per_10m_rolled_m)},
              {"sim_s", s.sim_s}}},
            {"runs", runs}};
  if (with_timing) {
    j["timing"] = {{"wall_s", t.timing.wall_s},
                   {"real_time_factor", t.timing.real_time_factor},
                   {"steps_per_s", t.timing.steps_per_s}};
  }
  return j.dump(1, ' ') + "\n";
}

Trace parseTraceJson(const std::string& text, const std::string& file_label) {
  const JNode root = parseJsonTree(text, file_label);
  JsonReader r(file_label);
  TraceReader tr(r);
  Trace t;
  JFields f(r, root);
  if (!f.ok()) r.throwIfFaults();
  if (const JNode* v = f.require("format")) r.format(*v, kTraceFormat);
  tr.text(f, "scenario", t.scenario);
  tr.text(f, "scenario_sha256", t.scenario_sha256);
  tr.text(f, "plan_sha256", t.plan_sha256);
  tr.text(f, "gait_sha256", t.gait_sha256);
  if (const JNode* v = f.require("seed")) r.unsignedInteger(*v, t.seed);
  tr.text(f, "perturb", t.perturb);
  if (const JNode* v = f.require("summary")) {
    JFields g(r, *v);
    if (g.ok()) {
      TraceSummary& s = t.summary;
      tr.integer(g, "runs", 0, 1000000000, s.runs);
      tr.number(g, "success_rate", 0.0, 1.0, s.success_rate);
      tr.quantiles(g, "end_error_m", s.end_error_m);
      tr.quantiles(g, "roll_center_error_m", s.roll_center_error_m);
      tr.quantiles(g, "roll_yaw_error_deg", s.roll_yaw_error_deg);
      tr.quantiles(g, "error_per_10m_rolled_m", s.error_per_10m_rolled_m);
      tr.number(g, "sim_s", 0.0, kBig, s.sim_s);
      g.finish();
    }
  }
  tr.list(f, "runs", t.runs, [&tr](JFields& g, RunTrace& run) { tr.run(g, run); });
  if (const JNode* v = f.get("timing")) {
    JFields g(r, *v);
    if (g.ok()) {
      tr.number(g, "wall_s", 0.0, kBig, t.timing.wall_s);
      tr.number(g, "real_time_factor", 0.0, 1e300, t.timing.real_time_factor);
      tr.number(g, "steps_per_s", 0.0, 1e300, t.timing.steps_per_s);
      g.finish();
    }
  }
  f.finish();
  if (r.faults().empty() && t.summary.runs != static_cast<int>(t.runs.size())) {
    r.fault(root, "summary.runs says " + std::to_string(t.summary.runs) + " but runs holds " +
                      std::to_string(t.runs.size()));
    r.faults().back().path = "summary.runs";
  }
  r.throwIfFaults();
  return t;
}

Trace readTraceFile(const std::string& path) { return parseTraceJson(readFile(path), path); }

}  // namespace tensegrone::io
