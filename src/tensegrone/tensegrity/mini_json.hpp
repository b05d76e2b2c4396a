#pragma once
// A small strict JSON reader for the calibration file (nlohmann-json is not linked into this
// module; the format needs only objects, arrays, numbers and strings). Written by hand for that
// reason.
#include <string>
#include <utility>
#include <vector>

namespace tensegrone::json_lite {

struct Value {
  enum class Type { kNull, kBool, kNumber, kString, kArray, kObject };
  Type type = Type::kNull;
  bool boolean = false;
  double number = 0.0;
  std::string string;
  std::vector<Value> array;
  std::vector<std::pair<std::string, Value>> object;  ///< in file order; duplicate keys refused
  int line = 1;  ///< 1-based position of the value's first character
  int column = 1;
  /// The member named `key`, or nullptr.
  const Value* find(const std::string& key) const;
};

/// Parses one JSON document. @throws InputError "source:line:column: message" on a syntax fault.
Value parse(const std::string& text, const std::string& source);

}  // namespace tensegrone::json_lite
