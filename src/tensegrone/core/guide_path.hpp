#pragma once
// What the roadmap hands the planner: guide paths as legs with a mode each (paper Sec. 3).
#include <algorithm>
#include <string>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/core/status.hpp"

namespace tensegrone {

enum class Mode { kRoll, kFly };
const char* toString(Mode m);

/// One leg: a polyline travelled in one mode. A roll leg lies on `surface`; a fly leg has kAir and
/// runs from the takeoff point (on a surface) to the landing point (or the hover goal).
/// Switch points are where consecutive legs meet.
struct GuideLeg {
  Mode mode = Mode::kRoll;
  SurfaceId surface = kGround;
  std::vector<Vec3> polyline;  ///< pulled tight (roadmap/guide_shortening.hpp)
  double cost = 0.0;
  std::vector<Vec3> roadmap_polyline;  ///< the roadmap's own, before shortening (empty: the same)
};

struct GuidePath {
  std::string graph;  ///< "joint", "ground" or "air": the mode graph it was found in
  std::vector<GuideLeg> legs;
  double cost = 0.0;       ///< energy by the robot's model (Sec. 3 edge costs)
  std::vector<int> nodes;  ///< roadmap node indices along the path (start first)
};

/// The roadmap as plain data, for output and the viewer (Alg. 2-5).
enum class NodeKind { kGuard, kBridge };
struct RoadmapNode {
  Vec3 position = Vec3::Zero();
  SurfaceId label = kAir;
  NodeKind kind = NodeKind::kGuard;
};
struct RoadmapEdge {
  int a = 0;
  int b = 0;
  double cost = 0.0;          ///< energy from a to b
  double reverse_cost = 0.0;  ///< energy from b to a (takeoff, landing and climb are not symmetric)
  Mode mode = Mode::kRoll;    ///< kFly for air-air, takeoff and landing links
  std::vector<Vec3> polyline;  ///< from a to b (a takeoff link climbs vertically first)
};
/// Where the roadmap sampled: the whole bounds, or the horizontal corridor of the points within
/// `half_width` of the segment from `a` to `b` (start and goal, x y; the bounds' full height),
/// after `rounds` growths.
struct RoadmapRegion {
  bool whole_world = true;
  Vec2 a = Vec2::Zero();
  Vec2 b = Vec2::Zero();
  double half_width = 0.0;
  int rounds = 1;  ///< regions sampled, the last one included
  /// Distance in the plane from p to the segment ab.
  double distanceToAxis(const Vec2& p) const {
    const Vec2 d = b - a;
    const double len2 = d.squaredNorm();
    const double t = len2 > 0.0 ? std::clamp((p - a).dot(d) / len2, 0.0, 1.0) : 0.0;
    return (p - (a + t * d)).norm();
  }
  bool contains(const Vec2& p) const { return whole_world || distanceToAxis(p) <= half_width; }
};
struct Roadmap {
  std::vector<RoadmapNode> nodes;  ///< node 0 is the start, node 1 the goal
  std::vector<RoadmapEdge> edges;
  std::vector<GuidePath> guide_paths;  ///< all graphs' paths, cheapest first
  int samples = 0;
  double build_ms = 0.0;
  double search_ms = 0.0;  ///< guide-path search part of build_ms
  StopReason stopped_by =
      StopReason::kBudget;  ///< why sampling ended: budget, stall, deadline, stop
  RoadmapRegion region;     ///< the last region sampled
};

}  // namespace tensegrone
