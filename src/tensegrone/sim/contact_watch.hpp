#pragma once
// Contacts with obstacles a plan did not expect (docs/sim.md, docs/trace.md unexpected_contacts): a
// rod geom touching an obstacle, or the hull of the measured nodes reaching into one; the top the
// body rolls on is expected, nothing is in flight. Shared by the open-loop run and the closed-loop
// robot.
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tensegrone/core/trace.hpp"
#include "tensegrone/sim/body.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::world {
class World;
}

namespace tensegrone::sim {

class ContactWatch {
 public:
  /// `world` is the simulated world (indices of the contacts are its obstacles').
  ContactWatch(const SimBody& sim, const world::World& world, const Tensegrity& body)
      : sim_(sim), world_(world), body_(body) {}
  SurfaceId surface = kGround;  ///< the surface the present leg rolls on (its tops are expected)
  bool flying = false;
  /// Appends to `out` each contact that begins at this measurement (one that lasts is recorded
  /// once, until it ends).
  void check(const MeasuredPose& pose, const Nodes& nodes, std::vector<ContactRecord>& out);

 private:
  bool expected(int obstacle) const;
  const SimBody& sim_;
  const world::World& world_;
  const Tensegrity& body_;
  std::set<std::pair<int, std::string>> touching_;  // contacts already recorded, until they end
};

}  // namespace tensegrone::sim
