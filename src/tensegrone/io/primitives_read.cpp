// The primitive library reader (docs/primitives.md, /1 and /2): syntax and types; the faces are
// checked against the body by PrimitiveLibrary::fromData.
#include <algorithm>
#include <cmath>
#include <set>

#include "tensegrone/io/detail/json_tree.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/primitives_json.hpp"
#include "tensegrone/io/sha256.hpp"

namespace tensegrone::io {
namespace {

using detail::JNode;
using detail::parseJsonTree;

using Kind = JNode::Kind;

/// "DLD" and the like: D (closed) and L (open) faces, at least two, no DD (docs/primitives.md).
bool rollSequence(const std::string& name) {
  if (name.size() < 2) return false;
  for (std::size_t i = 0; i < name.size(); ++i) {
    if (name[i] != 'D' && name[i] != 'L') return false;
    if (i > 0 && name[i] == 'D' && name[i - 1] == 'D') return false;
  }
  return true;
}

class LibraryReader {
 public:
  LibraryReader(std::string file, std::vector<Fault>& faults)
      : file_(std::move(file)), faults_(faults) {}

  void read(const JNode& doc, PrimitiveData& out) {
    if (doc.kind != Kind::kObject) {
      fault(doc, "", "must be an object");
      return;
    }
    // The version first: /2 allows more keys.
    if (const JNode* f = member(doc, "", "format")) {
      const bool string = f->kind == Kind::kString;
      if (string && f->text == kPrimitivesFormat2) {
        out.version = 2;
      } else if (!string || f->text != kPrimitivesFormat) {
        fault(
            *f, "format",
            std::string("must be \"") + kPrimitivesFormat + "\" or \"" + kPrimitivesFormat2 + "\"");
      }
    }
    v2_ = out.version == 2;
    std::set<std::string> keys{"format", "geometric_apex_deg", "roll_s", "primitives", "rolls"};
    if (v2_) keys.insert({"provenance", "lost"});
    object(doc, "", keys);
    if (const JNode* v = doc.find("roll_s")) {
      double x = 0.0;
      if (number(*v, "roll_s", x) && !(x > 0.0)) fault(*v, "roll_s", "must be > 0");
      out.roll_s = x;
    }
    if (const JNode* v = doc.find("geometric_apex_deg")) {
      double x = 0.0;
      if (number(*v, "geometric_apex_deg", x) && !(x > 0.0 && x <= 60.0)) {
        fault(*v, "geometric_apex_deg", "must be in (0, 60]");
      }
      out.geometric_apex_deg = x;
    }
    if (const JNode* v = doc.find("primitives")) readPrimitives(*v, out);
    if (const JNode* v = doc.find("rolls")) readRolls(*v, out);
    if (const JNode* v = doc.find("provenance"); v && v2_) readProvenance(*v, out);
    if (const JNode* v = doc.find("lost"); v && v2_) readLost(*v, out);
  }

