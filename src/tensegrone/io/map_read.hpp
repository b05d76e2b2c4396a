#pragma once
// Map files (docs/maps.md): OctoMap .bt and .ot, point clouds as PCD (ASCII and binary, as PCL
// writes them), PLY (ASCII and binary little-endian) and XYZ text; and their writers.
#include <cstddef>
#include <functional>
#include <string>
#include <vector>

#include "tensegrone/core/map_data.hpp"
#include "tensegrone/core/math.hpp"

namespace tensegrone::io {

/// The largest map file read (a 200 m x 200 m scan fits well below).
inline constexpr std::size_t kMaxMapBytes = std::size_t{4} << 30;

/// The format a file name's extension names: .bt .ot .pcd .ply .xyz (.txt is XYZ).
/// @throws InputError naming the file for any other extension.
MapFormat mapFormatOf(const std::string& path);

/// Reads a map file whole. Every header is checked against its data before anything trusts it (an
/// OctoMap's tree is walked once before OctoMap's reader sees it).
/// @throws InputError naming the file (and the line, where a header line is at fault) when it
/// cannot be read, is empty, holds no finite point or known cell, or its header does not match its
/// data.
MapData readMapFile(const std::string& path);

/// The same from bytes already in memory; `name` stands for the file in messages.
MapData parseMap(const std::string& bytes, MapFormat format, const std::string& name);

/// True when this build reads and writes OctoMap files (liboctomap found at configure time).
bool haveOctomap();

enum class CloudEncoding { kAscii, kBinary };

/// A point cloud in `format` (kPcd, kPly or kXyz; XYZ is always text) as its writers lay it out:
/// PCD as PCL writes it (FIELDS x y z, float), PLY with `element vertex` of float x y z.
std::string formatPointCloud(const std::vector<Vec3>& points, MapFormat format,
                             CloudEncoding encoding);

/// Writes a point cloud atomically, its format from the extension. @throws InputError.
void writePointCloud(const std::string& path, const std::vector<Vec3>& points,
                     CloudEncoding encoding = CloudEncoding::kBinary);

/// Writes an OctoMap .bt (binary, maximum likelihood) or .ot file atomically from known cells of
/// side `resolution` or a power of two times it. @throws InputError (also when built without
/// OctoMap).
void writeOctomap(const std::string& path, const std::vector<MapCell>& cells, double resolution);

/// What a cube of an octree holds: nothing known, all free, all occupied, or a mix (look closer).
enum class OctantState { kUnknown, kFree, kOccupied, kMixed };

/// Writes an OctoMap .bt or .ot file top down, without a list of its cells: `classify(lo, hi)` is
/// asked about OctoMap's own cubes that meet `region`, from the largest down to cells of
/// `resolution` (where kMixed counts as occupied); a uniform cube is one leaf, and a cube whose
/// eight children come out alike is pruned as soon as they are written. Memory and time follow the
/// pruned tree (for a 200 x 200 x 20 m city at 0.2 m, millions of leaves, not 10^8 cells).
/// @throws InputError (also when built without OctoMap).
void writeOctomap(const std::string& path, double resolution, const Aabb& region,
                  const std::function<OctantState(const Vec3& lo, const Vec3& hi)>& classify);

}  // namespace tensegrone::io
