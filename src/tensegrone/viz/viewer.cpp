#include "tensegrone/viz/viewer.hpp"

#include <algorithm>
#include <cmath>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/viz/bundle.hpp"
#include "tensegrone/viz/trace_view.hpp"
#include "tensegrone/world/map_surfaces.hpp"
#include "tensegrone/world/occupancy_map.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::viz {
namespace {

using Json = nlohmann::ordered_json;

Json vec(const Vec3& v) { return Json::array({v.x(), v.y(), v.z()}); }
Json vec2(const Vec2& v) { return Json::array({v.x(), v.y()}); }
Json surfaceId(SurfaceId id) {
  return id == kGround ? Json("ground") : id == kAir ? Json("air") : Json(id);
}

/// Rounded to the millimetre: the page's obstacles are drawn, not computed with.
double mm(double v) { return std::round(v * 1e3) / 1e3; }
void push(Json& list, std::initializer_list<double> values) {
  for (double v : values) list.push_back(mm(v));
}

/// The obstacles as compact numeric arrays per shape (docs/viewer.md): `index` in the scenario,
/// the shape's numbers flattened, and `surface` (the top's label, or null): a 50,000-obstacle
/// world then costs bytes per number, not a JSON object per obstacle.
Json obstaclesJson(const world::World& world) {
  Json boxes = {{"index", Json::array()},
                {"center", Json::array()},
                {"size", Json::array()},
                {"yaw_deg", Json::array()},
                {"surface", Json::array()}};
  Json cylinders = {{"index", Json::array()},
                    {"center", Json::array()},
                    {"radius", Json::array()},
                    {"z", Json::array()},
                    {"surface", Json::array()}};
  Json spheres = {{"index", Json::array()}, {"center", Json::array()}, {"radius", Json::array()}};
  Json prisms = {{"index", Json::array()},
                 {"start", Json::array()},
                 {"xy", Json::array()},
                 {"z", Json::array()},
                 {"surface", Json::array()}};
  const auto& all = world.shapes();
  for (int i = 0; i < static_cast<int>(all.size()); ++i) {
    const Obstacle& o = all[i];
    const SurfaceId s = world.surfaceOfObstacle(i);
    const Json surface = s == kAir ? Json(nullptr) : Json(s);
    switch (o.type) {
      case ShapeType::kBox:
        boxes["index"].push_back(i);
        push(boxes["center"], {o.center.x(), o.center.y(), o.center.z()});
        push(boxes["size"], {o.size.x(), o.size.y(), o.size.z()});
        boxes["yaw_deg"].push_back(mm(o.yaw_deg));
        boxes["surface"].push_back(surface);
        break;
      case ShapeType::kCylinder:
        cylinders["index"].push_back(i);
        push(cylinders["center"], {o.center.x(), o.center.y()});
        cylinders["radius"].push_back(mm(o.radius));
        push(cylinders["z"], {o.z_min, o.z_max});
        cylinders["surface"].push_back(surface);
        break;
      case ShapeType::kPrism:  // polygon k's corners are xy[2 start[k]] .. xy[2 start[k+1]]
        prisms["index"].push_back(i);
        prisms["start"].push_back(prisms["xy"].size() / 2);
        for (const auto& p : o.polygon) push(prisms["xy"], {p.x(), p.y()});
        push(prisms["z"], {o.z_min, o.z_max});
        prisms["surface"].push_back(surface);
        break;
      case ShapeType::kSphere:
        spheres["index"].push_back(i);
        push(spheres["center"], {o.center.x(), o.center.y(), o.center.z()});
        spheres["radius"].push_back(mm(o.radius));
        break;
    }
  }
  prisms["start"].push_back(prisms["xy"].size() / 2);
  return {{"count", all.size()},
          {"boxes", boxes},
          {"cylinders", cylinders},
          {"spheres", spheres},
          {"prisms", prisms}};
}

Json robotJson(const RobotDrawing& r) {
  Json nodes = Json::array(), rods = Json::array(), cables = Json::array(), faces = Json::array();
  for (const auto& n : r.nodes_body) nodes.push_back(vec(n));
  for (const auto& e : r.rods) rods.push_back({e[0], e[1]});
  for (const auto& e : r.cables) cables.push_back({e[0], e[1]});
  for (const auto& f : r.takeoff_faces) faces.push_back({f[0], f[1], f[2]});
  return {{"nodes_body", nodes},
          {"rods", rods},
          {"cables", cables},
          {"takeoff_faces", faces},
          {"roll_s", r.roll_s}};
}

Json esdfJson(const EsdfSlice& s) {
  Json d = Json::array();
  // Centimetres are plenty for a picture and keep the page small.
  for (float v : s.distance) d.push_back(std::round(static_cast<double>(v) * 100.0) / 100.0);
  return {{"z", s.z},
          {"origin", vec2(s.origin)},
          {"resolution", s.resolution},
          {"nx", s.nx},
          {"ny", s.ny},
          {"distance", d}};
}

/// The start and goal; the start also as its resting pose, where the robot stands without a plan.
Json endsJson(const Scenario& sc, const world::World& world) {
  const auto& st = sc.start;
  const auto& g = sc.goal;
  Json start = {{"position", vec2(st.position)},
                {"on", surfaceId(st.on)},
                {"face", {st.face[0], st.face[1], st.face[2]}},
                {"yaw_deg", st.yaw_deg}};
  const world::Surface* support = world.surface(st.on);
  const double height = support != nullptr ? support->height : world.groundHeight();
  const Pose pose = Tensegrity(sc.robot.tensegrity)
                        .restingPose(st.on, height, st.face, st.position, deg2rad(st.yaw_deg));
  const Quat& q = pose.rotation;
  start["pose"] = {{"center", vec(pose.center)}, {"rotation", {q.w(), q.x(), q.y(), q.z()}}};
  Json goal = {{"position", vec(g.position)}, {"on", surfaceId(g.on)}, {"tolerance", g.tolerance}};
  return {{"start", start}, {"goal", goal}};
}

/// A map world's cells (docs/viewer.md, Maps): the occupied cells above the ground's layer as runs
/// along x (`runs`: i, j, k, length; `top`: each run's upper face, a top's cells capped at its
/// height), and the surfaces found as runs of columns (`columns`: i, j, length) per surface.
/// Unknown space is not drawn (under `unknown: occupied` it would hide the scene: the sky above a
/// scan).
Json mapJson(const world::World& world) {
  const world::OccupancyMap& m = *world.map();
  const Eigen::Vector3i d = m.dims();
  Json runs = Json::array(), top = Json::array();
  std::size_t cells = 0;
  for (int k = 1; k < d.z(); ++k)
    for (int j = 0; j < d.y(); ++j)
      for (int i = 0; i < d.x(); ++i) {
        if (m.state(i, j, k) != world::CellState::kOccupied) continue;
        const double z1 = m.blockedBox(i, j, k).max.z();
        int end = i;
        while (end + 1 < d.x() && m.state(end + 1, j, k) == world::CellState::kOccupied &&
               m.blockedBox(end + 1, j, k).max.z() == z1)
          ++end;
        runs.insert(runs.end(), {i, j, k, end - i + 1});
        top.push_back(mm(z1));
        cells += static_cast<std::size_t>(end - i + 1);
        i = end;
      }
  Json surfaces = {{"id", Json::array()},
                   {"height", Json::array()},
                   {"start", Json::array()},
                   {"columns", Json::array()}};
  for (const world::MapSurface& s : world.mapSurfaces()) {
    surfaces["id"].push_back(surfaceId(s.id == kGround ? kGround : kMapSurfaceBase + s.id));
    surfaces["height"].push_back(mm(s.height));
    surfaces["start"].push_back(surfaces["columns"].size() / 3);
    std::vector<int> cols = s.cells;
    std::sort(cols.begin(), cols.end());
    for (std::size_t a = 0; a < cols.size();) {
      std::size_t b = a;
      while (b + 1 < cols.size() && cols[b + 1] == cols[b] + 1 && cols[b + 1] % d.x() != 0) ++b;
      surfaces["columns"].insert(surfaces["columns"].end(),
                                 {cols[a] % d.x(), cols[a] / d.x(), static_cast<int>(b - a + 1)});
      a = b + 1;
    }
  }
  surfaces["start"].push_back(surfaces["columns"].size() / 3);
  return {{"resolution", m.resolution()},
          {"origin", vec(m.origin())},
          {"dims", {d.x(), d.y(), d.z()}},
          {"cells", cells},
          {"runs", runs},
          {"top", top},
          {"surfaces", surfaces}};
}

const char* const kPageHead = R"(<!doctype html>
<html lang="en"><head><meta charset="utf-8">
<meta http-equiv="Content-Security-Policy" content="default-src 'none'; script-src 'unsafe-inline'; style-src 'unsafe-inline'; img-src data: blob:">
<meta name="viewport" content="width=device-width, initial-scale=1">
<meta name="generator" content="tensegrone view">
<script>window.__tgErrors=[];addEventListener('error',function(e){__tgErrors.push('error: '+e.message)});addEventListener('unhandledrejection',function(e){__tgErrors.push('rejection: '+e.reason)});document.addEventListener('securitypolicyviolation',function(e){__tgErrors.push('blocked: '+e.blockedURI)});(function(){var f=console.error;console.error=function(){__tgErrors.push('console: '+Array.prototype.join.call(arguments,' '));f.apply(console,arguments)}})();</script>
)";

