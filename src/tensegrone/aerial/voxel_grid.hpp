#pragma once
// The leg's voxel grid as the front end sees it: world::VoxelGrid (the ESDF's geometry) plus a
// free-voxel test.
#include <functional>

#include "tensegrone/world/voxel_grid.hpp"

namespace tensegrone::aerial {

using Voxel = Eigen::Vector3i;
using world::VoxelGrid;

/// True when the body centre may be at this voxel's centre; called only for voxels inside the grid.
using FreeVoxel = std::function<bool(const Voxel&)>;

}  // namespace tensegrone::aerial
