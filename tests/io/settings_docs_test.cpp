// docs/scenario.md lists every planner setting with its default: the list is checked against the
// settings' own visit() (core/settings.hpp), so a new field or a changed default cannot go
// undocumented.
#include <gtest/gtest.h>

#include <cstdio>
#include <fstream>
#include <sstream>
#include <string>
#include <type_traits>
#include <vector>

#include "tensegrone/core/settings.hpp"
#include "tensegrone/io/enum_text.hpp"

namespace tensegrone {
namespace {

std::string settingsSection() {
  std::ifstream in(std::string(TENSEGRONE_SOURCE_DIR) + "/docs/scenario.md");
  std::stringstream ss;
  ss << in.rdbuf();
  const std::string doc = ss.str();
  const auto a = doc.find("### Planner settings and defaults");
  const auto b = doc.find("\n## ", a);
  if (a == std::string::npos) return "";
  std::string section = doc.substr(a, b == std::string::npos ? std::string::npos : b - a);
  for (char& c : section)
    if (c == '\n') c = ' ';
  // Collapse the line breaks' indentation so "key value" matches across a wrapped line.
  std::string out;
  for (char c : section)
    if (!(c == ' ' && !out.empty() && out.back() == ' ')) out += c;
  return out;
}

/// "key default" as the docs write it: numbers in %g form, strings in backticks.
struct Expected {
  std::vector<std::string> items;
  void operator()(const char* key, double v) { add(key, format(v)); }
  void operator()(const char* key, int v) { add(key, std::to_string(v)); }
  void operator()(const char* key, bool v) { add(key, v ? "1" : "0"); }  // as scenarios write it
  template <class E, std::enable_if_t<std::is_enum_v<E>, int> = 0>
  void operator()(const char* key, E v) {
    add(key, std::string("`") + io::toText(v) + "`");
  }
  static std::string format(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%g", v);
    return buf;
  }
  void add(const char* key, const std::string& value) {
    items.push_back(std::string(key) + " " + value);
  }
};

template <class Settings>
void expectDocumented(const std::string& doc, const char* group) {
  Settings s;
  Expected e;
  s.visit(e);
  ASSERT_FALSE(e.items.empty());
  for (const std::string& item : e.items) {
    EXPECT_NE(doc.find(" " + item), std::string::npos)
        << "docs/scenario.md, Planner settings and defaults, " << group << ": '" << item
        << "' is missing (a new setting or a changed default)";
  }
}

TEST(SettingsDocs, ScenarioDocListsEverySettingWithItsDefault) {
  const std::string doc = settingsSection();
  ASSERT_FALSE(doc.empty()) << "docs/scenario.md has no '### Planner settings and defaults'";
  expectDocumented<RoadmapSettings>(doc, "roadmap");
  expectDocumented<RollingSettings>(doc, "rolling");
  expectDocumented<AerialSettings>(doc, "aerial");
  const PlannerSettings p;
  for (const std::string& item :
       {"seed " + std::to_string(p.seed), "time_limit_s " + Expected::format(p.time_limit_s),
        "improve_attempts " + std::to_string(p.improve_attempts)}) {
    EXPECT_NE(doc.find(" " + item), std::string::npos) << "'" << item << "' is missing";
  }
}

}  // namespace
}  // namespace tensegrone
