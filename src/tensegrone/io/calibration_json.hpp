#pragma once
// The library `tensegrone calibrate` writes (docs/sim.md, Calibrating primitives):
// tensegrone-primitives/2 is a /1 file (docs/primitives.md) whose rolls also carry their spread and
// sample counts, with the calibration's provenance (read back by io::parsePrimitives); version 1
// writes the same means alone.
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "tensegrone/core/math.hpp"

namespace tensegrone::io {

/// One roll's calibrated outcome: the mean of its landed samples and their spread.
struct CalibratedRoll {
  FaceNodes from{0, 0, 0}, to{0, 0, 0};
  int samples = 0;
  int landed = 0;
  Vec2 mean = Vec2::Zero(), spread = Vec2::Zero();  ///< dx, dy (m); spread: sample std dev
  double dyaw_deg = 0.0, dyaw_spread_deg = 0.0;     ///< circular mean; std dev of wrapped diffs
  double duration_s = 0.0, duration_spread_s = 0.0;
};

struct Calibration {
  std::vector<CalibratedRoll> rolls;
  std::string scenario_sha256, robot_sha256, gait_sha256, perturb;
  std::uint64_t seed = 1;
  int samples = 0;
  std::string faults;  ///< the body's faults ("": intact; /2 provenance)
  std::vector<std::pair<FaceNodes, FaceNodes>> lost;  ///< rolls the damaged body cannot make (/2)
};

/// The library as JSON: `version` 2 (spread, counts, provenance; io::parsePrimitives reads it) or
/// 1 (the means alone). Rolls that never landed are left out (they keep the geometric outcome).
std::string writeCalibrationJson(const Calibration& c, int version);

}  // namespace tensegrone::io
