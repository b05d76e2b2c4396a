// The robot block of a scenario file (docs/scenario.md), its primitive library read once here
// (docs/primitives.md).
#include "tensegrone/io/detail/physics_block.hpp"
#include "tensegrone/io/detail/scenario_reader.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/primitives_json.hpp"

namespace tensegrone::io::detail {

void ScenarioReader::readRobot(const YNode& n) {
  Fields f(r_, n);
  if (const YNode* t = f.get("tensegrity")) readTensegrity(*t);
  if (const YNode* a = f.get("aerial")) readAerial(*a);
  if (const YNode* e = f.get("energy")) readEnergy(*e);
  if (const YNode* m = f.get("modes")) readModes(*m);
  if (const YNode* v = f.get("sensing"))
    readNumbers(*v, {{"range_m", &s_.robot.sensing.range_m, Rule::kPositive}});
  if (const YNode* p = f.get("physics")) readPhysicsBlock(r_, *p, s_.robot.physics);
  f.finish();
}

void ScenarioReader::readTensegrity(const YNode& n) {
  TensegritySpec& t = s_.robot.tensegrity;
  Fields f(r_, n);
  if (const YNode* v = f.get("rod_length")) r_.positive(*v, t.rod_length);
  if (const YNode* v = f.get("open_face_apex_deg")) readApex(*v, t.open_face_apex_deg);
  takeoff_node_ = f.get("takeoff_faces");
  if (takeoff_node_) readTakeoffFaces(*takeoff_node_);
  if (const YNode* v = f.get("thrust_axis")) readThrust(f, *v);
  if (const YNode* v = f.get("primitives")) readPrimitives(*v, t);
  if (const YNode* v = f.get("roll_s")) r_.positive(*v, t.roll_s);
  if (const YNode* v = f.get("clearance")) r_.nonNegative(*v, t.clearance);
  f.finish();
}

void ScenarioReader::readApex(const YNode& n, double& out) {
  // The hull keeps the face list of docs/tensegrity.md for apex angles in (0, 60].
  double v = 0.0;
  if (!r_.number(n, v)) return;
  if (!(v > 0.0 && v <= 60.0)) {
    r_.fault(n, "must be in (0, 60] degrees, got " + describe(n));
    return;
  }
  out = v;
}

void ScenarioReader::readTakeoffFaces(const YNode& n) {
  auto& faces = s_.robot.tensegrity.takeoff_faces;
  faces.clear();
  if (!r_.list(n, 0, 20)) return;
  for (const YNode& item : n.items) {
    FaceNodes face{};
    if (readFace(item, face)) faces.push_back(face);
  }
}

void ScenarioReader::readThrust(Fields& f, const YNode& n) {
  TensegritySpec& t = s_.robot.tensegrity;
  // Given with takeoff_faces, both are kept: verify::checkScenario refuses the pair.
  if (takeoff_node_ == nullptr) t.takeoff_faces.clear();
  Vec3 axis = Vec3::Zero();
  if (r_.vec3(n, axis)) {
    if (axis.norm() == 0.0) r_.fault(n, "must not be the zero vector");
    t.thrust_axis = axis;
  }
  if (const YNode* v = f.require("max_takeoff_tilt_deg");
      v && r_.number(*v, t.max_takeoff_tilt_deg)) {
    if (!(t.max_takeoff_tilt_deg > 0.0 && t.max_takeoff_tilt_deg <= 90.0)) {
      r_.fault(*v, "must be in (0, 90] degrees, got " + describe(*v));
    }
  }
}

void ScenarioReader::readPrimitives(const YNode& n, TensegritySpec& t) {
  const std::string& out = t.primitives;
  if (!r_.text(n, t.primitives) || out == "geometric") return;
  if (out.empty()) {
    r_.fault(n, "must be geometric or a file path, got an empty string");
    return;
  }
  const std::string full = out.front() == '/' || base_dir_.empty() ? out : base_dir_ + "/" + out;
  // Read here, once: the digest written into plans is of the bytes parsed (docs/primitives.md).
  std::string bytes;
  const std::string problem = tryReadFile(full, kMaxPrimitivesBytes, bytes);
  if (problem == "does not exist") {
    r_.fault(n, "no such primitive library file: " + full);
    return;
  }
  if (!problem.empty()) {
    r_.fault(n, "the primitive library file " + full + " " + problem);
    return;
  }
  try {
    t.primitives_data = parsePrimitives(bytes, full);
    t.primitives_sha256 = t.primitives_data->sha256;
  } catch (const InputError& e) {
    r_.fault(n, "names a faulty primitive library file: " + full);
    library_faults_.insert(library_faults_.end(), e.faults().begin(), e.faults().end());
  }
}

// A map of optional numbers, each keeping its default when absent.
void ScenarioReader::readNumbers(const YNode& n, std::initializer_list<NumberField> fields) {
  Fields f(r_, n);
  for (const NumberField& nf : fields) {
    const YNode* v = f.get(nf.key);
    if (v == nullptr) continue;
    if (nf.rule == Rule::kPositive) {
      r_.positive(*v, *nf.value);
    } else {
      r_.nonNegative(*v, *nf.value);
    }
  }
  f.finish();
}

void ScenarioReader::readAerial(const YNode& n) {
  AerialLimits& a = s_.robot.aerial;
  readNumbers(n, {{"max_vel", &a.max_vel, Rule::kPositive},
                  {"max_acc", &a.max_acc, Rule::kPositive},
                  {"clearance", &a.clearance, Rule::kNonNegative},
                  {"max_flight_s", &a.max_flight_s, Rule::kPositive}});
}

void ScenarioReader::readEnergy(const YNode& n) {
  EnergyModel& e = s_.robot.energy;
  readNumbers(n, {{"roll_per_m", &e.roll_per_m, Rule::kNonNegative},
                  {"fly_per_m", &e.fly_per_m, Rule::kNonNegative},
                  {"climb_per_m", &e.climb_per_m, Rule::kNonNegative},
                  {"takeoff", &e.takeoff, Rule::kNonNegative},
                  {"landing", &e.landing, Rule::kNonNegative},
                  {"max_roll_s", &e.max_roll_s, Rule::kPositive}});
}

void ScenarioReader::readModes(const YNode& n) {
  if (!r_.list(n, 0, 2)) return;
  if (n.items.empty()) {
    r_.fault(n, "must not be empty: give roll, fly or both");
    return;
  }
  bool roll = false, fly = false;
  for (const YNode& item : n.items) {
    std::string m;
    if (!r_.choice(item, {"roll", "fly"}, m)) continue;
    bool& seen = m == "roll" ? roll : fly;
    if (seen) r_.fault(item, "mode " + m + " is listed twice");
    seen = true;
  }
  s_.robot.can_roll = roll;
  s_.robot.can_fly = fly;
}

}  // namespace tensegrone::io::detail
