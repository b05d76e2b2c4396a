#include "tensegrone/io/detail/map_header.hpp"

#include <cerrno>
#include <cstdlib>

namespace tensegrone::io::detail {

bool LineCursor::next(std::string_view& line) {
  if (pos_ >= bytes_.size()) return false;
  std::size_t end = bytes_.find('\n', pos_);
  std::size_t stop = end == std::string::npos ? bytes_.size() : end;
  line = std::string_view(bytes_).substr(pos_, stop - pos_);
  if (!line.empty() && line.back() == '\r') line.remove_suffix(1);
  pos_ = end == std::string::npos ? bytes_.size() : end + 1;
  ++line_;
  return true;
}

void LineCursor::failAt(const std::string& name, int line, const std::string& message) {
  throw InputError({Fault{name, line, line > 0 ? 1 : 0, "", message}});
}

std::vector<std::string_view> splitTokens(std::string_view line, bool commas) {
  std::vector<std::string_view> out;
  std::size_t i = 0;
  auto sep = [&](char c) { return c == ' ' || c == '\t' || (commas && c == ','); };
  while (i < line.size()) {
    while (i < line.size() && sep(line[i])) ++i;
    std::size_t j = i;
    while (j < line.size() && !sep(line[j])) ++j;
    if (j > i) out.push_back(line.substr(i, j - i));
    i = j;
  }
  return out;
}

bool parseDouble(std::string_view token, double& out) {
  if (token.empty() || token.size() > 64) return false;
  std::string s(token);
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return end == s.c_str() + s.size() && errno != ERANGE;
}

bool parseCount(std::string_view token, std::size_t& out) {
  if (token.empty() || token.size() > 12) return false;  // below 10^12: no overflow
  out = 0;
  for (char c : token) {
    if (c < '0' || c > '9') return false;
    out = out * 10 + static_cast<std::size_t>(c - '0');
  }
  return true;
}

}  // namespace tensegrone::io::detail