std::string escapeHtml(const std::string& s) {
  std::string out;
  for (char c : s) {
    if (c == '<')
      out += "&lt;";
    else if (c == '>')
      out += "&gt;";
    else if (c == '&')
      out += "&amp;";
    else
      out += c;
  }
  return out;
}

std::string dataScript(const char* id, const std::string& json) {
  return std::string("<script type=\"application/json\" id=\"") + id + "\">" +
         scriptSafeJson(json) + "</script>\n";
}

}  // namespace

std::string scriptSafeJson(const std::string& json) {
  std::string out;
  out.reserve(json.size());
  for (char c : json) {
    if (c == '<')
      out += "\\u003c";
    else
      out += c;
  }
  return out;
}

std::string sceneJson(const Scenario& scenario, const world::World& world,
                      const RobotDrawing& robot, double esdf_z, int esdf_cells) {
  // Compact too: surface k owns obstacles[start[k]] .. obstacles[start[k+1]].
  Json surfaces = {{"id", Json::array()},
                   {"height", Json::array()},
                   {"area", Json::array()},
                   {"start", Json::array()},
                   {"obstacles", Json::array()}};
  for (const auto& s : world.surfaces()) {
    surfaces["id"].push_back(surfaceId(s.id));
    surfaces["height"].push_back(mm(s.height));
    surfaces["area"].push_back(std::round(s.area * 100.0) / 100.0);
    surfaces["start"].push_back(surfaces["obstacles"].size());
    for (int o : s.obstacles) surfaces["obstacles"].push_back(o);
  }
  surfaces["start"].push_back(surfaces["obstacles"].size());
  const Aabb& b = world.bounds();
  Json scene = {{"format", "tensegrone-view/2"},
                {"name", scenario.name},
                {"three", viewerThreeVersion()},
                {"bounds", {{"min", vec(b.min)}, {"max", vec(b.max)}}},
                {"ground_rollable", world.spec().ground_rollable},
                {"obstacles", obstaclesJson(world)},
                {"surfaces", surfaces},
                {"robot", robotJson(robot)},
                {"esdf", esdfJson(esdfSlice(world, esdf_z, esdf_cells))}};
  if (world.map() != nullptr) scene["map"] = mapJson(world);
  scene.update(endsJson(scenario, world));
  return scene.dump();
}

