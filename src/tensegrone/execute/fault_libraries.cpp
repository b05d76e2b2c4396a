#include "tensegrone/execute/fault_libraries.hpp"

#include <filesystem>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/gait_json.hpp"
#include "tensegrone/io/primitives_json.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/tensegrity/primitives.hpp"

namespace tensegrone::execute {

std::string faultLibraryName(const std::string& kind, int cable) {
  return kind + "-" + std::to_string(cable) + ".json";
}

std::vector<FaultLibrary> readFaultLibraries(const std::string& dir, const Scenario& sc,
                                             const PhysicsSpec& physics) {
  namespace fs = std::filesystem;
  std::error_code ec;
  if (!fs::is_directory(dir, ec))
    throw InputError({Fault{dir, 0, 0, "--fault-libraries", "is not a folder"}});
  const Tensegrity body(sc.robot.tensegrity);
  const std::string robot = io::robotPhysicsSha256(sc.robot, physics);
  std::vector<FaultLibrary> out;
  for (const char* kind : {"cable_break", "cable_stuck"}) {
    for (int c = 0; c < 24; ++c) {
      const fs::path path = fs::path(dir) / faultLibraryName(kind, c);
      if (!fs::exists(path, ec)) continue;
      FaultLibrary lib;
      lib.fault = std::string(kind) + ":" + std::to_string(c);
      lib.data = io::readPrimitivesFile(path.string());
      const std::string file = path.string();
      if (lib.data.version != 2 || !lib.data.provenance)
        throw InputError({Fault{file, 1, 1, "provenance",
                                "a fault library is tensegrone-primitives/2 with a provenance "
                                "(tensegrone calibrate --faults)"}});
      const PrimitiveProvenance& p = *lib.data.provenance;
      if (p.faults != lib.fault)
        throw InputError(
            {Fault{file, 1, 1, "provenance.faults",
                   "is \"" + p.faults + "\", the file name says \"" + lib.fault + "\""}});
      if (!p.robot_sha256.empty() && p.robot_sha256 != robot)
        throw InputError({Fault{file, 1, 1, "provenance.robot_sha256",
                                "is not this scenario's robot (calibrated for another body)"}});
      PrimitiveLibrary::fromData(body, lib.data, sc.robot.tensegrity.roll_s);  // faces checked
      out.push_back(std::move(lib));
    }
  }
  if (out.empty())
    throw InputError({Fault{dir, 0, 0, "--fault-libraries",
                            "holds no cable_break-C.json or cable_stuck-C.json (C = 0..23)"}});
  return out;
}

}  // namespace tensegrone::execute
