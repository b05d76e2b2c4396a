#pragma once
// 3-D Bresenham lines (paper Alg. 6) and the longest-visible-path reduction of an A* path
// (Sec. 4.1.2).
#include <functional>
#include <vector>

#include "tensegrone/aerial/voxel_grid.hpp"

namespace tensegrone::aerial {

/// Visits the voxels of the 3-D Bresenham line from a to b (Alg. 6: one step along the dominant
/// axis per voxel, the other two axes stepped by integer decision variables), a and b included, in
/// order, until `visit` returns false. Returns true when every voxel was visited.
bool visitBresenham(const Voxel& a, const Voxel& b, const std::function<bool(const Voxel&)>& visit);

/// The voxels of the line from a to b: max_axis |b - a| + 1 of them, consecutive ones
/// 26-neighbours.
std::vector<Voxel> bresenhamLine(const Voxel& a, const Voxel& b);

/// True when every voxel of the line from a to b is inside the grid and free.
bool lineFree(const VoxelGrid& grid, const FreeVoxel& free, const Voxel& a, const Voxel& b);

/// Longest visible path (Sec. 4.1.2): from each kept point, the farthest later path voxel whose
/// Bresenham line is free becomes the next kept point. Returns the kept indices into `path`, first
/// and last included.
/// @pre consecutive voxels of `path` are 26-neighbours (so the next voxel is always visible)
std::vector<int> longestVisiblePath(const VoxelGrid& grid, const FreeVoxel& free,
                                    const std::vector<Voxel>& path);

}  // namespace tensegrone::aerial
