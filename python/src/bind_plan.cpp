// Plans: tensegrone.plan() (the joint planner, GIL released, Ctrl-C stops it), the plan's
// segments as numpy arrays, its JSON (io's plan format) and tensegrone.verify().
#include "common.hpp"
#include "tensegrone/core/bspline.hpp"
#include "tensegrone/io/enum_text.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/io/sha256.hpp"
#include "tensegrone/planner/joint_planner.hpp"
#include "tensegrone/verify/plan_check.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::python {
namespace {

UniformBspline curveOf(const FlySegment& f) {
  return UniformBspline(f.control_points, f.knot_interval_s, f.degree);
}

/// (t, p, v, a) of samples as arrays (M,), (M, 3) x 3.
py::tuple sampleArrays(const std::vector<FlySample>& s) {
  return py::make_tuple(column<double>(s, [](const FlySample& x) { return x.t; }),
                        vec3Array(gather(s, [](const FlySample& x) { return x.p; })),
                        vec3Array(gather(s, [](const FlySample& x) { return x.v; })),
                        vec3Array(gather(s, [](const FlySample& x) { return x.a; })));
}

double stepTime(const RollStep& s) { return s.t; }
Vec3 stepCentre(const RollStep& s) { return s.center; }
FaceNodes stepFace(const RollStep& s) { return s.face; }

py::object segmentObject(const Segment& s) {
  return s.mode() == Mode::kRoll ? py::cast(s.roll()) : py::cast(s.fly());
}

py::dict costDict(const PlanCost& c) {
  py::dict d;
  d["energy"] = c.energy;
  d["roll_length_m"] = c.roll_length_m;
  d["fly_length_m"] = c.fly_length_m;
  d["rolls"] = c.rolls;
  d["flights"] = c.flights;
  d["duration_s"] = c.duration_s;
  return d;
}

py::dict timingDict(const PlanTiming& t) {
  py::dict d;
  d["world"] = t.world;
  d["roadmap"] = t.roadmap;
  d["rolling"] = t.rolling;
  d["aerial"] = t.aerial;
  d["total"] = t.total;
  return d;
}

PlanObject fromJson(const std::string& text, const std::string& label) {
  return PlanObject{io::parsePlanJson(text, label), nullptr, 0.0, io::sha256Hex(text)};
}

void bindSegments(py::module_& m) {
  py::class_<RollSegment>(m, "RollSegment", "Rolls on one surface; step 0 is the starting pose")
      .def_property_readonly("mode", [](const RollSegment&) { return "roll"; })
      .def_readonly("on", &RollSegment::on, "GROUND or a top's id")
      .def_property_readonly(
          "times", [](const RollSegment& r) { return column<double>(r.steps, stepTime); },
          "(K,) float64, plan clock (s)")
      .def_property_readonly(
          "centres", [](const RollSegment& r) { return vec3Array(gather(r.steps, stepCentre)); },
          "(K, 3) float64 body centres")
      .def_property_readonly(
          "quaternions",
          [](const RollSegment& r) {
            Array out({static_cast<py::ssize_t>(r.steps.size()), py::ssize_t{4}});
            for (std::size_t i = 0; i < r.steps.size(); ++i) {
              const Quat& q = r.steps[i].rotation;
              out.mutable_at(i, 0) = q.w();
              out.mutable_at(i, 1) = q.x();
              out.mutable_at(i, 2) = q.y();
              out.mutable_at(i, 3) = q.z();
            }
            return out;
          },
          "(K, 4) float64 (w, x, y, z), body to world; scipy wants (x, y, z, w)")
      .def_property_readonly(
          "faces", [](const RollSegment& r) { return faceArray(gather(r.steps, stepFace)); },
          "(K, 3) int32 ascending node triples on the surface")
      .def_property_readonly("primitives", [](const RollSegment& r) {
        return gather(r.steps, [](const RollStep& s) { return s.primitive; });
      });

  py::class_<FlySegment>(m, "FlySegment", "A flight: a uniform B-spline of the body centre")
      .def_property_readonly("mode", [](const FlySegment&) { return "fly"; })
      .def_readonly("t0", &FlySegment::t0, "plan time of take-off (s)")
      .def_readonly("degree", &FlySegment::degree)
      .def_readonly("knot_interval_s", &FlySegment::knot_interval_s)
      .def_property_readonly(
          "control_points", [](const FlySegment& f) { return vec3Array(f.control_points); },
          "(n, 3) float64")
      .def_property_readonly("duration", [](const FlySegment& f) { return curveOf(f).duration(); })
      .def_property_readonly(
          "samples", [](const FlySegment& f) { return sampleArrays(f.samples); },
          "The plan's samples (t, p, v, a): (M,), (M, 3), (M, 3), (M, 3); t from take-off")
      .def(
          "evaluate",
          [](const FlySegment& f, const py::array_t<double, py::array::forcecast>& t) {
            const UniformBspline c = curveOf(f);
            const UniformBspline v = c.derivative();
            const UniformBspline a = v.derivative();
            std::vector<FlySample> s;
            const double* d = t.data();
            for (py::ssize_t i = 0; i < t.size(); ++i)
              s.push_back({d[i], c.evaluate(d[i]), v.evaluate(d[i]), a.evaluate(d[i])});
            py::tuple arrays = sampleArrays(s);
            if (t.ndim() == 0) {
              return py::make_tuple(arrays[1].attr("__getitem__")(0),
                                    arrays[2].attr("__getitem__")(0),
                                    arrays[3].attr("__getitem__")(0));
            }
            return py::make_tuple(arrays[1], arrays[2], arrays[3]);
          },
          py::arg("t"),
          "(p, v, a) at t (s from take-off, clamped to [0, duration]): (3,) each for a scalar, "
          "(M, 3) each for an (M,) array")
      .def(
          "sample",
          [](const FlySegment& f, double dt) {
            if (!(dt > 0.0)) throw py::value_error("dt must be > 0");
            return sampleArrays(denseSamples(curveOf(f), dt));
          },
          py::arg("dt"),
          "(t, p, v, a) evenly spaced at most dt apart from 0 to the duration, both included");
}

}  // namespace

