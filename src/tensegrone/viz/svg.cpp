#include "tensegrone/viz/svg.hpp"

#include <algorithm>
#include <cstdio>
#include <sstream>

#include "tensegrone/world/shapes.hpp"
#include "tensegrone/world/world.hpp"

namespace tensegrone::viz {
namespace {

/// World xy to SVG pixels: x to the right, y up (SVG's y runs down).
class Canvas {
 public:
  Canvas(const Aabb& bounds, double width_px)
      : min_(bounds.min.head<2>()),
        max_(bounds.max.head<2>()),
        scale_((width_px - 2 * kMargin) / std::max(max_.x() - min_.x(), 1e-9)) {}

  static constexpr double kMargin = 20.0;
  static constexpr double kLegend = 170.0;
  double width() const { return (max_.x() - min_.x()) * scale_ + 2 * kMargin + kLegend; }
  double height() const { return (max_.y() - min_.y()) * scale_ + 2 * kMargin; }
  double scale() const { return scale_; }
  std::string xy(const Vec2& p) const {
    return num(kMargin + (p.x() - min_.x()) * scale_) + "," +
           num(kMargin + (max_.y() - p.y()) * scale_);
  }
  std::string xy(const Vec3& p) const { return xy(Vec2(p.head<2>())); }
  std::string points(const std::vector<Vec2>& ps) const {
    std::string s;
    for (const auto& p : ps) s += (s.empty() ? "" : " ") + xy(p);
    return s;
  }
  static std::string num(double v) {
    char buf[32];
    std::snprintf(buf, sizeof buf, "%.2f", v);
    return buf;
  }

