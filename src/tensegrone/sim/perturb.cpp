#include "tensegrone/sim/perturb.hpp"

#include <charconv>
#include <cmath>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/io/physics_read.hpp"

namespace tensegrone::sim {
namespace {

/// A physics key and the bare name that scales it; "" where only one of the two is offered.
struct Perturbable {
  const char* factor;
  const char* absolute;  ///< a robot.physics key, or one of the world's below
};

const Perturbable kPerturbable[] = {
    {"rod_mass", "rod_mass_kg"},
    {"rod_radius", "rod_radius_m"},
    {"end_mass", "end_mass_kg"},
    {"drone_mass", "drone_mass_kg"},
    {"drone_inertia", ""},  // a vector: scaled only
    {"cable_stiffness", "cable_stiffness_n_per_m"},
    {"cable_damping", "cable_damping_ns_per_m"},
    {"pretension", "pretension_n"},
    {"motor_speed", "motor_speed_m_per_s"},
    {"friction", ""},  // no unit: a factor
    {"max_thrust", "max_thrust_n"},
    {"", "ground_tilt_deg"},
    {"", "actuator_delay_s"},
};

constexpr double kMaxFactor = 10.0;
constexpr double kMaxTiltDeg = 30.0;
constexpr double kMaxDelayS = 1.0;

const io::PhysicsKey* physicsKey(const std::string& name) {
  for (const io::PhysicsKey& k : io::physicsKeys()) {
    if (name == k.name) return &k;
  }
  return nullptr;
}

// The physics key a bare (factor) name scales.
const io::PhysicsKey* scaledKey(const std::string& factor) {
  if (factor == "drone_inertia") return physicsKey("drone_inertia_kgm2");
  if (factor == "friction") return physicsKey("friction");
  for (const Perturbable& p : kPerturbable) {
    if (factor == p.factor) return physicsKey(p.absolute);
  }
  return nullptr;
}

bool isFactor(const std::string& name) {
  for (const Perturbable& p : kPerturbable) {
    if (*p.factor != '\0' && name == p.factor) return true;
  }
  return false;
}

bool isAbsolute(const std::string& name) {
  for (const Perturbable& p : kPerturbable) {
    if (*p.absolute != '\0' && name == p.absolute) return true;
  }
  return false;
}

std::string trim(const std::string& s) {
  const auto a = s.find_first_not_of(" \t");
  if (a == std::string::npos) return "";
  return s.substr(a, s.find_last_not_of(" \t") - a + 1);
}

bool parseNumber(const std::string& s, double& out) {
  if (s.empty()) return false;
  const char* end = s.data() + s.size();
  const auto r = std::from_chars(s.data(), end, out);
  return r.ec == std::errc() && r.ptr == end && std::isfinite(out);
}

[[noreturn]] void refuse(const std::string& token, const std::string& why) {
  throw InputError("--perturb: \"" + token + "\": " + why + " (docs/sim.md lists the names)");
}

// Checks one range against what its name allows.
void checkRange(const std::string& token, const PerturbRange& r) {
  if (r.low > r.high) refuse(token, "low is above high");
  double lo = 0.0, hi = 0.0;
  bool lo_open = false;
  if (isFactor(r.name)) {
    lo = 0.0, hi = kMaxFactor, lo_open = true;
  } else if (r.name == "ground_tilt_deg") {
    hi = kMaxTiltDeg;
  } else if (r.name == "actuator_delay_s") {
    hi = kMaxDelayS;
  } else {
    const io::PhysicsKey* k = physicsKey(r.name);
    lo = k->lo, hi = k->hi, lo_open = k->lo_open;
  }
  const auto inside = [&](double v) { return (lo_open ? v > lo : v >= lo) && v <= hi; };
  if (!inside(r.low) || !inside(r.high)) {
    char buf[2][32];
    const auto a = std::to_chars(buf[0], buf[0] + 32, lo).ptr;
    const auto b = std::to_chars(buf[1], buf[1] + 32, hi).ptr;
    refuse(token, std::string("must lie in ") + (lo_open ? "(" : "[") + std::string(buf[0], a) +
                      ", " + std::string(buf[1], b) + "]" +
                      (isFactor(r.name) ? " (a factor on the nominal value)" : ""));
  }
}

std::uint64_t nameStream(const std::string& name) {  // FNV-1a
  std::uint64_t h = 0xcbf29ce484222325ULL;
  for (unsigned char c : name) h = (h ^ c) * 0x100000001b3ULL;
  return h;
}

}  // namespace

std::vector<std::string> perturbNames() {
  std::vector<std::string> names;
  for (const Perturbable& p : kPerturbable) {
    if (*p.factor != '\0') names.emplace_back(p.factor);
    if (*p.absolute != '\0') names.emplace_back(p.absolute);
  }
  return names;
}

PerturbSpec parsePerturb(const std::string& text) {
  PerturbSpec spec;
  spec.text = text;
  const std::string body = text == "default" ? std::string(kDefaultPerturb) : text;
  if (trim(body).empty()) return spec;
  std::size_t start = 0;
  while (start <= body.size()) {
    const std::size_t comma = std::min(body.find(',', start), body.size());
    const std::string token = trim(body.substr(start, comma - start));
    start = comma + 1;
    const auto eq = token.find('=');
    if (token.empty()) refuse(token, "an empty item (two commas in a row?)");
    if (eq == std::string::npos) refuse(token, "expected name=low:high");
    PerturbRange r;
    r.name = trim(token.substr(0, eq));
    const std::string range = trim(token.substr(eq + 1));
    if (!isFactor(r.name) && !isAbsolute(r.name)) refuse(token, "unknown name \"" + r.name + "\"");
    const auto colon = range.find(':');
    if (colon == std::string::npos) {
      if (!parseNumber(range, r.low)) refuse(token, "the value is not a number");
      r.high = r.low;
    } else if (!parseNumber(trim(range.substr(0, colon)), r.low)) {
      refuse(token, "low is not a number");
    } else if (!parseNumber(trim(range.substr(colon + 1)), r.high)) {
      refuse(token, "high is not a number");
    }
    for (const PerturbRange& other : spec.ranges) {
      if (other.name == r.name) refuse(token, r.name + " is given twice");
      const io::PhysicsKey* a = isFactor(r.name) ? scaledKey(r.name) : physicsKey(r.name);
      const io::PhysicsKey* b =
          isFactor(other.name) ? scaledKey(other.name) : physicsKey(other.name);
      if (a != nullptr && a == b) refuse(token, "names the same parameter as " + other.name);
    }
    checkRange(token, r);
    spec.ranges.push_back(r);
  }
  return spec;
}

std::uint64_t runSeed(std::uint64_t seed, int run) {
  Rng mix(seed, 0x5EEDULL + static_cast<std::uint64_t>(run));
  return mix.next() >> 11;
}

RunSettings drawRun(const PhysicsSpec& nominal, const PerturbSpec& spec, std::uint64_t seed,
                    int run) {
  RunSettings s;
  s.physics = nominal;
  s.run = run;
  s.seed = runSeed(seed, run);
  for (const PerturbRange& r : spec.ranges) {
    Rng rng(s.seed, nameStream(r.name));
    const double v = r.low == r.high ? r.low : rng.uniform(r.low, r.high);
    s.parameters[r.name] = v;
    if (r.name == "ground_tilt_deg") {
      s.ground_tilt_deg = v;
    } else if (r.name == "actuator_delay_s") {
      s.actuator_delay_s = v;
    } else if (isFactor(r.name)) {
      const io::PhysicsKey* k = scaledKey(r.name);
      for (int i = 0; i < k->count; ++i) *k->at(s.physics, i) *= v;
    } else {
      *physicsKey(r.name)->at(s.physics, 0) = v;
    }
  }
  return s;
}

}  // namespace tensegrone::sim