std::string planFileSha256(const PlanObject& p) {
  return p.source_sha256.empty() ? io::sha256Hex(io::writePlanJson(p.plan)) : p.source_sha256;
}

void bindPlan(py::module_& m) {
  bindSegments(m);
  py::class_<verify::Violation>(m, "Violation", "One broken rule of docs/verify.md")
      .def_readonly("segment", &verify::Violation::segment, "-1 for the whole plan")
      .def_readonly("step", &verify::Violation::step, "-1 for the whole segment")
      .def_readonly("rule", &verify::Violation::rule)
      .def_readonly("message", &verify::Violation::message)
      .def("__str__", &verify::Violation::str)
      .def("__repr__", [](const verify::Violation& v) { return "<Violation " + v.str() + ">"; });

  py::class_<PlanObject>(m, "Plan", "A plan (tensegrone-plan/1, docs/plan.md)")
      .def_property_readonly("scenario", [](const PlanObject& p) { return p.plan.scenario; })
      .def_property_readonly("scenario_sha256",
                             [](const PlanObject& p) { return p.plan.scenario_sha256; })
      .def_property_readonly(
          "status", [](const PlanObject& p) { return std::string(io::toText(p.plan.status)); })
      .def_property_readonly("seed", [](const PlanObject& p) { return p.plan.seed; })
      .def_property_readonly(
          "stopped_by",
          [](const PlanObject& p) { return std::string(io::toText(p.plan.stopped_by)); },
          "budget (reproducible bytes) or deadline")
      .def_property_readonly("cost", [](const PlanObject& p) { return costDict(p.plan.cost); })
      .def_property_readonly(
          "timing", [](const PlanObject& p) { return timingDict(p.plan.timing); },
          "wall ms per phase")
      .def_property_readonly("segments",
                             [](const PlanObject& p) {
                               py::list out;
                               for (const auto& s : p.plan.segments) out.append(segmentObject(s));
                               return out;
                             })
      .def_property_readonly("guide", [](const PlanObject& p) { return p.plan.guide; })
      .def_property_readonly("attempts", [](const PlanObject& p) { return p.plan.attempts; })
      .def_property_readonly(
          "takeoff_faces",
          [](const PlanObject& p) { return faceArray(p.plan.robot.takeoff_faces); })
      .def_property_readonly("nodes_body",
                             [](const PlanObject& p) { return vec3Array(p.plan.robot.nodes_body); })
      .def_property_readonly(
          "roadmap", [](const PlanObject& p) { return p.roadmap; },
          "the roadmap the planner searched (None for a plan read from JSON)")
      .def_readonly("_cpp_cpu_s", &PlanObject::cpp_cpu_s)
      .def("to_json", [](const PlanObject& p) { return io::writePlanJson(p.plan); })
      .def(
          "write",
          [](const PlanObject& p, const std::string& path) {
            io::writeFileAtomically(path, io::writePlanJson(p.plan));
          },
          py::arg("path"), "Writes to_json() to path atomically")
      .def_static("from_json", &fromJson, py::arg("text"), py::arg("label") = "<string>",
                  "Reads plan JSON; raises InputError naming label, line, column and field")
      .def_static(
          "read", [](const std::string& path) { return fromJson(io::readFile(path), path); },
          py::arg("path"));

  m.def(
      "_plan",
      [](const Scenario& scenario, std::optional<std::uint64_t> seed,
         std::optional<double> time_limit_s, std::optional<int> improve_attempts, bool check) {
        checkOverrides(time_limit_s, improve_attempts);
        // A copy only to override settings (copying a scenario with its source map is not free).
        std::optional<Scenario> changed;
        if (seed || time_limit_s || improve_attempts) changed = scenario;
        if (seed) changed->planner.seed = *seed;
        if (time_limit_s) changed->planner.time_limit_s = *time_limit_s;
        if (improve_attempts) changed->planner.improve_attempts = *improve_attempts;
        const Scenario& s = changed ? *changed : scenario;
        planner::PlanOutcome out;
        std::vector<verify::Violation> violations;
        double cpu_s = 0.0;
        runInterruptible([&](const std::atomic<bool>& stop) {
          const double c0 = threadCpuSeconds();
          // As `tensegrone plan`: the limit covers building the world too.
          const Termination limit = limitWithStop(s.planner.time_limit_s, stop);
          {
            const planner::JointPlanner jp(s);
            out = jp.plan(limit);
            if (out.solved() && check) violations = verify::verifyPlan(s, jp.world(), out.plan);
          }
          cpu_s = threadCpuSeconds() - c0;  // the planner's teardown (and the check) included
        });
        auto roadmap = std::make_shared<const Roadmap>(std::move(out.roadmap));
        if (!out.solved()) {
          py::object exc = noPlanError()(out.reason);
          exc.attr("reason") = out.reason;
          exc.attr("roadmap") = roadmap;
          PyErr_SetObject(noPlanError().ptr(), exc.ptr());
          throw py::error_already_set();
        }
        if (!violations.empty()) {
          std::string text = "internal error: the plan fails verification:";
          for (const auto& v : violations) text += "\n  " + v.str();
          throw std::runtime_error(text);
        }
        return PlanObject{std::move(out.plan), roadmap, cpu_s, ""};
      },
      py::arg("scenario"), py::arg("seed"), py::arg("time_limit_s"), py::arg("improve_attempts"),
      py::arg("check"));

  m.def(
      "verify",
      [](const Scenario& s, const PlanObject& p) {
        py::gil_scoped_release nogil;
        const world::World world(s.world);
        return verify::verifyPlan(s, world, p.plan);
      },
      py::arg("scenario"), py::arg("plan"),
      "Every rule of docs/verify.md the plan breaks (empty for a valid plan)");
}

}  // namespace tensegrone::python
