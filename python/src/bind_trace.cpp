// Simulation traces (tensegrone-trace/1, docs/trace.md) and gait tables (tensegrone-gait/1,
// docs/sim.md) as Python objects: a run's planned and measured poses as numpy arrays, the rest as
// plain values; JSON through io's reader and writer.
#include "common.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/gait_json.hpp"
#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/io/sha256.hpp"
#include "tensegrone/io/trace_json.hpp"

namespace tensegrone::python {
namespace {

/// A face as an int32 (3,) array, (-1, -1, -1) while none is known.
IntArray face3(const FaceNodes& f, bool known = true) {
  return faceArray({known ? f : FaceNodes{-1, -1, -1}}).reshape({3});
}

py::dict poseDict(const MeasuredPose& p) {
  py::dict d;
  d["t"] = p.t;
  d["center"] = vec3Array({p.center}).reshape({3});
  d["yaw_deg"] = p.yaw_deg;
  d["face"] = p.face_known ? py::object(face3(p.face)) : py::object(py::none());
  return d;
}

py::dict quantileDict(const Quantiles& q) {
  py::dict d;
  d["median"] = q.median;
  d["p95"] = q.p95;
  return d;
}

py::dict summaryDict(const TraceSummary& s) {
  py::dict d;
  d["runs"] = s.runs;
  d["success_rate"] = s.success_rate;
  d["end_error_m"] = quantileDict(s.end_error_m);
  d["roll_center_error_m"] = quantileDict(s.roll_center_error_m);
  d["roll_yaw_error_deg"] = quantileDict(s.roll_yaw_error_deg);
  d["error_per_10m_rolled_m"] = quantileDict(s.error_per_10m_rolled_m);
  d["sim_s"] = s.sim_s;
  return d;
}

// The measured poses' columns: times, centres, yaw, faces (-1 rows where unknown), known mask.
const MeasuredPose& measuredOf(const RollRecord& r) { return r.measured; }
const MeasuredPose& samePose(const MeasuredPose& p) { return p; }

template <class Items, class PoseOf>
void defPoseColumns(py::class_<RunTrace>& c, const char* prefix, Items RunTrace::*items,
                    PoseOf pose, const char* what) {
  const std::string p = prefix;
  c.def_property_readonly((p + "_times").c_str(),
                          [=](const RunTrace& r) {
                            return column<double>(r.*items,
                                                  [&](const auto& x) { return pose(x).t; });
                          },
                          (std::string("(N,) float64 simulated s of ") + what).c_str());
  c.def_property_readonly(
      (p + "_centres").c_str(),
      [=](const RunTrace& r) {
        return vec3Array(gather(r.*items, [&](const auto& x) { return pose(x).center; }));
      },
      "(N, 3) float64: the mean of the 12 measured nodes");
  c.def_property_readonly((p + "_yaw_deg").c_str(),
                          [=](const RunTrace& r) {
                            return column<double>(r.*items,
                                                  [&](const auto& x) { return pose(x).yaw_deg; });
                          },
                          "(N,) float64 degrees (docs/scenario.md)");
  c.def_property_readonly((p + "_faces").c_str(),
                          [=](const RunTrace& r) {
                            return faceArray(gather(r.*items, [&](const auto& x) {
                              return pose(x).face_known ? pose(x).face : FaceNodes{-1, -1, -1};
                            }));
                          },
                          "(N, 3) int32 nodes on the support; -1 rows where none are");
  c.def_property_readonly((p + "_face_known").c_str(),
                          [=](const RunTrace& r) {
                            return column<bool>(r.*items,
                                                [&](const auto& x) { return pose(x).face_known; });
                          },
                          "(N,) bool");
}

void bindRunTrace(py::module_& m) {
  py::class_<RunTrace> c(m, "RunTrace", "One run of a simulation (docs/trace.md, A run)");
  c.def_readonly("run", &RunTrace::run)
      .def_readonly("seed", &RunTrace::seed, "the run's own seed f(S, k)")
      .def_readonly("parameters", &RunTrace::parameters, "name -> the value drawn")
      .def_property_readonly("verdict", [](const RunTrace& r) { return toString(r.verdict); })
      .def_readonly("reason", &RunTrace::reason)
      .def_readonly("end_error_m", &RunTrace::end_error_m)
      .def_readonly("rolled_m", &RunTrace::rolled_m)
      .def_readonly("sim_s", &RunTrace::sim_s)
      .def_readonly("steps", &RunTrace::steps)
      .def_readonly("closed_loop", &RunTrace::closed_loop)
      .def_property_readonly("legs",
                             [](const RunTrace& r) {
                               py::list out;
                               for (const LegVerdict& l : r.legs) {
                                 py::dict d;
                                 d["segment"] = l.segment;
                                 d["verdict"] = toString(l.verdict);
                                 d["end_error_m"] = l.end_error_m;
                                 d["reason"] = l.reason;
                                 out.append(d);
                               }
                               return out;
                             })
      .def_property_readonly(
          "roll_segments",
          [](const RunTrace& r) {
            return column<std::int32_t>(r.rolls, [](const RollRecord& x) { return x.segment; });
          },
          "(R,) int32: the plan segment of each executed roll")
      .def_property_readonly(
          "roll_steps",
          [](const RunTrace& r) {
            return column<std::int32_t>(r.rolls, [](const RollRecord& x) { return x.step; });
          },
          "(R,) int32: its step in the segment (>= 1)")
      .def_property_readonly(
          "planned_centres",
          [](const RunTrace& r) {
            return vec3Array(gather(r.rolls, [](const RollRecord& x) { return x.planned_center; }));
          },
          "(R, 3) float64: where the plan has the centre after each roll")
      .def_property_readonly(
          "planned_yaw_deg",
          [](const RunTrace& r) {
            return column<double>(r.rolls, [](const RollRecord& x) { return x.planned_yaw_deg; });
          },
          "(R,) float64")
      .def_property_readonly(
          "planned_faces",
          [](const RunTrace& r) {
            return faceArray(gather(r.rolls, [](const RollRecord& x) { return x.planned_face; }));
          },
          "(R, 3) int32");
  defPoseColumns(c, "measured", &RunTrace::rolls, measuredOf, "each roll's end");
  defPoseColumns(c, "path", &RunTrace::path, samePose, "the sampled path (capped)");
  c.def_property_readonly("flights",
                          [](const RunTrace& r) {
                            py::list out;
                            for (const FlightRecord& f : r.flights) {
                              py::dict d;
                              d["segment"] = f.segment;
                              d["max_tracking_error_m"] = f.max_tracking_error_m;
                              d["rms_tracking_error_m"] = f.rms_tracking_error_m;
                              d["landing_face"] = face3(f.landing_face);
                              d["landed"] = poseDict(f.landed);
                              out.append(d);
                            }
                            return out;
                          })
      .def_property_readonly("unexpected_contacts",
                             [](const RunTrace& r) {
                               py::list out;
                               for (const ContactRecord& k : r.unexpected_contacts) {
                                 py::dict d;
                                 d["t"] = k.t;
                                 d["obstacle"] = k.obstacle;
                                 d["part"] = k.part;
                                 d["where"] = vec3Array({k.where}).reshape({3});
                                 out.append(d);
                               }
                               return out;
                             })
      .def_property_readonly("replans",
                             [](const RunTrace& r) {
                               py::list out;
                               for (const ReplanRecord& k : r.replans) {
                                 py::dict d;
                                 d["t"] = k.t;
                                 d["segment"] = k.segment;
                                 d["why"] = k.why;
                                 d["scope"] = k.scope;
                                 d["wait_s"] = k.wait_s;
                                 d["planning_ms"] = k.planning_ms;  // from timing.replan_ms
                                 d["change"] = k.change;
                                 d["ok"] = k.ok;
                                 out.append(d);
                               }
                               return out;
                             })
      .def("__repr__", [](const RunTrace& r) {
        return "<RunTrace " + std::to_string(r.run) + ": " + toString(r.verdict) + ">";
      });
}

TraceObject traceFromJson(const std::string& text, const std::string& label) {
  return TraceObject{io::parseTraceJson(text, label), std::nullopt};
}

GaitObject gaitFromJson(const std::string& text, const std::string& label) {
  return GaitObject{io::parseGaitJson(text, label), io::sha256Hex(text), label};
}

void bindGait(py::module_& m) {
  py::class_<GaitObject>(m, "Gait", "A gait table: the cable command of each directed roll")
      .def_property_readonly("robot_sha256",
                             [](const GaitObject& g) { return g.table.robot_sha256; })
      .def_property_readonly("seed", [](const GaitObject& g) { return g.table.seed; })
      .def_property_readonly("search_settings",
                             [](const GaitObject& g) { return g.table.search_settings; })
      .def_readonly("sha256", &GaitObject::sha256, "of the file's bytes (or of to_json())")
      .def_property_readonly(
          "rolls",
          [](const GaitObject& g) {
            py::list out;
            for (const GaitRoll& r : g.table.rolls) {
              py::dict d;
              d["from"] = face3(r.from);
              d["to"] = face3(r.to);
              d["cables"] = r.cables;
              d["rest_change_m"] = r.rest_change_m;
              d["speed_m_per_s"] = r.speed_m_per_s;
              d["timeout_s"] = r.timeout_s;
              d["verified"] = r.verified;
              out.append(d);
            }
            return out;
          },
          "list of dicts: from, to (int32 faces), cables, rest_change_m, speed_m_per_s, "
          "timeout_s, verified")
      .def("to_json", [](const GaitObject& g) { return io::writeGaitJson(g.table); })
      .def(
          "write",
          [](const GaitObject& g, const std::string& path) {
            io::writeFileAtomically(path, io::writeGaitJson(g.table));
          },
          py::arg("path"), "Writes to_json() to path atomically")
      .def_static("from_json", &gaitFromJson, py::arg("text"), py::arg("label") = "<string>",
                  "Reads gait JSON; raises InputError naming label, line, column and field")
      .def_static(
          "read", [](const std::string& path) { return gaitFromJson(io::readFile(path), path); },
          py::arg("path"))
      .def("__repr__", [](const GaitObject& g) {
        return "<Gait " + std::to_string(g.table.rolls.size()) + " rolls>";
      });
}

}  // namespace

void bindTrace(py::module_& m) {
  bindRunTrace(m);
  bindGait(m);
  py::class_<TraceObject>(m, "Trace", "A simulation trace (tensegrone-trace/1, docs/trace.md)")
      .def_property_readonly("scenario", [](const TraceObject& t) { return t.trace.scenario; })
      .def_property_readonly("scenario_sha256",
                             [](const TraceObject& t) { return t.trace.scenario_sha256; })
      .def_property_readonly("plan_sha256",
                             [](const TraceObject& t) { return t.trace.plan_sha256; })
      .def_property_readonly("gait_sha256",
                             [](const TraceObject& t) { return t.trace.gait_sha256; })
      .def_property_readonly("seed", [](const TraceObject& t) { return t.trace.seed; })
      .def_property_readonly("perturb", [](const TraceObject& t) { return t.trace.perturb; })
      .def_property_readonly("summary",
                             [](const TraceObject& t) { return summaryDict(t.trace.summary); })
      .def_property_readonly(
          "timing",
          [](const TraceObject& t) {
            py::dict d;
            d["wall_s"] = t.trace.timing.wall_s;
            d["real_time_factor"] = t.trace.timing.real_time_factor;
            d["steps_per_s"] = t.trace.timing.steps_per_s;
            return d;
          },
          "wall_s, real_time_factor, steps_per_s (outside the byte-identity rule)")
      .def_property_readonly(
          "runs",
          [](py::object self) {
            const TraceObject& t = self.cast<const TraceObject&>();
            py::list out;
            for (const RunTrace& r : t.trace.runs)
              out.append(py::cast(&r, py::return_value_policy::reference_internal, self));
            return out;
          },
          "list of RunTrace (they live as long as the trace)")
      .def_property_readonly(
          "executed", [](const TraceObject& t) { return t.executed; },
          "closed loop: the Plan one run really executed (None open loop or read from JSON)")
      .def(
          "to_json",
          [](const TraceObject& t, bool with_timing) {
            return io::writeTraceJson(t.trace, with_timing);
          },
          py::arg("with_timing") = true,
          "The trace file's text; without timing, the bytes the same inputs always give")
      .def(
          "write",
          [](const TraceObject& t, const std::string& path) {
            io::writeFileAtomically(path, io::writeTraceJson(t.trace));
          },
          py::arg("path"), "Writes to_json() to path atomically")
      .def_static("from_json", &traceFromJson, py::arg("text"), py::arg("label") = "<string>",
                  "Reads trace JSON; raises InputError naming label, line, column and field")
      .def_static(
          "read", [](const std::string& path) { return traceFromJson(io::readFile(path), path); },
          py::arg("path"))
      .def("__repr__", [](const TraceObject& t) {
        return "<Trace " + t.trace.scenario + ", " + std::to_string(t.trace.runs.size()) +
               " runs, success " + std::to_string(t.trace.summary.success_rate) + ">";
      });
}

}  // namespace tensegrone::python
