#pragma once
// A strict JSON tree for the gait and trace readers, built from nlohmann's SAX events so that every
// node keeps its 1-based line and column and a path ("runs[2].rolls[0].measured.center"), and a key
// given twice is an error (nlohmann's DOM keeps the last one silently). The typed reads below turn
// each failure into a Fault `FILE:LINE:COL: PATH: message`, like the scenario reader's.
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/math.hpp"

namespace tensegrone::io {

struct JNode {
  enum class Kind { kNull, kBool, kInteger, kFloat, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  int line = 0;
  int column = 0;
  std::string path;
  bool boolean = false;
  bool negative = false;          ///< kInteger: below zero (then `integer` holds the magnitude)
  std::uint64_t integer = 0;      ///< kInteger: magnitude
  double number = 0.0;            ///< kInteger and kFloat: the value as a double
  std::string text;               ///< kString
  std::vector<std::string> keys;  ///< kObject: keys[i] names items[i]
  std::vector<JNode> items;
};

inline constexpr int kMaxJsonDepth = 64;

/// Parses `text`. @throws InputError naming FILE:LINE:COL for a syntax error, a duplicate key or
/// nesting deeper than kMaxJsonDepth.
JNode parseJsonTree(const std::string& text, const std::string& file);

/// Typed reads from a JNode tree; each failure is one Fault at the node's path and mark.
class JsonReader {
 public:
  explicit JsonReader(std::string file) : file_(std::move(file)) {}
  void fault(const JNode& n, const std::string& message);
  std::vector<Fault>& faults() { return faults_; }
  /// @throws InputError with every fault collected, if any.
  void throwIfFaults();

  bool number(const JNode& n, double& out);
  /// A number in [lo, hi].
  bool number(const JNode& n, double lo, double hi, double& out);
  bool integer(const JNode& n, long long lo, long long hi, long long& out);
  bool integer(const JNode& n, long long lo, long long hi, int& out);
  bool unsignedInteger(const JNode& n, std::uint64_t& out);
  bool boolean(const JNode& n, bool& out);
  bool text(const JNode& n, std::string& out);
  /// The string `expected` (a file's format tag).
  bool format(const JNode& n, const char* expected);
  /// An array with between lo and hi items.
  bool array(const JNode& n, std::size_t lo, std::size_t hi);
  bool vec3(const JNode& n, Vec3& out);
  /// Three node numbers 0..11.
  bool face(const JNode& n, FaceNodes& out);

 private:
  std::string file_;
  std::vector<Fault> faults_;
};

/// The members of one object: keys that were never asked for are faults in finish().
class JFields {
 public:
  JFields(JsonReader& r, const JNode& object);
  bool ok() const { return ok_; }
  const JNode* get(const std::string& key);
  const JNode* require(const std::string& key);
  void finish();

 private:
  JsonReader& r_;
  const JNode& object_;
  bool ok_ = true;
  std::vector<bool> used_;
};

/// How a node reads in a message: "an array", "an object", "null", "the string \"x\"", or its
/// value.
std::string describe(const JNode& n);

}  // namespace tensegrone::io
