#include "tensegrone/io/plan_json.hpp"

#include <cmath>
#include <nlohmann/json.hpp>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/enum_text.hpp"
#include "tensegrone/io/files.hpp"

namespace tensegrone::io {
namespace {

using Json = nlohmann::ordered_json;

Json vec(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }
Json quat(const Quat& q) { return Json::array({q.w(), q.x(), q.y(), q.z()}); }
Json face(const FaceNodes& f) { return Json::array({f[0], f[1], f[2]}); }
Json surface(SurfaceId on) { return on == kGround ? Json("ground") : Json(on); }

Json robotJson(const RobotSummary& r) {
  Json nodes = Json::array();
  for (const auto& n : r.nodes_body) nodes.push_back(vec(n));
  Json faces = Json::array();
  for (const auto& f : r.takeoff_faces) faces.push_back(face(f));
  Json j = {{"rod_length", r.rod_length},
            {"open_face_apex_deg", r.open_face_apex_deg},
            {"nodes_body", nodes},
            {"takeoff_faces", faces},
            {"bounding_radius", r.bounding_radius},
            {"primitives", r.primitives}};
  if (!r.primitives_sha256.empty()) j["primitives_sha256"] = r.primitives_sha256;
  return j;
}

Json rollJson(const RollSegment& s) {
  Json steps = Json::array();
  for (const auto& st : s.steps) {
    steps.push_back({{"t", st.t},
                     {"primitive", st.primitive},
                     {"face", face(st.face)},
                     {"center", vec(st.center)},
                     {"rotation", quat(st.rotation)}});
  }
  return {{"mode", "roll"}, {"on", surface(s.on)}, {"steps", steps}};
}

Json flyJson(const FlySegment& s) {
  Json cps = Json::array();
  for (const auto& q : s.control_points) cps.push_back(vec(q));
  Json samples = Json::array();
  for (const auto& x : s.samples) {
    samples.push_back({{"t", x.t}, {"p", vec(x.p)}, {"v", vec(x.v)}, {"a", vec(x.a)}});
  }
  return {{"mode", "fly"},
          {"t0", s.t0},
          {"bspline",
           {{"degree", s.degree}, {"knot_interval_s", s.knot_interval_s}, {"control_points", cps}}},
          {"samples", samples}};
}

Json guideJson(const GuidePath& g) {
  Json legs = Json::array();
  for (const auto& l : g.legs) {
    Json pts = Json::array();
    for (const auto& p : l.polyline) pts.push_back(vec(p));
    legs.push_back({{"mode", toString(l.mode)},
                    {"on", l.surface == kAir ? Json("air") : surface(l.surface)},
                    {"cost", l.cost},
                    {"polyline", pts}});
  }
  return {{"graph", g.graph}, {"cost", g.cost}, {"legs", legs}};
}

/// Strict reading: every fault is collected with its JSON path.
class Reader {
 public:
  explicit Reader(std::string file) : file_(std::move(file)) {}

