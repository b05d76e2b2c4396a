#pragma once
// A world's obstacles from a map (docs/maps.md): occupancy on a grid of the map's resolution over
// the world's bounds, with exact distances and segment tests against the blocked cells' boxes.
#include <cstdint>
#include <limits>
#include <vector>

#include <Eigen/Core>

#include "tensegrone/core/map_data.hpp"
#include "tensegrone/core/math.hpp"

namespace tensegrone::world {

/// What a map makes of its cells (the keys of `world.map`, docs/maps.md).
struct MapSettings {
  double resolution_m = 0.0;  ///< clouds: the cell side (0: 0.1 m); octrees: 0 or the file's own
  double occupied_threshold = 0.5;  ///< a known cell is occupied above this probability...
  double free_threshold = 0.5;      ///< ...and free at or below this one; between the two: unknown
  bool unknown_is_free = false;     ///< air policy: unknown cells are obstacles unless this is set
  std::vector<Vec3>
      sensor_origins;            ///< clouds: free space is ray cast from these (none: all unknown)
  double max_range_m = -1.0;     ///< clouds: rays longer than this clear free space only this far
  double sensor_step_deg = 1.0;  ///< clouds with origins: the angle between the sensor's rays
  bool no_return_free = false;   ///< a direction of the field of view without a return is free
  double min_elevation_deg = -90.0;  ///< the field of view (no_return_free)
  double max_elevation_deg = 90.0;
};

/// How far an obstacle's true surface may reach out of a map's blocked cells (docs/maps.md,
/// Clearance): a cell, where a ray grazing a cell cleared all of it though an obstacle fills the
/// rest, and three standard deviations of range noise where a return landed behind the surface it
/// hit. Clearances grow by this in a world from a map.
inline double mapClearanceGrowth(double resolution_m, double range_noise_m) {
  return resolution_m + 3.0 * range_noise_m;
}

enum class CellState : std::uint8_t { kUnknown = 0, kFree = 1, kOccupied = 2 };

class OccupancyMap {
 public:
  /// Builds the grid over `bounds` from a map file's data. A cloud's points go into an octree of
  /// `resolution_m` (ray cast from the sensor origins when given: point i from origin_of_point[i],
  /// or from the nearest origin when that list is empty); an octree's known leaves are copied.
  /// @throws InputError naming data.file when no point or known cell lies inside the bounds, when
  /// an octree's resolution differs from a resolution_m > 0 that is not the file's, or when the
  /// settings are out of range.
  static OccupancyMap fromData(const MapData& data, const Aabb& bounds, const MapSettings& settings,
                               const std::vector<int>& origin_of_point = {});

  double resolution() const { return res_; }
  const Aabb& bounds() const { return bounds_; }
  /// Cells per axis and the grid's lower corner (the resolution's multiple at or below the
  /// bounds').
  Eigen::Vector3i dims() const { return dims_; }
  const Vec3& origin() const { return origin_; }
  /// A cell's state; outside the grid, free.
  CellState state(int i, int j, int k) const;
  /// An obstacle cell: occupied, or unknown under the air policy. The grid's lowest layer holds the
  /// ground: one of its cells is an obstacle only when the cell above it is one (docs/maps.md).
  bool blocked(int i, int j, int k) const;
  std::size_t blockedCells() const { return blocked_count_; }
  /// The cell holding p (floor of its grid coordinates; may lie outside the grid).
  Eigen::Vector3i cellOf(const Vec3& p) const;
  Aabb cellBox(int i, int j, int k) const;
  /// A blocked cell's box as an obstacle: its cell, capped at its column's top height (capColumn).
  Aabb blockedBox(int i, int j, int k) const;
  /// Caps the cells of column (i, j) from `layer` down at height h: a rollable top found in the
  /// map ends at the height its points give, not at its cells' upper faces (docs/maps.md, The world
  /// from a map). Cells above `layer` keep their boxes.
  void capColumn(int i, int j, int layer, double h);

  /// Exact signed distance from p to the union of the blocked cells' boxes (negative inside; ground
  /// and bounds not included), +inf when nothing is blocked. Exact when below max_dist, else
  /// >= max_dist. Cells of layers below `floor` are left out (a body resting on a top ignores the
  /// cells under its support plane, as the analytic world ignores the support's obstacles).
  double signedDistance(const Vec3& p, double max_dist = std::numeric_limits<double>::infinity(),
                        int floor = 0) const;
  /// True when every point of segment ab lies outside every blocked box (of layers >= floor) and
  /// at least `clearance` (>= 0) from it; with clearance 0 a segment touching a box is not clear.
  /// Exact up to rounding.
  bool segmentClear(const Vec3& a, const Vec3& b, double clearance, int floor = 0) const;

  /// Every known cell (free and occupied) of the grid, one per cell, in grid order: what a .bt of
  /// this map holds.
  std::vector<MapCell> knownCells() const;
  /// The map's points inside the grid (clouds only), for surface heights.
  const std::vector<Vec3>& points() const { return points_; }

 private:
  OccupancyMap() = default;
  void fill(const std::vector<MapCell>& cells);
  void finish(bool unknown_is_free);
  void carveSeenVolume(const std::vector<Vec3>& pts, const std::vector<int>& seen_by,
                       const MapSettings& s);
  std::size_t index(int i, int j, int k) const;
  double nearest(const Vec3& p, bool blocked_target, double best, int floor) const;

  double res_ = 0.1;
  Aabb bounds_;
  Vec3 origin_ = Vec3::Zero();
  Eigen::Vector3i dims_ = Eigen::Vector3i::Zero();
  Eigen::Vector3i blocks_ = Eigen::Vector3i::Zero();  ///< blocks of kBlock^3 cells per axis
  std::vector<CellState> state_;
  std::vector<std::uint8_t> blocked_;
  std::vector<std::uint32_t> block_blocked_;  ///< blocked cells per block
  std::vector<std::uint32_t> block_open_;     ///< cells of the grid per block that are not blocked
  std::vector<Eigen::Vector3i> block_lo_, block_hi_;  ///< per block: its blocked cells' index box
  std::size_t blocked_count_ = 0;
  std::vector<Vec3> points_;
  std::vector<float> cap_;               ///< per column: a top's height (capColumn), or +inf
  std::vector<std::int16_t> cap_layer_;  ///< per column: the highest capped layer, or -1
};

}  // namespace tensegrone::world
