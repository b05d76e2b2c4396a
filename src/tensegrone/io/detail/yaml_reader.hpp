#pragma once
// Typed, strict reads from a YNode tree, each failure one Fault at the node's path and mark.
#include <cstdint>
#include <string>
#include <vector>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/math.hpp"
#include "tensegrone/io/detail/yaml_tree.hpp"

namespace tensegrone::io {

class YamlReader {
 public:
  YamlReader(std::string file, std::vector<Fault>& faults)
      : file_(std::move(file)), faults_(faults) {}

  void fault(const YNode& n, const std::string& message);
  std::size_t faultCount() const { return faults_.size(); }

  /// A finite number (a plain scalar: a quoted "2" is a string).
  bool number(const YNode& n, double& out);
  /// A number with |v| <= kMaxCoordinate.
  bool coordinate(const YNode& n, double& out);
  bool positive(const YNode& n, double& out);
  bool nonNegative(const YNode& n, double& out);
  /// A plain integer in [lo, hi].
  bool integer(const YNode& n, long long lo, long long hi, long long& out);
  bool unsignedInteger(const YNode& n, std::uint64_t& out);
  bool boolean(const YNode& n, bool& out);
  bool text(const YNode& n, std::string& out);
  /// A string out of `options` (message lists them).
  bool choice(const YNode& n, const std::vector<std::string>& options, std::string& out);
  /// A list with between lo and hi items.
  bool list(const YNode& n, std::size_t lo, std::size_t hi);
  /// A list of exactly `count` coordinates.
  bool coordinates(const YNode& n, std::size_t count, double* out);
  bool vec2(const YNode& n, Vec2& out) { return coordinates(n, 2, out.data()); }
  bool vec3(const YNode& n, Vec3& out) { return coordinates(n, 3, out.data()); }

 private:
  /// out = v when ok, else a fault "RULE, got TEXT".
  bool accept(const YNode& n, bool ok, const std::string& rule, double v, double& out);
  std::string file_;
  std::vector<Fault>& faults_;
};

/// The keys of one map: duplicates and non-scalar keys are faults on construction; keys that were
/// never asked for are faults in finish().
class Fields {
 public:
  Fields(YamlReader& r, const YNode& map);
  bool ok() const { return ok_; }
  const YNode* get(const std::string& key);
  const YNode* require(const std::string& key);
  void finish();

 private:
  YamlReader& r_;
  const YNode& map_;
  bool ok_ = true;
  std::vector<bool> used_;
};

/// How a node reads in a message: "a list", "a map", "nothing", "the string \"2\"", or its text.
std::string describe(const YNode& n);
/// Shortest text that reads back to exactly `v` (std::to_chars).
std::string formatNumber(double v);

}  // namespace tensegrone::io
