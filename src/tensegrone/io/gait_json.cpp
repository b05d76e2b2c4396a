#include "tensegrone/io/gait_json.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>
#include <set>

#include "tensegrone/io/detail/json_tree.hpp"
#include "tensegrone/io/detail/yaml_reader.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/physics_read.hpp"
#include "tensegrone/io/sha256.hpp"

namespace tensegrone::io {

using detail::JFields;
using detail::JNode;
using detail::JsonReader;
using detail::parseJsonTree;
namespace {

using Json = nlohmann::ordered_json;

constexpr int kCables = 24;
constexpr std::size_t kMaxRolls = 60;  // 20 faces x 3 neighbours

Json face(const FaceNodes& f) { return Json::array({f[0], f[1], f[2]}); }

bool isSha256(const std::string& s) {
  return s.size() == 64 && std::all_of(s.begin(), s.end(), [](char c) {
           return (c >= '0' && c <= '9') || (c >= 'a' && c <= 'f');
         });
}

FaceNodes sorted(FaceNodes f) {
  std::sort(f.begin(), f.end());
  return f;
}

// Three distinct node numbers; whether they make a face of the hull is the body's question
// (sim::checkGait).
bool readFace(JsonReader& r, const JNode& n, FaceNodes& out) {
  if (!r.face(n, out)) return false;
  const FaceNodes s = sorted(out);
  if (s[0] == s[1] || s[1] == s[2]) {
    r.fault(n, "must name three different nodes");
    return false;
  }
  return true;
}

void readRoll(JsonReader& r, const JNode& n, GaitRoll& roll) {
  JFields f(r, n);
  if (!f.ok()) return;
  if (const JNode* v = f.require("from")) readFace(r, *v, roll.from);
  if (const JNode* v = f.require("to"); v && readFace(r, *v, roll.to)) {
    if (sorted(roll.to) == sorted(roll.from)) r.fault(*v, "must differ from from");
  }
  const JNode* cables = f.require("cables");
  if (cables && r.array(*cables, 1, kCables)) {
    std::set<int> seen;
    for (const JNode& c : cables->items) {
      int k = 0;
      if (!r.integer(c, 0, kCables - 1, k)) continue;
      if (!seen.insert(k).second) r.fault(c, "cable " + std::to_string(k) + " is listed twice");
      roll.cables.push_back(k);
    }
  }
  if (const JNode* v = f.require("rest_change_m"); v && r.array(*v, 0, kCables)) {
    for (const JNode& c : v->items) {
      double x = 0.0;
      if (r.number(c, -10.0, 10.0, x)) roll.rest_change_m.push_back(x);
    }
    if (cables && v->items.size() != cables->items.size()) {
      r.fault(*v, "must hold one value per cable (" + std::to_string(cables->items.size()) + ")");
    }
  }
  if (const JNode* v = f.require("speed_m_per_s");
      v && r.number(*v, 0.0, 10.0, roll.speed_m_per_s)) {
    if (roll.speed_m_per_s == 0.0) r.fault(*v, "must be above 0");
  }
  if (const JNode* v = f.require("timeout_s"); v && r.number(*v, 0.0, 3600.0, roll.timeout_s)) {
    if (roll.timeout_s == 0.0) r.fault(*v, "must be above 0");
  }
  if (const JNode* v = f.require("verified")) r.boolean(*v, roll.verified);
  f.finish();
}

}  // namespace

std::string writeGaitJson(const GaitTable& gait) {
  Json rolls = Json::array();
  for (const GaitRoll& g : gait.rolls) {
    rolls.push_back({{"from", face(g.from)},
                     {"to", face(g.to)},
                     {"cables", g.cables},
                     {"rest_change_m", g.rest_change_m},
                     {"speed_m_per_s", g.speed_m_per_s},
                     {"timeout_s", g.timeout_s},
                     {"verified", g.verified}});
  }
  const Json j = {{"format", kGaitFormat},
                  {"robot_sha256", gait.robot_sha256},
                  {"seed", gait.seed},
                  {"search", gait.search_settings},
                  {"rolls", rolls}};
  return j.dump(1, ' ') + "\n";
}

GaitTable parseGaitJson(const std::string& text, const std::string& file_label) {
  const JNode root = parseJsonTree(text, file_label);
  JsonReader r(file_label);
  GaitTable g;
  JFields f(r, root);
  if (!f.ok()) r.throwIfFaults();
  if (const JNode* v = f.require("format")) r.format(*v, kGaitFormat);
  if (const JNode* v = f.require("robot_sha256"); v && r.text(*v, g.robot_sha256)) {
    if (!isSha256(g.robot_sha256)) r.fault(*v, "must be 64 lower-case hex digits");
  }
  if (const JNode* v = f.require("seed")) r.unsignedInteger(*v, g.seed);
  if (const JNode* v = f.require("search")) r.text(*v, g.search_settings);
  if (const JNode* v = f.require("rolls"); v && r.array(*v, 0, kMaxRolls)) {
    std::set<std::pair<FaceNodes, FaceNodes>> seen;
    for (const JNode& item : v->items) {
      GaitRoll roll;
      const std::size_t before = r.faults().size();
      readRoll(r, item, roll);
      if (r.faults().size() == before &&
          !seen.insert({sorted(roll.from), sorted(roll.to)}).second) {
        r.fault(item, "the roll from this face to that one is given twice");
      }
      g.rolls.push_back(std::move(roll));
    }
  }
  f.finish();
  r.throwIfFaults();
  return g;
}

GaitTable readGaitFile(const std::string& path) { return parseGaitJson(readFile(path), path); }

std::string robotPhysicsSha256(const RobotSpec& robot, const PhysicsSpec& physics) {
  std::string text = "rod_length: " + formatNumber(robot.tensegrity.rod_length) +
                     "\nopen_face_apex_deg: " + formatNumber(robot.tensegrity.open_face_apex_deg) +
                     "\n";
  PhysicsKeys all;
  PhysicsSpec p = physics;
  for (const PhysicsKey& k : physicsKeys()) {
    for (int i = 0; i < k.count; ++i) all[k.name].push_back(*k.at(p, i));
  }
  return sha256Hex(text + writePhysicsBlock(all, ""));
}

}  // namespace tensegrone::io
