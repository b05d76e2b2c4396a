#pragma once
// A simulation trace (tensegrone-trace/1, docs/trace.md) as the viewer draws it beside its plan
// (docs/viewer.md, Trace): one run's measured path with the body's rotation recovered through
// the rigid model, each roll step's planned and measured pose, and the verdicts.
#include <string>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/core/trace.hpp"

namespace tensegrone::viz {

/// One measured pose as the page animates it.
struct TracePose {
  double t = 0.0;
  Vec3 center = Vec3::Zero();
  Quat rotation = Quat::Identity();
};

/// The rotation of each measured pose: the rigid body resting on the measured face with the
/// measured yaw (docs/scenario.md); a pose with no known face (in the air, mid roll) keeps the
/// last known face and takes its own yaw. `start_face` stands in before any face is known.
std::vector<TracePose> tracePoses(const std::vector<MeasuredPose>& path, const TensegritySpec& spec,
                                  FaceNodes start_face);

/// The page's trace data (JSON): run `run` (1-based) of `trace`, compact numeric arrays for the
/// path. @throws InputError naming `file_label` and `runs` when the trace has no run `run`.
std::string traceViewJson(const Trace& trace, int run, const Scenario& scenario,
                          const std::string& file_label = "trace");

}  // namespace tensegrone::viz
