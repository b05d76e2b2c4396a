// Fuzz target: the map readers (OctoMap .bt and .ot, PCD, PLY, XYZ) must reject or accept any bytes
// without crashing; OctoMap's own reader only ever sees trees whose header and layout were checked.
// The bytes are tried as every format, so a seed of one format exercises the others' rejections.
#include <cstddef>
#include <cstdint>
#include <string>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/map_read.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  using namespace tensegrone;
  const std::string bytes(reinterpret_cast<const char*>(data), size);
  for (MapFormat f : {MapFormat::kOctomapBinary, MapFormat::kOctomapFull, MapFormat::kPcd,
                      MapFormat::kPly, MapFormat::kXyz}) {
    try {
      MapData m = io::parseMap(bytes, f, "fuzz.map");
      if (m.isCloud())
        (void)io::parseMap(io::formatPointCloud(m.points, f, io::CloudEncoding::kBinary), f,
                           "again");
    } catch (const InputError&) {
    }
  }
  return 0;
}
