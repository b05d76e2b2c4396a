// The roadmap (guards, bridges, edges, guide paths as arrays) and tensegrone.roadmap(), which
// builds it as `tensegrone roadmap` does.
#include "common.hpp"
#include "tensegrone/io/enum_text.hpp"
#include "tensegrone/io/roadmap_json.hpp"
#include "tensegrone/planner/legs.hpp"
#include "tensegrone/roadmap/query.hpp"
#include "tensegrone/roadmap/roadmap.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::python {
namespace {

py::list polylines(const std::vector<RoadmapEdge>& edges) {
  py::list out;
  for (const auto& e : edges) out.append(vec3Array(e.polyline));
  return out;
}

/// The positions of the nodes of one kind.
Array nodesOf(const Roadmap& r, NodeKind kind) {
  std::vector<Vec3> p;
  for (const auto& n : r.nodes)
    if (n.kind == kind) p.push_back(n.position);
  return vec3Array(p);
}

}  // namespace

void bindRoadmap(py::module_& m) {
  py::class_<GuideLeg>(m, "GuideLeg", "One leg of a guide path, travelled in one mode")
      .def_property_readonly("mode",
                             [](const GuideLeg& l) { return std::string(toString(l.mode)); })
      .def_readonly("surface", &GuideLeg::surface, "GROUND, a top's id, or AIR for a flight")
      .def_property_readonly(
          "polyline", [](const GuideLeg& l) { return vec3Array(l.polyline); }, "(M, 3) float64")
      .def_readonly("cost", &GuideLeg::cost);

  py::class_<GuidePath>(m, "GuidePath", "A guide path of the roadmap (paper Sec. 3)")
      .def_readonly("graph", &GuidePath::graph, "joint, ground or air")
      .def_readonly("legs", &GuidePath::legs)
      .def_readonly("cost", &GuidePath::cost)
      .def_property_readonly(
          "nodes",
          [](const GuidePath& g) { return column<std::int32_t>(g.nodes, [](int i) { return i; }); },
          "roadmap node indices, start first: (K,) int32");

  py::class_<Roadmap, std::shared_ptr<Roadmap>>(m, "Roadmap", "Guards, bridges, edges, guide paths")
      .def_property_readonly(
          "positions",
          [](const Roadmap& r) {
            return vec3Array(gather(r.nodes, [](const RoadmapNode& n) { return n.position; }));
          },
          "(N, 3) float64; node 0 is the start, node 1 the goal")
      .def_property_readonly(
          "labels",
          [](const Roadmap& r) {
            return column<std::int32_t>(r.nodes, [](const RoadmapNode& n) { return n.label; });
          },
          "(N,) int32 surface of each node (AIR in the air)")
      .def_property_readonly("is_bridge",
                             [](const Roadmap& r) {
                               return column<bool>(r.nodes, [](const RoadmapNode& n) {
                                 return n.kind == NodeKind::kBridge;
                               });
                             })
      .def_property_readonly("guards",
                             [](const Roadmap& r) { return nodesOf(r, NodeKind::kGuard); })
      .def_property_readonly("bridges",
                             [](const Roadmap& r) { return nodesOf(r, NodeKind::kBridge); })
      .def_property_readonly(
          "edges",
          [](const Roadmap& r) {
            return pairColumns<std::int32_t>(r.edges, [](const RoadmapEdge& e) {
              return std::array<int, 2>{e.a, e.b};
            });
          },
          "(E, 2) int32 node indices")
      .def_property_readonly(
          "edge_costs",
          [](const Roadmap& r) {
            return pairColumns<double>(r.edges, [](const RoadmapEdge& e) {
              return std::array<double, 2>{e.cost, e.reverse_cost};
            });
          },
          "(E, 2) float64: energy a to b, b to a")
      .def_property_readonly(
          "edge_is_fly",
          [](const Roadmap& r) {
            return column<bool>(r.edges, [](const RoadmapEdge& e) { return e.mode == Mode::kFly; });
          })
      .def_property_readonly("edge_polylines", [](const Roadmap& r) { return polylines(r.edges); })
      .def_readonly("guide_paths", &Roadmap::guide_paths, "every graph's paths, cheapest first")
      .def_readonly("samples", &Roadmap::samples)
      .def_readonly("build_ms", &Roadmap::build_ms)
      .def_property_readonly("stopped_by",
                             [](const Roadmap& r) { return std::string(io::toText(r.stopped_by)); })
      .def(
          "to_json",
          [](const Roadmap& r, const std::string& name, std::uint64_t seed) {
            return io::writeRoadmapJson(r, name, seed);
          },
          py::arg("scenario_name"), py::arg("seed"), "tensegrone-roadmap/1 (docs/roadmap.md)");

  m.def(
      "roadmap",
      [](const Scenario& scenario, std::optional<std::uint64_t> seed,
         std::optional<double> time_limit_s) {
        checkOverrides(time_limit_s, std::nullopt);
        Scenario s = scenario;
        if (seed) s.planner.seed = *seed;
        if (time_limit_s) s.planner.time_limit_s = *time_limit_s;
        auto out = std::make_shared<Roadmap>();
        runInterruptible([&](const std::atomic<bool>& stop) {
          const world::World world(s.world);
          Rng rng(s.planner.seed);
          *out = roadmap::buildRoadmap(
              world,
              roadmap::queryOf(
                  s, world, planner::bodyFigures(Tensegrity(s.robot.tensegrity), s, s.start.face)),
              s.planner.roadmap, rng, limitWithStop(s.planner.time_limit_s, stop));
        });
        return out;
      },
      py::arg("scenario"), py::arg("seed") = py::none(), py::arg("time_limit_s") = py::none(),
      "Builds the roadmap and guide paths as `tensegrone roadmap` does");
}

}  // namespace tensegrone::python
