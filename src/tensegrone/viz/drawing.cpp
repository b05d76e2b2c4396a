#include "tensegrone/viz/drawing.hpp"

#include <algorithm>
#include <nlohmann/json.hpp>

#include "tensegrone/core/error.hpp"
#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/world/esdf.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::viz {
namespace {

using Json = nlohmann::json;

/// Collects the roadmap file's faults with their JSON paths.
class RoadmapReader {
 public:
  explicit RoadmapReader(std::string file) : file_(std::move(file)) {}

  void fault(const std::string& path, const std::string& message) {
    faults_.push_back(Fault{file_, 0, 0, path, message});
  }
  const std::vector<Fault>& faults() const { return faults_; }

  bool point(const Json& j, const std::string& path, Vec3& out) {
    if (!j.is_array() || j.size() != 3 || !j[0].is_number() || !j[1].is_number() ||
        !j[2].is_number()) {
      fault(path, "must be [x, y, z]");
      return false;
    }
    out = Vec3(j[0].get<double>(), j[1].get<double>(), j[2].get<double>());
    return true;
  }

  /// A label is "air", "ground" or a component's obstacle index.
  SurfaceId label(const Json& j, const std::string& path) {
    if (j.is_number_integer()) return j.get<int>();
    if (j == "air") return kAir;
    if (j == "ground") return kGround;
    fault(path, "must be \"air\", \"ground\" or an obstacle index");
    return kAir;
  }

  void node(const Json& j, const std::string& path, bool bridge_default, RoadmapDrawing& out) {
    RoadmapNodeDrawing n;
    n.bridge = bridge_default;
    const Json* pos = j.contains("position") ? &j["position"] : j.contains("p") ? &j["p"] : nullptr;
    if (!j.is_object() || pos == nullptr) return fault(path, "must be an object with a position");
    point(*pos, path + ".position", n.position);
    const char* label_key = j.contains("label") ? "label" : "on";
    if (j.contains(label_key)) n.label = label(j[label_key], path + "." + label_key);
    if (j.contains("kind")) n.bridge = j["kind"] == "bridge";
    out.nodes.push_back(n);
  }

  void edge(const Json& j, const std::string& path, RoadmapDrawing& out) {
    const Json a = j.is_array() && j.size() == 2 ? j[0]
                   : j.is_object()               ? j.value("a", Json())
                                                 : Json();
    const Json b = j.is_array() && j.size() == 2 ? j[1]
                   : j.is_object()               ? j.value("b", Json())
                                                 : Json();
    if (!a.is_number_integer() || !b.is_number_integer()) return fault(path, "must be {a, b}");
    out.edges.push_back({a.get<int>(), b.get<int>()});
  }

  void guidePath(const Json& j, const std::string& path, RoadmapDrawing& out) {
    std::vector<Vec3> line = joinedLegs(j, path, "polyline");
    std::vector<Vec3> roadmap = joinedLegs(j, path, "roadmap_polyline");
    const bool same =
        roadmap.size() == line.size() &&
        std::equal(line.begin(), line.end(), roadmap.begin(),
                   [](const Vec3& a, const Vec3& b) { return (a - b).norm() <= 1e-9; });
    out.guide_paths.push_back(std::move(line));
    out.roadmap_guide_paths.push_back(same ? std::vector<Vec3>{} : std::move(roadmap));
  }

  /// The legs' `key` polylines joined (a leg without `key` gives its `polyline`), repeated points
  /// kept once.
  std::vector<Vec3> joinedLegs(const Json& j, const std::string& path, const char* key) {
    std::vector<Vec3> line;
    const Json legs = j.is_object() ? j.value("legs", Json::array()) : Json::array();
    for (std::size_t l = 0; l < legs.size(); ++l) {
      if (!legs[l].is_object()) continue;
      const char* used = legs[l].contains(key) ? key : "polyline";
      const Json pts = legs[l].value(used, Json::array());
      for (std::size_t k = 0; k < pts.size(); ++k) {
        Vec3 p;
        if (!point(
                pts[k],
                path + ".legs[" + std::to_string(l) + "]." + used + "[" + std::to_string(k) + "]",
                p))
          continue;
        if (line.empty() || (line.back() - p).norm() > 1e-9) line.push_back(p);
      }
    }
    return line;
  }

  template <class F>
  void each(const Json& root, const char* key, F&& f) {
    if (!root.contains(key)) return;
    const Json& list = root[key];
    if (!list.is_array()) return fault(key, "must be a list");
    for (std::size_t i = 0; i < list.size(); ++i)
      f(list[i], std::string(key) + "[" + std::to_string(i) + "]");
  }

 private:
  std::string file_;
  std::vector<Fault> faults_;
};

std::vector<Vec3> planNodes(const Plan& plan, const RobotDrawing& robot) {
  return plan.robot.nodes_body.size() == 12 ? plan.robot.nodes_body : robot.nodes_body;
}

}  // namespace

RobotDrawing robotDrawing(const TensegritySpec& spec) {
  const Tensegrity body(spec);
  RobotDrawing d;
  d.nodes_body.assign(body.nodesBody().begin(), body.nodesBody().end());
  d.rods.assign(Tensegrity::rods().begin(), Tensegrity::rods().end());
  d.cables.assign(Tensegrity::cables().begin(), Tensegrity::cables().end());
  d.takeoff_faces = body.takeoffFaces(spec);
  d.roll_s = spec.roll_s;
  return d;
}

