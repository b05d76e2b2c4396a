// Fuzz target: the plan reader that verify uses must reject or accept any bytes without crashing.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/plan_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tensegrone::Plan p = tensegrone::io::parsePlanJson(text, "fuzz.json");
    (void)tensegrone::io::parsePlanJson(tensegrone::io::writePlanJson(p), "fuzz-again.json");
  } catch (const tensegrone::InputError&) {
  }
  return 0;
}
