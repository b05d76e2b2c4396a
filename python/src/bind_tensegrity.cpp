// The six-bar tensegrity model: nodes, faces, rolls, resting poses (docs/tensegrity.md).
#include "common.hpp"
#include "tensegrone/core/pose.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::python {
namespace {

template <std::size_t N>
IntArray edgeArray(const std::array<Edge, N>& edges) {
  return pairColumns<std::int32_t>(edges, [](const Edge& e) { return e; });
}

/// A quaternion given as (w, x, y, z), normalized.
Quat quatOf(const InArray& q) {
  if (q.ndim() != 1 || q.shape(0) != 4) throw py::value_error("rotation must be (w, x, y, z)");
  const double* d = q.data();
  return Quat(d[0], d[1], d[2], d[3]).normalized();
}

FaceNodes faceOf(const std::array<int, 3>& f) { return FaceNodes{f[0], f[1], f[2]}; }

py::dict rollsDict(const Tensegrity& t) {
  const auto& rolls = t.rolls();
  py::dict d;
  d["from"] = column<std::int32_t>(rolls, [](const Roll& r) { return r.from; });
  d["to"] = column<std::int32_t>(rolls, [](const Roll& r) { return r.to; });
  d["edge"] = pairColumns<std::int32_t>(rolls, [](const Roll& r) { return r.edge; });
  d["kind"] = gather(rolls, [](const Roll& r) { return std::string(toString(r.kind)); });
  d["tip_angle"] = column<double>(rolls, [](const Roll& r) { return r.tip_angle; });
  d["travel"] = column<double>(rolls, [](const Roll& r) { return r.travel; });
  return d;
}

}  // namespace

void bindTensegrity(py::module_& m) {
  py::class_<Pose>(m, "Pose", "A resting pose: world node i = rotation * nodes_body[i] + center")
      .def(py::init([](SurfaceId surface, const std::array<int, 3>& face, const Vec3& center,
                       const InArray& rotation) {
             return Pose{surface, faceOf(face), center, quatOf(rotation)};
           }),
           py::arg("surface"), py::arg("face"), py::arg("center"), py::arg("rotation"))
      .def_readonly("surface", &Pose::surface)
      .def_property_readonly("face", [](const Pose& p) { return faceArray({p.face}).reshape({3}); })
      .def_readonly("center", &Pose::center)
      .def_property_readonly(
          "rotation", [](const Pose& p) { return quatArray(p.rotation); },
          "unit quaternion (w, x, y, z); scipy's Rotation wants (x, y, z, w)");

  py::class_<Tensegrity>(m, "Tensegrity", "The six-bar's rigid geometry (docs/tensegrity.md)")
      .def(py::init<double, double>(), py::arg("rod_length") = 0.8,
           py::arg("open_face_apex_deg") = 45.0)
      .def(py::init([](const Scenario& s) { return Tensegrity(s.robot.tensegrity); }),
           py::arg("scenario"))
      .def_property_readonly("rod_length", &Tensegrity::rodLength)
      .def_property_readonly("open_face_apex_deg", &Tensegrity::apexDeg)
      .def_property_readonly("rod_offset", &Tensegrity::rodOffset)
      .def_property_readonly("cable_length", &Tensegrity::cableLength)
      .def_property_readonly("bounding_radius", &Tensegrity::boundingRadius)
      .def_property_readonly(
          "nodes_body",
          [](const Tensegrity& t) {
            return vec3Array({t.nodesBody().begin(), t.nodesBody().end()});
          },
          "(12, 3) float64")
      .def_property_readonly(
          "faces", [](const Tensegrity& t) { return faceArray(t.faces()); },
          "(20, 3) int32, ascending triples")
      .def_property_readonly("rods",
                             [](const Tensegrity&) { return edgeArray(Tensegrity::rods()); })
      .def_property_readonly("cables",
                             [](const Tensegrity&) { return edgeArray(Tensegrity::cables()); })
      .def_property_readonly(
          "virtual_edges", [](const Tensegrity&) { return edgeArray(Tensegrity::virtualEdges()); })
      .def_property_readonly("closed",
                             [](const Tensegrity& t) {
                               py::array_t<bool> out(Tensegrity::kFaces);
                               for (int f = 0; f < Tensegrity::kFaces; ++f)
                                 out.mutable_at(f) = t.isClosed(f);
                               return out;
                             })
      .def_property_readonly("normals",
                             [](const Tensegrity& t) {
                               std::vector<Vec3> n;
                               for (int f = 0; f < Tensegrity::kFaces; ++f)
                                 n.push_back(t.outwardNormal(f));
                               return vec3Array(n);
                             })
      .def_property_readonly("centre_heights",
                             [](const Tensegrity& t) {
                               Array out(Tensegrity::kFaces);
                               for (int f = 0; f < Tensegrity::kFaces; ++f)
                                 out.mutable_at(f) = t.centreHeight(f);
                               return out;
                             })
      .def_property_readonly(
          "rolls", &rollsDict,
          "The 60 directed rolls: from, to, edge (int32), kind, tip_angle (rad), "
          "travel (m)")
      .def(
          "face_index",
          [](const Tensegrity& t, const std::array<int, 3>& f) { return t.faceIndex(faceOf(f)); },
          py::arg("face"), "Index of a face given in any node order; -1 when it is none")
      .def(
          "neighbours",
          [](const Tensegrity& t, int face) {
            if (face < 0 || face >= Tensegrity::kFaces) throw py::index_error("face index");
            py::list out;
            for (const Neighbour& n : t.neighbours(face))
              out.append(py::make_tuple(n.face, py::make_tuple(n.edge[0], n.edge[1])));
            return out;
          },
          py::arg("face"), "(face, edge) across the edge opposite each of the face's nodes")
      .def(
          "takeoff_faces",
          [](const Tensegrity& t, const Scenario& s) {
            return faceArray(t.takeoffFaces(s.robot.tensegrity));
          },
          py::arg("scenario"), "The scenario's takeoff faces: (K, 3) int32")
      .def(
          "resting_pose",
          [](const Tensegrity& t, const std::array<int, 3>& face, const Vec2& xy, double yaw_rad,
             double height, SurfaceId surface) {
            return t.restingPose(surface, height, faceOf(face), xy, yaw_rad);
          },
          py::arg("face"), py::arg("xy"), py::arg("yaw_rad") = 0.0, py::arg("height") = 0.0,
          py::arg("surface") = kGround)
      .def(
          "world_nodes",
          [](const Tensegrity& t, const Pose& p) {
            const auto n = t.worldNodes(p);
            return vec3Array({n.begin(), n.end()});
          },
          py::arg("pose"), "(12, 3) float64")
      .def(
          "roll",
          [](const Tensegrity& t, const Pose& p, int to_face) {
            if (!t.findRoll(t.faceIndex(p.face), to_face)) {
              throw py::value_error("to_face is not adjacent to the pose's face");
            }
            return t.roll(p, to_face);
          },
          py::arg("pose"), py::arg("to_face"), "The exact roll onto an adjacent face index")
      .def("yaw_of", &Tensegrity::yawOf, py::arg("pose"));
}

}  // namespace tensegrone::python
