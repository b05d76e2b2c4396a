// Fuzz target: the primitive library reader (docs/primitives.md) must reject or accept any bytes
// without crashing, leaking or tripping a sanitizer; what it accepts builds a library (or is
// refused as bad input) whose written document reads back.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/primitives_json.hpp"
#include "tensegrone/tensegrity/primitives.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const tensegrone::Tensegrity body;
  const std::string text(reinterpret_cast<const char*>(data), size);
  try {
    const tensegrone::PrimitiveData d = tensegrone::io::parsePrimitives(text, "fuzz.json");
    const auto lib = tensegrone::PrimitiveLibrary::fromData(body, d, 1.0);
    (void)tensegrone::io::parsePrimitives(lib.toJson(), "fuzz-again.json");
  } catch (const tensegrone::InputError&) {
  }
  return 0;
}