std::string viewerHtml(const Scenario& scenario, const world::World& world,
                       const RobotDrawing& robot, const std::string& plan_json,
                       const std::string& roadmap_json, const ViewOptions& options) {
  const std::string bundle = viewerBundle();
  if (bundle.empty()) throw std::runtime_error("this build has no viewer bundle (npm was missing)");
  std::optional<Plan> plan;
  if (!plan_json.empty()) plan = io::parsePlanJson(plan_json, "plan");  // refuse a malformed plan
  parseRoadmapDrawing(roadmap_json, "roadmap");                         // likewise the roadmap
  const double z = options.esdf_z ? *options.esdf_z
                                  : defaultSliceHeight(plan ? &*plan : nullptr, world.bounds());
  std::string html = kPageHead;
  html += "<title>tensegrone view: " + escapeHtml(scenario.name) + "</title>\n</head><body>\n";
  html += dataScript("tg-scene", sceneJson(scenario, world, robot, z, options.esdf_cells));
  html += dataScript("tg-plan", plan_json.empty() ? "null" : plan_json);
  html += dataScript("tg-roadmap", roadmap_json.empty() ? "null" : roadmap_json);
  html += dataScript("tg-trace",
                     options.trace != nullptr
                         ? traceViewJson(*options.trace, options.run, scenario, options.trace_label)
                         : "null");
  html += "<script>" + bundle + "</script>\n</body></html>\n";
  return html;
}

}  // namespace tensegrone::viz
