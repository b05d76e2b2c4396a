// Inputs the fuzzer found (tests/data/fuzz/): each must be read or refused, promptly, never crash.
#include <gtest/gtest.h>

#include <filesystem>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/io/scenario_yaml.hpp"

namespace tensegrone {
namespace {

TEST(FuzzRegressions, EveryFoundInputIsReadOrRefused) {
  int count = 0;
  for (const auto& e : std::filesystem::directory_iterator(std::string(TENSEGRONE_SOURCE_DIR) +
                                                           "/tests/data/fuzz")) {
    SCOPED_TRACE(e.path().string());
    const std::string text = io::readFile(e.path().string());
    bool refused = false;
    try {
      if (e.path().extension() == ".json") {
        io::parsePlanJson(text, e.path().filename().string());
      } else {
        io::parseScenario(text, e.path().filename().string());
      }
    } catch (const InputError& err) {
      refused = true;
      EXPECT_FALSE(err.faults().empty());
    }
    EXPECT_TRUE(refused) << "every regression input so far is malformed";
    ++count;
  }
  EXPECT_GE(count, 1);
}

}  // namespace
}  // namespace tensegrone
