#include "tensegrone/aerial/bresenham.hpp"

#include <cstdlib>

namespace tensegrone::aerial {

bool visitBresenham(const Voxel& a, const Voxel& b,
                    const std::function<bool(const Voxel&)>& visit) {
  // Alg. 6: order the axes by |b - a| (lines 3-7), step the dominant one every time and each other
  // one when its decision variable turns positive (lines 19-23), all in integers.
  const Voxel d = b - a;
  const Voxel mag = d.cwiseAbs();
  int m = 0;
  for (int axis = 1; axis < 3; ++axis)
    if (mag[axis] > mag[m]) m = axis;
  const int o1 = (m + 1) % 3;
  const int o2 = (m + 2) % 3;
  const Voxel step(d.x() > 0 ? 1 : -1, d.y() > 0 ? 1 : -1, d.z() > 0 ? 1 : -1);
  int flag1 = 2 * mag[o1] - mag[m];
  int flag2 = 2 * mag[o2] - mag[m];
  Voxel p = a;
  if (!visit(p)) return false;
  for (int k = 0; k < mag[m]; ++k) {
    p[m] += step[m];
    if (flag1 > 0) {
      p[o1] += step[o1];
      flag1 -= 2 * mag[m];
    }
    if (flag2 > 0) {
      p[o2] += step[o2];
      flag2 -= 2 * mag[m];
    }
    flag1 += 2 * mag[o1];
    flag2 += 2 * mag[o2];
    if (!visit(p)) return false;
  }
  return true;
}

std::vector<Voxel> bresenhamLine(const Voxel& a, const Voxel& b) {
  std::vector<Voxel> out;
  visitBresenham(a, b, [&](const Voxel& v) {
    out.push_back(v);
    return true;
  });
  return out;
}

bool lineFree(const VoxelGrid& grid, const FreeVoxel& free, const Voxel& a, const Voxel& b) {
  return visitBresenham(a, b, [&](const Voxel& v) { return grid.inside(v) && free(v); });
}

std::vector<int> longestVisiblePath(const VoxelGrid& grid, const FreeVoxel& free,
                                    const std::vector<Voxel>& path) {
  std::vector<int> kept;
  if (path.empty()) return kept;
  const int last = static_cast<int>(path.size()) - 1;
  int anchor = 0;
  kept.push_back(anchor);
  while (anchor < last) {
    // Reverse traversal from the end point (Sec. 4.1.2): the first visible voxel is the farthest
    // one.
    int next = anchor + 1;
    for (int j = last; j > anchor + 1; --j) {
      if (lineFree(grid, free, path[anchor], path[j])) {
        next = j;
        break;
      }
    }
    kept.push_back(next);
    anchor = next;
  }
  return kept;
}

}  // namespace tensegrone::aerial
