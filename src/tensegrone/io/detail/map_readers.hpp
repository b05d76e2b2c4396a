#pragma once
// Internal: one parser per map format, each appending to `out` or throwing InputError naming
// `name`.
#include <string>

#include "tensegrone/core/map_data.hpp"

namespace tensegrone::io::detail {

void parsePcd(const std::string& bytes, const std::string& name, MapData& out);
void parsePly(const std::string& bytes, const std::string& name, MapData& out);
void parseXyz(const std::string& bytes, const std::string& name, MapData& out);
/// .bt (binary) or .ot (full): the header and the whole tree are checked, then OctoMap reads it.
void parseOctomap(const std::string& bytes, bool binary, const std::string& name, MapData& out);
/// The checked header of an OctoMap file (what parseOctomap checks before OctoMap reads).
struct OctomapHeader {
  double resolution = 0.0;
  std::size_t size = 0;  ///< nodes, as the header says and as the data holds
  std::size_t data = 0;  ///< offset of the tree's bytes
};
OctomapHeader checkOctomap(const std::string& bytes, bool binary, const std::string& name);

}  // namespace tensegrone::io::detail
