#include "tensegrone/io/detail/yaml_tree.hpp"

#include <yaml-cpp/eventhandler.h>
#include <yaml-cpp/exceptions.h>
#include <yaml-cpp/mark.h>
#include <yaml-cpp/parser.h>

#include <sstream>

namespace tensegrone::io {
namespace {

using Kind = YNode::Kind;

class TreeBuilder : public YAML::EventHandler {
 public:
  TreeBuilder(const std::string& file, std::vector<Fault>& faults, SourceMap& marks)
      : file_(file), faults_(faults), marks_(marks) {}

  YNode takeRoot() { return std::move(root_); }
  void fault(const YAML::Mark& m, const std::string& path, const std::string& message) {
    faults_.push_back(Fault{file_, m.line + 1, m.column + 1, path, message});
  }

  void OnDocumentStart(const YAML::Mark& m) override {
    if (++documents_ == 2) fault(m, "", "several documents in one file: only one is allowed");
  }
  void OnDocumentEnd() override {}
  int documents() const { return documents_; }
  void OnNull(const YAML::Mark& m, YAML::anchor_t anchor) override {
    if (skip()) return;
    add(leaf(m, Kind::kNull, anchor));
  }
  void OnAlias(const YAML::Mark& m, YAML::anchor_t) override {
    if (skip()) return;
    YNode n = leaf(m, Kind::kNull, 0);
    fault(m, n.path, "aliases are not allowed");
    add(std::move(n));
  }
  void OnScalar(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor,
                const std::string& value) override {
    if (skip()) return;
    YNode n = leaf(m, Kind::kScalar, anchor);
    checkTag(m, n.path, tag);
    n.quoted = tag == "!";
    n.value = value;
    add(std::move(n));
  }
  void OnSequenceStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor,
                       YAML::EmitterStyle::value) override {
    open(m, Kind::kSeq, tag, anchor);
  }
  void OnSequenceEnd() override { close(); }
  void OnMapStart(const YAML::Mark& m, const std::string& tag, YAML::anchor_t anchor,
                  YAML::EmitterStyle::value) override {
    open(m, Kind::kMap, tag, anchor);
  }
  void OnMapEnd() override { close(); }

 private:
  // Only the first document is kept; deep or huge inputs are cut off (with a fault), never
  // recursed.
  bool skip() {
    if (documents_ > 1 || skipped_depth_ > 0) return true;
    if (++nodes_ <= kMaxYamlNodes) return false;
    if (nodes_ == kMaxYamlNodes + 1) faults_.push_back(Fault{file_, 0, 0, "", "too many nodes"});
    return true;
  }
  std::string childPath() const {
    if (stack_.empty()) return "";
    const YNode& parent = stack_.back();
    if (parent.kind == Kind::kSeq) {
      return parent.path + "[" + std::to_string(parent.items.size()) + "]";
    }
    if (parent.keys.size() == parent.items.size()) return parent.path;  // the next node is a key
    const std::string& key = parent.keys.back().value;
    return parent.path.empty() ? key : parent.path + "." + key;
  }
  YNode leaf(const YAML::Mark& m, Kind kind, YAML::anchor_t anchor) {
    YNode n;
    n.kind = kind;
    n.line = m.line + 1;
    n.column = m.column + 1;
    n.path = childPath();
    if (anchor != 0) fault(m, n.path, "anchors are not allowed");
    return n;
  }
  void checkTag(const YAML::Mark& m, const std::string& path, const std::string& tag) {
    if (tag != "?" && tag != "!" && tag != "") fault(m, path, "tags are not allowed, got " + tag);
  }
  void open(const YAML::Mark& m, Kind kind, const std::string& tag, YAML::anchor_t anchor) {
    if (documents_ > 1 || skipped_depth_ > 0 || stack_.size() >= kMaxYamlDepth) {
      if (documents_ == 1 && skipped_depth_ == 0) {
        fault(m, childPath(), "nested deeper than " + std::to_string(kMaxYamlDepth) + " levels");
      }
      ++skipped_depth_;
      return;
    }
    if (skip()) return;
    YNode n = leaf(m, kind, anchor);
    if (tag != "?" && tag != "") fault(m, n.path, "tags are not allowed, got " + tag);
    stack_.push_back(std::move(n));
  }
  void close() {
    if (skipped_depth_ > 0) {
      --skipped_depth_;
      return;
    }
    if (documents_ > 1 || stack_.empty()) return;
    YNode n = std::move(stack_.back());
    stack_.pop_back();
    add(std::move(n));
  }
  void add(YNode n) {
    if (stack_.empty()) {
      root_ = std::move(n);
      return;
    }
    YNode& parent = stack_.back();
    if (parent.kind == Kind::kMap && parent.keys.size() == parent.items.size()) {
      parent.keys.push_back(std::move(n));
      return;
    }
    marks_.marks.emplace(n.path, std::make_pair(n.line, n.column));
    parent.items.push_back(std::move(n));
  }

  const std::string& file_;
  std::vector<Fault>& faults_;
  SourceMap& marks_;
  std::vector<YNode> stack_;
  YNode root_;
  int documents_ = 0;
  int skipped_depth_ = 0;
  std::size_t nodes_ = 0;
};

}  // namespace

YNode parseYamlTree(const std::string& text, const std::string& file, std::vector<Fault>& faults,
                    SourceMap& marks) {
  std::istringstream in(text);
  TreeBuilder builder(file, faults, marks);
  try {
    YAML::Parser parser(in);
    // Stop at the second document: it is a fault anyway, and yaml-cpp 0.7 can return true forever
    // on some malformed input (an empty document per call; fixed upstream after 0.8).
    while (builder.documents() < 2 && parser.HandleNextDocument(builder)) {
    }
  } catch (const YAML::Exception& e) {
    builder.fault(e.mark, "", "syntax error: " + e.msg);
    return YNode{};
  }
  return builder.takeRoot();
}

}  // namespace tensegrone::io
