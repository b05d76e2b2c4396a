#pragma once
// SHA-256 (FIPS 180-4) of scenario and primitive library bytes, as plans name them
// (docs/plan.md); computed by OpenSSL's libcrypto.
#include <string>
#include <string_view>

namespace tensegrone::io {

/// Lower-case hex digest (64 characters) of `bytes`.
std::string sha256Hex(std::string_view bytes);

}  // namespace tensegrone::io
