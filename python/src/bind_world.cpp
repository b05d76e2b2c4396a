// The world's queries, vectorized over numpy arrays (the loops run without the GIL), and the ESDF
// of a region.
#include "common.hpp"
#include "tensegrone/world/esdf.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::python {
namespace {

using world::Esdf;
using world::World;

/// out[i] = f(point i) for an (N, 3) array (a scalar for a (3,) array).
template <class T, class F>
py::object mapPoints(const InArray& points, const char* what, F&& f) {
  const py::ssize_t n = pointCount(points, what);
  py::array_t<T> out(n);
  T* o = out.mutable_data();
  const double* p = points.data();
  {
    py::gil_scoped_release nogil;
    for (py::ssize_t i = 0; i < n; ++i) o[i] = f(Vec3(p[3 * i], p[3 * i + 1], p[3 * i + 2]));
  }
  if (points.ndim() == 1) return py::cast(o[0]);
  return std::move(out);
}

py::dict surfaceDict(const world::Surface& s) {
  py::dict d;
  d["id"] = s.id;
  d["height"] = s.height;
  d["obstacles"] = s.obstacles;
  d["area"] = s.area;
  d["box"] = vec3Array({s.box.min, s.box.max});
  return d;
}

}  // namespace

void bindWorld(py::module_& m) {
  py::class_<World>(m, "World", "The scenario's world: exact distance and segment queries")
      .def(py::init([](const Scenario& s) { return World(s.world); }), py::arg("scenario"))
      .def_property_readonly("bounds",
                             [](const World& w) {
                               return vec3Array({w.bounds().min, w.bounds().max});
                             })
      .def_property_readonly("surfaces",
                             [](const World& w) {
                               py::list out;
                               for (const auto& s : w.surfaces()) out.append(surfaceDict(s));
                               return out;
                             })
      .def(
          "signed_distance",
          [](const World& w, const InArray& points, SurfaceId ignore) {
            return mapPoints<double>(points, "points",
                                     [&](const Vec3& p) { return w.signedDistance(p, ignore); });
          },
          py::arg("points"), py::arg("ignore") = kAir,
          "Exact signed distance (m, negative inside) to the nearest obstacle for each of (N, 3) "
          "points: (N,) float64; +inf without obstacles")
      .def(
          "nearest_obstacle",
          [](const World& w, const InArray& points, SurfaceId ignore) {
            return mapPoints<std::int32_t>(points, "points", [&](const Vec3& p) {
              int k = -1;
              w.signedDistance(p, ignore, &k);
              return static_cast<std::int32_t>(k);
            });
          },
          py::arg("points"), py::arg("ignore") = kAir,
          "Index of the nearest obstacle for each point: (N,) int32 (-1 without obstacles)")
      .def(
          "segment_clear",
          [](const World& w, const InArray& a, const InArray& b, double clearance,
             SurfaceId ignore) -> py::object {
            const py::ssize_t n = pointCount(a, "a");
            if (pointCount(b, "b") != n || a.ndim() != b.ndim()) {
              throw py::value_error("a and b must have the same shape");
            }
            py::array_t<bool> out(n);
            bool* o = out.mutable_data();
            const double* pa = a.data();
            const double* pb = b.data();
            {
              py::gil_scoped_release nogil;
              for (py::ssize_t i = 0; i < n; ++i) {
                o[i] = w.segmentClear(Vec3(pa[3 * i], pa[3 * i + 1], pa[3 * i + 2]),
                                      Vec3(pb[3 * i], pb[3 * i + 1], pb[3 * i + 2]), clearance,
                                      ignore);
              }
            }
            if (a.ndim() == 1) return py::cast(o[0]);
            return std::move(out);
          },
          py::arg("a"), py::arg("b"), py::arg("clearance") = 0.0, py::arg("ignore") = kAir,
          "For each segment a[i]-b[i]: True when it keeps `clearance` from every obstacle: (N,) "
          "bool")
      .def(
          "surface_at",
          [](const World& w, const InArray& points, double tol) {
            return mapPoints<std::int32_t>(points, "points",
                                           [&](const Vec3& p) { return w.surfaceAt(p, tol); });
          },
          py::arg("points"), py::arg("tol") = 1e-6,
          "The surface each point rests on (GROUND, a top's id, or AIR): (N,) int32")
      .def(
          "esdf",
          [](const World& w, const Vec3& lo, const Vec3& hi, double resolution) {
            if (!(resolution > 0.0)) throw py::value_error("resolution must be > 0");
            if (!((hi - lo).array() > 0.0).all())
              throw py::value_error("need region_max > region_min");
            py::gil_scoped_release nogil;
            return Esdf(w, Aabb{lo, hi}, resolution);
          },
          py::arg("region_min"), py::arg("region_max"), py::arg("resolution"),
          "The signed distance field of the region's voxels (docs/python.md)");

  py::class_<Esdf>(m, "Esdf", "Voxel signed distance field (negative inside obstacles)")
      .def_property_readonly("origin", &Esdf::origin)
      .def_property_readonly("resolution", &Esdf::resolution)
      .def_property_readonly("dims", [](const Esdf& e) { return Eigen::Vector3i(e.dims()); })
      .def_property_readonly(
          "values",
          [](const Esdf& e) {
            const auto d = e.dims();
            // values[i, j, k] is voxel (i, j, k), centred at origin + (i + 0.5, j + 0.5, k + 0.5)
            // res.
            py::array_t<double, py::array::f_style> out({d.x(), d.y(), d.z()});
            double* o = out.mutable_data();
            for (int k = 0; k < d.z(); ++k)
              for (int j = 0; j < d.y(); ++j)
                for (int i = 0; i < d.x(); ++i) o[e.index(i, j, k)] = e.voxelDistance({i, j, k});
            return out;
          },
          "(nx, ny, nz) float64, values[i, j, k] at origin + (i + 0.5, j + 0.5, k + 0.5) * "
          "resolution")
      .def(
          "distance",
          [](const Esdf& e, const InArray& points) {
            return mapPoints<double>(points, "points",
                                     [&](const Vec3& p) { return e.distance(p); });
          },
          py::arg("points"), "Trilinear interpolation between voxel centres: (N,) float64");
}

}  // namespace tensegrone::python
