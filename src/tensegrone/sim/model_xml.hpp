#pragma once
// The MuJoCo model as MJCF text (docs/sim.md, Model): the world's ground and obstacles, six rods
// with their end masses, 24 cables and the virtual-edge members as spatial tendons, the octocopter.
#include <array>
#include <string>
#include <vector>

#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/sim/rest_shape.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::sim {

/// Names in the model: rods "rod0".."rod5" (Tensegrity::rods() order), node sites "n0".."n11", the
/// octocopter "drone", obstacle k's geoms "o<k>" or "o<k>_<part>". The cables and virtual-edge
/// members are not MuJoCo tendons: SimBody applies their forces at the node sites each step.
struct ModelXml {
  std::string xml;
  std::vector<std::string> mesh_names;
  bool virtual_members = false;
};

/// The octocopter rides on this rod (4-5) and, in flight, is welded to its parallel partner
/// (10-11).
inline constexpr int kDroneRod = 2;
inline constexpr int kDronePartnerRod = 5;

ModelXml buildModelXml(const WorldSpec& world, const Tensegrity& body, const PhysicsSpec& physics,
                       const RestShape& rest, double ground_tilt_deg);

/// Ear clipping of a simple polygon (either orientation) into triangles of vertex indices.
std::vector<std::array<int, 3>> triangulate(const std::vector<Vec2>& polygon);

}  // namespace tensegrone::sim