  const Json* field(const Json& obj, const std::string& key, const std::string& path) {
    if (!obj.is_object()) {
      fault(path, "must be an object");
      return nullptr;
    }
    auto it = obj.find(key);
    if (it == obj.end()) {
      fault(path.empty() ? key : path + "." + key, "is missing");
      return nullptr;
    }
    return &*it;
  }
  double number(const Json& obj, const std::string& key, const std::string& path) {
    const Json* j = field(obj, key, path);
    if (j == nullptr) return 0.0;
    if (!j->is_number()) {
      fault(join(path, key), "must be a number");
      return 0.0;
    }
    return j->get<double>();
  }
  /// A whole number in [0, 1e9].
  int count(const Json& obj, const std::string& key, const std::string& path) {
    const double v = number(obj, key, path);
    if (!(v >= 0 && v <= 1e9 && v == std::floor(v))) {
      fault(join(path, key), "must be a whole number from 0 to 1e9");
      return 0;
    }
    return static_cast<int>(v);
  }
  std::string text(const Json& obj, const std::string& key, const std::string& path) {
    const Json* j = field(obj, key, path);
    if (j == nullptr) return "";
    if (!j->is_string()) {
      fault(join(path, key), "must be a string");
      return "";
    }
    return j->get<std::string>();
  }
  /// One of E's texts (io/enum_text.hpp); `fallback` after a fault.
  template <class E>
  E enumerated(const Json& obj, const std::string& key, E fallback) {
    const Json* j = field(obj, key, "");
    if (j == nullptr) return fallback;
    if (const auto e = j->is_string() ? fromText<E>(j->get<std::string>()) : std::nullopt)
      return *e;
    std::string all;
    for (const std::string& t : textsOf<E>()) all += (all.empty() ? "\"" : ", \"") + t + "\"";
    fault(key, "must be one of " + all);
    return fallback;
  }
  Eigen::VectorXd numbers(const Json& j, int n, const std::string& path) {
    Eigen::VectorXd v = Eigen::VectorXd::Zero(n);
    if (!j.is_array() || static_cast<int>(j.size()) != n) {
      fault(path, "must be an array of " + std::to_string(n) + " numbers");
      return v;
    }
    for (int i = 0; i < n; ++i) {
      if (!j[i].is_number()) {
        fault(path + "[" + std::to_string(i) + "]", "must be a number");
      } else {
        v[i] = j[i].get<double>();
      }
    }
    return v;
  }
  Vec3 vec3(const Json& obj, const std::string& key, const std::string& path) {
    const Json* j = field(obj, key, path);
    return j ? Vec3(numbers(*j, 3, join(path, key))) : Vec3::Zero();
  }
  FaceNodes faceOf(const Json& j, const std::string& path) {
    FaceNodes f{0, 0, 0};
    if (!j.is_array() || j.size() != 3) {
      fault(path, "must be an array of 3 node numbers");
      return f;
    }
    for (int i = 0; i < 3; ++i) {
      if (!j[i].is_number_integer() || j[i].get<std::int64_t>() < 0 ||
          j[i].get<std::int64_t>() > 11) {
        fault(path + "[" + std::to_string(i) + "]", "must be a node number 0 to 11");
      } else {
        f[i] = j[i].get<int>();
      }
    }
    return f;
  }
  const Json* array(const Json& obj, const std::string& key, const std::string& path) {
    const Json* j = field(obj, key, path);
    if (j != nullptr && !j->is_array()) {
      fault(join(path, key), "must be an array");
      return nullptr;
    }
    return j;
  }
  SurfaceId surfaceOf(const Json& obj, const std::string& path) {
    const Json* j = field(obj, "on", path);
    if (j == nullptr) return kGround;
    if (j->is_string() && j->get<std::string>() == "ground") return kGround;
    if (j->is_number_integer() && j->get<std::int64_t>() >= 0 &&
        j->get<std::int64_t>() < (1 << 30)) {
      return static_cast<SurfaceId>(j->get<std::int64_t>());
    }
    fault(join(path, "on"), "must be \"ground\" or an obstacle index");
    return kGround;
  }
  void fault(const std::string& path, const std::string& message) {
    faults_.push_back(Fault{file_, 0, 0, path, message});
  }
  static std::string join(const std::string& path, const std::string& key) {
    return path.empty() ? key : path + "." + key;
  }
  std::vector<Fault>& faults() { return faults_; }

