#pragma once
// Shared pieces of the Python binding (docs/python.md): numpy conversions and the interruptible
// runner. The binding holds no planning logic of its own: each function forwards to the library.
#include <pybind11/eigen.h>
#include <pybind11/numpy.h>
#include <pybind11/pybind11.h>
#include <pybind11/stl.h>

#include <atomic>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <string>
#include <type_traits>
#include <vector>

#include "tensegrone/core/guide_path.hpp"
#include "tensegrone/core/math.hpp"
#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/plan.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/core/termination.hpp"
#include "tensegrone/core/trace.hpp"

namespace tensegrone::python {

namespace py = pybind11;
using Array = py::array_t<double>;
using IntArray = py::array_t<std::int32_t>;
/// An input array: float64, C order (numpy converts anything else once, on the way in).
using InArray = py::array_t<double, py::array::c_style | py::array::forcecast>;

/// (N, 3) float64 array of the points.
Array vec3Array(const std::vector<Vec3>& v);
/// (N, 3) int32 array of node triples.
IntArray faceArray(const std::vector<FaceNodes>& faces);
/// Quaternion as (w, x, y, z), the plan file's order.
Array quatArray(const Quat& q);
/// The points of an (N, 3) or (3,) array; throws ValueError naming `what` on any other shape.
std::vector<Vec3> vec3List(const InArray& a, const char* what);
/// Checks an (N, 3) or (3,) array and returns N (a (3,) array is one point).
py::ssize_t pointCount(const InArray& a, const char* what);

/// (N,) array of f(item) over items.
template <class T, class Items, class F>
py::array_t<T> column(const Items& items, F&& f) {
  py::array_t<T> out(static_cast<py::ssize_t>(items.size()));
  T* o = out.mutable_data();
  std::size_t i = 0;
  for (const auto& x : items) o[i++] = static_cast<T>(f(x));
  return out;
}

/// (N, 2) array of the pairs f(item) over items.
template <class T, class Items, class F>
py::array_t<T> pairColumns(const Items& items, F&& f) {
  py::array_t<T> out({static_cast<py::ssize_t>(items.size()), py::ssize_t{2}});
  T* o = out.mutable_data();
  for (const auto& x : items) {
    const auto [a, b] = f(x);
    *o++ = static_cast<T>(a);
    *o++ = static_cast<T>(b);
  }
  return out;
}

/// The values f(item) over items, as a vector (for vec3Array, faceArray or a Python list).
template <class Items, class F>
auto gather(const Items& items, F&& f) {
  std::vector<std::decay_t<decltype(f(*items.begin()))>> out;
  out.reserve(items.size());
  for (const auto& x : items) out.push_back(f(x));
  return out;
}

/// Runs `work(stop)` on a worker thread with the GIL released, so other Python threads run (and
/// plan) meanwhile; the calling thread polls PyErr_CheckSignals, and on Ctrl-C sets `stop` (the
/// Termination's stop flag), waits for the work to end and raises KeyboardInterrupt. Exceptions
/// of `work` are rethrown here.
void runInterruptible(const std::function<void(const std::atomic<bool>& stop)>& work);

/// The overrides of plan() and roadmap() as `tensegrone plan` checks its options: ValueError for a
/// time limit <= 0 or a negative improve_attempts.
void checkOverrides(std::optional<double> time_limit_s, std::optional<int> improve_attempts);

/// The time limit as a Termination with the stop flag: seconds <= 0 never expires.
Termination limitWithStop(double seconds, const std::atomic<bool>& stop);

/// CPU seconds of the calling thread (for the overhead measurement of docs/benchmarks.md).
double threadCpuSeconds();

/// A plan with what the run left beside it: the roadmap it searched (empty for a plan read from
/// JSON), the CPU time of the C++ call (0 for a plan read from JSON) and, for a plan read from
/// JSON, the SHA-256 of those bytes (a trace's plan_sha256, as `tensegrone simulate` takes it).
struct PlanObject {
  Plan plan;
  std::shared_ptr<const Roadmap> roadmap;
  double cpp_cpu_s = 0.0;
  std::string source_sha256;
};

/// The SHA-256 of the plan's file: the bytes it was read from, else its JSON.
std::string planFileSha256(const PlanObject& p);

/// A gait table (tensegrone-gait/1) with the digest of its file's bytes (a trace's gait_sha256) and
/// the label its faults name.
struct GaitObject {
  GaitTable table;
  std::string sha256;
  std::string label;
};

/// A simulation trace (tensegrone-trace/1) and, closed loop, the plan one run really executed.
struct TraceObject {
  Trace trace;
  std::optional<PlanObject> executed;
};

/// Raised for a plan search that ends without a plan (the CLI's exit 3).
py::object noPlanError();

void bindErrors(py::module_& m);
void bindScenario(py::module_& m);
void bindWorld(py::module_& m);
void bindTensegrity(py::module_& m);
void bindRoadmap(py::module_& m);
void bindPlan(py::module_& m);
void bindTrace(py::module_& m);
void bindSimulate(py::module_& m);
void bindBenchHooks(py::module_& m);

}  // namespace tensegrone::python
