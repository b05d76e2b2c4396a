#pragma once
// A primitive library file as io read it (docs/primitives.md): the values, where each stands in
// the file, and the SHA-256 of the bytes parsed. tensegrity builds the library from this
// (PrimitiveLibrary::fromData), so the file is read once and never by the planner or the checker.
#include <cstdint>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tensegrone/core/math.hpp"

namespace tensegrone {

/// A 1-based (line, column) in the library file.
using FileMark = std::pair<int, int>;

/// A calibrated roll's sample standard deviations (tensegrone-primitives/2, `rolls[i].spread`).
struct PrimitiveRollSpread {
  double dx = 0.0;
  double dy = 0.0;
  double dyaw_deg = 0.0;
  double duration_s = 0.0;
};

/// One measured roll (`rolls[i]`): node triples as written (any order, not yet checked to be
/// faces of the body).
struct PrimitiveRollData {
  FaceNodes from{};
  FaceNodes to{};
  double dx = 0.0;
  double dy = 0.0;
  double dyaw_deg = 0.0;
  std::optional<double> duration_s;
  std::optional<double> energy;
  // tensegrone-primitives/2 only (kept, not planned with: the planner uses the mean above).
  std::optional<PrimitiveRollSpread> spread;
  std::optional<int> samples;  ///< how many samples ran
  std::optional<int> landed;   ///< how many of them ended on `to`
  FileMark mark{0, 0};         ///< of the entry's '{'
  FileMark from_mark{0, 0};
  FileMark to_mark{0, 0};
};

/// A roll the damaged body cannot make (tensegrone-primitives/2, `lost[i]`).
struct PrimitiveLostRoll {
  FaceNodes from{};
  FaceNodes to{};
  FileMark mark{0, 0};
  FileMark from_mark{0, 0};
  FileMark to_mark{0, 0};
};

/// Where a calibrated library came from (tensegrone-primitives/2, `provenance`).
struct PrimitiveProvenance {
  std::string scenario_sha256, robot_sha256, gait_sha256, perturb;
  std::string faults;  ///< the body's faults during calibration ("" for an intact body)
  std::uint64_t seed = 0;
  int samples = 0;
};

struct PrimitiveData {
  std::string file;    ///< names the file in faults
  std::string sha256;  ///< of the bytes parsed
  int version = 1;     ///< tensegrone-primitives/1 or /2
  std::optional<double> roll_s;
  std::optional<double> geometric_apex_deg;
  std::optional<std::vector<std::string>> primitives;  ///< names such as "DLD", checked lexically
  std::vector<PrimitiveRollData> rolls;
  std::optional<PrimitiveProvenance> provenance;  ///< /2 only
  std::vector<PrimitiveLostRoll> lost;            ///< /2 only: refused by hasRoll
};

}  // namespace tensegrone
