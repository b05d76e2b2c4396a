#pragma once
// Primitive library files (docs/primitives.md, tensegrone-primitives/1 and /2, the calibrated
// library `tensegrone calibrate` writes): the one reader. It checks
// the syntax and types of the document and returns its values with the SHA-256 of the bytes it
// parsed; tensegrity builds the library from them (PrimitiveLibrary::fromData), which checks the
// faces against the body.
#include <cstddef>
#include <string>

#include "tensegrone/core/primitive_data.hpp"

namespace tensegrone::io {

inline constexpr const char* kPrimitivesFormat = "tensegrone-primitives/1";
/// /1 plus each roll's spread and sample counts and the calibration's provenance.
inline constexpr const char* kPrimitivesFormat2 = "tensegrone-primitives/2";
inline constexpr std::size_t kMaxPrimitivesBytes = std::size_t{16} << 20;

/// Parses a library document; `file_label` names it in faults and in the result.
/// @throws InputError with every fault, each `FILE:LINE:COLUMN: PATH: message`.
PrimitiveData parsePrimitives(const std::string& text, const std::string& file_label);

/// Reads and parses a library file. @throws InputError when the path is no regular file, cannot be
/// read, holds more than kMaxPrimitivesBytes, or its document is faulty.
PrimitiveData readPrimitivesFile(const std::string& path);

}  // namespace tensegrone::io
