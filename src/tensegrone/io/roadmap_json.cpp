#include "tensegrone/io/roadmap_json.hpp"

#include <nlohmann/json.hpp>

#include "tensegrone/io/enum_text.hpp"
#include "tensegrone/io/files.hpp"

namespace tensegrone::io {
namespace {

using Json = nlohmann::ordered_json;

Json point(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }

Json points(const std::vector<Vec3>& polyline) {
  Json out = Json::array();
  for (const Vec3& p : polyline) out.push_back(point(p));
  return out;
}

Json label(SurfaceId id) {
  if (id == kAir) return "air";
  if (id == kGround) return "ground";
  return id;
}

Json nodeJson(const RoadmapNode& n) {
  return {{"position", point(n.position)},
          {"label", label(n.label)},
          {"kind", n.kind == NodeKind::kGuard ? "guard" : "bridge"}};
}

Json edgeJson(const RoadmapEdge& e) {
  return {{"a", e.a},
          {"b", e.b},
          {"mode", toString(e.mode)},
          {"cost", e.cost},
          {"reverse_cost", e.reverse_cost},
          {"polyline", points(e.polyline)}};
}

Json pathJson(const GuidePath& g) {
  Json legs = Json::array();
  Json switches = Json::array();
  for (std::size_t i = 0; i < g.legs.size(); ++i) {
    const GuideLeg& l = g.legs[i];
    legs.push_back({{"mode", toString(l.mode)},
                    {"on", label(l.surface)},
                    {"cost", l.cost},
                    {"polyline", points(l.polyline)}});
    // The roadmap's polyline before it was pulled tight (docs/roadmap.md).
    if (!l.roadmap_polyline.empty()) legs.back()["roadmap_polyline"] = points(l.roadmap_polyline);
    if (i > 0 && !l.polyline.empty()) switches.push_back(point(l.polyline.front()));
  }
  return {{"graph", g.graph},
          {"cost", g.cost},
          {"nodes", g.nodes},
          {"switch_points", switches},
          {"legs", legs}};
}

/// Where sampling ran (docs/roadmap.md, Query region).
Json regionJson(const RoadmapRegion& r) {
  if (r.whole_world) return {{"shape", "world"}, {"rounds", r.rounds}};
  return {{"shape", "corridor"},
          {"ends", Json::array({Json::array({r.a.x(), r.a.y()}), Json::array({r.b.x(), r.b.y()})})},
          {"half_width", r.half_width},
          {"rounds", r.rounds}};
}

}  // namespace

std::string writeRoadmapJson(const Roadmap& roadmap, const std::string& scenario_name,
                             std::uint64_t seed) {
  Json nodes = Json::array();
  for (const RoadmapNode& n : roadmap.nodes) nodes.push_back(nodeJson(n));
  Json edges = Json::array();
  for (const RoadmapEdge& e : roadmap.edges) edges.push_back(edgeJson(e));
  Json paths = Json::array();
  for (const GuidePath& g : roadmap.guide_paths) paths.push_back(pathJson(g));
  const Json doc = {{"format", kRoadmapFormat},
                    {"scenario", scenario_name},
                    {"seed", seed},
                    {"samples", roadmap.samples},
                    {"stopped_by", toText(roadmap.stopped_by)},
                    {"region", regionJson(roadmap.region)},
                    {"timing_ms", {{"build", roadmap.build_ms}, {"search", roadmap.search_ms}}},
                    {"nodes", nodes},
                    {"edges", edges},
                    {"guide_paths", paths}};
  return doc.dump(2) + "\n";
}

void writeRoadmapFile(const std::string& path, const Roadmap& roadmap,
                      const std::string& scenario_name, std::uint64_t seed) {
  writeFileAtomically(path, writeRoadmapJson(roadmap, scenario_name, seed));
}

}  // namespace tensegrone::io
