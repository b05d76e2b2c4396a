// The extension module tensegrone._tensegrone; the package tensegrone re-exports it
// (docs/python.md).
#include <ctime>

#include "common.hpp"
#include "tensegrone/core/error.hpp"

namespace tensegrone::python {

Array vec3Array(const std::vector<Vec3>& v) {
  Array out({static_cast<py::ssize_t>(v.size()), py::ssize_t{3}});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < v.size(); ++i)
    for (int k = 0; k < 3; ++k) w(i, k) = v[i][k];
  return out;
}

IntArray faceArray(const std::vector<FaceNodes>& faces) {
  IntArray out({static_cast<py::ssize_t>(faces.size()), py::ssize_t{3}});
  auto w = out.mutable_unchecked<2>();
  for (std::size_t i = 0; i < faces.size(); ++i)
    for (int k = 0; k < 3; ++k) w(i, k) = faces[i][k];
  return out;
}

Array quatArray(const Quat& q) {
  Array out(4);
  auto w = out.mutable_unchecked<1>();
  w(0) = q.w();
  w(1) = q.x();
  w(2) = q.y();
  w(3) = q.z();
  return out;
}

py::ssize_t pointCount(const InArray& a, const char* what) {
  if (a.ndim() == 1 && a.shape(0) == 3) return 1;
  if (a.ndim() != 2 || a.shape(1) != 3) {
    throw py::value_error(std::string(what) + " must be an (N, 3) or (3,) array");
  }
  return a.shape(0);
}

std::vector<Vec3> vec3List(const InArray& a, const char* what) {
  const py::ssize_t n = pointCount(a, what);
  const double* d = a.data();
  std::vector<Vec3> out(static_cast<std::size_t>(n));
  for (py::ssize_t i = 0; i < n; ++i) out[i] = Vec3(d[3 * i], d[3 * i + 1], d[3 * i + 2]);
  return out;
}

void checkOverrides(std::optional<double> time_limit_s, std::optional<int> improve_attempts) {
  if (time_limit_s && !(*time_limit_s > 0.0)) throw py::value_error("time_limit_s must be > 0");
  if (improve_attempts && *improve_attempts < 0) {
    throw py::value_error("improve_attempts must be >= 0");
  }
}

Termination limitWithStop(double seconds, const std::atomic<bool>& stop) {
  return Termination::afterSeconds(seconds).withStopFlag(&stop);
}

double threadCpuSeconds() {
  timespec ts{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &ts);
  return static_cast<double>(ts.tv_sec) + 1e-9 * static_cast<double>(ts.tv_nsec);
}

}  // namespace tensegrone::python

PYBIND11_MODULE(_tensegrone, m) {
  namespace tp = tensegrone::python;
  m.doc() = "tensegrone's C++ library (docs/python.md); import the package tensegrone instead";
  tp::bindErrors(m);
  tp::bindScenario(m);
  tp::bindWorld(m);
  tp::bindTensegrity(m);
  tp::bindRoadmap(m);
  tp::bindPlan(m);
  tp::bindTrace(m);
  tp::bindSimulate(m);
  tp::bindBenchHooks(m);
}
