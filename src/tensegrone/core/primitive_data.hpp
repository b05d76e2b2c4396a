#pragma once
// A primitive library file as io read it (docs/primitives.md): the values, where each stands in
// the file, and the SHA-256 of the bytes parsed. tensegrity builds the library from this
// (PrimitiveLibrary::fromData), so the file is read once and never by the planner or the checker.
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "tensegrone/core/math.hpp"

namespace tensegrone {

/// A 1-based (line, column) in the library file.
using FileMark = std::pair<int, int>;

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
  FileMark mark{0, 0};  ///< of the entry's '{'
  FileMark from_mark{0, 0};
  FileMark to_mark{0, 0};
};

struct PrimitiveData {
  std::string file;    ///< names the file in faults
  std::string sha256;  ///< of the bytes parsed
  std::optional<double> roll_s;
  std::optional<double> geometric_apex_deg;
  std::optional<std::vector<std::string>> primitives;  ///< names such as "DLD", checked lexically
  std::vector<PrimitiveRollData> rolls;
};

}  // namespace tensegrone
