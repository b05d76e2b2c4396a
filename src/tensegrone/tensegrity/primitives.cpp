#include "tensegrone/tensegrity/primitives.hpp"

#include <algorithm>
#include <cstdio>
#include <fstream>
#include <set>
#include <sstream>

#include "tensegrone/core/error.hpp"
#include "tensegrone/tensegrity/mini_json.hpp"

namespace tensegrone {
namespace {

using json_lite::Value;

const char* const kFormat = "tensegrone-primitives/1";
const char* const kDefaultPrimitives[] = {"DL", "LD", "LL", "DLD"};

Vec2 rotate(double yaw, const Vec2& v) {
  const double c = std::cos(yaw), s = std::sin(yaw);
  return Vec2(c * v.x() - s * v.y(), s * v.x() + c * v.y());
}

/// "DLD" -> {closed->open, open->closed}; empty when the name is no valid sequence.
std::vector<RollKind> kindsOf(const std::string& name) {
  std::vector<RollKind> kinds;
  if (name.size() < 2) return {};
  for (std::size_t i = 0; i + 1 < name.size(); ++i) {
    const char a = name[i], b = name[i + 1];
    if (a == 'D' && b == 'L')
      kinds.push_back(RollKind::kClosedToOpen);
    else if (a == 'L' && b == 'D')
      kinds.push_back(RollKind::kOpenToClosed);
    else if (a == 'L' && b == 'L')
      kinds.push_back(RollKind::kOpenToOpen);
    else
      return {};
  }
  return kinds;
}

/// Outcomes of the exact rolls of t, in the order of t.rolls().
std::vector<RollOutcome> geometricOutcomes(const Tensegrity& t, double roll_s) {
  std::vector<RollOutcome> out;
  for (const Roll& r : t.rolls()) {
    const Pose p = t.restingPose(kGround, 0.0, t.faces()[r.from], Vec2::Zero(), 0.0);
    const Pose q = t.roll(p, r.to);
    RollOutcome o;
    o.from = r.from;
    o.to = r.to;
    o.displacement = q.center.head<2>();
    o.heading_change = wrapAngle(t.yawOf(q));
    o.duration_s = roll_s;
    o.energy = r.travel;
    out.push_back(o);
  }
  return out;
}

class CalibrationReader {
 public:
  CalibrationReader(const Tensegrity& t, std::string source) : t_(t), source_(std::move(source)) {}

  [[noreturn]] void fail(const Value& v, const std::string& path, const std::string& msg) const {
    throw InputError({Fault{source_, v.line, v.column, path, msg}});
  }
  double number(const Value& v, const std::string& path) const {
    if (v.type != Value::Type::kNumber) fail(v, path, "must be a number");
    return v.number;
  }
  void onlyKeys(const Value& v, const std::string& path, const std::set<std::string>& keys) const {
    if (v.type != Value::Type::kObject) fail(v, path, "must be an object");
    for (const auto& kv : v.object)
      if (keys.count(kv.first) == 0)
        fail(kv.second, path + (path.empty() ? "" : ".") + kv.first, "unknown key");
  }
  int face(const Value& v, const std::string& path) const {
    if (v.type != Value::Type::kArray || v.array.size() != 3)
      fail(v, path, "must be a node triple");
    FaceNodes f{};
    for (int k = 0; k < 3; ++k) {
      const double d = number(v.array[k], path + "[" + std::to_string(k) + "]");
      if (d != std::floor(d)) fail(v.array[k], path, "node numbers are integers");
      f[k] = static_cast<int>(std::clamp(d, -1.0, 99.0));
    }
    const int idx = t_.faceIndex(f);
    if (idx < 0) fail(v, path, "not a face of the tensegrity");
    return idx;
  }
  const Value& member(const Value& obj, const std::string& path, const std::string& key) const {
    const Value* v = obj.find(key);
    if (v == nullptr) fail(obj, path, "missing key \"" + key + "\"");
    return *v;
  }

