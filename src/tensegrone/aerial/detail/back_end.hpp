#pragma once
// The aerial back end (paper Sec. 4.1.3): the B-spline's eq. 11 optimization with the ESDF or the
// guided collision term (Fig. 10b), time reallocation, and retries with a heavier collision term;
// each candidate is judged by the exact flight check.
#include <vector>

#include "tensegrone/aerial/detail/flight_check.hpp"
#include "tensegrone/aerial/detail/leg_frame.hpp"
#include "tensegrone/aerial/time_allocation.hpp"
#include "tensegrone/aerial/trajectory_optimizer.hpp"

namespace tensegrone::aerial {

/// Everything the back end works on.
struct BackEnd {
  const world::World& world;
  DistanceField field;  ///< the ESDF or the lazy exact field; empty for collision kGuided
  const LegFrame& frame;
  const AerialRobot& robot;
  const AerialSettings& settings;
  const Termination& stop;
  std::vector<Vec3> astar_path;  ///< the guided term's anchors lie on it
};

struct Trajectory {
  std::vector<Vec3> q;  ///< control points
  double dt = 0.0;      ///< knot interval
  FlightCheck check;
};

/// The optimized curve of piece `middle` of `init`, retried with a heavier collision term, and the
/// initial curve as a last resort; the first that passes the exact check wins.
Trajectory backEnd(const BackEnd& be, const InitialControlPoints& init, int middle, double dt0);

}  // namespace tensegrone::aerial
