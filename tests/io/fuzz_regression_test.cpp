// Inputs the fuzzer found (tests/data/fuzz/): each must be read or refused, promptly, never crash.
// NAME.yaml is a scenario, primitives_NAME.json a primitive library, any other .json a plan.
// primitives_directory.yaml names a directory as its library (it once threw
// std::ios_base::failure out of the reader): refused as bad input, run from the source folder.
#include <gtest/gtest.h>

#include <filesystem>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/io/primitives_json.hpp"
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
      const std::string name = e.path().filename().string();
      if (name.rfind("primitives_", 0) == 0 && e.path().extension() == ".json") {
        io::parsePrimitives(text, name);
      } else if (e.path().extension() == ".json") {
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
