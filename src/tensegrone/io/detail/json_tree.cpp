#include "tensegrone/io/detail/json_tree.hpp"

#include <cstdint>
#include <cstring>
#include <nlohmann/json.hpp>
#include <set>
#include <utility>

namespace tensegrone::io::detail {

const JNode* JNode::find(const std::string& key) const {
  for (std::size_t i = 0; i < keys.size(); ++i)
    if (keys[i] == key) return &items[i];
  return nullptr;
}

namespace {

using Json = nlohmann::json;

/// Builds the tree from SAX events. The events carry no position, so the handler walks the text
/// beside the parser: each event is the next token after whitespace, ',' and ':' (the parser has
/// accepted the text up to it, so the token's extent follows from its kind).
class TreeBuilder : public nlohmann::json_sax<Json> {
 public:
  TreeBuilder(const std::string& text, std::string file, std::vector<Fault>& faults)
      : text_(text), file_(std::move(file)), faults_(faults) {
    // The parser skips a UTF-8 byte order mark; columns count from after it, as editors show them.
    if (text_.compare(0, 3, "\xEF\xBB\xBF") == 0) pos_ = 3;
  }
  JNode root;

  bool null() override { return value(JNode::Kind::kNull, 4); }
  bool boolean(bool v) override {
    JNode* n = add(JNode::Kind::kBool, v ? 4 : 5);
    if (n) n->boolean = v;
    return n != nullptr;
  }
  bool number_integer(number_integer_t v) override {
    JNode* n = number(JNode::Kind::kInteger, static_cast<double>(v));
    if (n) {
      n->negative = v < 0;
      n->integer = v < 0 ? static_cast<std::uint64_t>(-(v + 1)) + 1 : static_cast<std::uint64_t>(v);
    }
    return n != nullptr;
  }
  bool number_unsigned(number_unsigned_t v) override {
    JNode* n = number(JNode::Kind::kInteger, static_cast<double>(v));
    if (n) n->integer = v;
    return n != nullptr;
  }
  bool number_float(number_float_t v, const string_t&) override {
    return number(JNode::Kind::kFloat, v) != nullptr;
  }
  bool string(string_t& v) override {
    JNode* n = add(JNode::Kind::kString, stringLength());
    if (n) n->text = std::move(v);
    return n != nullptr;
  }
  bool binary(binary_t&) override { return false; }  // not produced by the JSON parser
  bool start_object(std::size_t) override { return open(JNode::Kind::kObject); }
  bool key(string_t& k) override {
    const auto [line, column] = token(stringLength());
    if (!keys_.back().insert(k).second) {
      const std::string& where = stack_.back()->path;
      return fail(
          line, column,
          "the key \"" + k + "\" is given twice in " + (where.empty() ? "the file" : where));
    }
    key_ = std::move(k);
    key_line_ = line;
    key_column_ = column;
    return true;
  }
  bool end_object() override { return close(); }
  bool start_array(std::size_t) override { return open(JNode::Kind::kArray); }
  bool end_array() override { return close(); }
  /// At the start of the token the parser stopped in (its own position is where it gave up).
  bool parse_error(std::size_t, const std::string&,
                   const nlohmann::detail::exception& ex) override {
    std::string what = ex.what();
    const auto syntax = what.find("syntax error");
    const auto bracket = what.find("] ");
    if (syntax != std::string::npos) {
      what = what.substr(syntax);
    } else if (bracket != std::string::npos) {
      what = what.substr(bracket + 2);
    }
    advance(skipSeparators());
    return fail(line_, column_, what);
  }

