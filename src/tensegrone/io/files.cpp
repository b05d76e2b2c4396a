#include "tensegrone/io/files.hpp"

#include <cerrno>
#include <cstdio>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <system_error>

#include "tensegrone/core/error.hpp"

namespace tensegrone::io {

void writeFileAtomically(const std::string& path, const std::string& text) {
  const std::string tmp = path + ".tmp~";
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw InputError(path + ": cannot write: " + std::strerror(errno));
    out.write(text.data(), static_cast<std::streamsize>(text.size()));
    out.flush();
    if (!out) {
      std::remove(tmp.c_str());
      throw InputError(path + ": cannot write: " + std::strerror(errno));
    }
  }
  if (std::rename(tmp.c_str(), path.c_str()) != 0) {
    const std::string why = std::strerror(errno);
    std::remove(tmp.c_str());
    throw InputError(path + ": cannot write: " + why);
  }
}

std::string tryReadFile(const std::string& path, std::size_t max_bytes, std::string& out) {
  namespace fs = std::filesystem;
  std::error_code ec;
  const fs::file_status st = fs::status(path, ec);
  if (st.type() == fs::file_type::not_found) return "does not exist";
  if (ec) return "cannot be read (" + ec.message() + ")";
  if (st.type() == fs::file_type::directory) return "is a directory";
  if (st.type() != fs::file_type::regular) return "is not a regular file";
  const std::uintmax_t size = fs::file_size(path, ec);
  if (ec) return "cannot be read (" + ec.message() + ")";
  if (size > max_bytes) {
    return "is larger than " + std::to_string(max_bytes >> 20) + " MiB (" + std::to_string(size) +
           " bytes)";
  }
  std::ifstream in(path, std::ios::binary);
  if (!in) return std::string("cannot be read (") + std::strerror(errno) + ")";
  out.assign(static_cast<std::size_t>(size), '\0');
  in.read(out.data(), static_cast<std::streamsize>(size));
  if (in.gcount() != static_cast<std::streamsize>(size)) return "cannot be read (it changed size)";
  return "";
}

std::string readFile(const std::string& path, std::size_t max_bytes) {
  std::string text;
  const std::string problem = tryReadFile(path, max_bytes, text);
  if (!problem.empty()) throw InputError(path + ": " + problem);
  return text;
}

}  // namespace tensegrone::io