 private:
  const Tensegrity& t_;
  std::string source_;
};

}  // namespace

int PrimitiveLibrary::slot(int from, int to) const {
  for (int k = 0; k < 3; ++k)
    if (neighbour_faces_[from][k] == to) return from * 3 + k;
  throw InputError("roll between faces that are not adjacent");
}

const RollOutcome& PrimitiveLibrary::outcome(int from, int to) const {
  return outcomes_[slot(from, to)];
}

PlanarState PrimitiveLibrary::apply(const PlanarState& s, int to_face) const {
  const RollOutcome& o = outcome(s.face, to_face);
  return {s.xy + rotate(s.yaw, o.displacement), wrapAngle(s.yaw + o.heading_change), to_face};
}

PlanarState PrimitiveLibrary::apply(const PlanarState& s, const Control& c) const {
  PlanarState x = s;
  for (int f : c.faces) x = apply(x, f);
  return x;
}

double PrimitiveLibrary::maxRollTravel() const {
  double m = 0.0;
  for (const RollOutcome& o : outcomes_) m = std::max(m, o.displacement.norm());
  return m;
}

// Every instance of each primitive from each face: a depth-first walk through neighbours of the
// primitive's kinds that never revisits a face.
void PrimitiveLibrary::buildControls(const Tensegrity& t) {
  faces_ = t.faces();
  controls_.assign(Tensegrity::kFaces, {});
  for (int f = 0; f < Tensegrity::kFaces; ++f)
    for (int p = 0; p < static_cast<int>(primitives_.size()); ++p) {
      const std::vector<RollKind>& kinds = primitives_[p].kinds;
      std::vector<int> path{f};
      auto walk = [&](auto&& self) -> void {
        const std::size_t depth = path.size() - 1;
        if (depth == kinds.size()) {
          Control c;
          c.primitive = p;
          c.faces.assign(path.begin() + 1, path.end());
          PlanarState x{Vec2::Zero(), 0.0, f};
          for (int g : c.faces) {
            const RollOutcome& o = outcome(x.face, g);
            c.duration_s += o.duration_s;
            c.energy += o.energy;
            c.travel += o.displacement.norm();
            x = apply(x, g);
          }
          c.displacement = x.xy;
          c.heading_change = x.yaw;
          c.cos_heading = std::cos(x.yaw);
          c.sin_heading = std::sin(x.yaw);
          controls_[f].push_back(c);
          return;
        }
        const int at = path.back();
        for (const Neighbour& nb : t.neighbours(at)) {
          const Roll* r = t.findRoll(at, nb.face);
          if (r->kind != kinds[depth]) continue;
          if (std::find(path.begin(), path.end(), nb.face) != path.end()) continue;
          path.push_back(nb.face);
          self(self);
          path.pop_back();
        }
      };
      walk(walk);
    }
}

PrimitiveLibrary PrimitiveLibrary::geometric(const Tensegrity& t, double roll_s) {
  PrimitiveLibrary lib;
  for (const char* name : kDefaultPrimitives) lib.primitives_.push_back({name, kindsOf(name)});
  lib.outcomes_ = geometricOutcomes(t, roll_s);
  for (int f = 0; f < Tensegrity::kFaces; ++f)
    lib.neighbour_faces_.push_back(
        {t.neighbours(f)[0].face, t.neighbours(f)[1].face, t.neighbours(f)[2].face});
  lib.buildControls(t);
  return lib;
}

PrimitiveLibrary PrimitiveLibrary::fromJson(const Tensegrity& t, const std::string& text,
                                            double roll_s, const std::string& source) {
  const Value doc = json_lite::parse(text, source);
  const CalibrationReader rd(t, source);
  rd.onlyKeys(doc, "", {"format", "geometric_apex_deg", "roll_s", "primitives", "rolls"});
  const Value& format = rd.member(doc, "", "format");
  if (format.type != Value::Type::kString || format.string != kFormat)
    rd.fail(format, "format", std::string("must be \"") + kFormat + "\"");
  if (const Value* v = doc.find("roll_s")) {
    roll_s = rd.number(*v, "roll_s");
    if (!(roll_s > 0.0)) rd.fail(*v, "roll_s", "must be > 0");
  }
  PrimitiveLibrary lib = geometric(t, roll_s);
  lib.calibrated_ = true;
  if (const Value* v = doc.find("geometric_apex_deg")) {
    // The paper's Sec. 6 correction: outcomes of another shape's exact rolls (same numbering).
    const double apex = rd.number(*v, "geometric_apex_deg");
    if (!(apex > 0.0 && apex <= 60.0)) rd.fail(*v, "geometric_apex_deg", "must be in (0, 60]");
    lib.outcomes_ = geometricOutcomes(Tensegrity(t.rodLength(), apex), roll_s);
  }
  if (const Value* v = doc.find("primitives")) {
    if (v->type != Value::Type::kArray || v->array.empty())
      rd.fail(*v, "primitives", "must be a non-empty list");
    lib.primitives_.clear();
    for (std::size_t i = 0; i < v->array.size(); ++i) {
      const Value& p = v->array[i];
      const std::string path = "primitives[" + std::to_string(i) + "]";
      if (p.type != Value::Type::kString || kindsOf(p.string).empty())
        rd.fail(p, path, "must be a roll sequence such as \"DLD\" (D closed, L open face, no DD)");
      lib.primitives_.push_back({p.string, kindsOf(p.string)});
    }
  }
  if (const Value* v = doc.find("rolls")) {
    if (v->type != Value::Type::kArray) rd.fail(*v, "rolls", "must be a list");
    std::set<int> seen;
    for (std::size_t i = 0; i < v->array.size(); ++i) {
      const Value& e = v->array[i];
      const std::string path = "rolls[" + std::to_string(i) + "]";
      rd.onlyKeys(e, path, {"from", "to", "dx", "dy", "dyaw_deg", "duration_s", "energy"});
      const int from = rd.face(rd.member(e, path, "from"), path + ".from");
      const int to = rd.face(rd.member(e, path, "to"), path + ".to");
      if (t.findRoll(from, to) == nullptr) rd.fail(e, path, "from and to are not adjacent faces");
      const int k = lib.slot(from, to);
      if (!seen.insert(k).second) rd.fail(e, path, "a second entry for the same roll");
      RollOutcome& o = lib.outcomes_[k];
      o.displacement = Vec2(rd.number(rd.member(e, path, "dx"), path + ".dx"),
                            rd.number(rd.member(e, path, "dy"), path + ".dy"));
      o.heading_change =
          wrapAngle(deg2rad(rd.number(rd.member(e, path, "dyaw_deg"), path + ".dyaw_deg")));
      if (const Value* d = e.find("duration_s")) {
        o.duration_s = rd.number(*d, path + ".duration_s");
        if (!(o.duration_s > 0.0)) rd.fail(*d, path + ".duration_s", "must be > 0");
      }
      if (const Value* d = e.find("energy")) {
        o.energy = rd.number(*d, path + ".energy");
        if (o.energy < 0.0) rd.fail(*d, path + ".energy", "must be >= 0");
      }
    }
  }
  lib.buildControls(t);
  return lib;
}

PrimitiveLibrary PrimitiveLibrary::fromFile(const Tensegrity& t, const std::string& path,
                                            double roll_s) {
  std::ifstream in(path, std::ios::binary);
  if (!in) throw InputError({Fault{path, 0, 0, "", "cannot read the primitive library"}});
  std::ostringstream ss;
  ss << in.rdbuf();
  if (ss.str().size() > (16u << 20)) throw InputError({Fault{path, 0, 0, "", "file over 16 MiB"}});
  return fromJson(t, ss.str(), roll_s, path);
}

PrimitiveLibrary PrimitiveLibrary::fromSpec(const Tensegrity& t, const TensegritySpec& spec,
                                            const std::string& base_dir) {
  if (spec.primitives == "geometric") return geometric(t, spec.roll_s);
  std::string path = spec.primitives;
  if (!path.empty() && path[0] != '/' && !base_dir.empty()) path = base_dir + "/" + path;
  return fromFile(t, path, spec.roll_s);
}

std::string PrimitiveLibrary::toJson() const {
  std::string s = std::string("{\n  \"format\": \"") + kFormat + "\",\n  \"primitives\": [";
  for (std::size_t i = 0; i < primitives_.size(); ++i)
    s += (i ? ", \"" : "\"") + primitives_[i].name + "\"";
  s += "],\n  \"rolls\": [\n";
  char buf[512];
  auto triple = [](const FaceNodes& f) {
    return "[" + std::to_string(f[0]) + ", " + std::to_string(f[1]) + ", " + std::to_string(f[2]) +
           "]";
  };
  for (std::size_t i = 0; i < outcomes_.size(); ++i) {
    const RollOutcome& o = outcomes_[i];
    std::snprintf(buf, sizeof buf,
                  "\"dx\": %.17g, \"dy\": %.17g, \"dyaw_deg\": %.17g, \"duration_s\": %.17g, "
                  "\"energy\": %.17g}",
                  o.displacement.x(), o.displacement.y(), rad2deg(o.heading_change), o.duration_s,
                  o.energy);
    s += "    {\"from\": " + triple(faces_[o.from]) + ", \"to\": " + triple(faces_[o.to]) + ", " +
         buf + (i + 1 < outcomes_.size() ? ",\n" : "\n");
  }
  return s + "  ]\n}\n";
}

Pose poseOf(const Tensegrity& t, const PlanarState& s, SurfaceId surface, double height) {
  return t.restingPose(surface, height, t.faces()[s.face], s.xy, s.yaw);
}

PlanarState planarState(const Tensegrity& t, const Pose& p) {
  return {p.center.head<2>(), t.yawOf(p), t.faceIndex(p.face)};
}

PrimitiveLibrary PrimitiveLibrary::withoutRolls(
    const std::vector<std::pair<int, int>>& lost) const {
  PrimitiveLibrary out = *this;
  for (std::size_t f = 0; f < out.controls_.size(); ++f) {
    auto& list = out.controls_[f];
    list.erase(std::remove_if(list.begin(), list.end(),
                              [&](const Control& c) {
                                int at = static_cast<int>(f);
                                for (int g : c.faces) {
                                  if (std::find(lost.begin(), lost.end(), std::make_pair(at, g)) !=
                                      lost.end())
                                    return true;
                                  at = g;
                                }
                                return false;
                              }),
               list.end());
  }
  return out;
}

}  // namespace tensegrone
