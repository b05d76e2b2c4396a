#include "tensegrone/io/physics_read.hpp"

#include "tensegrone/io/detail/physics_block.hpp"

#include <sstream>

#include "tensegrone/io/sha256.hpp"

namespace tensegrone::io {
namespace {

#define TENSEGRONE_FIELD(member) [](PhysicsSpec& p, int) { return &p.member; }

}  // namespace

const std::vector<PhysicsKey>& physicsKeys() {
  // Ranges: physically meaningful and wide; MuJoCo decides what it can integrate.
  static const std::vector<PhysicsKey> keys = {
      {"rod_mass_kg", 1, 0.0, 1e3, true, TENSEGRONE_FIELD(rod_mass_kg)},
      {"rod_radius_m", 1, 0.0, 1.0, true, TENSEGRONE_FIELD(rod_radius_m)},
      {"end_mass_kg", 1, 0.0, 1e3, false, TENSEGRONE_FIELD(end_mass_kg)},
      {"drone_mass_kg", 1, 0.0, 1e4, true, TENSEGRONE_FIELD(drone_mass_kg)},
      {"drone_inertia_kgm2", 3, 0.0, 1e4, true,
       [](PhysicsSpec& p, int i) { return &p.drone_inertia_kgm2[i]; }},
      {"cable_stiffness_n_per_m", 1, 0.0, 1e8, true, TENSEGRONE_FIELD(cable_stiffness_n_per_m)},
      {"cable_damping_ns_per_m", 1, 0.0, 1e7, false, TENSEGRONE_FIELD(cable_damping_ns_per_m)},
      {"pretension_n", 1, 0.0, 1e6, false, TENSEGRONE_FIELD(pretension_n)},
      {"motor_speed_m_per_s", 1, 0.0, 10.0, true, TENSEGRONE_FIELD(motor_speed_m_per_s)},
      {"friction", 1, 0.0, 10.0, false, TENSEGRONE_FIELD(friction)},
      {"time_step_s", 1, 0.0, 0.01, true, TENSEGRONE_FIELD(time_step_s)},
      {"settle_speed_m_per_s", 1, 0.0, 10.0, true, TENSEGRONE_FIELD(settle_speed_m_per_s)},
      {"settle_time_s", 1, 0.0, 60.0, false, TENSEGRONE_FIELD(settle_time_s)},
      {"max_thrust_n", 1, 0.0, 1e6, false, TENSEGRONE_FIELD(max_thrust_n)},
  };
  return keys;
}

#undef TENSEGRONE_FIELD

namespace {

bool readValue(YamlReader& r, const YNode& n, const PhysicsKey& k, double& out) {
  double v = 0.0;
  if (!r.number(n, v)) return false;
  if (!((k.lo_open ? v > k.lo : v >= k.lo) && v <= k.hi)) {
    r.fault(n, std::string("must be in ") + (k.lo_open ? "(" : "[") + formatNumber(k.lo) + ", " +
                   formatNumber(k.hi) + "], got " + describe(n));
    return false;
  }
  out = v;
  return true;
}

}  // namespace

void readPhysicsBlock(YamlReader& r, const YNode& n, PhysicsKeys& out) {
  out.clear();
  Fields f(r, n);
  if (!f.ok()) return;
  for (const PhysicsKey& k : physicsKeys()) {
    const YNode* v = f.get(k.name);
    if (v == nullptr) continue;
    std::vector<double> values(static_cast<std::size_t>(k.count), 0.0);
    bool ok = true;
    if (k.count == 1) {
      ok = readValue(r, *v, k, values[0]);
    } else if ((ok = r.list(*v, static_cast<std::size_t>(k.count),
                            static_cast<std::size_t>(k.count)))) {
      for (int i = 0; i < k.count; ++i) ok = readValue(r, v->items[i], k, values[i]) && ok;
    }
    if (ok) out[k.name] = values;
  }
  f.finish();
}

PhysicsSpec applyPhysics(PhysicsSpec base, const PhysicsKeys& given) {
  for (const PhysicsKey& k : physicsKeys()) {
    const auto it = given.find(k.name);
    if (it == given.end()) continue;
    for (int i = 0; i < k.count && i < static_cast<int>(it->second.size()); ++i) {
      *k.at(base, i) = it->second[static_cast<std::size_t>(i)];
    }
  }
  return base;
}

PhysicsSpec scenarioPhysics(const Scenario& scenario) {
  return applyPhysics(physicsDefaults(scenario.robot.tensegrity.rod_length),
                      scenario.robot.physics);
}

std::string writePhysicsBlock(const PhysicsKeys& given, const std::string& indent) {
  std::string out;
  for (const PhysicsKey& k : physicsKeys()) {
    const auto it = given.find(k.name);
    if (it == given.end()) continue;
    std::string v;
    for (double x : it->second) v += (v.empty() ? "" : ", ") + formatNumber(x);
    out += indent + k.name + ": " + (k.count == 1 ? v : "[" + v + "]") + "\n";
  }
  return out;
}

namespace {

// The `physics:` key node under a block-style `robot:` map, or null.
const YNode* physicsKeyNode(const YNode& root) {
  if (root.kind != YNode::Kind::kMap) return nullptr;
  for (std::size_t i = 0; i < root.keys.size(); ++i) {
    if (root.keys[i].value != "robot" || root.items[i].kind != YNode::Kind::kMap) continue;
    const YNode& robot = root.items[i];
    for (const YNode& key : robot.keys) {
      if (key.value == "physics") return &key;
    }
  }
  return nullptr;
}

// Column (1-based) of a line's first character that is not a space; 0 for a blank or comment line.
int indentOf(const std::string& line) {
  const auto first = line.find_first_not_of(' ');
  if (first == std::string::npos || line[first] == '#' || line[first] == '\r' ||
      line[first] == '\n') {
    return 0;
  }
  return static_cast<int>(first) + 1;
}

}  // namespace

std::string scenarioSha256(const std::string& text, const YNode& root) {
  const YNode* key = physicsKeyNode(root);
  if (key == nullptr) return sha256Hex(text);
  std::vector<std::string> lines;
  std::size_t start = 0;
  while (start < text.size()) {
    const std::size_t nl = text.find('\n', start);
    const std::size_t end = nl == std::string::npos ? text.size() : nl + 1;
    lines.push_back(text.substr(start, end - start));
    start = end;
  }
  const std::size_t first = static_cast<std::size_t>(key->line - 1);
  // Block style only: the key begins its line (a flow map keeps the whole file in the hash).
  if (first >= lines.size() || indentOf(lines[first]) != key->column) return sha256Hex(text);
  std::size_t last = first;  // the block's last line
  for (std::size_t i = first + 1; i < lines.size(); ++i) {
    const int indent = indentOf(lines[i]);
    if (indent == 0) continue;  // blank or comment: part of the block only if more of it follows
    if (indent <= key->column) break;
    last = i;
  }
  std::string kept;
  for (std::size_t i = 0; i < lines.size(); ++i) {
    if (i < first || i > last) kept += lines[i];
  }
  return sha256Hex(kept);
}

}  // namespace tensegrone::io
