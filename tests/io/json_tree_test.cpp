// The one JSON tree of io's readers (io/detail/json_tree.hpp): every value's 1-based line and
// column and its key's, its path, exact integers, across escapes, nesting and a BOM; duplicate
// keys and depth are faults at their mark.
#include "tensegrone/io/detail/json_tree.hpp"

#include <gtest/gtest.h>

#include <functional>

namespace tensegrone::io::detail {
namespace {

std::string faultsOf(const std::function<void()>& f) {
  try {
    f();
  } catch (const InputError& e) {
    return e.what();
  }
  return "";
}

TEST(JsonTree, RefusesDuplicateKeysAndNamesSyntaxErrors) {
  EXPECT_EQ(faultsOf([] { parseJsonTree("{\"a\": 1,\n  \"b\": {\"c\": 2, \"c\": 3}}", "d.json"); }),
            "d.json:2:17: the key \"c\" is given twice in b");
  const std::string what =
      faultsOf([] { parseJsonTree("{\"a\": 1,\n  \"b\": [1, 2,]}", "s.json"); });
  EXPECT_EQ(what.rfind("s.json:2:14: syntax error", 0), 0u) << what;
  std::string deep(100, '[');
  EXPECT_NE(faultsOf([&] { parseJsonTree(deep, "deep.json"); }).find("nested deeper than 32"),
            std::string::npos);
  EXPECT_NE(faultsOf([] { parseJsonTree("[1e999]", "big.json"); }).find("big.json"),
            std::string::npos);
}

TEST(JsonTree, MarksPointAtKeysAndItems) {
  const JNode n =
      parseJsonTree("{\n  \"a\": [10,\n   -2.5e3, \"x\\\"y\"],\n \"b\": null}", "m.json");
  ASSERT_EQ(n.keys, (std::vector<std::string>{"a", "b"}));
  const JNode& a = n.items[0];
  EXPECT_EQ(a.key_line, 2);  // a member's faults stand at its key
  EXPECT_EQ(a.key_column, 3);
  EXPECT_EQ(a.column, 8);
  EXPECT_EQ(a.items[0].column, 9);
  EXPECT_EQ(a.items[1].line, 3);
  EXPECT_EQ(a.items[1].column, 4);
  EXPECT_EQ(a.items[1].number, -2500.0);
  EXPECT_EQ(a.items[2].path, "a[2]");
  EXPECT_EQ(a.items[2].text, "x\"y");
  EXPECT_EQ(a.items[2].column, 12);
  EXPECT_EQ(n.items[1].key_line, 4);
  EXPECT_EQ(n.items[1].key_column, 2);
}

TEST(JsonTree, ValuesCarryTheirMarks) {
  std::vector<Fault> faults;
  const JNode root = parseJsonTree(
      "{\"a\\\"b\": \"x\\\"}y\", \"n\": [1, -2.5e1, true, null],\n  \"o\": {\"k\": false}}",
      "t.json", faults);
  ASSERT_TRUE(faults.empty());
  ASSERT_EQ(root.kind, JNode::Kind::kObject);
  EXPECT_EQ(root.line, 1);
  EXPECT_EQ(root.column, 1);
  ASSERT_EQ(root.keys.size(), 3u);
  EXPECT_EQ(root.keys[0], "a\"b");
  const JNode& s = root.items[0];
  EXPECT_EQ(s.text, "x\"}y");
  EXPECT_EQ(s.column, 10);
  EXPECT_EQ(s.key_column, 2);
  const JNode* n = root.find("n");
  ASSERT_NE(n, nullptr);
  ASSERT_EQ(n->items.size(), 4u);
  EXPECT_EQ(n->column, 24);
  EXPECT_EQ(n->key_column, 19);
  EXPECT_EQ(n->items[0].kind, JNode::Kind::kInteger);
  EXPECT_EQ(n->items[1].number, -25.0);
  EXPECT_EQ(n->items[1].kind, JNode::Kind::kFloat);
  EXPECT_EQ(n->items[1].column, 28);
  EXPECT_EQ(n->items[1].key_column, 28);  // an item's key mark is its own
  EXPECT_EQ(n->items[1].path, "n[1]");
  EXPECT_EQ(n->items[2].kind, JNode::Kind::kBool);
  EXPECT_EQ(n->items[3].kind, JNode::Kind::kNull);
  EXPECT_EQ(n->items[3].column, 42);
  const JNode* k = root.find("o")->find("k");
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(k->line, 2);
  EXPECT_EQ(k->column, 14);
  EXPECT_EQ(k->path, "o.k");
  EXPECT_EQ(root.find("missing"), nullptr);
}

TEST(JsonTree, IntegersAreExact) {
  std::vector<Fault> faults;
  const JNode root = parseJsonTree("[18446744073709551615, -9223372036854775808, 9007199254740993]",
                                   "t.json", faults);
  ASSERT_TRUE(faults.empty());
  EXPECT_EQ(root.items[0].integer, 18446744073709551615u);
  EXPECT_FALSE(root.items[0].negative);
  EXPECT_EQ(root.items[1].integer, 9223372036854775808u);
  EXPECT_TRUE(root.items[1].negative);
  EXPECT_EQ(root.items[2].integer, 9007199254740993u);  // not a double's 2^53
}

TEST(JsonTree, AByteOrderMarkIsSkipped) {
  std::vector<Fault> faults;
  const JNode root = parseJsonTree("\xEF\xBB\xBF[7]", "t.json", faults);
  ASSERT_TRUE(faults.empty());
  EXPECT_EQ(root.items.at(0).column, 2);  // counted after the mark, as an editor shows it
}

TEST(JsonTree, DuplicateKeysAtAnyDepthAndDeepNestingAreFaults) {
  std::vector<Fault> faults;
  const JNode root = parseJsonTree("{\"a\": {\"b\": 1,\n \"b\": 2}}", "t.json", faults);
  EXPECT_EQ(root.kind, JNode::Kind::kNull);
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].str(), "t.json:2:2: the key \"b\" is given twice in a");
  faults.clear();
  // Same key in sibling objects is fine.
  parseJsonTree("[{\"b\": 1}, {\"b\": 2}]", "t.json", faults);
  EXPECT_TRUE(faults.empty());
  parseJsonTree(std::string(kMaxJsonDepth, '[') + std::string(kMaxJsonDepth, ']'), "t.json",
                faults);
  EXPECT_TRUE(faults.empty());
  parseJsonTree(std::string(kMaxJsonDepth + 1, '[') + std::string(kMaxJsonDepth + 1, ']'), "t.json",
                faults);
  ASSERT_EQ(faults.size(), 1u);
  EXPECT_EQ(faults[0].column, kMaxJsonDepth + 1);
  // The throwing form gives the same fault.
  try {
    parseJsonTree("{\"a\": 1, \"a\": 2}", "d.json");
    ADD_FAILURE() << "no throw";
  } catch (const InputError& e) {
    EXPECT_STREQ(e.what(), "d.json:1:10: the key \"a\" is given twice in the file");
  }
}

}  // namespace
}  // namespace tensegrone::io::detail
