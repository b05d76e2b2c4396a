#include "tensegrone/io/detail/yaml_reader.hpp"

#include <algorithm>
#include <cctype>
#include <cerrno>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <limits>

#include "tensegrone/io/scenario_yaml.hpp"

namespace tensegrone::io {
namespace {

using Kind = YNode::Kind;

std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

bool isPlain(const YNode& n) { return n.kind == Kind::kScalar && !n.quoted; }

// YAML 1.2 core-schema floats, but only in decimal notation; .inf and .nan are read (and refused
// later as not finite).
bool parseNumberText(const std::string& t, double& out) {
  const std::string l = lower(t);
  if (l == ".nan") return out = std::numeric_limits<double>::quiet_NaN(), true;
  if (l == ".inf" || l == "+.inf") return out = std::numeric_limits<double>::infinity(), true;
  if (l == "-.inf") return out = -std::numeric_limits<double>::infinity(), true;
  bool digit = false;
  for (char c : t) {
    if (std::isdigit(static_cast<unsigned char>(c))) {
      digit = true;
    } else if (c != '+' && c != '-' && c != '.' && c != 'e' && c != 'E') {
      return false;
    }
  }
  if (!digit) return false;
  char* end = nullptr;
  out = std::strtod(t.c_str(), &end);
  return end == t.c_str() + t.size();
}

bool isIntegerText(const std::string& t) {
  std::size_t i = (!t.empty() && (t[0] == '-' || t[0] == '+')) ? 1 : 0;
  if (i == t.size()) return false;
  for (; i < t.size(); ++i) {
    if (!std::isdigit(static_cast<unsigned char>(t[i]))) return false;
  }
  return true;
}

std::string joinOptions(const std::vector<std::string>& options) {
  std::string s;
  for (std::size_t i = 0; i < options.size(); ++i) {
    s += (i == 0 ? "" : (i + 1 == options.size() ? " or " : ", ")) + options[i];
  }
  return s;
}

}  // namespace

std::string describe(const YNode& n) {
  switch (n.kind) {
    case Kind::kNull:
      return "nothing";
    case Kind::kSeq:
      return "a list";
    case Kind::kMap:
      return "a map";
    case Kind::kScalar:
      break;
  }
  std::string v = n.value.size() > 40 ? n.value.substr(0, 40) + "..." : n.value;
  return n.quoted ? "the string \"" + v + "\"" : v;
}

std::string formatNumber(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

void YamlReader::fault(const YNode& n, const std::string& message) {
  faults_.push_back(Fault{file_, n.line, n.column, n.path, message});
}

bool YamlReader::number(const YNode& n, double& out) {
  double v = 0.0;
  if (!isPlain(n) || !parseNumberText(n.value, v)) {
    fault(n, "expected a number, got " + describe(n));
    return false;
  }
  if (!std::isfinite(v)) {
    fault(n, "must be a finite number, got " + describe(n));
    return false;
  }
  out = v;
  return true;
}

bool YamlReader::accept(const YNode& n, bool ok, const std::string& rule, double v, double& out) {
  if (!ok) {
    fault(n, rule + ", got " + describe(n));
    return false;
  }
  out = v;
  return true;
}

bool YamlReader::coordinate(const YNode& n, double& out) {
  double v = 0.0;
  return number(n, v) &&
         accept(n, std::abs(v) <= kMaxCoordinate, "must be within [-1e5, 1e5]", v, out);
}

bool YamlReader::positive(const YNode& n, double& out) {
  double v = 0.0;
  return coordinate(n, v) && accept(n, v > 0.0, "must be > 0", v, out);
}

bool YamlReader::nonNegative(const YNode& n, double& out) {
  double v = 0.0;
  return number(n, v) && accept(n, v >= 0.0, "must be >= 0", v, out);
}

bool YamlReader::integer(const YNode& n, long long lo, long long hi, long long& out) {
  if (!isPlain(n) || !isIntegerText(n.value)) {
    fault(n, "expected an integer, got " + describe(n));
    return false;
  }
  errno = 0;
  const long long v = std::strtoll(n.value.c_str(), nullptr, 10);
  if (errno == ERANGE || v < lo || v > hi) {
    fault(n, "must be in [" + std::to_string(lo) + ", " + std::to_string(hi) + "], got " +
                 describe(n));
    return false;
  }
  out = v;
  return true;
}

bool YamlReader::unsignedInteger(const YNode& n, std::uint64_t& out) {
  if (!isPlain(n) || !isIntegerText(n.value) || n.value[0] == '-' || n.value[0] == '+') {
    fault(n, "expected an integer >= 0, got " + describe(n));
    return false;
  }
  errno = 0;
  const unsigned long long v = std::strtoull(n.value.c_str(), nullptr, 10);
  if (errno == ERANGE) {
    fault(n, "must be below 2^64, got " + describe(n));
    return false;
  }
  out = v;
  return true;
}

bool YamlReader::boolean(const YNode& n, bool& out) {
  if (isPlain(n) && (n.value == "true" || n.value == "false")) {
    out = n.value == "true";
    return true;
  }
  fault(n, "expected true or false, got " + describe(n));
  return false;
}

bool YamlReader::text(const YNode& n, std::string& out) {
  if (n.kind != Kind::kScalar) {
    fault(n, "expected a string, got " + describe(n));
    return false;
  }
  out = n.value;
  return true;
}

bool YamlReader::choice(const YNode& n, const std::vector<std::string>& options, std::string& out) {
  if (n.kind == Kind::kScalar &&
      std::find(options.begin(), options.end(), n.value) != options.end()) {
    out = n.value;
    return true;
  }
  fault(n, "must be " + joinOptions(options) + ", got " + describe(n));
  return false;
}

bool YamlReader::list(const YNode& n, std::size_t lo, std::size_t hi) {
  if (n.kind != Kind::kSeq) {
    fault(n, "expected a list, got " + describe(n));
    return false;
  }
  if (n.items.size() < lo || n.items.size() > hi) {
    const std::string want = lo == hi ? std::to_string(lo)
                                      : (hi == static_cast<std::size_t>(-1)
                                             ? "at least " + std::to_string(lo)
                                             : std::to_string(lo) + " to " + std::to_string(hi));
    fault(n, "expected " + want + " items, got " + std::to_string(n.items.size()));
    return false;
  }
  return true;
}

bool YamlReader::coordinates(const YNode& n, std::size_t count, double* out) {
  if (!list(n, count, count)) return false;
  bool ok = true;
  for (std::size_t i = 0; i < count; ++i) ok = coordinate(n.items[i], out[i]) && ok;
  return ok;
}

Fields::Fields(YamlReader& r, const YNode& map) : r_(r), map_(map) {
  if (map.kind != Kind::kMap) {
    r.fault(map, "expected a map, got " + describe(map));
    ok_ = false;
    return;
  }
  used_.assign(map.keys.size(), false);
  for (std::size_t i = 0; i < map.keys.size(); ++i) {
    const YNode& key = map.keys[i];
    YNode at = key;
    at.path = map.items[i].path;
    if (key.kind != Kind::kScalar) {
      r.fault(at, "keys must be plain names, got " + describe(key));
      used_[i] = true;
      continue;
    }
    for (std::size_t j = 0; j < i; ++j) {
      if (map.keys[j].kind == Kind::kScalar && map.keys[j].value == key.value) {
        r.fault(at, "duplicate key '" + key.value + "' (first at line " +
                        std::to_string(map.keys[j].line) + ")");
        used_[i] = true;
        break;
      }
    }
  }
}

const YNode* Fields::get(const std::string& key) {
  if (!ok_) return nullptr;
  for (std::size_t i = 0; i < map_.keys.size(); ++i) {
    if (map_.keys[i].kind == Kind::kScalar && map_.keys[i].value == key) {
      used_[i] = true;
      return &map_.items[i];
    }
  }
  return nullptr;
}

const YNode* Fields::require(const std::string& key) {
  const YNode* n = get(key);
  if (n == nullptr && ok_) r_.fault(map_, "missing key '" + key + "'");
  return n;
}

void Fields::finish() {
  for (std::size_t i = 0; i < used_.size(); ++i) {
    if (used_[i]) continue;
    YNode at = map_.keys[i];
    at.path = map_.items[i].path;
    r_.fault(at, "unknown key '" + map_.keys[i].value + "'");
  }
}

}  // namespace tensegrone::io
