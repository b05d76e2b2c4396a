// Scenarios: reading (the CLI's checks: io's file rules, then verify's geometric ones), writing,
// generating, and their fields as Python values.
#include "common.hpp"
#include "tensegrone/core/error.hpp"
#include "tensegrone/generate/generate.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/io/sha256.hpp"
#include "tensegrone/verify/scenario_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::python {
namespace {

/// verify's scenario rules, as `tensegrone plan` applies them after reading.
Scenario checked(Scenario sc) {
  const world::World world(sc.world);
  std::vector<Fault> faults = verify::checkScenario(sc, world);
  if (!faults.empty()) throw InputError(std::move(faults));
  return sc;
}

/// A scenario not read from a file records the digest of its canonical YAML (what write() writes).
Scenario withCanonicalDigest(Scenario sc) {
  sc.sha256 = io::sha256Hex(io::writeScenario(sc));
  return sc;
}

const char* faceRequirementName(FaceRequirement r) {
  switch (r) {
    case FaceRequirement::kTakeoff:
      return "takeoff";
    case FaceRequirement::kFace:
      return "face";
    case FaceRequirement::kAny:
      break;
  }
  return "any";
}

Array boundsArray(const Aabb& b) {
  Array out({2, 3});
  auto w = out.mutable_unchecked<2>();
  for (int k = 0; k < 3; ++k) {
    w(0, k) = b.min[k];
    w(1, k) = b.max[k];
  }
  return out;
}

Array vec2Array(const std::vector<Vec2>& v) {
  Array out({static_cast<py::ssize_t>(v.size()), py::ssize_t{2}});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i) {
    w(i, 0) = v[i].x();
    w(i, 1) = v[i].y();
  }
  return out;
}

IntArray face3(const FaceNodes& f) { return faceArray({f}).reshape({3}); }

}  // namespace

void bindScenario(py::module_& m) {
  m.attr("GROUND") = kGround;
  m.attr("AIR") = kAir;

  py::class_<Obstacle>(m, "Obstacle", "One obstacle as the scenario states it (docs/scenario.md)")
      .def_property_readonly("type",
                             [](const Obstacle& o) { return std::string(toString(o.type)); })
      .def_readonly("center", &Obstacle::center)
      .def_readonly("size", &Obstacle::size)
      .def_readonly("yaw_deg", &Obstacle::yaw_deg)
      .def_readonly("radius", &Obstacle::radius)
      .def_readonly("z_min", &Obstacle::z_min)
      .def_readonly("z_max", &Obstacle::z_max)
      .def_property_readonly("polygon", [](const Obstacle& o) { return vec2Array(o.polygon); })
      .def_readonly("top_rollable", &Obstacle::top_rollable)
      .def("__repr__",
           [](const Obstacle& o) { return std::string("<Obstacle ") + toString(o.type) + ">"; });

  py::class_<Scenario>(m, "Scenario", "A checked scenario (tensegrone-scenario/1)")
      .def_readonly("name", &Scenario::name)
      .def_readonly(
          "sha256", &Scenario::sha256,
          "of the file's bytes; of the canonical YAML (to_yaml()) when not read from a file")
      .def_readonly("base_dir", &Scenario::base_dir)
      .def_property_readonly("seed", [](const Scenario& s) { return s.planner.seed; })
      .def_property_readonly("time_limit_s",
                             [](const Scenario& s) { return s.planner.time_limit_s; })
      .def_property_readonly("improve_attempts",
                             [](const Scenario& s) { return s.planner.improve_attempts; })
      .def_property_readonly(
          "bounds", [](const Scenario& s) { return boundsArray(s.world.bounds); },
          "(2, 3) float64: [min, max]")
      .def_property_readonly("ground_rollable",
                             [](const Scenario& s) { return s.world.ground_rollable; })
      .def_property_readonly("obstacles", [](const Scenario& s) { return s.world.obstacles; })
      .def_property_readonly("can_roll", [](const Scenario& s) { return s.robot.can_roll; })
      .def_property_readonly("can_fly", [](const Scenario& s) { return s.robot.can_fly; })
      .def_property_readonly("start",
                             [](const Scenario& s) {
                               py::dict d;
                               d["position"] = s.start.position;
                               d["on"] = s.start.on;
                               d["face"] = face3(s.start.face);
                               d["yaw_deg"] = s.start.yaw_deg;
                               return d;
                             })
      .def_property_readonly("goal",
                             [](const Scenario& s) {
                               py::dict d;
                               d["position"] = s.goal.position;
                               d["on"] = s.goal.on;
                               d["tolerance"] = s.goal.tolerance;
                               d["face_requirement"] = faceRequirementName(s.goal.face_requirement);
                               d["face"] = face3(s.goal.face);
                               return d;
                             })
      .def("to_yaml", &io::writeScenario,
           "The scenario as YAML, every field written out; reads back the same")
      .def(
          "write",
          [](const Scenario& s, const std::string& path) {
            io::writeFileAtomically(path, io::writeScenario(s));
          },
          py::arg("path"), "Writes to_yaml() to path atomically")
      .def("__repr__", [](const Scenario& s) {
        return "<Scenario " + s.name + ", " + std::to_string(s.world.obstacles.size()) +
               " obstacles>";
      });

  m.def(
      "read_scenario", [](const std::string& path) { return checked(io::readScenarioFile(path)); },
      py::arg("path"),
      "Reads and checks a scenario file as `tensegrone plan` does; raises InputError");
  m.def(
      "_scenario_from_text",
      [](const std::string& text, const std::string& label, const std::string& base_dir) {
        return withCanonicalDigest(checked(io::parseScenario(text, label, base_dir)));
      },
      py::arg("text"), py::arg("label"), py::arg("base_dir"));
  m.def(
      "generate",
      [](const std::string& family, std::uint64_t seed) {
        return withCanonicalDigest(generate::generateScenario(family, seed).scenario);
      },
      py::arg("family"), py::arg("seed"),
      "One scenario of a suite (forest, city, wall, plateau, scale-N), as `tensegrone generate`");
  m.def("families", &generate::familyNames, "The suites generate() knows");
}

}  // namespace tensegrone::python
