#pragma once
// Errors and exit codes shared by the library and the CLI.
#include <stdexcept>
#include <string>
#include <vector>

namespace tensegrone {

/// The CLI's exit codes (README; docs/plan.md, Outcomes).
enum ExitCode : int { kExitOk = 0, kExitInternal = 1, kExitBadInput = 2, kExitNoPlan = 3 };

/// One fault in an input file: `FILE:LINE:COLUMN: PATH: message` (line and column 1-based, 0 =
/// unknown).
struct Fault {
  std::string file;
  int line = 0;
  int column = 0;
  std::string path;
  std::string message;
  std::string str() const;
};

/// Thrown for bad input (a file, a value, a usage); carries every fault found, not just the first.
class InputError : public std::runtime_error {
 public:
  explicit InputError(std::vector<Fault> faults);
  explicit InputError(const std::string& message);
  const std::vector<Fault>& faults() const { return faults_; }

 private:
  std::vector<Fault> faults_;
};

/// Thrown for a broken internal invariant (a bug, not bad input): the CLI answers exit 1.
class InternalError : public std::logic_error {
 public:
  using std::logic_error::logic_error;
};

}  // namespace tensegrone
