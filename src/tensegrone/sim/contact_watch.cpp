#include "tensegrone/sim/contact_watch.hpp"

#include "tensegrone/world/world.hpp"

namespace tensegrone::sim {

bool ContactWatch::expected(int obstacle) const {
  return !flying && surface != kGround && world_.surfaceOfObstacle(obstacle) == surface;
}

void ContactWatch::check(const MeasuredPose& pose, const Nodes& nodes,
                         std::vector<ContactRecord>& out) {
  std::set<std::pair<int, std::string>> now;
  for (const RodContact& c : sim_.obstacleContacts())
    if (!expected(c.obstacle)) {
      const auto key = std::make_pair(c.obstacle, "rod " + std::to_string(c.rod));
      if (!touching_.count(key)) out.push_back({pose.t, c.obstacle, key.second, c.where});
      now.insert(key);
    }
  // The hull's edges (cables and virtual edges) against the world, near obstacles only.
  const SurfaceId ignore = flying ? kAir : surface;
  const double near = body_.boundingRadius() * 1.1;
  if (world_.signedDistanceUpTo(pose.center, near, ignore) < near) {
    const auto check = [&](const Edge& e) {
      if (world_.segmentClear(nodes[e[0]], nodes[e[1]], 0.0, ignore)) return;
      int k = -1;
      world_.signedDistance(0.5 * (nodes[e[0]] + nodes[e[1]]), ignore, &k);
      if (k < 0 || expected(k)) return;
      const auto key = std::make_pair(k, std::string("hull"));
      if (!touching_.count(key) && !now.count(key))
        out.push_back({pose.t, k, "hull", 0.5 * (nodes[e[0]] + nodes[e[1]])});
      now.insert(key);
    };
    for (const Edge& e : Tensegrity::cables()) check(e);
    for (const Edge& e : Tensegrity::virtualEdges()) check(e);
  }
  touching_ = std::move(now);
}

}  // namespace tensegrone::sim
