// Calibrating a damaged body (docs/sim.md, Calibrating a damaged body): the faults reach every
// sample, a roll that missed once is lost, and the library written says so and refuses it.
#include <gtest/gtest.h>

#include <algorithm>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/calibration_json.hpp"
#include "tensegrone/io/primitives_json.hpp"
#include "tensegrone/sim/calibrate.hpp"
#include "tensegrone/tensegrity/primitives.hpp"

namespace tensegrone::sim {
namespace {

GaitRoll command(FaceNodes from, FaceNodes to, std::vector<int> cables, std::vector<double> f,
                 const Tensegrity& body) {
  GaitRoll g;
  g.from = from;
  g.to = to;
  g.cables = std::move(cables);
  for (double x : f) g.rest_change_m.push_back(x * body.cableLength());
  g.timeout_s = 6.0;
  g.verified = true;
  return g;
}

// (0, 7, 9) -> (7, 9, 11) is made by contracting cable 2 alone: with cable 2 stuck the command
// moves no rest length, so the body must stay on (0, 7, 9); intact it lands.
TEST(CalibrateFaults, ARollWhoseOnlyCableIsStuckDoesNotLand) {
  const Tensegrity body(0.8, 45.0);
  const Scenario sc;
  RunSettings nominal;
  nominal.physics = physicsDefaults(0.8);
  const GaitRoll roll = command({0, 7, 9}, {7, 9, 11}, {2}, {-0.45}, body);
  const RollSample intact = sampleRoll(sc, roll, nominal);
  EXPECT_TRUE(intact.landed) << intact.reason;
  BodyFaults stuck;
  stuck.stuck = {2};
  const RollSample damaged = sampleRoll(sc, roll, nominal, nullptr, stuck);
  EXPECT_FALSE(damaged.landed);
  EXPECT_EQ(damaged.reason, "came to rest on another face");
}

// A fake sampler: the faults reach every sample; roll 1 misses in its 3rd sample only.
TEST(CalibrateFaults, OneMissInKSamplesMakesTheRollLostInTheLibrary) {
  const Tensegrity body(0.8, 45.0);
  const Scenario sc;
  GaitTable gait;
  const auto& faces = body.faces();
  for (int r = 0; r < 3; ++r) {
    const Roll& e = body.rolls()[static_cast<std::size_t>(r)];
    gait.rolls.push_back(command(faces[e.from], faces[e.to], {0}, {-0.4}, body));
  }
  CalibrationSettings cs;
  cs.samples = 4;
  cs.faults.broken = {5};
  int calls = 0;
  const SampleRollFn fake = [&](const Scenario&, const GaitRoll& g, const RunSettings&,
                                const GaitRoll*, const BodyFaults& f) {
    EXPECT_EQ(f.broken, std::vector<int>{5});
    RollSample s;
    ++calls;
    s.landed = !(g.from == gait.rolls[1].from && g.to == gait.rolls[1].to && calls == 4 + 3);
    s.displacement = Vec2(0.3, 0.0);
    s.duration_s = 1.0;
    return s;
  };
  const std::vector<CalibratedRoll> rolls = calibrate(sc, gait, physicsDefaults(0.8), cs, fake);
  ASSERT_EQ(rolls.size(), 3u);
  EXPECT_EQ(calls, 12);
  EXPECT_TRUE(keptWithFaults(rolls[0]));
  EXPECT_FALSE(keptWithFaults(rolls[1]));  // 3 of 4 landed
  EXPECT_EQ(rolls[1].landed, 3);
  EXPECT_TRUE(keptWithFaults(rolls[2]));

  io::Calibration c;
  c.rolls = rolls;
  c.samples = 4;
  c.faults = "cable_break:5";
  c.lost.emplace_back(rolls[1].from, rolls[1].to);
  const std::string text = io::writeCalibrationJson(c, 2);
  const PrimitiveData data = io::parsePrimitives(text, "damaged.json");
  ASSERT_TRUE(data.provenance);
  EXPECT_EQ(data.provenance->faults, "cable_break:5");
  ASSERT_EQ(data.lost.size(), 1u);
  const PrimitiveLibrary lib = PrimitiveLibrary::fromData(body, data, 1.0);
  const Roll& lost = body.rolls()[1];
  EXPECT_FALSE(lib.hasRoll(lost.from, lost.to));
  EXPECT_TRUE(lib.hasRoll(body.rolls()[0].from, body.rolls()[0].to));
  EXPECT_TRUE(lib.hasRoll(lost.to, lost.from));  // the roll back is another roll
  for (const Control& k : lib.controls(lost.from))
    EXPECT_NE(k.faces.front(), lost.to) << "a control still starts with the lost roll";

  // An intact body's library has neither key (its bytes are those of before).
  io::Calibration intact = c;
  intact.faults.clear();
  intact.lost.clear();
  const std::string plain = io::writeCalibrationJson(intact, 2);
  EXPECT_EQ(plain.find("\"lost\""), std::string::npos);
  EXPECT_EQ(plain.find("\"faults\""), std::string::npos);
}

TEST(CalibrateFaults, ALostRollThatIsNoRollOfTheBodyIsBadInput) {
  const Tensegrity body(0.8, 45.0);
  const std::string text =
      "{\"format\": \"tensegrone-primitives/2\",\n"
      " \"lost\": [{\"from\": [0, 4, 8], \"to\": [1, 2, 3]}]}\n";
  const PrimitiveData data = io::parsePrimitives(text, "bad.json");
  try {
    (void)PrimitiveLibrary::fromData(body, data, 1.0);
    FAIL() << "accepted";
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find("bad.json:2:"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("lost[0]"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tensegrone::sim
