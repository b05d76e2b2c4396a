#pragma once
// SHA-256 (FIPS 180-4), written by hand because no hashing library is in the dependency list.
#include <string>
#include <string_view>

namespace tensegrone::io {

/// Lower-case hex digest (64 characters) of `bytes`.
std::string sha256Hex(std::string_view bytes);

}  // namespace tensegrone::io
