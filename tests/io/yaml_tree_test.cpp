// The strict YAML tree (io/yaml_tree.hpp): kinds, quoting, 1-based marks, paths, and the faults
// for what the scenario format refuses (docs/scenario.md).
#include "tensegrone/io/detail/yaml_tree.hpp"

#include <gtest/gtest.h>

namespace tensegrone::io {
namespace {

struct Parsed {
  YNode root;
  std::vector<Fault> faults;
  SourceMap marks;
};

Parsed parse(const std::string& text) {
  Parsed p;
  p.root = parseYamlTree(text, "t.yaml", p.faults, p.marks);
  return p;
}

std::string faultText(const Parsed& p) {
  std::string s;
  for (const Fault& f : p.faults) s += f.str() + "\n";
  return s;
}

TEST(YamlTree, KindsMarksAndPaths) {
  const Parsed p = parse("a: 1\nb:\n  - x\n  - {c: 'q', d: [2, 3]}\ne:\n");
  EXPECT_EQ(faultText(p), "");
  ASSERT_EQ(p.root.kind, YNode::Kind::kMap);
  ASSERT_EQ(p.root.keys.size(), 3u);
  EXPECT_EQ(p.root.keys[0].value, "a");
  EXPECT_EQ(p.root.items[0].kind, YNode::Kind::kScalar);
  EXPECT_EQ(p.root.items[0].value, "1");
  EXPECT_EQ(p.root.items[0].path, "a");
  EXPECT_EQ(p.root.items[0].line, 1);
  EXPECT_EQ(p.root.items[0].column, 4);
  const YNode& b = p.root.items[1];
  ASSERT_EQ(b.kind, YNode::Kind::kSeq);
  ASSERT_EQ(b.items.size(), 2u);
  EXPECT_EQ(b.items[0].path, "b[0]");
  EXPECT_EQ(b.items[0].line, 3);
  EXPECT_EQ(b.items[0].column, 5);
  const YNode& m = b.items[1];
  ASSERT_EQ(m.kind, YNode::Kind::kMap);
  EXPECT_EQ(m.items[0].path, "b[1].c");
  EXPECT_TRUE(m.items[0].quoted);
  EXPECT_EQ(m.items[0].value, "q");
  EXPECT_FALSE(p.root.items[0].quoted);
  EXPECT_EQ(m.items[1].items[1].path, "b[1].d[1]");
  EXPECT_EQ(m.items[1].items[1].value, "3");
  EXPECT_EQ(m.items[1].items[1].column, 21);
  EXPECT_EQ(p.root.items[2].kind, YNode::Kind::kNull);  // "e:" with no value
  // Every node's mark is recorded by path.
  EXPECT_EQ(p.marks.find("b[1].d[1]"), std::make_pair(4, 21));
  EXPECT_EQ(p.marks.find("a"), std::make_pair(1, 4));
}

TEST(YamlTree, EmptyTextHoldsNoDocument) {
  const Parsed p = parse("");
  EXPECT_EQ(p.root.kind, YNode::Kind::kNull);
  EXPECT_TRUE(p.faults.empty());
}

TEST(YamlTree, RefusesAnchorsAliasesTagsAndSecondDocuments) {
  EXPECT_EQ(faultText(parse("a: &x 1\nb: *x\n")),
            "t.yaml:1:4: a: anchors are not allowed\nt.yaml:2:4: b: aliases are not allowed\n");
  EXPECT_EQ(faultText(parse("a: !!str 1\n")),
            "t.yaml:1:4: a: tags are not allowed, got tag:yaml.org,2002:str\n");
  EXPECT_EQ(faultText(parse("a: 1\n---\nb: 2\n")),
            "t.yaml:2:1: several documents in one file: only one is allowed\n");
  // A quoted scalar is a string even when it reads as a number; a non-specific "!" tag too.
  const Parsed q = parse("a: \"2\"\nb: ! 3\n");
  EXPECT_TRUE(q.root.items[0].quoted);
  EXPECT_TRUE(q.root.items[1].quoted);
}

TEST(YamlTree, SyntaxErrorsAndDepthAreFaultsWithMarks) {
  const Parsed s = parse("a: [1, 2\nb: 3\n");
  ASSERT_EQ(s.faults.size(), 1u);
  EXPECT_EQ(s.faults[0].file, "t.yaml");
  EXPECT_GT(s.faults[0].line, 0);
  EXPECT_EQ(s.faults[0].message.rfind("syntax error: ", 0), 0u) << s.faults[0].message;
  std::string deep;
  for (int i = 0; i < kMaxYamlDepth + 5; ++i) deep += "[";
  for (int i = 0; i < kMaxYamlDepth + 5; ++i) deep += "]";
  const Parsed d = parse(deep);
  ASSERT_FALSE(d.faults.empty());
  EXPECT_NE(d.faults[0].message.find("nested deeper than 32 levels"), std::string::npos);
  EXPECT_EQ(d.faults[0].line, 1);
  EXPECT_EQ(d.faults[0].column, kMaxYamlDepth + 1);
}

}  // namespace
}  // namespace tensegrone::io
