#pragma once
// The damaged bodies' libraries the executive may switch to (docs/execute.md, A damaged body's
// library): one file per fault, calibrated offline with `tensegrone calibrate --faults`.
#include <string>
#include <vector>

#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/primitive_data.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone::execute {

struct FaultLibrary {
  std::string fault;  ///< the body's fault, e.g. "cable_break:5" (the file's provenance.faults)
  PrimitiveData data;
};

/// The file a fault's library has in a fault-library folder: "cable_break-5.json".
std::string faultLibraryName(const std::string& kind, int cable);

/// Reads DIR/cable_break-C.json and DIR/cable_stuck-C.json, C = 0..23, those that exist. Each must
/// be a tensegrone-primitives/2 library whose provenance.faults is the file name's fault, of this
/// robot (provenance.robot_sha256, when given) and body (PrimitiveLibrary::fromData's checks).
/// @throws InputError naming the file and the field, or the folder when it holds none.
std::vector<FaultLibrary> readFaultLibraries(const std::string& dir, const Scenario& scenario,
                                             const PhysicsSpec& physics);

}  // namespace tensegrone::execute
