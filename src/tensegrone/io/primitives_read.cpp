// The primitive library reader (docs/primitives.md): syntax and types; the faces are checked
// against the body by PrimitiveLibrary::fromData.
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
using detail::kMaxJsonDepth;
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
    if (!object(doc, "", {"format", "geometric_apex_deg", "roll_s", "primitives", "rolls"})) return;
    if (const JNode* f = member(doc, "", "format");
        f && (f->kind != Kind::kString || f->text != kPrimitivesFormat)) {
      fault(*f, "format", std::string("must be \"") + kPrimitivesFormat + "\"");
    }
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
    for (const auto& [k, v] : n.members) {
      if (keys.count(k) == 0) fault(v, path + (path.empty() ? "" : ".") + k, "unknown key");
    }
    return true;
  }
  const JNode* member(const JNode& obj, const std::string& path, const std::string& key) {
    const JNode* v = obj.find(key);
    if (v == nullptr) fault(obj, path, "missing key \"" + key + "\"");
    return v;
  }
  bool number(const JNode& n, const std::string& path, double& out) {
    if (n.kind != Kind::kNumber) {
      fault(n, path, "must be a number");
      return false;
    }
    out = n.number;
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
      if (!object(e, path, {"from", "to", "dx", "dy", "dyaw_deg", "duration_s", "energy"}))
        continue;
      PrimitiveRollData r;
      r.mark = {e.line, e.column};
      if (const JNode* f = member(e, path, "from")) {
        face(*f, path + ".from", r.from);
        r.from_mark = {f->line, f->column};
      }
      if (const JNode* t = member(e, path, "to")) {
        face(*t, path + ".to", r.to);
        r.to_mark = {t->line, t->column};
      }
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
      out.rolls.push_back(r);
    }
  }

  std::string file_;
  std::vector<Fault>& faults_;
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
