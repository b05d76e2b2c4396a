#pragma once
// Reading and writing whole files safely (shared by every reader and writer in io and the CLI).
#include <cstddef>
#include <string>

namespace tensegrone::io {

/// Writes `text` to `path` atomically: a temporary file beside it, flushed, then renamed over it,
/// so an existing file is never left half written. @throws InputError when it cannot be written.
void writeFileAtomically(const std::string& path, const std::string& text);

/// Reads a whole file. @throws InputError when it cannot be read or exceeds `max_bytes`.
std::string readFile(const std::string& path, std::size_t max_bytes = std::size_t{64} << 20);

/// Reads a whole regular file into `out`. Returns "" on success, else what is wrong, phrased to
/// follow the path: "does not exist", "is a directory", "is not a regular file", "cannot be read
/// (REASON)" or "is larger than N MiB (M bytes)".
std::string tryReadFile(const std::string& path, std::size_t max_bytes, std::string& out);

}  // namespace tensegrone::io
