// The endurance rule on rolling time (docs/verify.md, docs/energy.md "Endurance"). Flight time has
// its own rule, fly.max_flight_s (plan_check_fly.cpp).
#include "tensegrone/verify/detail/endurance_check.hpp"

#include "tensegrone/tensegrity/geometry.hpp"
#include "tensegrone/tensegrity/primitives.hpp"
#include "tensegrone/verify/detail/plan_checker.hpp"

namespace tensegrone::verify::detail {

double rollingTime(const Scenario& sc, const Plan& plan) {
  const auto& t = sc.robot.tensegrity;
  const Tensegrity geometry(t.rod_length, t.open_face_apex_deg);
  const PrimitiveLibrary library = PrimitiveLibrary::fromSpec(geometry, t);
  double total = 0.0;
  for (const Segment& s : plan.segments) {
    if (s.mode() != Mode::kRoll) continue;
    const auto& steps = s.roll().steps;
    for (std::size_t k = 1; k < steps.size(); ++k) {
      const int from = geometry.faceIndex(steps[k - 1].face),
                to = geometry.faceIndex(steps[k].face);
      // A step that is no roll onto a neighbour is the `roll.adjacent` rule's: priced at roll_s.
      const bool roll = from >= 0 && to >= 0 && adjacent(steps[k - 1].face, steps[k].face, nullptr);
      total += roll ? library.outcome(from, to).duration_s : t.roll_s;
    }
  }
  return total;
}

std::vector<Violation> checkEndurance(const Scenario& sc, const Plan& plan) {
  const double limit = sc.robot.energy.max_roll_s;
  if (!(limit > 0.0)) return {};
  const double rolled = rollingTime(sc, plan);
  if (rolled <= limit + 1e-9) return {};
  return {Violation{
      -1, -1, "roll.max_roll_s",
      "rolls last " + fmt(rolled) + " s in all, more than max_roll_s (" + fmt(limit) + " s)"}};
}

}  // namespace tensegrone::verify::detail