 private:
  bool value(JNode::Kind kind, std::size_t length) { return add(kind, length) != nullptr; }
  JNode* number(JNode::Kind kind, double v) {
    std::size_t length = 0;
    const std::size_t start = skipSeparators();
    while (start + length < text_.size() && std::strchr("+-0123456789.eE", text_[start + length]) &&
           text_[start + length] != '\0') {
      ++length;
    }
    JNode* n = add(kind, length);
    n->number = v;
    return n;
  }
  /// Length of the string token at the next position (quotes included).
  std::size_t stringLength() {
    const std::size_t start = skipSeparators();
    std::size_t i = start + 1;
    while (i < text_.size() && text_[i] != '"') i += text_[i] == '\\' ? 2 : 1;
    return i + 1 - start;
  }
  std::size_t skipSeparators() {
    std::size_t i = pos_;
    while (i < text_.size() && std::strchr(" \t\r\n,:", text_[i]) && text_[i] != '\0') ++i;
    return i;
  }
  /// Moves past the next token of `length` characters; returns its mark.
  std::pair<int, int> token(std::size_t length) {
    advance(skipSeparators());
    const std::pair<int, int> mark{line_, column_};
    advance(pos_ + length);
    return mark;
  }
  void advance(std::size_t to) {
    for (; pos_ < to && pos_ < text_.size(); ++pos_) {
      if (text_[pos_] == '\n') {
        ++line_;
        column_ = 1;
      } else {
        ++column_;
      }
    }
  }
  /// A new value at the next token: the root, an array item or the member named by the last key.
  JNode* add(JNode::Kind kind, std::size_t length) {
    const auto [line, column] = token(length);
    JNode* n = &root;
    std::string path;
    int key_line = line, key_column = column;
    if (!stack_.empty()) {
      JNode& parent = *stack_.back();
      if (parent.kind == JNode::Kind::kArray) {
        path = parent.path + "[" + std::to_string(parent.items.size()) + "]";
      } else {
        path = parent.path.empty() ? key_ : parent.path + "." + key_;
        parent.keys.push_back(std::move(key_));
        key_line = key_line_;
        key_column = key_column_;
      }
      parent.items.emplace_back();
      n = &parent.items.back();
    }
    n->kind = kind;
    n->line = line;
    n->column = column;
    n->key_line = key_line;
    n->key_column = key_column;
    n->path = std::move(path);
    return n;
  }
  bool open(JNode::Kind kind) {
    if (static_cast<int>(stack_.size()) >= kMaxJsonDepth) {
      advance(skipSeparators());
      return fail(line_, column_,
                  "nested deeper than " + std::to_string(kMaxJsonDepth) + " levels");
    }
    stack_.push_back(add(kind, 1));
    keys_.emplace_back();
    return true;
  }
  bool close() {
    token(1);
    stack_.pop_back();
    keys_.pop_back();
    return true;
  }
  bool fail(int line, int column, const std::string& message) {
    faults_.push_back(Fault{file_, line, column, "", message});
    return false;
  }

  const std::string& text_;
  std::string file_;
  std::vector<Fault>& faults_;
  std::size_t pos_ = 0;
  int line_ = 1;
  int column_ = 1;
  std::vector<JNode*> stack_;  ///< open arrays and objects (items only grow at the innermost)
  std::vector<std::set<std::string>> keys_;
  std::string key_;
  int key_line_ = 0, key_column_ = 0;
};

}  // namespace

JNode parseJsonTree(const std::string& text, const std::string& file, std::vector<Fault>& faults) {
  TreeBuilder builder(text, file, faults);
  const std::size_t before = faults.size();
  const bool ok = Json::sax_parse(text, &builder, Json::input_format_t::json, true);
  if (!ok || faults.size() != before) {
    if (faults.size() == before) faults.push_back(Fault{file, 0, 0, "", "not valid JSON"});
    return JNode{};
  }
  return std::move(builder.root);
}

JNode parseJsonTree(const std::string& text, const std::string& file) {
  std::vector<Fault> faults;
  JNode root = parseJsonTree(text, file, faults);
  if (!faults.empty()) throw InputError(std::move(faults));
  return root;
}

}  // namespace tensegrone::io::detail
