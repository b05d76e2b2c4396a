#pragma once
// Field-by-field comparison of two scenarios (everything but source marks, sha256 and base_dir),
// shared by tests/io and tests/generate.
#include <gtest/gtest.h>

#include <sstream>
#include <string>
#include <type_traits>

#include "tensegrone/core/scenario.hpp"
#include "tensegrone/io/enum_text.hpp"

namespace tensegrone::testing {

/// Every semantic field of a scenario as text, one per line, numbers at full precision.
inline std::string fieldDump(Scenario s) {
  std::ostringstream o;
  o.precision(17);
  o << "name " << s.name << "\n";
  const WorldSpec& w = s.world;
  o << "bounds " << w.bounds.min.transpose() << " / " << w.bounds.max.transpose() << "\n";
  o << "ground " << w.ground_rollable << "\n";
  if (w.map) {
    const MapSpec& m = *w.map;
    o << "map " << m.file << " res " << m.resolution_m << " occ " << m.occupied_threshold
      << " free " << m.free_threshold << " unknown_free " << m.unknown_free << " range "
      << m.max_range_m << " step " << m.sensor_step_deg << " noise " << m.range_noise_m << " sky "
      << m.no_return_free << " fov " << m.min_elevation_deg << " " << m.max_elevation_deg
      << " surfaces " << m.step_m << " " << m.max_slope_deg << " " << m.min_radius_m << " origins";
    for (const Vec3& v : m.sensor_origins) o << " " << v.transpose();
    o << "\n";
  }
  for (const Obstacle& ob : w.obstacles) {
    o << "obstacle " << toString(ob.type) << " c " << ob.center.transpose() << " s "
      << ob.size.transpose() << " yaw " << ob.yaw_deg << " r " << ob.radius << " z " << ob.z_min
      << " " << ob.z_max << " top " << ob.top_rollable << " poly";
    for (const Vec2& p : ob.polygon) o << " " << p.transpose();
    o << "\n";
  }
  const TensegritySpec& t = s.robot.tensegrity;
  o << "tensegrity " << t.rod_length << " " << t.open_face_apex_deg << " " << t.primitives << " "
    << t.roll_s << " " << t.clearance << " faces";
  for (const FaceNodes& f : t.takeoff_faces) o << " " << f[0] << "," << f[1] << "," << f[2];
  if (t.thrust_axis) o << " axis " << t.thrust_axis->transpose() << " " << t.max_takeoff_tilt_deg;
  const AerialLimits& a = s.robot.aerial;
  o << "\naerial " << a.max_vel << " " << a.max_acc << " " << a.clearance << " " << a.max_flight_s;
  const EnergyModel& e = s.robot.energy;
  o << "\nenergy " << e.roll_per_m << " " << e.fly_per_m << " " << e.climb_per_m << " " << e.takeoff
    << " " << e.landing << " " << e.max_roll_s << "\nmodes " << s.robot.can_roll << s.robot.can_fly;
  o << "\nsensing " << s.robot.sensing.range_m;
  for (const auto& [key, values] : s.robot.physics) {
    o << "\nphysics " << key;
    for (double v : values) o << " " << v;
  }
  o << "\nstart " << s.start.position.transpose() << " on " << s.start.on << " face "
    << s.start.face[0] << "," << s.start.face[1] << "," << s.start.face[2] << " yaw "
    << s.start.yaw_deg;
  o << "\ngoal " << s.goal.position.transpose() << " on " << s.goal.on << " tol "
    << s.goal.tolerance << " req " << static_cast<int>(s.goal.face_requirement) << " face "
    << s.goal.face[0] << "," << s.goal.face[1] << "," << s.goal.face[2];
  o << "\nplanner " << s.planner.seed << " " << s.planner.time_limit_s << " "
    << s.planner.improve_attempts;
  auto dump = [&o](const char* key, const auto& v) {
    if constexpr (std::is_enum_v<std::decay_t<decltype(v)>>) {
      o << "\n" << key << " " << io::toText(v);
    } else {
      o << "\n" << key << " " << v;
    }
  };
  s.planner.roadmap.visit(dump);
  s.planner.rolling.visit(dump);
  s.planner.aerial.visit(dump);
  return o.str() + "\n";
}

}  // namespace tensegrone::testing