 private:
  Vec2 min_, max_;
  double scale_;
};

std::vector<Vec2> boxCorners(const Obstacle& o) {
  const double c = std::cos(deg2rad(o.yaw_deg)), s = std::sin(deg2rad(o.yaw_deg));
  const Vec2 hx = Vec2(c, s) * (o.size.x() / 2), hy = Vec2(-s, c) * (o.size.y() / 2);
  const Vec2 m = o.center.head<2>();
  return {m - hx - hy, m + hx - hy, m + hx + hy, m - hx + hy};
}

/// The obstacle's footprint outline as an SVG element with the given attributes.
std::string outline(const Canvas& cv, const Obstacle& o, const std::string& attrs) {
  switch (o.type) {
    case ShapeType::kBox:
      return "<polygon points=\"" + cv.points(boxCorners(o)) + "\" " + attrs + "/>";
    case ShapeType::kPrism:
      return "<polygon points=\"" + cv.points(o.polygon) + "\" " + attrs + "/>";
    case ShapeType::kCylinder:
    case ShapeType::kSphere: {
      const std::string c = cv.xy(Vec2(o.center.head<2>()));
      const auto comma = c.find(',');
      return "<circle cx=\"" + c.substr(0, comma) + "\" cy=\"" + c.substr(comma + 1) + "\" r=\"" +
             Canvas::num(o.radius * cv.scale()) + "\" " + attrs + "/>";
    }
  }
  return "";
}

std::string circle(const Canvas& cv, const Vec3& p, double r_px, const std::string& attrs) {
  const std::string c = cv.xy(p);
  const auto comma = c.find(',');
  return "<circle cx=\"" + c.substr(0, comma) + "\" cy=\"" + c.substr(comma + 1) + "\" r=\"" +
         Canvas::num(r_px) + "\" " + attrs + "/>\n";
}

std::string diamond(const Canvas& cv, const Vec3& p, double r_px, const std::string& attrs) {
  const double k = r_px / cv.scale();
  const Vec2 m = p.head<2>();
  return "<polygon points=\"" +
         cv.points({m + Vec2(k, 0), m + Vec2(0, k), m - Vec2(k, 0), m - Vec2(0, k)}) + "\" " +
         attrs + "/>\n";
}

void drawWorld(std::ostream& out, const Canvas& cv, const world::World& world) {
  const Aabb& b = world.bounds();
  out << "<g id=\"world\">\n<rect data-kind=\"bounds\" x=\"" << Canvas::kMargin << "\" y=\""
      << Canvas::kMargin << "\" width=\"" << Canvas::num((b.max.x() - b.min.x()) * cv.scale())
      << "\" height=\"" << Canvas::num((b.max.y() - b.min.y()) * cv.scale()) << "\" fill=\""
      << (world.spec().ground_rollable ? "#dfe8f5" : "#eeeeee") << "\" stroke=\"#888\"/>\n";
  // Lower obstacles first, so that a taller one hides what it stands over.
  std::vector<int> order(world.shapes().size());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = static_cast<int>(i);
  auto top = [&](int i) { return world::boundingBox(world.shapes()[i]).max.z(); };
  std::stable_sort(order.begin(), order.end(), [&](int a, int c) { return top(a) < top(c); });
  for (int i : order) {
    const Obstacle& o = world.shapes()[i];
    out << outline(cv, o,
                   "data-kind=\"obstacle\" data-index=\"" + std::to_string(i) +
                       "\" fill=\"#9aa0a6\" stroke=\"#555\" stroke-width=\"1\"")
        << "\n";
    const SurfaceId s = world.surfaceOfObstacle(i);
    if (s != kAir)
      out << outline(cv, o,
                     "data-kind=\"top\" data-label=\"" + std::to_string(s) + "\" fill=\"" +
                         labelColour(s) + "\" fill-opacity=\"0.45\" stroke=\"none\"")
          << "\n";
  }
  out << "</g>\n";
}

void drawRoadmap(std::ostream& out, const Canvas& cv, const RoadmapDrawing& r) {
  out << "<g id=\"roadmap\">\n";
  for (const auto& e : r.edges) {
    const auto& a = r.nodes[e[0]];
    const auto& b = r.nodes[e[1]];
    const std::string colour = a.label == b.label ? labelColour(a.label) : "#ff9f1c";
    const std::string pa = cv.xy(a.position), pb = cv.xy(b.position);
    out << "<line data-kind=\"roadmap-edge\" x1=\"" << pa.substr(0, pa.find(',')) << "\" y1=\""
        << pa.substr(pa.find(',') + 1) << "\" x2=\"" << pb.substr(0, pb.find(',')) << "\" y2=\""
        << pb.substr(pb.find(',') + 1) << "\" stroke=\"" << colour
        << "\" stroke-opacity=\"0.6\" stroke-width=\"1\"/>\n";
  }
  for (const auto& n : r.nodes) {
    const std::string attrs =
        "fill=\"" + labelColour(n.label) + "\" stroke=\"#fff\" stroke-width=\"0.8\"";
    out << (n.bridge ? diamond(cv, n.position, 5, "data-kind=\"bridge\" " + attrs)
                     : circle(cv, n.position, 3.5, "data-kind=\"guard\" " + attrs));
  }
  // The cheapest only, as in the page: pulled tight, and dashed beside it as the roadmap found it
  // (docs/roadmap.md; nothing when the shortening changed no leg).
  const auto line = [&](const std::vector<Vec3>& path, const std::string& attrs) {
    std::vector<Vec2> pts;
    for (const auto& p : path) pts.push_back(p.head<2>());
    out << "<polyline " << attrs << " points=\"" << cv.points(pts) << "\" fill=\"none\"/>\n";
  };
  if (!r.guide_paths.empty())
    line(r.guide_paths[0],
         "data-kind=\"guide-path\" stroke=\"#ffb000\" stroke-width=\"2\" stroke-opacity=\"0.7\"");
  if (!r.roadmap_guide_paths.empty() && !r.roadmap_guide_paths[0].empty())
    line(r.roadmap_guide_paths[0],
         "data-kind=\"roadmap-guide\" stroke=\"#7b5800\" stroke-width=\"1.5\" "
         "stroke-dasharray=\"6 4\"");
  out << "</g>\n";
}

void drawPlan(std::ostream& out, const Canvas& cv, const Plan& plan, const RobotDrawing& robot) {
  out << "<g id=\"footprints\">\n";
  for (const auto& f : footprints(plan, robot)) {
    std::vector<Vec2> pts;
    for (const auto& c : f.corners) pts.push_back(c.head<2>());
    out << "<polygon data-kind=\"footprint\" class=\"" << (f.takeoff ? "takeoff" : "other")
        << "\" points=\"" << cv.points(pts) << "\" fill=\"" << (f.takeoff ? "#d62728" : "#1f77b4")
        << "\" fill-opacity=\"" << (f.takeoff ? "0.85" : "0.5")
        << "\" stroke=\"#1a1a1a\" stroke-width=\"0.6\"/>\n";
  }
  out << "</g>\n<g id=\"flight\">\n";
  for (const auto& seg : plan.segments) {
    if (seg.mode() != Mode::kFly) continue;
    std::vector<Vec2> path, control;
    for (const auto& s : seg.fly().samples) path.push_back(s.p.head<2>());
    for (const auto& q : seg.fly().control_points) control.push_back(q.head<2>());
    out << "<polyline data-kind=\"control-polygon\" points=\"" << cv.points(control)
        << "\" fill=\"none\" stroke=\"#222\" stroke-dasharray=\"4 3\" stroke-width=\"0.8\"/>\n";
    out << "<polyline data-kind=\"flight\" points=\"" << cv.points(path)
        << "\" fill=\"none\" stroke=\"#e4572e\" stroke-width=\"2.5\"/>\n";
    for (const auto& q : seg.fly().control_points)
      out << circle(cv, q, 2.2, "data-kind=\"control-point\" fill=\"#222\"");
  }
  out << "</g>\n";
}

void drawEnds(std::ostream& out, const Canvas& cv, const Scenario& sc) {
  const Vec3 s(sc.start.position.x(), sc.start.position.y(), 0.0);
  out << circle(cv, s, 6,
                "data-kind=\"start\" fill=\"#ffd400\" stroke=\"#333\" stroke-width=\"1.5\"");
  out << circle(cv, sc.goal.position, std::max(6.0, sc.goal.tolerance * cv.scale()),
                "data-kind=\"goal\" fill=\"none\" stroke=\"#333\" stroke-width=\"2\" "
                "stroke-dasharray=\"3 2\"");
}

void legendRow(std::ostream& out, double x, double& y, const std::string& swatch,
               const std::string& text) {
  out << "<g transform=\"translate(" << Canvas::num(x) << "," << Canvas::num(y) << ")\">" << swatch
      << "<text x=\"18\" y=\"9\">" << text << "</text></g>\n";
  y += 16;
}

constexpr int kLegendTops = 12;

void drawLegend(std::ostream& out, const Canvas& cv, const world::World& world) {
  const double x = cv.width() - Canvas::kLegend + 10;
  double y = Canvas::kMargin;
  out << "<g id=\"legend\" font-family=\"sans-serif\" font-size=\"11\" fill=\"#222\">\n";
  auto rect = [](const std::string& c) {
    return "<rect width=\"12\" height=\"10\" fill=\"" + c + "\"/>";
  };
  legendRow(out, x, y, rect(labelColour(kAir)), "air");
  if (world.spec().ground_rollable) legendRow(out, x, y, rect(labelColour(kGround)), "ground");
  // At most a dozen tops, as on the page (docs/viewer.md): a city's thousand would run off the
  // picture.
  int tops = 0;
  for (const auto& s : world.surfaces())
    if (s.id != kGround && ++tops <= kLegendTops)
      legendRow(out, x, y, rect(labelColour(s.id)), "top " + std::to_string(s.id));
  if (tops > kLegendTops)
    legendRow(out, x, y, "", "... " + std::to_string(tops - kLegendTops) + " more tops");
  legendRow(out, x, y, rect("#9aa0a6"), "obstacle");
  legendRow(out, x, y, "<circle cx=\"6\" cy=\"5\" r=\"3.5\" fill=\"#777\"/>", "guard");
  legendRow(out, x, y, "<polygon points=\"6,0 11,5 6,10 1,5\" fill=\"#777\"/>", "bridge");
  legendRow(out, x, y, rect("#d62728"), "takeoff face");
  legendRow(out, x, y, rect("#1f77b4"), "other contact face");
  legendRow(out, x, y, "<rect y=\"4\" width=\"12\" height=\"3\" fill=\"#e4572e\"/>", "flight");
  legendRow(out, x, y, "<circle cx=\"6\" cy=\"5\" r=\"2.2\" fill=\"#222\"/>", "control point");
  legendRow(out, x, y, "<rect y=\"4\" width=\"12\" height=\"3\" fill=\"#ffb000\"/>", "guide path");
  legendRow(out, x, y,
            "<line x1=\"0\" y1=\"5\" x2=\"12\" y2=\"5\" stroke=\"#7b5800\" stroke-width=\"1.5\" "
            "stroke-dasharray=\"3 2\"/>",
            "roadmap guide, before shortening");
  out << "</g>\n";
}

}  // namespace

std::string svgTopDown(const Scenario& scenario, const world::World& world,
                       const RobotDrawing& robot, const Plan* plan, const RoadmapDrawing* roadmap,
                       const SvgOptions& options) {
  const Canvas cv(world.bounds(), options.width_px);
  std::ostringstream out;
  out << "<svg xmlns=\"http://www.w3.org/2000/svg\" width=\"" << Canvas::num(cv.width())
      << "\" height=\"" << Canvas::num(cv.height()) << "\" viewBox=\"0 0 "
      << Canvas::num(cv.width()) << " " << Canvas::num(cv.height())
      << "\">\n<title>tensegrone: " << scenario.name << "</title>\n";
  drawWorld(out, cv, world);
  if (roadmap != nullptr) drawRoadmap(out, cv, *roadmap);
  if (plan != nullptr) drawPlan(out, cv, *plan, robot);
  drawEnds(out, cv, scenario);
  drawLegend(out, cv, world);
  out << "</svg>\n";
  return out.str();
}

}  // namespace tensegrone::viz
