#pragma once
// Placing obstacles at random while keeping a witness clear: polylines (or points) that every
// later obstacle's footprint keeps a distance from.
#include <functional>
#include <vector>

#include "tensegrone/core/math.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/core/scenario.hpp"

namespace tensegrone::generate {

class Layout {
 public:
  Layout(Scenario& s, Rng& rng) : s_(s), rng_(rng) {}

  /// Every obstacle added later keeps its footprint at least `half_width` from the polyline.
  void keepClear(std::vector<Vec2> polyline, double half_width);
  /// No later obstacle overlaps obstacle k's footprint, so its whole top stays free.
  void protectTop(int k);
  /// Adds up to `count` obstacles drawn by `draw`, skipping those that break a keep-clear rule
  /// (at most 50 draws per obstacle asked for).
  void scatter(int count, const std::function<Obstacle()>& draw);
  /// Adds a box with a rollable top, width in [wmin, wmax], height in [hmin, hmax], its centre at
  /// least `away` from the start. @pre the world has room for it
  const Obstacle& placePlateau(double wmin, double wmax, double hmin, double hmax, double away);

  /// A vertical cylinder from the ground to the ceiling, radius in [rmin, rmax], top none.
  Obstacle tree(double rmin, double rmax);
  /// A box (with yaw) or a star-shaped prism with a rollable top.
  Obstacle building(double wmin, double wmax, double hmin, double hmax);
  /// A random point on a box's top at least `margin` inside its edges.
  Vec2 pointOnTop(const Obstacle& box, double margin);

 private:
  struct KeepClear {
    std::vector<Vec2> polyline;
    double half_width = 0.0;
  };
  bool fits(const Obstacle& o) const;
  Vec2 randomCentre(double margin);
  Obstacle box(double wmin, double wmax, double hmin, double hmax);

  Scenario& s_;
  Rng& rng_;
  std::vector<KeepClear> keep_;
};

/// The footprint's centre and the radius of a circle around it that holds the whole footprint.
std::pair<Vec2, double> footprintCircle(const Obstacle& o);

}  // namespace tensegrone::generate
