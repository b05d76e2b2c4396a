#include "tensegrone/sim/model_xml.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <sstream>

namespace tensegrone::sim {
namespace {

std::string num(double v) {
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.17g", v);
  return buf;
}
std::string vec(const Vec3& v) { return num(v.x()) + " " + num(v.y()) + " " + num(v.z()); }

// Collision classes: the body (contype 2, conaffinity 1) meets the world (1, 2) but neither meets
// itself: rods never touch in the shapes the planner uses, and skipping those pairs keeps the step
// cheap.
const char* kWorldGeom = " contype=\"1\" conaffinity=\"2\"";
const char* kBodyGeom = " contype=\"2\" conaffinity=\"1\"";

double cross(const Vec2& o, const Vec2& a, const Vec2& b) {
  return (a - o).x() * (b - o).y() - (a - o).y() * (b - o).x();
}

void worldGeoms(std::ostringstream& x, const WorldSpec& world, ModelXml& out) {
  x << "<geom name=\"ground\" type=\"plane\" size=\"0 0 1\" pos=\"0 0 " << num(world.bounds.min.z())
    << "\"" << kWorldGeom << "/>\n";
  for (std::size_t k = 0; k < world.obstacles.size(); ++k) {
    const Obstacle& o = world.obstacles[k];
    const std::string name = "o" + std::to_string(k);
    switch (o.type) {
      case ShapeType::kBox:
        x << "<geom name=\"" << name << "\" type=\"box\" pos=\"" << vec(o.center) << "\" size=\""
          << vec(0.5 * o.size) << "\" euler=\"0 0 " << num(o.yaw_deg * M_PI / 180.0) << "\""
          << kWorldGeom << "/>\n";
        break;
      case ShapeType::kSphere:
        x << "<geom name=\"" << name << "\" type=\"sphere\" pos=\"" << vec(o.center) << "\" size=\""
          << num(o.radius) << "\"" << kWorldGeom << "/>\n";
        break;
      case ShapeType::kCylinder:
        x << "<geom name=\"" << name << "\" type=\"cylinder\" pos=\""
          << vec(Vec3(o.center.x(), o.center.y(), 0.5 * (o.z_min + o.z_max))) << "\" size=\""
          << num(o.radius) << " " << num(0.5 * (o.z_max - o.z_min)) << "\"" << kWorldGeom << "/>\n";
        break;
      case ShapeType::kPrism: {
        // MuJoCo collides convex meshes only: one triangular prism per triangle of the polygon.
        const auto tris = triangulate(o.polygon);
        for (std::size_t t = 0; t < tris.size(); ++t) {
          const std::string part = name + "_" + std::to_string(t);
          out.mesh_names.push_back(part);
          x << "<geom name=\"" << part << "\" type=\"mesh\" mesh=\"" << part << "\"" << kWorldGeom
            << "/>\n";
        }
        break;
      }
    }
  }
}

void meshAssets(std::ostringstream& x, const WorldSpec& world) {
  for (std::size_t k = 0; k < world.obstacles.size(); ++k) {
    const Obstacle& o = world.obstacles[k];
    if (o.type != ShapeType::kPrism) continue;
    const auto tris = triangulate(o.polygon);
    for (std::size_t t = 0; t < tris.size(); ++t) {
      x << "<mesh name=\"o" << k << "_" << t << "\" vertex=\"";
      for (double z : {o.z_min, o.z_max})
        for (int i : tris[t]) x << vec(Vec3(o.polygon[i].x(), o.polygon[i].y(), z)) << " ";
      x << "\"/>\n";
    }
  }
}

}  // namespace

std::vector<std::array<int, 3>> triangulate(const std::vector<Vec2>& polygon) {
  std::vector<int> idx(polygon.size());
  for (std::size_t i = 0; i < idx.size(); ++i) idx[i] = static_cast<int>(i);
  double area = 0.0;
  for (std::size_t i = 0; i < polygon.size(); ++i)
    area += cross(Vec2::Zero(), polygon[i], polygon[(i + 1) % polygon.size()]);
  if (area < 0.0) std::reverse(idx.begin(), idx.end());  // counter-clockwise from here on
  std::vector<std::array<int, 3>> tris;
  while (idx.size() > 3) {
    const std::size_t n = idx.size();
    bool clipped = false;
    for (std::size_t i = 0; i < n && !clipped; ++i) {
      const int a = idx[(i + n - 1) % n], b = idx[i], c = idx[(i + 1) % n];
      if (cross(polygon[a], polygon[b], polygon[c]) <= 0.0) continue;  // reflex or flat corner
      bool inside = false;
      for (int p : idx) {
        if (p == a || p == b || p == c) continue;
        const Vec2& q = polygon[p];
        inside = cross(polygon[a], polygon[b], q) >= 0.0 &&
                 cross(polygon[b], polygon[c], q) >= 0.0 && cross(polygon[c], polygon[a], q) >= 0.0;
        if (inside) break;
      }
      if (inside) continue;
      tris.push_back({a, b, c});
      idx.erase(idx.begin() + static_cast<long>(i));
      clipped = true;
    }
    if (!clipped) break;  // degenerate (collinear) rest: leave it out
  }
  if (idx.size() == 3 && cross(polygon[idx[0]], polygon[idx[1]], polygon[idx[2]]) > 0.0)
    tris.push_back({idx[0], idx[1], idx[2]});
  return tris;
}

ModelXml buildModelXml(const WorldSpec& world, const Tensegrity& body, const PhysicsSpec& physics,
                       const RestShape& rest, double ground_tilt_deg) {
  ModelXml out;
  out.virtual_members = rest.virtual_members;
  const double tilt = ground_tilt_deg * M_PI / 180.0;
  std::ostringstream x;
  x << "<mujoco model=\"tensegrone\">\n<compiler angle=\"radian\"/>\n"
    // A tilted ground is a tilted gravity (about y): the ground stays the plane z = min z.
    << "<option timestep=\"" << num(physics.time_step_s) << "\" gravity=\""
    << vec(9.81 * Vec3(std::sin(tilt), 0.0, -std::cos(tilt)))
    << "\" integrator=\"Euler\" cone=\"pyramidal\" iterations=\"30\" solver=\"Newton\" "
       "jacobian=\"sparse\"/>\n"
    << "<size nconmax=\"400\" njmax=\"1600\"/>\n"
    << "<default><geom friction=\"" << num(physics.friction)
    << " 0.005 0.0001\" solref=\"0.01 1\"/></default>\n<asset>\n";
  meshAssets(x, world);
  x << "</asset>\n<worldbody>\n";
  worldGeoms(x, world, out);
  const auto& nodes = body.nodesBody();
  const auto& rods = Tensegrity::rods();
  const double r = physics.rod_radius_m;
  for (std::size_t i = 0; i < rods.size(); ++i) {
    const Vec3 a = nodes[rods[i][0]], b = nodes[rods[i][1]], c = 0.5 * (a + b);
    // The rod's frame: its centre, axes parallel to the body frame (so qpos quat = body rotation).
    // Tube and end masses as one inertia (fewer geoms, a cheaper step): a thin cylinder plus two
    // solid spheres of the tube's radius at the ends.
    const Vec3 u = (b - a).normalized();
    const double mr = physics.rod_mass_kg, me = physics.end_mass_kg, h = 0.5 * (b - a).norm();
    const double axial = 0.5 * mr * r * r + 2.0 * 0.4 * me * r * r;
    const double across =
        mr * ((2.0 * h) * (2.0 * h) / 12.0 + r * r / 4.0) + 2.0 * me * (h * h + 0.4 * r * r);
    const Mat3 inertia =
        across * (Mat3::Identity() - u * u.transpose()) + axial * u * u.transpose();
    x << "<body name=\"rod" << i << "\" pos=\"" << vec(c) << "\">\n<freejoint/>\n"
      << "<inertial pos=\"0 0 0\" mass=\"" << num(mr + 2.0 * me) << "\" fullinertia=\""
      << num(inertia(0, 0)) << " " << num(inertia(1, 1)) << " " << num(inertia(2, 2)) << " "
      << num(inertia(0, 1)) << " " << num(inertia(0, 2)) << " " << num(inertia(1, 2)) << "\"/>\n"
      << "<geom name=\"rod" << i << "\" type=\"capsule\" fromto=\"" << vec(a - c) << " "
      << vec(b - c) << "\" size=\"" << num(r) << "\" mass=\"0\"" << kBodyGeom << "/>\n";
    for (int e = 0; e < 2; ++e) {
      const int n = rods[i][e];
      x << "<site name=\"n" << n << "\" pos=\"" << vec(nodes[n] - c) << "\"/>\n";
    }
    if (static_cast<int>(i) == kDroneRod) {
      // The octocopter at the body's centre, fixed to this rod; its inertia about its own axes.
      x << "<body name=\"drone\" pos=\"" << vec(-c) << "\">\n<inertial pos=\"0 0 0\" mass=\""
        << num(physics.drone_mass_kg) << "\" diaginertia=\"" << vec(physics.drone_inertia_kgm2)
        << "\"/>\n</body>\n";
    }
    x << "</body>\n";
  }
  x << "</worldbody>\n<equality>\n<weld name=\"merge\" body1=\"drone\" body2=\"rod"
    << kDronePartnerRod << "\" active=\"false\"/>\n</equality>\n</mujoco>\n";
  out.xml = x.str();
  return out;
}

}  // namespace tensegrone::sim