 private:
  std::string file_;
  std::vector<Fault> faults_;
};

void readRobot(Reader& r, const Json& j, RobotSummary& robot) {
  const std::string p = "robot";
  robot.rod_length = r.number(j, "rod_length", p);
  robot.open_face_apex_deg = r.number(j, "open_face_apex_deg", p);
  robot.bounding_radius = r.number(j, "bounding_radius", p);
  robot.primitives = r.text(j, "primitives", p);
  if (j.contains("primitives_sha256")) robot.primitives_sha256 = r.text(j, "primitives_sha256", p);
  if (const Json* nodes = r.array(j, "nodes_body", p)) {
    if (nodes->size() != 12) r.fault(p + ".nodes_body", "must hold 12 nodes");
    for (std::size_t i = 0; i < nodes->size(); ++i) {
      robot.nodes_body.push_back(
          r.numbers((*nodes)[i], 3, p + ".nodes_body[" + std::to_string(i) + "]"));
    }
  }
  if (const Json* faces = r.array(j, "takeoff_faces", p)) {
    for (std::size_t i = 0; i < faces->size(); ++i) {
      robot.takeoff_faces.push_back(
          r.faceOf((*faces)[i], p + ".takeoff_faces[" + std::to_string(i) + "]"));
    }
  }
}

void readRoll(Reader& r, const Json& j, const std::string& p, RollSegment& seg) {
  seg.on = r.surfaceOf(j, p);
  const Json* steps = r.array(j, "steps", p);
  if (steps == nullptr) return;
  if (steps->empty()) r.fault(p + ".steps", "must hold at least the start pose");
  for (std::size_t i = 0; i < steps->size(); ++i) {
    const std::string sp = p + ".steps[" + std::to_string(i) + "]";
    const Json& s = (*steps)[i];
    RollStep st;
    st.t = r.number(s, "t", sp);
    st.primitive = r.text(s, "primitive", sp);
    if (const Json* f = r.field(s, "face", sp)) st.face = r.faceOf(*f, sp + ".face");
    st.center = r.vec3(s, "center", sp);
    if (const Json* q = r.field(s, "rotation", sp)) {
      const Eigen::VectorXd v = r.numbers(*q, 4, sp + ".rotation");
      st.rotation = Quat(v[0], v[1], v[2], v[3]);
    }
    seg.steps.push_back(st);
  }
}

void readFly(Reader& r, const Json& j, const std::string& p, FlySegment& seg) {
  seg.t0 = r.number(j, "t0", p);
  if (const Json* b = r.field(j, "bspline", p)) {
    const std::string bp = p + ".bspline";
    const double degree = r.number(*b, "degree", bp);
    const bool whole = degree >= 1 && degree <= 7 && degree == std::floor(degree);
    seg.degree = whole ? static_cast<int>(degree) : 3;
    if (!whole) r.fault(bp + ".degree", "must be a whole number from 1 to 7");
    seg.knot_interval_s = r.number(*b, "knot_interval_s", bp);
    if (const Json* cps = r.array(*b, "control_points", bp)) {
      for (std::size_t i = 0; i < cps->size(); ++i) {
        seg.control_points.push_back(
            r.numbers((*cps)[i], 3, bp + ".control_points[" + std::to_string(i) + "]"));
      }
    }
  }
  if (const Json* samples = r.array(j, "samples", p)) {
    for (std::size_t i = 0; i < samples->size(); ++i) {
      const std::string sp = p + ".samples[" + std::to_string(i) + "]";
      const Json& s = (*samples)[i];
      seg.samples.push_back(
          {r.number(s, "t", sp), r.vec3(s, "p", sp), r.vec3(s, "v", sp), r.vec3(s, "a", sp)});
    }
  }
}

void readTiming(Reader& r, const Json& j, PlanTiming& t) {
  t.world = r.number(j, "world", "timing_ms");
  t.roadmap = r.number(j, "roadmap", "timing_ms");
  t.rolling = r.number(j, "rolling", "timing_ms");
  t.aerial = r.number(j, "aerial", "timing_ms");
  t.total = r.number(j, "total", "timing_ms");
}

// The extra field `guide` as guideJson writes it (a leg's `on` is "air" for a flight).
void readGuide(Reader& r, const Json& j, GuidePath& g) {
  g.graph = r.text(j, "graph", "guide");
  g.cost = r.number(j, "cost", "guide");
  const Json* legs = r.array(j, "legs", "guide");
  for (std::size_t i = 0; legs != nullptr && i < legs->size(); ++i) {
    const std::string p = "guide.legs[" + std::to_string(i) + "]";
    const Json& l = (*legs)[i];
    GuideLeg leg;
    const std::string mode = r.text(l, "mode", p);
    if (mode == "fly")
      leg.mode = Mode::kFly;
    else if (mode != "roll" && !mode.empty())
      r.fault(p + ".mode", "must be \"roll\" or \"fly\"");
    const bool air = l.is_object() && l.contains("on") && l.at("on") == "air";
    leg.surface = air ? kAir : r.surfaceOf(l, p);
    leg.cost = r.number(l, "cost", p);
    if (const Json* pts = r.array(l, "polyline", p)) {
      for (std::size_t k = 0; k < pts->size(); ++k)
        leg.polyline.push_back(r.numbers((*pts)[k], 3, p + ".polyline[" + std::to_string(k) + "]"));
    }
    g.legs.push_back(std::move(leg));
  }
}

void readAttempts(Reader& r, const Json& j, std::vector<std::string>& out) {
  if (!j.is_array()) return r.fault("attempts", "must be an array of strings");
  for (std::size_t i = 0; i < j.size(); ++i) {
    if (j[i].is_string())
      out.push_back(j[i].get<std::string>());
    else
      r.fault("attempts[" + std::to_string(i) + "]", "must be a string");
  }
}

void readCost(Reader& r, const Json& j, PlanCost& c) {
  c.energy = r.number(j, "energy", "cost");
  c.roll_length_m = r.number(j, "roll_length_m", "cost");
  c.fly_length_m = r.number(j, "fly_length_m", "cost");
  c.rolls = r.count(j, "rolls", "cost");
  c.flights = r.count(j, "flights", "cost");
  c.duration_s = r.number(j, "duration_s", "cost");
}

std::pair<int, int> lineColumn(const std::string& text, std::size_t offset) {
  int line = 1, col = 1;
  for (std::size_t i = 0; i < offset && i < text.size(); ++i) {
    if (text[i] == '\n') {
      ++line;
      col = 1;
    } else {
      ++col;
    }
  }
  return {line, col};
}

}  // namespace

std::string writePlanJson(const Plan& plan) {
  Json segments = Json::array();
  for (const auto& s : plan.segments)
    segments.push_back(s.mode() == Mode::kRoll ? rollJson(s.roll()) : flyJson(s.fly()));
  Json attempts = Json::array();
  for (const auto& a : plan.attempts) attempts.push_back(a);
  Json j = {{"format", kPlanFormat},
            {"scenario", plan.scenario},
            {"scenario_sha256", plan.scenario_sha256}};
  if (!plan.map_sha256.empty()) j["map_sha256"] = plan.map_sha256;  // beside the scenario's
  j.update(Json{{"status", toText(plan.status)},
                {"seed", plan.seed},
                {"stopped_by", toText(plan.stopped_by)},
                {"robot", robotJson(plan.robot)},
                {"cost",
                 {{"energy", plan.cost.energy},
                  {"roll_length_m", plan.cost.roll_length_m},
                  {"fly_length_m", plan.cost.fly_length_m},
                  {"rolls", plan.cost.rolls},
                  {"flights", plan.cost.flights},
                  {"duration_s", plan.cost.duration_s}}},
                {"timing_ms",
                 {{"world", plan.timing.world},
                  {"roadmap", plan.timing.roadmap},
                  {"rolling", plan.timing.rolling},
                  {"aerial", plan.timing.aerial},
                  {"total", plan.timing.total}}},
                {"segments", segments},
                {"guide", guideJson(plan.guide)},
                {"attempts", attempts}});
  if (plan.executed) j["executed"] = true;
  return j.dump(1, ' ') + "\n";
}

Plan parsePlanJson(const std::string& text, const std::string& file_label) {
  Json j;
  try {
    j = Json::parse(text);
  } catch (const Json::parse_error& e) {
    const auto [line, col] = lineColumn(text, e.byte > 0 ? e.byte - 1 : 0);
    std::string what = e.what();
    const auto cut = what.find("syntax error");
    throw InputError(
        {Fault{file_label, line, col, "", cut == std::string::npos ? what : what.substr(cut)}});
  } catch (const Json::exception& e) {  // e.g. a number too large for a double
    std::string what = e.what();
    const auto cut = what.find("] ");
    throw InputError(
        {Fault{file_label, 0, 0, "", cut == std::string::npos ? what : what.substr(cut + 2)}});
  }
  Reader r(file_label);
  Plan plan;
  if (r.text(j, "format", "") != kPlanFormat && r.faults().empty()) {
    r.fault("format", std::string("must be \"") + kPlanFormat + "\"");
  }
  plan.scenario = r.text(j, "scenario", "");
  plan.scenario_sha256 = r.text(j, "scenario_sha256", "");
  if (j.contains("map_sha256")) plan.map_sha256 = r.text(j, "map_sha256", "");
  plan.status = r.enumerated(j, "status", plan.status);
  const double seed = r.number(j, "seed", "");
  if (!(seed >= 0 && seed < 1.8e19 && seed == std::floor(seed)))
    r.fault("seed", "must be a whole number >= 0");
  plan.seed = r.faults().empty() ? static_cast<std::uint64_t>(seed) : 0;
  plan.stopped_by = r.enumerated(j, "stopped_by", plan.stopped_by);
  if (const auto e = j.find("executed"); e != j.end()) {
    if (e->is_boolean())
      plan.executed = e->get<bool>();
    else
      r.fault("executed", "must be true or false");
  }
  if (const Json* robot = r.field(j, "robot", "")) readRobot(r, *robot, plan.robot);
  if (const Json* cost = r.field(j, "cost", "")) readCost(r, *cost, plan.cost);
  // What the run left beside the plan: read back when present (older files and hand-made plans
  // may lack them; they mean nothing to a checker).
  if (j.contains("timing_ms")) readTiming(r, j.at("timing_ms"), plan.timing);
  if (j.contains("guide")) readGuide(r, j.at("guide"), plan.guide);
  if (j.contains("attempts")) readAttempts(r, j.at("attempts"), plan.attempts);
  if (const Json* segs = r.array(j, "segments", "")) {
    for (std::size_t i = 0; i < segs->size(); ++i) {
      const std::string p = "segments[" + std::to_string(i) + "]";
      const Json& s = (*segs)[i];
      Segment seg;
      const std::string mode = r.text(s, "mode", p);
      if (mode == "roll") {
        seg.motion = RollSegment{};
        readRoll(r, s, p, seg.roll());
      } else if (mode == "fly") {
        seg.motion = FlySegment{};
        readFly(r, s, p, seg.fly());
      } else if (!mode.empty()) {
        r.fault(p + ".mode", "must be \"roll\" or \"fly\"");
      }
      plan.segments.push_back(std::move(seg));
    }
  }
  if (!r.faults().empty()) throw InputError(std::move(r.faults()));
  return plan;
}

Plan readPlanFile(const std::string& path) { return parsePlanJson(readFile(path), path); }

}  // namespace tensegrone::io
