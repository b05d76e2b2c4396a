// Fuzz target: the strict scenario reader must reject or accept any bytes without crashing, leaking
// or tripping a sanitizer; what it accepts must write out and read back.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/scenario_yaml.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tensegrone::Scenario s = tensegrone::io::parseScenario(text, "fuzz.yaml");
    const std::string again = tensegrone::io::writeScenario(s);
    (void)tensegrone::io::parseScenario(again, "fuzz-again.yaml");
  } catch (const tensegrone::InputError&) {
  }
  return 0;
}
