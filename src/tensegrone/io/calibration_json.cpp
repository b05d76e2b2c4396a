#include "tensegrone/io/calibration_json.hpp"

#include <nlohmann/json.hpp>

namespace tensegrone::io {

std::string writeCalibrationJson(const Calibration& c, int version) {
  using Json = nlohmann::ordered_json;
  Json rolls = Json::array();
  for (const CalibratedRoll& r : c.rolls) {
    if (r.landed == 0) continue;
    Json j = {{"from", {r.from[0], r.from[1], r.from[2]}},
              {"to", {r.to[0], r.to[1], r.to[2]}},
              {"dx", r.mean.x()},
              {"dy", r.mean.y()},
              {"dyaw_deg", r.dyaw_deg},
              {"duration_s", r.duration_s}};
    if (version >= 2) {
      j["spread"] = {{"dx", r.spread.x()},
                     {"dy", r.spread.y()},
                     {"dyaw_deg", r.dyaw_spread_deg},
                     {"duration_s", r.duration_spread_s}};
      j["samples"] = r.samples;
      j["landed"] = r.landed;
    }
    rolls.push_back(std::move(j));
  }
  Json j = {{"format", version >= 2 ? "tensegrone-primitives/2" : "tensegrone-primitives/1"}};
  j["rolls"] = rolls;
  if (version >= 2) {
    j["provenance"] = {{"scenario_sha256", c.scenario_sha256},
                       {"robot_sha256", c.robot_sha256},
                       {"gait_sha256", c.gait_sha256},
                       {"seed", c.seed},
                       {"samples", c.samples},
                       {"perturb", c.perturb}};
    // Only a damaged body's library has these: an intact one keeps its bytes.
    if (!c.faults.empty()) j["provenance"]["faults"] = c.faults;
    if (!c.faults.empty() || !c.lost.empty()) {
      Json lost = Json::array();
      for (const auto& [from, to] : c.lost)
        lost.push_back({{"from", {from[0], from[1], from[2]}}, {"to", {to[0], to[1], to[2]}}});
      j["lost"] = lost;
    }
  }
  return j.dump(1, ' ') + "\n";
}

}  // namespace tensegrone::io
