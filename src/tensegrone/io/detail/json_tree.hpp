#pragma once
// The one strict JSON tree of io's readers (primitive libraries, gait tables, traces): built from
// nlohmann-json's SAX events so that a key given twice is refused (nlohmann's DOM keeps the last
// one silently), nesting is bounded, and every node keeps its 1-based line and column and its
// path ("runs[2].rolls[0].measured.center"). JsonReader and JFields turn each failure into a Fault
// `FILE:LINE:COL: PATH: message`, as the scenario reader's (docs/primitives.md, docs/trace.md).
#include <cstddef>
#include <cstdint>
#include <string>
#include <vector>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/math.hpp"

namespace tensegrone::io::detail {

struct JNode {
  enum class Kind { kNull, kBool, kInteger, kFloat, kString, kArray, kObject };
  Kind kind = Kind::kNull;
  int line = 0;  ///< of the value's first character
  int column = 0;
  int key_line = 0;  ///< of an object member's key; of the value for an array item or the root
  int key_column = 0;
  std::string path;
  bool boolean = false;
  bool negative = false;          ///< kInteger: below zero (then `integer` holds the magnitude)
  std::uint64_t integer = 0;      ///< kInteger: magnitude
  double number = 0.0;            ///< kInteger and kFloat: the value as a double
  std::string text;               ///< kString
  std::vector<std::string> keys;  ///< kObject: keys[i] names items[i], in file order, unique
  std::vector<JNode> items;

  bool isNumber() const { return kind == Kind::kInteger || kind == Kind::kFloat; }
  /// The member named `key`, or nullptr.
  const JNode* find(const std::string& key) const;
};

inline constexpr int kMaxJsonDepth = 32;

/// Parses one JSON document. On a syntax fault (the parser's message at the start of the token it
/// stopped in), a duplicate key or nesting deeper than kMaxJsonDepth, appends one fault naming
/// `file` and returns a kNull root.
JNode parseJsonTree(const std::string& text, const std::string& file, std::vector<Fault>& faults);
/// The same. @throws InputError with that fault.
JNode parseJsonTree(const std::string& text, const std::string& file);

/// Typed reads from a JNode tree; each failure is one Fault at the node's path and key mark.
class JsonReader {
 public:
  explicit JsonReader(std::string file) : file_(std::move(file)) {}
  void fault(const JNode& n, const std::string& message);
  std::vector<Fault>& faults() { return faults_; }
  /// @throws InputError with every fault collected, if any, in file order.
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

}  // namespace tensegrone::io::detail
