// Fuzz target: the gait table and trace readers (tensegrone simulate, calibrate and the viewer read
// them) must reject or accept any bytes without crashing; what they accept writes back readably.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/gait_json.hpp"
#include "tensegrone/io/trace_json.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tensegrone;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const GaitTable g = io::parseGaitJson(text, "fuzz.json");
    (void)io::parseGaitJson(io::writeGaitJson(g), "fuzz-again.json");
  } catch (const InputError&) {
  }
  try {
    const Trace t = io::parseTraceJson(text, "fuzz.json");
    (void)io::parseTraceJson(io::writeTraceJson(t), "fuzz-again.json");
  } catch (const InputError&) {
  }
  return 0;
}
