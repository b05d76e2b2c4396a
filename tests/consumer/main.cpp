// A downstream program built against the installed tensegrone package.
#include <cstdio>

#include "tensegrone/core/random.hpp"
#include "tensegrone/core/scenario.hpp"

int main() {
  tensegrone::Scenario s;
  tensegrone::Rng rng(s.planner.seed);
  const double u = rng.uniform01();
  if (!(u >= 0.0 && u < 1.0) || s.robot.tensegrity.rod_length != 0.8) {
    std::puts("consumer: unexpected values from the installed library");
    return 1;
  }
  std::puts("consumer: linked tensegrone::tensegrone");
  return 0;
}
