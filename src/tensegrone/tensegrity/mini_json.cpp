#include "tensegrone/tensegrity/mini_json.hpp"

#include <cmath>
#include <cstdlib>

#include "tensegrone/core/error.hpp"

namespace tensegrone::json_lite {
namespace {

class Parser {
 public:
  Parser(const std::string& text, const std::string& source) : s_(text), source_(source) {}

  Value document() {
    Value v = value(0);
    skipSpace();
    if (i_ != s_.size()) fail("unexpected text after the document");
    return v;
  }

 private:
  [[noreturn]] void fail(const std::string& message) const {
    throw InputError({Fault{source_, line_, col_, "", message}});
  }
  void advance() {
    if (s_[i_] == '\n') {
      ++line_;
      col_ = 1;
    } else {
      ++col_;
    }
    ++i_;
  }
  void skipSpace() {
    while (i_ < s_.size() && (s_[i_] == ' ' || s_[i_] == '\t' || s_[i_] == '\n' || s_[i_] == '\r'))
      advance();
  }
  void expect(char c) {
    skipSpace();
    if (i_ >= s_.size() || s_[i_] != c) fail(std::string("expected '") + c + "'");
    advance();
  }
  bool literal(const char* word) {
    const std::string w(word);
    if (s_.compare(i_, w.size(), w) != 0) return false;
    for (std::size_t k = 0; k < w.size(); ++k) advance();
    return true;
  }

  Value value(int depth) {
    if (depth > 32) fail("nesting deeper than 32");
    skipSpace();
    if (i_ >= s_.size()) fail("unexpected end of the document");
    Value v;
    v.line = line_;
    v.column = col_;
    const char c = s_[i_];
    if (c == '{') return object(v, depth);
    if (c == '[') return array(v, depth);
    if (c == '"') {
      v.type = Value::Type::kString;
      v.string = string();
    } else if (literal("true") || literal("false")) {
      v.type = Value::Type::kBool;
      v.boolean = c == 't';
    } else if (literal("null")) {
      v.type = Value::Type::kNull;
    } else {
      v.type = Value::Type::kNumber;
      v.number = number();
    }
    return v;
  }

  Value object(Value v, int depth) {
    v.type = Value::Type::kObject;
    advance();
    skipSpace();
    if (i_ < s_.size() && s_[i_] == '}') {
      advance();
      return v;
    }
    for (;;) {
      skipSpace();
      if (i_ >= s_.size() || s_[i_] != '"') fail("expected a key string");
      std::string key = string();
      if (v.find(key) != nullptr) fail("duplicate key \"" + key + "\"");
      expect(':');
      v.object.emplace_back(std::move(key), value(depth + 1));
      skipSpace();
      if (i_ < s_.size() && s_[i_] == ',') {
        advance();
        continue;
      }
      expect('}');
      return v;
    }
  }

  Value array(Value v, int depth) {
    v.type = Value::Type::kArray;
    advance();
    skipSpace();
    if (i_ < s_.size() && s_[i_] == ']') {
      advance();
      return v;
    }
    for (;;) {
      v.array.push_back(value(depth + 1));
      skipSpace();
      if (i_ < s_.size() && s_[i_] == ',') {
        advance();
        continue;
      }
      expect(']');
      return v;
    }
  }

  std::string string() {
    advance();  // opening quote
    std::string out;
    while (i_ < s_.size() && s_[i_] != '"') {
      if (static_cast<unsigned char>(s_[i_]) < 0x20) fail("control character in a string");
      if (s_[i_] == '\\') {
        advance();
        if (i_ >= s_.size()) break;
        const char e = s_[i_];
        const std::string plain = "\"\\/";
        if (plain.find(e) != std::string::npos)
          out += e;
        else if (e == 'n')
          out += '\n';
        else if (e == 't')
          out += '\t';
        else
          fail("unsupported escape in a string");
      } else {
        out += s_[i_];
      }
      advance();
    }
    if (i_ >= s_.size()) fail("unterminated string");
    advance();
    return out;
  }

  double number() {
    const std::size_t start = i_;
    const std::string allowed = "+-0123456789.eE";
    while (i_ < s_.size() && allowed.find(s_[i_]) != std::string::npos) advance();
    const std::string token = s_.substr(start, i_ - start);
    char* end = nullptr;
    const double d = token.empty() ? 0.0 : std::strtod(token.c_str(), &end);
    if (token.empty() || end != token.c_str() + token.size() || !std::isfinite(d))
      fail("expected a value");
    return d;
  }

  const std::string& s_;
  const std::string& source_;
  std::size_t i_ = 0;
  int line_ = 1;
  int col_ = 1;
};

}  // namespace

const Value* Value::find(const std::string& key) const {
  for (const auto& kv : object)
    if (kv.first == key) return &kv.second;
  return nullptr;
}

Value parse(const std::string& text, const std::string& source) {
  return Parser(text, source).document();
}

}  // namespace tensegrone::json_lite
