// C++-only reference runs for python/bench/overhead.py (docs/benchmarks.md, Python): the same work
// as the bound calls with no Python in the loop, timed by this thread's CPU clock.
#include "common.hpp"
#include "tensegrone/planner/joint_planner.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::python {

void bindBenchHooks(py::module_& m) {
  m.def(
      "_cpp_plan_cpu_s",
      [](const Scenario& s) {
        py::gil_scoped_release nogil;
        planner::PlanOutcome out;  // freed untimed, as a plan returned to Python is
        const double c0 = threadCpuSeconds();
        {
          const planner::JointPlanner jp(s);
          out = jp.plan(Termination::afterSeconds(s.planner.time_limit_s));
        }
        return threadCpuSeconds() - c0;
      },
      py::arg("scenario"), "CPU s of JointPlanner(scenario).plan(time limit), all in C++");
  m.def(
      "_interruptible_noop", [] { runInterruptible([](const std::atomic<bool>&) {}); },
      "The runner alone (worker thread, GIL release, signal polling) around no work");
  m.def(
      "_cpp_signed_distance_loop",
      [](const world::World& w, const InArray& points) {
        const std::vector<Vec3> p = vec3List(points, "points");
        py::gil_scoped_release nogil;
        std::vector<double> d(p.size());
        const double c0 = threadCpuSeconds();
        for (std::size_t i = 0; i < p.size(); ++i) d[i] = w.signedDistance(p[i]);
        const double cpu = threadCpuSeconds() - c0;
        double sum = 0.0;
        for (double x : d) sum += x;
        return std::make_pair(cpu, sum);
      },
      py::arg("world"), py::arg("points"),
      "(CPU s, sum) of a plain C++ loop of World::signedDistance over the points");
}

}  // namespace tensegrone::python
