#pragma once
// A strict JSON tree with 1-based marks on every value, built from nlohmann-json's SAX events so
// that duplicate keys are refused and every fault names its line and column, as the YAML
// reader's do (docs/primitives.md).
#include <cstddef>
#include <string>
#include <utility>
#include <vector>

#include "tensegrone/core/error.hpp"

// In io::detail: io/json_tree.hpp is the gait and trace files' tree (another layout).
namespace tensegrone::io::detail {

struct JNode {
  enum class Kind { kNull, kBool, kNumber, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  bool boolean = false;
  double number = 0.0;
  bool integral = false;                               ///< written as an integer literal
  std::string text;                                    ///< a string's value
  std::vector<std::pair<std::string, JNode>> members;  ///< in file order, keys unique
  std::vector<JNode> items;
  int line = 0;  ///< of the value's first character
  int column = 0;
  /// The member named `key`, or nullptr.
  const JNode* find(const std::string& key) const;
};

inline constexpr int kMaxJsonDepth = 32;

/// Parses one JSON document. On a syntax fault, a duplicate key or nesting deeper than
/// kMaxJsonDepth, appends one fault naming `file` and returns a kNull root.
JNode parseJsonTree(const std::string& text, const std::string& file, std::vector<Fault>& faults);

}  // namespace tensegrone::io::detail
