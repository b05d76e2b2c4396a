#pragma once
// The robot's physical parameters for simulation (the scenario's `robot.physics` block,
// docs/sim.md). Every key carries its unit; defaults come from a published six-bar robot scaled to
// the rod length (physicsDefaults). Planning never reads this block.
#include <cstdint>
#include <string>
#include <vector>

#include "tensegrone/core/math.hpp"

namespace tensegrone {

struct PhysicsSpec {
  double rod_mass_kg = 0.0;                ///< one rod, without its end masses
  double rod_radius_m = 0.0;               ///< capsule radius
  double end_mass_kg = 0.0;                ///< at each of the 12 nodes
  double drone_mass_kg = 0.0;              ///< the octocopter
  Vec3 drone_inertia_kgm2 = Vec3::Zero();  ///< principal moments, body frame
  double cable_stiffness_n_per_m = 0.0;
  double cable_damping_ns_per_m = 0.0;
  double pretension_n = 0.0;         ///< cable tension in the rest shape
  double motor_speed_m_per_s = 0.0;  ///< how fast a cable's rest length changes
  double friction = 0.0;  ///< sliding friction coefficient, body against ground and obstacles
  double time_step_s = 0.0;
  double settle_speed_m_per_s = 0.0;  ///< "at rest": every node slower than this ...
  double settle_time_s = 0.0;         ///< ... for this long
  double max_thrust_n = 0.0;          ///< the octocopter's total thrust
};

/// Defaults for a rod of this length (docs/sim.md names the published robot they are scaled from).
PhysicsSpec physicsDefaults(double rod_length_m);

/// One directed roll's cable command, found in simulation on flat ground (tensegrone-gait/1).
struct GaitRoll {
  FaceNodes from{0, 0, 0};
  FaceNodes to{0, 0, 0};
  std::vector<int> cables;            ///< cable indices 0..23 (docs/tensegrity.md numbering)
  std::vector<double> rest_change_m;  ///< per cable: change of rest length (negative = contract)
  double speed_m_per_s = 0.0;         ///< how fast the rest lengths move
  double timeout_s = 0.0;             ///< give up when the face has not changed by then
  bool verified = false;              ///< the search saw this command land on `to`
};

struct GaitTable {
  std::string robot_sha256;  ///< provenance: hash of the robot and physics blocks (docs/sim.md)
  std::uint64_t seed = 1;
  std::string search_settings;  ///< a readable summary of the search's settings
  std::vector<GaitRoll> rolls;  ///< one per directed roll the body can make (up to 60)
};

}  // namespace tensegrone
