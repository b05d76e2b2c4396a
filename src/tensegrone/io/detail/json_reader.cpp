// Typed reads from the JSON tree (json_tree.hpp): each failure is one Fault at the node's path.
#include <algorithm>
#include <cmath>

#include "tensegrone/io/detail/json_tree.hpp"
#include "tensegrone/io/detail/yaml_reader.hpp"

namespace tensegrone::io::detail {

using Kind = JNode::Kind;

std::string describe(const JNode& n) {
  switch (n.kind) {
    case Kind::kNull:
      return "null";
    case Kind::kBool:
      return n.boolean ? "true" : "false";
    case Kind::kInteger:
    case Kind::kFloat:
      return formatNumber(n.number);
    case Kind::kString:
      return "the string \"" + (n.text.size() > 40 ? n.text.substr(0, 40) + "..." : n.text) + "\"";
    case Kind::kArray:
      return "an array";
    case Kind::kObject:
      return "an object";
  }
  return "?";
}

// A member's faults stand at its key, as the scenario reader's do.
void JsonReader::fault(const JNode& n, const std::string& message) {
  faults_.push_back(Fault{file_, n.key_line, n.key_column, n.path, message});
}

void JsonReader::throwIfFaults() {
  if (faults_.empty()) return;
  std::stable_sort(faults_.begin(), faults_.end(), [](const Fault& a, const Fault& b) {
    return std::make_pair(a.line, a.column) < std::make_pair(b.line, b.column);
  });
  throw InputError(std::move(faults_));
}

bool JsonReader::number(const JNode& n, double& out) {
  if (n.kind != Kind::kInteger && n.kind != Kind::kFloat) {
    fault(n, "expected a number, got " + describe(n));
    return false;
  }
  if (!std::isfinite(n.number)) {
    fault(n, "must be a finite number, got " + describe(n));
    return false;
  }
  out = n.number;
  return true;
}

bool JsonReader::number(const JNode& n, double lo, double hi, double& out) {
  double v = 0.0;
  if (!number(n, v)) return false;
  if (!(v >= lo && v <= hi)) {
    fault(n, "must be in [" + formatNumber(lo) + ", " + formatNumber(hi) + "], got " + describe(n));
    return false;
  }
  out = v;
  return true;
}

bool JsonReader::integer(const JNode& n, long long lo, long long hi, long long& out) {
  const bool whole = n.kind == Kind::kInteger && n.integer <= (std::uint64_t{1} << 62);
  const long long v =
      whole ? (n.negative ? -static_cast<long long>(n.integer) : static_cast<long long>(n.integer))
            : 0;
  if (!whole || v < lo || v > hi) {
    fault(n, "expected a whole number from " + std::to_string(lo) + " to " + std::to_string(hi) +
                 ", got " + describe(n));
    return false;
  }
  out = v;
  return true;
}

bool JsonReader::integer(const JNode& n, long long lo, long long hi, int& out) {
  long long v = 0;
  if (!integer(n, lo, hi, v)) return false;
  out = static_cast<int>(v);
  return true;
}

bool JsonReader::unsignedInteger(const JNode& n, std::uint64_t& out) {
  if (n.kind != Kind::kInteger || n.negative) {
    fault(n, "expected a whole number >= 0, got " + describe(n));
    return false;
  }
  out = n.integer;
  return true;
}

bool JsonReader::boolean(const JNode& n, bool& out) {
  if (n.kind != Kind::kBool) {
    fault(n, "expected true or false, got " + describe(n));
    return false;
  }
  out = n.boolean;
  return true;
}

bool JsonReader::text(const JNode& n, std::string& out) {
  if (n.kind != Kind::kString) {
    fault(n, "expected a string, got " + describe(n));
    return false;
  }
  out = n.text;
  return true;
}

bool JsonReader::format(const JNode& n, const char* expected) {
  std::string v;
  if (!text(n, v)) return false;
  if (v == expected) return true;
  fault(n, std::string("must be \"") + expected + "\", got " + describe(n));
  return false;
}

bool JsonReader::array(const JNode& n, std::size_t lo, std::size_t hi) {
  if (n.kind != Kind::kArray) {
    fault(n, "expected an array, got " + describe(n));
    return false;
  }
  if (n.items.size() < lo || n.items.size() > hi) {
    fault(n, "must hold " +
                 (lo == hi ? std::to_string(lo)
                           : "from " + std::to_string(lo) + " to " + std::to_string(hi)) +
                 " items, got " + std::to_string(n.items.size()));
    return false;
  }
  return true;
}

bool JsonReader::vec3(const JNode& n, Vec3& out) {
  if (!array(n, 3, 3)) return false;
  Vec3 v;
  bool ok = true;
  for (int i = 0; i < 3; ++i) ok = number(n.items[i], v[i]) && ok;
  if (ok) out = v;
  return ok;
}

bool JsonReader::face(const JNode& n, FaceNodes& out) {
  if (!array(n, 3, 3)) return false;
  FaceNodes f{};
  bool ok = true;
  for (int i = 0; i < 3; ++i) ok = integer(n.items[i], 0, 11, f[i]) && ok;
  if (ok) out = f;
  return ok;
}

JFields::JFields(JsonReader& r, const JNode& object) : r_(r), object_(object) {
  if (object.kind != Kind::kObject) {
    r.fault(object, "expected an object, got " + describe(object));
    ok_ = false;
  }
  used_.assign(object.keys.size(), false);
}

const JNode* JFields::get(const std::string& key) {
  for (std::size_t i = 0; i < object_.keys.size(); ++i) {
    if (object_.keys[i] == key) {
      used_[i] = true;
      return &object_.items[i];
    }
  }
  return nullptr;
}

const JNode* JFields::require(const std::string& key) {
  const JNode* n = get(key);
  if (n == nullptr && ok_) {
    r_.fault(object_, "is missing");
    r_.faults().back().path = object_.path.empty() ? key : object_.path + "." + key;
  }
  return n;
}

void JFields::finish() {
  for (std::size_t i = 0; i < used_.size(); ++i) {
    if (!used_[i]) r_.fault(object_.items[i], "unknown key \"" + object_.keys[i] + "\"");
  }
}

}  // namespace tensegrone::io::detail
