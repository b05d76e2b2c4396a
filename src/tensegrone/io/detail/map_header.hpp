#pragma once
// Internal: the text headers of map files, read line by line with their positions, and faults that
// name the file.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

#include "tensegrone/core/error.hpp"

namespace tensegrone::io::detail {

/// Reads `bytes` line by line from the start, counting lines (1-based) for messages.
class LineCursor {
 public:
  LineCursor(const std::string& bytes, const std::string& name) : bytes_(bytes), name_(name) {}
  /// The next line without its "\n" or "\r\n"; false at the end of the bytes.
  bool next(std::string_view& line);
  int line() const { return line_; }
  std::size_t offset() const { return pos_; }  ///< where the bytes after the last line start
  [[noreturn]] void fail(const std::string& message) const { failAt(name_, line_, message); }
  [[noreturn]] static void failAt(const std::string& name, int line, const std::string& message);

 private:
  const std::string& bytes_;
  const std::string& name_;
  std::size_t pos_ = 0;
  int line_ = 0;
};

/// Whitespace-separated tokens (spaces, tabs; commas too when `commas`).
std::vector<std::string_view> splitTokens(std::string_view line, bool commas = false);

/// Strict numbers: the whole token or nothing.
bool parseDouble(std::string_view token, double& out);
bool parseCount(std::string_view token, std::size_t& out);

}  // namespace tensegrone::io::detail
