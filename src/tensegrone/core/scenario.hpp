#pragma once
// The scenario as plain data (docs/scenario.md): world, robot, start, goal, planner
// settings. io reads and writes it; every later stage only reads it.
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tensegrone/core/map_data.hpp"
#include "tensegrone/core/math.hpp"
#include "tensegrone/core/primitive_data.hpp"
#include "tensegrone/core/settings.hpp"

namespace tensegrone {

/// A surface: the ground, a component of rollable tops (named by its smallest obstacle index), or
/// air.
using SurfaceId = int;
inline constexpr SurfaceId kGround = -1;
inline constexpr SurfaceId kAir = -2;
/// `on: map` as read: the map's rollable top under the position (docs/scenario.md), replaced by
/// that top's surface once the world is built (verify::resolveMapTops).
inline constexpr SurfaceId kMapTopUnder = -3;
/// A top found in a map (docs/maps.md) is surface kMapSurfaceBase + its label: above every obstacle
/// index, so that analytic obstacles listed beside a map keep theirs.
inline constexpr SurfaceId kMapSurfaceBase = 1 << 20;

enum class ShapeType { kBox, kCylinder, kPrism, kSphere };
const char* toString(ShapeType t);

/// One obstacle as the file states it; fields not used by its type keep their defaults.
struct Obstacle {
  ShapeType type = ShapeType::kBox;
  Vec3 center = Vec3::Zero();  ///< box, sphere: 3-D centre; cylinder: (x, y) used, z unused
  Vec3 size = Vec3::Zero();    ///< box: full extents along its own axes
  double yaw_deg = 0.0;        ///< box only
  double radius = 0.0;         ///< cylinder, sphere
  double z_min = 0.0;          ///< cylinder, prism
  double z_max = 0.0;          ///< cylinder, prism
  std::vector<Vec2> polygon;   ///< prism: simple polygon, either orientation
  bool top_rollable = false;   ///< box, cylinder, prism
};

/// `world.map` (docs/scenario.md, docs/maps.md): an OctoMap or a point cloud whose occupied cells
/// are obstacles beside the listed ones.
struct MapSpec {
  std::string file;                  ///< as written, relative to the scenario
  double resolution_m = 0.0;         ///< 0: 0.1 m for clouds, the file's own for octrees
  double occupied_threshold = 0.5;   ///< a known cell is occupied above this probability...
  double free_threshold = 0.5;       ///< ...and free at or below this one
  bool unknown_free = false;         ///< unknown air: an obstacle unless set (`unknown: free`)
  std::vector<Vec3> sensor_origins;  ///< clouds: free space is ray cast from these
  double max_range_m = 0.0;          ///< clouds: free space cleared this far along a ray (0: all)
  double sensor_step_deg = 1.0;      ///< clouds with origins: the angle between the sensor's rays
  double range_noise_m = 0.02;       ///< the sensor's range error (1 sigma): clearances grow by it
  bool no_return_free = false;  ///< `no_return: free`: a direction without a return saw no obstacle
  double min_elevation_deg = -90.0;  ///< the sensor's field of view, for no_return (elevation_deg)
  double max_elevation_deg = 90.0;
  double step_m = 0.06;                 ///< surfaces: the height step between neighbouring cells
  double max_slope_deg = 5.0;           ///< surfaces: the steepest rollable top
  double min_radius_m = 0.3;            ///< surfaces: the widest disk a rollable top must hold
  std::string sha256;                   ///< of the file's bytes when read (docs/plan.md)
  std::shared_ptr<const MapData> data;  ///< the file as read, shared by copies of the scenario
};

struct WorldSpec {
  Aabb bounds;
  bool ground_rollable = true;
  std::vector<Obstacle> obstacles;
  std::optional<MapSpec> map;
};

struct TensegritySpec {
  double rod_length = 0.8;
  double open_face_apex_deg = 45.0;
  std::vector<FaceNodes> takeoff_faces{{0, 9, 10}, {7, 9, 11}};
  std::optional<Vec3> thrust_axis;  ///< with max_takeoff_tilt_deg, instead of takeoff_faces
  double max_takeoff_tilt_deg = 0.0;
  std::string primitives = "geometric";  ///< or a calibration file path, relative to the scenario
  std::string primitives_sha256;         ///< of that file's bytes when read (plan.md names it)
  std::optional<PrimitiveData> primitives_data;  ///< that file as read (docs/primitives.md)
  double roll_s = 1.0;
  double clearance = 0.05;
};

struct AerialLimits {
  double max_vel = 2.0;
  double max_acc = 2.0;
  double clearance = 0.2;
  double max_flight_s = 180.0;
};

/// Relative energy units (docs/energy.md gives the derivation of the defaults).
struct EnergyModel {
  double roll_per_m = 1.0;
  double fly_per_m = 3.0;
  double climb_per_m = 2.0;
  double takeoff = 10.0;
  double landing = 5.0;
  /// Endurance: all rolls of a plan together last at most this (s); 0 = no limit (the key absent).
  /// Flights are bounded by AerialLimits::max_flight_s (docs/energy.md, Endurance).
  double max_roll_s = 0.0;
};

/// robot.physics as the file gives it (docs/scenario.md): key -> value (three for
/// drone_inertia_kgm2); a key not given takes physicsDefaults(rod_length) (io::applyPhysics).
using PhysicsKeys = std::map<std::string, std::vector<double>>;

/// What the robot senses while it executes a plan (docs/execute.md, Unknown obstacles).
struct SensingSpec {
  /// An obstacle within this range of a node is seen; 0 = the default, the flight's stopping
  /// distance plus the aerial clearance plus the bounding radius (execute::defaultSensingRange).
  double range_m = 0.0;
};

struct RobotSpec {
  TensegritySpec tensegrity;
  AerialLimits aerial;
  EnergyModel energy;
  SensingSpec sensing;  ///< for execution only: planning never reads it
  PhysicsKeys physics;  ///< for simulation only: planning never reads it
  bool can_roll = true;
  bool can_fly = true;
};

enum class FaceRequirement { kAny, kTakeoff, kFace };

struct StartSpec {
  Vec2 position = Vec2::Zero();
  SurfaceId on = kGround;
  FaceNodes face{0, 4, 8};
  double yaw_deg = 0.0;
};

struct GoalSpec {
  Vec3 position = Vec3::Zero();  ///< z used only for a hover goal (on == kAir)
  SurfaceId on = kGround;
  double tolerance = 0.5;
  FaceRequirement face_requirement = FaceRequirement::kAny;
  FaceNodes face{0, 0, 0};  ///< when face_requirement == kFace
};

/// Where each field came from in its file (path like "world.obstacles[3].size[1]" -> 1-based line,
/// column).
struct SourceMap {
  std::string file;
  std::map<std::string, std::pair<int, int>> marks;
  std::pair<int, int> find(const std::string& path) const;
};

struct Scenario {
  std::string name;
  WorldSpec world;
  RobotSpec robot;
  StartSpec start;
  GoalSpec goal;
  PlannerSettings planner;
  std::string sha256;    ///< of the file's bytes, empty when built in code
  std::string base_dir;  ///< folder of the file, for relative paths (primitives)
  SourceMap source;
};

}  // namespace tensegrone
