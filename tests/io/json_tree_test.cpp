// The JSON tree with marks (io/json_tree.hpp): every value's 1-based line and column, across
// escapes, nesting and a BOM; duplicate keys and depth are faults at their mark.
#include "tensegrone/io/detail/json_tree.hpp"

#include <gtest/gtest.h>

namespace tensegrone::io::detail {
namespace {

TEST(JsonTree, ValuesCarryTheirMarks) {
  std::vector<Fault> faults;
  const JNode root = parseJsonTree(
      "{\"a\\\"b\": \"x\\\"}y\", \"n\": [1, -2.5e1, true, null],\n  \"o\": {\"k\": false}}",
      "t.json", faults);
  ASSERT_TRUE(faults.empty());
  ASSERT_EQ(root.kind, JNode::Kind::kObject);
  EXPECT_EQ(root.line, 1);
  EXPECT_EQ(root.column, 1);
  ASSERT_EQ(root.members.size(), 3u);
  EXPECT_EQ(root.members[0].first, "a\"b");
  const JNode& s = root.members[0].second;
  EXPECT_EQ(s.text, "x\"}y");
  EXPECT_EQ(s.column, 10);
  const JNode* n = root.find("n");
  ASSERT_NE(n, nullptr);
  ASSERT_EQ(n->items.size(), 4u);
  EXPECT_EQ(n->column, 24);
  EXPECT_TRUE(n->items[0].integral);
  EXPECT_EQ(n->items[1].number, -25.0);
  EXPECT_FALSE(n->items[1].integral);
  EXPECT_EQ(n->items[1].column, 28);
  EXPECT_EQ(n->items[2].kind, JNode::Kind::kBool);
  EXPECT_EQ(n->items[3].kind, JNode::Kind::kNull);
  EXPECT_EQ(n->items[3].column, 42);
  const JNode* k = root.find("o")->find("k");
  ASSERT_NE(k, nullptr);
  EXPECT_EQ(k->line, 2);
  EXPECT_EQ(k->column, 14);
  EXPECT_EQ(root.find("missing"), nullptr);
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
  EXPECT_EQ(faults[0].str(), "t.json:2:2: duplicate key \"b\"");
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
}

}  // namespace
}  // namespace tensegrone::io::detail
