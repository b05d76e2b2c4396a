#include "tensegrone/io/json_tree.hpp"

#include <algorithm>
#include <cmath>
#include <iterator>
#include <nlohmann/json.hpp>

#include "tensegrone/io/yaml_reader.hpp"

namespace tensegrone::io {
namespace {

using Kind = JNode::Kind;
using Json = nlohmann::json;

/// A char iterator that tells how far nlohmann's lexer has read (its SAX events carry no
/// position): a token starts at the first character after the previous event's end that is not
/// white space or a separator.
class CountingIterator {
 public:
  using iterator_category = std::input_iterator_tag;
  using value_type = char;
  using difference_type = std::ptrdiff_t;
  using pointer = const char*;
  using reference = const char&;
  CountingIterator(const char* p, const char* base, std::size_t* read)
      : p_(p), base_(base), read_(read) {}
  reference operator*() const { return *p_; }
  CountingIterator& operator++() {
    ++p_;
    *read_ = static_cast<std::size_t>(p_ - base_);
    return *this;
  }
  CountingIterator operator++(int) {
    CountingIterator old = *this;
    ++*this;
    return old;
  }
  bool operator==(const CountingIterator& o) const { return p_ == o.p_; }
  bool operator!=(const CountingIterator& o) const { return p_ != o.p_; }

 private:
  const char* p_;
  const char* base_;
  std::size_t* read_;
};

class TreeBuilder : public nlohmann::json_sax<Json> {
 public:
  TreeBuilder(const std::string& text, std::string file, const std::size_t* read)
      : text_(text), file_(std::move(file)), read_(read) {}

  bool null() override { return leaf(JNode{}); }
  bool boolean(bool v) override {
    JNode n;
    n.kind = Kind::kBool;
    n.boolean = v;
    return leaf(std::move(n));
  }
  bool number_integer(number_integer_t v) override {
    JNode n;
    n.kind = Kind::kInteger;
    n.negative = v < 0;
    n.integer = v < 0 ? static_cast<std::uint64_t>(-(v + 1)) + 1 : static_cast<std::uint64_t>(v);
    n.number = static_cast<double>(v);
    return leaf(std::move(n));
  }
  bool number_unsigned(number_unsigned_t v) override {
    JNode n;
    n.kind = Kind::kInteger;
    n.integer = v;
    n.number = static_cast<double>(v);
    return leaf(std::move(n));
  }
  bool number_float(number_float_t v, const string_t&) override {
    JNode n;
    n.kind = Kind::kFloat;
    n.number = v;
    return leaf(std::move(n));
  }
  bool string(string_t& v) override {
    JNode n;
    n.kind = Kind::kString;
    n.text = v;
    return leaf(std::move(n));
  }
  bool binary(binary_t&) override { return fail("binary values are not JSON"); }
  bool start_object(std::size_t) override { return open(Kind::kObject); }
  bool start_array(std::size_t) override { return open(Kind::kArray); }
  bool end_object() override { return close(); }
  bool end_array() override { return close(); }
  bool key(string_t& k) override {
    mark();
    JNode& obj = stack_.back();
    for (const std::string& seen : obj.keys) {
      if (seen == k) return fail("the key \"" + k + "\" is given twice in " + where(obj));
    }
    obj.keys.push_back(k);
    key_line_ = line_;
    key_column_ = column_;
    return true;
  }
  bool parse_error(std::size_t position, const std::string&,
                   const nlohmann::detail::exception& e) override {
    std::string what = e.what();
    const auto cut = what.find("syntax error");
    error_ = Fault{file_, 0, 0, "", cut == std::string::npos ? what : what.substr(cut)};
    locate(position > 0 ? position - 1 : 0, error_.line, error_.column);
    return false;
  }

  JNode root;
  Fault error_;
  bool failed() const { return !error_.message.empty(); }

 private:
  // Moves the mark to the start of the token just read (see CountingIterator).
  void mark() {
    std::size_t i = scanned_;
    const std::size_t end = *read_;
    while (i < end && (text_[i] == ' ' || text_[i] == '\t' || text_[i] == '\n' ||
                       text_[i] == '\r' || text_[i] == ',' || text_[i] == ':')) {
      ++i;
    }
    locate(i, line_, column_);
    scanned_ = end;
  }
  void locate(std::size_t offset, int& line, int& column) {
    for (; counted_ < offset && counted_ < text_.size(); ++counted_) {
      if (text_[counted_] == '\n') {
        ++count_line_;
        count_column_ = 1;
      } else {
        ++count_column_;
      }
    }
    line = count_line_;
    column = count_column_;
  }
  std::string childPath(const JNode& parent) const {
    if (parent.kind == Kind::kObject) {
      return parent.path.empty() ? parent.keys.back() : parent.path + "." + parent.keys.back();
    }
    return parent.path + "[" + std::to_string(parent.items.size()) + "]";
  }
  static std::string where(const JNode& n) { return n.path.empty() ? "the file" : n.path; }
  // Places a new node: its mark is its key's for an object member, its own for an array item.
  void place(JNode& n) {
    if (stack_.empty()) {
      n.line = line_;
      n.column = column_;
      return;
    }
    JNode& parent = stack_.back();
    n.path = childPath(parent);
    n.line = parent.kind == Kind::kObject ? key_line_ : line_;
    n.column = parent.kind == Kind::kObject ? key_column_ : column_;
  }
  bool leaf(JNode n) {
    mark();
    place(n);
    if (stack_.empty()) {
      root = std::move(n);
    } else {
      stack_.back().items.push_back(std::move(n));
    }
    return true;
  }
  bool open(Kind kind) {
    mark();
    if (static_cast<int>(stack_.size()) >= kMaxJsonDepth) {
      return fail("nesting deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    }
    JNode n;
    n.kind = kind;
    place(n);
    stack_.push_back(std::move(n));
    return true;
  }
  bool close() {
    mark();
    JNode n = std::move(stack_.back());
    stack_.pop_back();
    if (stack_.empty()) {
      root = std::move(n);
    } else {
      stack_.back().items.push_back(std::move(n));
    }
    return true;
  }
  bool fail(const std::string& message) {
    error_ = Fault{file_, line_, column_, "", message};
    return false;
  }

  const std::string& text_;
  std::string file_;
  const std::size_t* read_;
  std::vector<JNode> stack_;
  std::size_t scanned_ = 0, counted_ = 0;
  int count_line_ = 1, count_column_ = 1;
  int line_ = 1, column_ = 1, key_line_ = 1, key_column_ = 1;
};

}  // namespace

JNode parseJsonTree(const std::string& text, const std::string& file) {
  std::size_t read = 0;
  TreeBuilder builder(text, file, &read);
  const char* base = text.data();
  try {
    Json::sax_parse(CountingIterator(base, base, &read),
                    CountingIterator(base + text.size(), base, &read), &builder);
  } catch (const Json::exception& e) {  // e.g. a number too large for a double
    std::string what = e.what();
    const auto cut = what.find("] ");
    throw InputError(
        {Fault{file, 0, 0, "", cut == std::string::npos ? what : what.substr(cut + 2)}});
  }
  if (builder.failed()) throw InputError({builder.error_});
  return std::move(builder.root);
}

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

void JsonReader::fault(const JNode& n, const std::string& message) {
  faults_.push_back(Fault{file_, n.line, n.column, n.path, message});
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

}  // namespace tensegrone::io
