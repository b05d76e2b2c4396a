#pragma once
// The six-bar's symmetries as node permutations (isometries of the node set that keep rods, cables
// and virtual edges): a roll's cable command maps onto every roll a symmetry maps it to.
#include <array>
#include <vector>

#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::sim {

struct Symmetry {
  std::array<int, Tensegrity::kNodes> node{};
  std::array<int, 24> cable_map{};
  int cable(int c) const { return cable_map[c]; }
  FaceNodes face(const FaceNodes& f) const;  ///< ascending
};

/// Every permutation of the nodes that preserves all pairwise distances (identity first).
std::vector<Symmetry> bodySymmetries(const Tensegrity& body);

}  // namespace tensegrone::sim