 private:
  void fault(const JNode& n, const std::string& path, const std::string& message) {
    faults_.push_back(Fault{file_, n.line, n.column, path, message});
  }
  bool object(const JNode& n, const std::string& path, const std::set<std::string>& keys) {
    if (n.kind != Kind::kObject) {
      fault(n, path, "must be an object");
      return false;
    }
    for (std::size_t i = 0; i < n.keys.size(); ++i) {
      const std::string& k = n.keys[i];
      if (keys.count(k) == 0)
        fault(n.items[i], path + (path.empty() ? "" : ".") + k, "unknown key");
    }
    return true;
  }
  const JNode* member(const JNode& obj, const std::string& path, const std::string& key) {
    const JNode* v = obj.find(key);
    if (v == nullptr) fault(obj, path, "missing key \"" + key + "\"");
    return v;
  }
  bool number(const JNode& n, const std::string& path, double& out) {
    if (!n.isNumber()) {
      fault(n, path, "must be a number");
      return false;
    }
    out = n.number;
    return true;
  }
  /// A whole number in [lo, hi].
  bool integer(const JNode& n, const std::string& path, double lo, double hi, double& out) {
    if (!number(n, path, out)) return false;
    if (out != std::floor(out) || out < lo || out > hi) {
      fault(n, path, "must be a whole number in [" + wholeText(lo) + ", " + wholeText(hi) + "]");
      return false;
    }
    return true;
  }
  static std::string wholeText(double v) { return std::to_string(static_cast<long long>(v)); }
  bool text(const JNode& n, const std::string& path, std::string& out) {
    if (n.kind != Kind::kString) {
      fault(n, path, "must be a string");
      return false;
    }
    out = n.text;
    return true;
  }
  /// A required number member; false (with a fault) when absent or not a number.
  bool required(const JNode& obj, const std::string& path, const std::string& key, double& out) {
    const JNode* v = member(obj, path, key);
    return v && number(*v, path + "." + key, out);
  }
  bool face(const JNode& n, const std::string& path, FaceNodes& out) {
    if (n.kind != Kind::kArray || n.items.size() != 3) {
      fault(n, path, "must be a node triple");
      return false;
    }
    bool ok = true;
    for (int k = 0; k < 3; ++k) {
      double d = 0.0;
      if (!number(n.items[k], path + "[" + std::to_string(k) + "]", d)) {
        ok = false;
      } else if (d != std::floor(d)) {
        fault(n.items[k], path, "node numbers are integers");
        ok = false;
      } else {
        out[k] = static_cast<int>(std::clamp(d, -1.0, 99.0));  // out of range: no face
      }
    }
    return ok;
  }
  /// A roll entry's `from` and `to` with where they and the entry stand.
  template <typename Entry>
  void ends(const JNode& e, const std::string& path, Entry& r) {
    r.mark = {e.line, e.column};
    if (const JNode* f = member(e, path, "from")) {
      face(*f, path + ".from", r.from);
      r.from_mark = {f->line, f->column};
    }
    if (const JNode* t = member(e, path, "to")) {
      face(*t, path + ".to", r.to);
      r.to_mark = {t->line, t->column};
    }
  }
  void readPrimitives(const JNode& v, PrimitiveData& out) {
    if (v.kind != Kind::kArray || v.items.empty()) {
      fault(v, "primitives", "must be a non-empty list");
      return;
    }
    std::vector<std::string> names;
    for (std::size_t i = 0; i < v.items.size(); ++i) {
      const JNode& p = v.items[i];
      if (p.kind != Kind::kString || !rollSequence(p.text)) {
        fault(p, "primitives[" + std::to_string(i) + "]",
              "must be a roll sequence such as \"DLD\" (D closed, L open face, no DD)");
      }
      names.push_back(p.text);
    }
    out.primitives = std::move(names);
  }
  void readRolls(const JNode& v, PrimitiveData& out) {
    if (v.kind != Kind::kArray) {
      fault(v, "rolls", "must be a list");
      return;
    }
    for (std::size_t i = 0; i < v.items.size(); ++i) {
      const JNode& e = v.items[i];
      const std::string path = "rolls[" + std::to_string(i) + "]";
      std::set<std::string> keys{"from", "to", "dx", "dy", "dyaw_deg", "duration_s", "energy"};
      if (v2_) keys.insert({"spread", "samples", "landed"});
      if (!object(e, path, keys)) continue;
      PrimitiveRollData r;
      ends(e, path, r);
      required(e, path, "dx", r.dx);
      required(e, path, "dy", r.dy);
      required(e, path, "dyaw_deg", r.dyaw_deg);
      double x = 0.0;
      if (const JNode* d = e.find("duration_s"); d && number(*d, path + ".duration_s", x)) {
        if (!(x > 0.0)) fault(*d, path + ".duration_s", "must be > 0");
        r.duration_s = x;
      }
      if (const JNode* d = e.find("energy"); d && number(*d, path + ".energy", x)) {
        if (x < 0.0) fault(*d, path + ".energy", "must be >= 0");
        r.energy = x;
      }
      if (v2_) readCalibration(e, path, r);
      out.rolls.push_back(r);
    }
  }

