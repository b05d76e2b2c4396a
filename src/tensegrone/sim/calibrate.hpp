#pragma once
// Calibrating primitive outcomes in simulation (tensegrone calibrate, docs/sim.md): each roll of
// the gait table from rest on its face on flat ground, sampled in perturbed worlds, its outcome
// stated in the frame of docs/primitives.md and averaged.
#include <functional>
#include <string>
#include <vector>

#include "tensegrone/core/physics.hpp"
#include "tensegrone/core/scenario.hpp"
#include "tensegrone/io/calibration_json.hpp"
#include "tensegrone/sim/perturb.hpp"
#include "tensegrone/sim/simulator.hpp"

namespace tensegrone::sim {

/// One execution of a roll from rest on `roll.from` (at the origin, yaw 0).
struct RollSample {
  bool landed = false;               ///< at rest on roll.to at the end
  Vec2 displacement = Vec2::Zero();  ///< the centre's move in the from-face's frame (m)
  double yaw_change_deg = 0.0;       ///< measured yaw after minus before, in (-180, 180]
  double duration_s = 0.0;           ///< from the command to at rest
  std::string reason;                ///< why it did not land ("" when it did)
  bool arrived = false;              ///< it started after a roll onto roll.from
};

/// Executes one roll in MuJoCo on flat ground (tilted by settings.ground_tilt_deg). With `arrive`
/// (a command onto roll.from), the body first rolls onto roll.from by it, from rest on its face,
/// and the sample starts from there, still: the state a plan's roll starts from (a body settled
/// from the rigid pose can rest in another shape). When `arrive` does not land on roll.from, the
/// sample starts from rest on roll.from placed (RollSample::arrived false).
/// A damaged body: cables broken (no force) or stuck (rest length held at the rest shape's), in
/// place from the start of every sample (docs/sim.md, Calibrating a damaged body).
struct BodyFaults {
  std::vector<int> broken, stuck;  ///< cable indices 0..23 (docs/tensegrity.md)
  bool empty() const { return broken.empty() && stuck.empty(); }
};

RollSample sampleRoll(const Scenario& scenario, const GaitRoll& roll, const RunSettings& settings,
                      const GaitRoll* arrive = nullptr, const BodyFaults& faults = {});

/// The command `calibrate` arrives by for `roll`: the first verified one in `gait` onto roll.from
/// that does not start on roll.to; null when there is none.
const GaitRoll* arrivalFor(const GaitTable& gait, const GaitRoll& roll);

using io::CalibratedRoll;

/// Mean and spread of one roll's samples (0 spread from fewer than two landed samples).
CalibratedRoll aggregate(const GaitRoll& roll, const std::vector<RollSample>& samples);

using SampleRollFn = std::function<RollSample(const Scenario&, const GaitRoll&, const RunSettings&,
                                              const GaitRoll* arrive, const BodyFaults&)>;

struct CalibrationSettings {
  int samples = 5;
  std::uint64_t seed = 1;
  PerturbSpec perturb;
  BodyFaults faults;  ///< given to every sample
  std::function<void(int done, int total)> progress;
};

/// Every roll of `gait`, K samples each; sample j (from 0) of roll r (from 0) is run
/// 60 * j + r + 1 of the seed (sim::drawRun), so adding samples keeps the earlier ones; each
/// arrives by arrivalFor(gait, roll). With faults, a roll is kept only when it landed in every
/// sample (keptWithFaults); the others are the damaged body's lost rolls.
std::vector<CalibratedRoll> calibrate(const Scenario& scenario, const GaitTable& gait,
                                      const PhysicsSpec& nominal, const CalibrationSettings& s,
                                      const SampleRollFn& sample);

/// The damaged body's rule (docs/sim.md): a roll is kept when all its samples landed; one miss in
/// K makes it lost, since a repair would plan on a roll that fails about once in K.
bool keptWithFaults(const CalibratedRoll& roll);

}  // namespace tensegrone::sim