int RoadmapDrawing::guards() const {
  return static_cast<int>(
      std::count_if(nodes.begin(), nodes.end(), [](const auto& n) { return !n.bridge; }));
}
int RoadmapDrawing::bridges() const { return static_cast<int>(nodes.size()) - guards(); }

RoadmapDrawing parseRoadmapDrawing(const std::string& text, const std::string& file_label) {
  RoadmapDrawing out;
  if (text.empty()) return out;
  Json root;
  try {
    root = Json::parse(text);
  } catch (const Json::parse_error& e) {
    throw InputError(file_label + ": not JSON: " + e.what());
  }
  RoadmapReader r(file_label);
  if (!root.is_object())
    r.fault("", "must be an object");
  else {
    r.each(root, "nodes", [&](const Json& j, const std::string& p) { r.node(j, p, false, out); });
    r.each(root, "guards", [&](const Json& j, const std::string& p) { r.node(j, p, false, out); });
    r.each(root, "bridges", [&](const Json& j, const std::string& p) { r.node(j, p, true, out); });
    r.each(root, "edges", [&](const Json& j, const std::string& p) { r.edge(j, p, out); });
    r.each(root, "guide_paths",
           [&](const Json& j, const std::string& p) { r.guidePath(j, p, out); });
  }
  const int n = static_cast<int>(out.nodes.size());
  for (std::size_t i = 0; i < out.edges.size(); ++i) {
    const auto& e = out.edges[i];
    if (e[0] < 0 || e[0] >= n || e[1] < 0 || e[1] >= n)
      r.fault("edges[" + std::to_string(i) + "]", "names a node that does not exist");
  }
  if (!r.faults().empty()) throw InputError(r.faults());
  return out;
}

std::vector<Footprint> footprints(const Plan& plan, const RobotDrawing& robot) {
  const std::vector<Vec3> nodes = planNodes(plan, robot);
  const auto& takeoff =
      plan.robot.takeoff_faces.empty() ? robot.takeoff_faces : plan.robot.takeoff_faces;
  std::vector<Footprint> out;
  for (const auto& seg : plan.segments) {
    if (seg.mode() != Mode::kRoll) continue;
    for (const auto& st : seg.roll().steps) {
      Footprint f;
      for (int k = 0; k < 3; ++k) {
        const int node = st.face[k];
        if (node < 0 || node >= static_cast<int>(nodes.size()))
          throw InputError("plan: face node out of range");
        f.corners[k] = st.rotation * nodes[node] + st.center;
      }
      FaceNodes sorted = st.face;
      std::sort(sorted.begin(), sorted.end());
      f.takeoff = std::find(takeoff.begin(), takeoff.end(), sorted) != takeoff.end();
      out.push_back(f);
    }
  }
  return out;
}

PlanCounts countPlan(const Plan& plan) {
  PlanCounts c;
  for (const auto& seg : plan.segments) {
    if (seg.mode() == Mode::kRoll) {
      ++c.roll_segments;
      c.roll_steps += static_cast<int>(seg.roll().steps.size());
    } else {
      ++c.fly_segments;
      c.flight_samples += static_cast<int>(seg.fly().samples.size());
      c.control_points += static_cast<int>(seg.fly().control_points.size());
    }
  }
  return c;
}

EsdfSlice esdfSlice(const world::World& world, double z, int cells) {
  const Aabb& b = world.bounds();
  const Vec3 size = b.size();
  EsdfSlice s;
  s.z = z;
  s.resolution = std::max(size.x(), size.y()) / std::max(cells, 2);
  // The whole bounds' height, so that distances count obstacles above and below the slice too.
  const world::Esdf esdf(world, b, s.resolution);
  const Eigen::Vector3i dims = esdf.dims();
  const int k = std::clamp(esdf.voxelOf(Vec3(b.min.x(), b.min.y(), z)).z(), 0, dims.z() - 1);
  s.nx = dims.x();
  s.ny = dims.y();
  s.origin = esdf.origin().head<2>();
  s.distance.resize(static_cast<std::size_t>(s.nx) * s.ny);
  for (int j = 0; j < s.ny; ++j)
    for (int i = 0; i < s.nx; ++i)
      s.distance[static_cast<std::size_t>(j) * s.nx + i] =
          static_cast<float>(esdf.voxelDistance(Eigen::Vector3i(i, j, k)));
  return s;
}

double defaultSliceHeight(const Plan* plan, const Aabb& bounds) {
  std::vector<double> zs;
  if (plan != nullptr)
    for (const auto& seg : plan->segments)
      if (seg.mode() == Mode::kFly)
        for (const auto& x : seg.fly().samples) zs.push_back(x.p.z());
  double z = bounds.min.z() + 1.0;
  if (!zs.empty()) {
    std::sort(zs.begin(), zs.end());
    z = zs[zs.size() / 2];
  }
  return std::clamp(z, bounds.min.z(), bounds.max.z());
}

std::string labelColour(SurfaceId label) {
  static const char* const kTops[] = {"#2ca02c", "#9467bd", "#ff9f1c", "#17becf",
                                      "#bcbd22", "#8c564b", "#e377c2", "#7f7f7f"};
  if (label == kAir) return "#e4572e";
  if (label == kGround) return "#3b75c4";
  return kTops[static_cast<unsigned>(label) % 8];
}

}  // namespace tensegrone::viz
