#pragma once
// Internal: a rolled path and its recovery from a search tree (stage 1 and stage 2 both keep their
// nodes as tree edges of one or more rolls).
#include <algorithm>
#include <string>
#include <vector>

#include "tensegrone/rolling/roll_space.hpp"

namespace tensegrone::rolling {

/// A rolled path: states one roll apart (start first) and the primitive that made each roll.
struct RolledPath {
  std::vector<PlanarState> states;
  std::vector<std::string> primitives;  ///< primitives[i] made states[i + 1]
  int rolls() const { return static_cast<int>(states.size()) - 1; }
};

/// The path from the root (node 0) to node `g` of a tree whose nodes hold `state`, `parent` (-1 at
/// the root), `edge` (the states after each roll from the parent) and `primitives` (one per roll).
template <class Node>
RolledPath pathTo(const std::vector<Node>& nodes, int g) {
  std::vector<int> chain;
  for (int i = g; i >= 0; i = nodes[i].parent) chain.push_back(i);
  std::reverse(chain.begin(), chain.end());
  RolledPath p;
  p.states.push_back(nodes[0].state);
  for (std::size_t k = 1; k < chain.size(); ++k) {
    const Node& n = nodes[chain[k]];
    p.states.insert(p.states.end(), n.edge.begin(), n.edge.end());
    p.primitives.insert(p.primitives.end(), n.primitives.begin(), n.primitives.end());
  }
  return p;
}

}  // namespace tensegrone::rolling