  /// A /2 roll's spread and sample counts (docs/primitives.md, Version 2).
  void readCalibration(const JNode& e, const std::string& path, PrimitiveRollData& r) {
    if (const JNode* sp = e.find("spread");
        sp && object(*sp, path + ".spread", {"dx", "dy", "dyaw_deg", "duration_s"})) {
      PrimitiveRollSpread spread;
      const std::pair<const char*, double*> fields[] = {{"dx", &spread.dx},
                                                        {"dy", &spread.dy},
                                                        {"dyaw_deg", &spread.dyaw_deg},
                                                        {"duration_s", &spread.duration_s}};
      for (const auto& [key, value] : fields) {
        const std::string at = path + ".spread." + key;
        if (required(*sp, path + ".spread", key, *value) && *value < 0.0) {
          fault(*sp->find(key), at, "must be >= 0");
        }
      }
      r.spread = spread;
    }
    double samples = 0.0, landed = 0.0;
    if (const JNode* n = e.find("samples");
        n && integer(*n, path + ".samples", 1, kMaxSamples, samples)) {
      r.samples = static_cast<int>(samples);
    }
    if (const JNode* n = e.find("landed");
        n && integer(*n, path + ".landed", 0, kMaxSamples, landed)) {
      r.landed = static_cast<int>(landed);
      if (r.samples && landed > samples) fault(*n, path + ".landed", "must be <= samples");
    }
  }
  /// A damaged body's lost rolls: {from, to} node triples (docs/primitives.md, Version 2).
  void readLost(const JNode& v, PrimitiveData& out) {
    if (v.kind != Kind::kArray) {
      fault(v, "lost", "must be a list");
      return;
    }
    for (std::size_t i = 0; i < v.items.size(); ++i) {
      const JNode& e = v.items[i];
      const std::string path = "lost[" + std::to_string(i) + "]";
      if (!object(e, path, {"from", "to"})) continue;
      PrimitiveLostRoll r;
      ends(e, path, r);
      out.lost.push_back(r);
    }
  }
  void readProvenance(const JNode& v, PrimitiveData& out) {
    const std::string path = "provenance";
    if (!object(v, path,
                {"scenario_sha256", "robot_sha256", "gait_sha256", "seed", "samples", "perturb",
                 "faults"})) {
      return;
    }
    PrimitiveProvenance p;
    const std::pair<const char*, std::string*> texts[] = {{"scenario_sha256", &p.scenario_sha256},
                                                          {"robot_sha256", &p.robot_sha256},
                                                          {"gait_sha256", &p.gait_sha256},
                                                          {"perturb", &p.perturb},
                                                          {"faults", &p.faults}};
    for (const auto& [key, value] : texts)
      if (const JNode* n = v.find(key)) text(*n, path + "." + key, *value);
    if (const JNode* n = v.find("seed")) {  // a 64-bit count: read exactly, not as a double
      if (n->kind != Kind::kInteger || n->negative) {
        fault(*n, path + ".seed", "must be a whole number >= 0");
      } else {
        p.seed = n->integer;
      }
    }
    double x = 0.0;
    if (const JNode* n = v.find("samples"); n && integer(*n, path + ".samples", 1, kMaxSamples, x))
      p.samples = static_cast<int>(x);
    out.provenance = p;
  }

  static constexpr double kMaxSamples = 1e6;
  std::string file_;
  std::vector<Fault>& faults_;
  bool v2_ = false;
};

}  // namespace

PrimitiveData parsePrimitives(const std::string& text, const std::string& file_label) {
  std::vector<Fault> faults;
  const JNode doc = parseJsonTree(text, file_label, faults);
  PrimitiveData data;
  data.file = file_label;
  data.sha256 = sha256Hex(text);
  if (faults.empty()) LibraryReader(file_label, faults).read(doc, data);
  if (!faults.empty()) {
    std::stable_sort(faults.begin(), faults.end(), [](const Fault& a, const Fault& b) {
      return std::make_pair(a.line, a.column) < std::make_pair(b.line, b.column);
    });
    throw InputError(std::move(faults));
  }
  return data;
}

PrimitiveData readPrimitivesFile(const std::string& path) {
  std::string bytes;
  const std::string problem = tryReadFile(path, kMaxPrimitivesBytes, bytes);
  if (!problem.empty()) throw InputError({Fault{path, 0, 0, "", "the file " + problem}});
  return parsePrimitives(bytes, path);
}

}  // namespace tensegrone::io
