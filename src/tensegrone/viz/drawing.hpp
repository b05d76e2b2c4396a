#pragma once
// What the viewer and the SVG draw, as plain data: the robot's drawing, the roadmap's nodes and
// edges, the rolling footprints of a plan and a horizontal ESDF slice (paper Fig. 9-13).
#include <array>
#include <string>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/plan.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone::world {
class World;
}

namespace tensegrone::viz {

/// The six-bar body as drawn: body-frame nodes (numbered as in docs/tensegrity.md), 6 rods,
/// 24 cables, the takeoff faces (ascending triples) and the duration of one roll.
struct RobotDrawing {
  std::vector<Vec3> nodes_body;
  std::vector<std::array<int, 2>> rods;
  std::vector<std::array<int, 2>> cables;
  std::vector<FaceNodes> takeoff_faces;
  double roll_s = 1.0;
};

/// From the scenario's robot, through the tensegrity module. @throws InputError for a bad spec.
RobotDrawing robotDrawing(const TensegritySpec& spec);

/// One roadmap node as the roadmap JSON states it (docs/roadmap.md).
struct RoadmapNodeDrawing {
  Vec3 position = Vec3::Zero();
  SurfaceId label = kAir;
  bool bridge = false;
};

struct RoadmapDrawing {
  std::vector<RoadmapNodeDrawing> nodes;
  std::vector<std::array<int, 2>> edges;
  std::vector<std::vector<Vec3>> guide_paths;  ///< each path's legs joined into one polyline
  /// The same paths as the roadmap found them (each leg's `roadmap_polyline`, else its
  /// `polyline`), empty for a path whose shortening changed nothing.
  std::vector<std::vector<Vec3>> roadmap_guide_paths;
  int guards() const;
  int bridges() const;
};

/// Reads the nodes, edges and guide paths of a roadmap JSON text (empty text: an empty roadmap).
/// @throws InputError naming `file_label` for malformed JSON or missing fields.
RoadmapDrawing parseRoadmapDrawing(const std::string& text, const std::string& file_label);

/// A rolling footprint: the contact triangle of one roll step in the world (Fig. 11-13).
struct Footprint {
  std::array<Vec3, 3> corners;
  bool takeoff = false;
};

/// Every roll step's contact triangle, in plan order. Node positions come from the plan's
/// robot.nodes_body when it lists 12 nodes, else from `robot`; takeoff faces likewise.
std::vector<Footprint> footprints(const Plan& plan, const RobotDrawing& robot);

/// Counts of what a plan holds, the numbers the viewer reports back.
struct PlanCounts {
  int roll_segments = 0;
  int roll_steps = 0;
  int fly_segments = 0;
  int flight_samples = 0;
  int control_points = 0;
};
PlanCounts countPlan(const Plan& plan);

/// Signed distance (m, negative inside obstacles) on a horizontal slice at height z (Fig. 10): cell
/// (i, j) has its centre at origin + (i + 0.5, j + 0.5) * resolution, i fastest.
struct EsdfSlice {
  double z = 0.0;
  Vec2 origin = Vec2::Zero();
  double resolution = 1.0;
  int nx = 0;
  int ny = 0;
  std::vector<float> distance;
};

/// Computes the slice with world::Esdf over the whole bounds at a coarse resolution: `cells` voxels
/// along the longer horizontal side. @pre cells >= 2
EsdfSlice esdfSlice(const world::World& world, double z, int cells);

/// The slice height used when none is chosen: the median height of the plan's flight samples, else
/// 1 m above the ground; clamped into the bounds.
double defaultSliceHeight(const Plan* plan, const Aabb& bounds);

/// Colour of a surface label, shared by the HTML and the SVG: air red, ground blue, tops from a
/// palette by component (the paper's Fig. 9 colours).
std::string labelColour(SurfaceId label);

}  // namespace tensegrone::viz
