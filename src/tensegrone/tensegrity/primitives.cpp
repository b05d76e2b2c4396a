#include "tensegrone/tensegrity/primitives.hpp"

#include <algorithm>
#include <cstdio>
#include <set>

#include "tensegrone/core/error.hpp"

namespace tensegrone {
namespace {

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

}  // namespace

int PrimitiveLibrary::slot(int from, int to) const {
  for (int k = 0; k < 3; ++k)
    if (neighbour_faces_[from][k] == to) return from * 3 + k;
  throw InternalError("roll between faces that are not adjacent");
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

PrimitiveLibrary PrimitiveLibrary::fromData(const Tensegrity& t, const PrimitiveData& data,
                                            double roll_s) {
  std::vector<Fault> faults;
  const auto fault = [&](const FileMark& m, const std::string& path, const std::string& msg) {
    faults.push_back(Fault{data.file, m.first, m.second, path, msg});
  };
  if (data.roll_s) roll_s = *data.roll_s;
  PrimitiveLibrary lib = geometric(t, roll_s);
  lib.calibrated_ = true;
  if (data.geometric_apex_deg) {
    // The paper's Sec. 6 correction: outcomes of another shape's exact rolls (same numbering).
    lib.outcomes_ = geometricOutcomes(Tensegrity(t.rodLength(), *data.geometric_apex_deg), roll_s);
  }
  if (data.primitives) {
    lib.primitives_.clear();
    for (std::size_t i = 0; i < data.primitives->size(); ++i) {
      const std::string& name = (*data.primitives)[i];
      if (kindsOf(name).empty()) {
        fault({0, 0}, "primitives[" + std::to_string(i) + "]", "is no roll sequence: " + name);
      }
      lib.primitives_.push_back({name, kindsOf(name)});
    }
  }
  // An entry's (from, to) as face indices, or false with the faults at its marks.
  const auto roll = [&](const auto& e, const std::string& path, int& from, int& to) {
    from = t.faceIndex(e.from);
    to = t.faceIndex(e.to);
    if (from < 0) fault(e.from_mark, path + ".from", "not a face of the tensegrity");
    if (to < 0) fault(e.to_mark, path + ".to", "not a face of the tensegrity");
    if (from < 0 || to < 0) return false;
    if (t.findRoll(from, to) == nullptr) {
      fault(e.mark, path, "from and to are not adjacent faces");
      return false;
    }
    return true;
  };
  std::set<int> seen;
  for (std::size_t i = 0; i < data.rolls.size(); ++i) {
    const PrimitiveRollData& e = data.rolls[i];
    const std::string path = "rolls[" + std::to_string(i) + "]";
    int from = 0, to = 0;
    if (!roll(e, path, from, to)) continue;
    const int k = lib.slot(from, to);
    if (!seen.insert(k).second) {
      fault(e.mark, path, "a second entry for the same roll");
      continue;
    }
    RollOutcome& o = lib.outcomes_[k];
    o.displacement = Vec2(e.dx, e.dy);
    o.heading_change = wrapAngle(deg2rad(e.dyaw_deg));
    if (e.duration_s) o.duration_s = *e.duration_s;
    if (e.energy) o.energy = *e.energy;
  }
  std::vector<std::pair<int, int>> lost;
  for (std::size_t i = 0; i < data.lost.size(); ++i) {
    int from = 0, to = 0;
    if (roll(data.lost[i], "lost[" + std::to_string(i) + "]", from, to))
      lost.emplace_back(from, to);
  }
  if (!faults.empty()) throw InputError(std::move(faults));
  lib.buildControls(t);
  // A damaged body's library (docs/primitives.md, Version 2): its lost rolls are refused.
  return lost.empty() ? lib : lib.withoutRolls(lost);
}

PrimitiveLibrary PrimitiveLibrary::fromSpec(const Tensegrity& t, const TensegritySpec& spec) {
  if (spec.primitives == "geometric") return geometric(t, spec.roll_s);
  if (!spec.primitives_data) {
    throw InternalError("robot.tensegrity.primitives names " + spec.primitives +
                        ", but its data was not read (io::readPrimitivesFile reads it)");
  }
  return fromData(t, *spec.primitives_data, spec.roll_s);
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
  if (out.removed_.empty()) out.removed_.assign(outcomes_.size(), false);
  for (const auto& [from, to] : lost) out.removed_[static_cast<std::size_t>(slot(from, to))] = true;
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
