// The primitive library against the exact rolls, and one built from a calibration file's data.
#include "tensegrone/tensegrity/primitives.hpp"

#include <gtest/gtest.h>

#include "tensegrone/core/error.hpp"
#include "tensegrone/core/random.hpp"
#include "tensegrone/io/primitives_json.hpp"

namespace tensegrone {
namespace {

PrimitiveLibrary fromJson(const Tensegrity& t, const std::string& text, double roll_s,
                          const std::string& label) {
  return PrimitiveLibrary::fromData(t, io::parsePrimitives(text, label), roll_s);
}

TEST(Primitives, ThePapersFourPrimitivesAndTheirInstances) {
  const Tensegrity t(0.8, 45.0);
  const auto lib = PrimitiveLibrary::geometric(t, 1.5);
  ASSERT_EQ(lib.primitives().size(), 4u);
  EXPECT_FALSE(lib.calibrated());
  for (int f = 0; f < 20; ++f) {
    int count[4] = {0, 0, 0, 0};
    for (const Control& c : lib.controls(f)) {
      ++count[c.primitive];
      EXPECT_EQ(c.faces.size(), lib.primitives()[c.primitive].kinds.size());
      EXPECT_NEAR(c.duration_s, 1.5 * static_cast<double>(c.faces.size()), 1e-12);
    }
    if (t.isClosed(f)) {
      EXPECT_EQ(count[0], 3);  // DL
      EXPECT_EQ(count[3], 3);  // DLD
      EXPECT_EQ(count[1] + count[2], 0);
    } else {
      EXPECT_EQ(count[1], 2);  // LD
      EXPECT_EQ(count[2], 1);  // LL
      EXPECT_EQ(count[0] + count[3], 0);
    }
  }
}

TEST(Primitives, GeometricOutcomesComposeToTheExactRolls) {
  const Tensegrity t(0.8, 45.0);
  const auto lib = PrimitiveLibrary::geometric(t);
  Rng rng(3);
  for (int seq = 0; seq < 300; ++seq) {
    Pose p = t.restingPose(kGround, 0.5, t.faces()[rng.uniformInt(20)],
                           Vec2(rng.uniform(-5, 5), 0.0), rng.uniform(-kPi, kPi));
    PlanarState s = planarState(t, p);
    for (int k = 0; k < 30; ++k) {
      const auto& controls = lib.controls(s.face);
      const Control& c = controls[rng.uniformInt(controls.size())];
      for (int f : c.faces) p = t.roll(p, f);
      s = lib.apply(s, c);
      const Pose q = poseOf(t, s, kGround, 0.5);
      ASSERT_EQ(q.face, p.face);
      ASSERT_LT((q.center - p.center).norm(), 1e-9);
      ASSERT_LT(q.rotation.angularDistance(p.rotation), 1e-9);
    }
  }
}

TEST(Primitives, CalibrationRoundTripAndApexCorrection) {
  const Tensegrity t(0.8, 45.0);
  const auto lib = PrimitiveLibrary::geometric(t);
  const auto back = fromJson(t, lib.toJson(), 1.0, "round-trip");
  EXPECT_TRUE(back.calibrated());
  for (const Roll& r : t.rolls()) {
    EXPECT_NEAR(
        (back.outcome(r.from, r.to).displacement - lib.outcome(r.from, r.to).displacement).norm(),
        0.0, 1e-15);
    EXPECT_NEAR(back.outcome(r.from, r.to).heading_change, lib.outcome(r.from, r.to).heading_change,
                1e-14);
  }
  // Sec. 6: the prototype's outcomes from the corrected apex, while the body model stays at 45 deg.
  const auto corrected = fromJson(
      t, R"({"format": "tensegrone-primitives/1", "geometric_apex_deg": 31.89})", 1.0, "c");
  const auto proto = PrimitiveLibrary::geometric(Tensegrity(0.8, 31.89));
  for (const Roll& r : t.rolls())
    EXPECT_LT(
        (corrected.outcome(r.from, r.to).displacement - proto.outcome(r.from, r.to).displacement)
            .norm(),
        1e-15);
  // One measured entry overrides one roll and nothing else.
  const auto one = fromJson(t, R"({"format": "tensegrone-primitives/1", "rolls": [
      {"from": [8, 4, 0], "to": [0, 4, 10], "dx": 0.1, "dy": -0.2, "dyaw_deg": 90, "duration_s": 2.5}]})",
                            1.0, "one");
  const int a = t.faceIndex({0, 4, 8}), b = t.faceIndex({0, 4, 10});
  EXPECT_EQ(one.outcome(a, b).displacement, Vec2(0.1, -0.2));
  EXPECT_NEAR(one.outcome(a, b).heading_change, kPi / 2, 1e-15);
  EXPECT_EQ(one.outcome(a, b).duration_s, 2.5);
  const PlanarState s = one.apply(PlanarState{Vec2(1, 1), kPi / 2, a}, b);
  EXPECT_LT((s.xy - Vec2(1.2, 1.1)).norm(), 1e-15);  // displacement turned by the yaw
  EXPECT_NEAR(s.yaw, kPi, 1e-15);
  const int c = t.neighbours(a)[0].face == b ? t.neighbours(a)[1].face : t.neighbours(a)[0].face;
  EXPECT_EQ(one.outcome(a, c).displacement, lib.outcome(a, c).displacement);
}

void expectFault(const std::string& text, const std::string& needle) {
  const Tensegrity t(0.8, 45.0);
  try {
    fromJson(t, text, 1.0, "lib.json");
    ADD_FAILURE() << "accepted: " << text;
  } catch (const InputError& e) {
    EXPECT_NE(std::string(e.what()).find(needle), std::string::npos) << e.what();
  }
}

// The faults only the body can tell (the file's syntax and types: tests/io/primitives_read_test).
TEST(Primitives, CalibrationFaultsAgainstTheBody) {
  expectFault(R"({"format": "tensegrone-primitives/1", "rolls": [{"from": [0,4,8], "to": [7,9,11],
      "dx": 0, "dy": 0, "dyaw_deg": 0}]})",
              "lib.json:1:49: rolls[0]: from and to are not adjacent faces");
  expectFault(R"({"format": "tensegrone-primitives/1", "rolls": [{"from": [0,1,8], "to": [0,4,10],
      "dx": 0, "dy": 0, "dyaw_deg": 0}]})",
              "lib.json:1:58: rolls[0].from: not a face of the tensegrity");
  expectFault(R"({"format": "tensegrone-primitives/1", "rolls": [
      {"from": [0,4,8], "to": [0,4,10], "dx": 0, "dy": 0, "dyaw_deg": 0},
      {"from": [8,0,4], "to": [10,4,0], "dx": 1, "dy": 0, "dyaw_deg": 0}]})",
              "lib.json:3:7: rolls[1]: a second entry for the same roll");
  // Both faults of one file, not just the first.
  try {
    fromJson(Tensegrity(), R"({"format": "tensegrone-primitives/1", "rolls": [
      {"from": [0,1,2], "to": [0,4,10], "dx": 0, "dy": 0, "dyaw_deg": 0},
      {"from": [0,4,8], "to": [0,1,3], "dx": 0, "dy": 0, "dyaw_deg": 0}]})",
             1.0, "two.json");
    ADD_FAILURE() << "accepted";
  } catch (const InputError& e) {
    ASSERT_EQ(e.faults().size(), 2u) << e.what();
    EXPECT_EQ(e.faults()[0].str(), "two.json:2:16: rolls[0].from: not a face of the tensegrity");
    EXPECT_EQ(e.faults()[1].str(), "two.json:3:31: rolls[1].to: not a face of the tensegrity");
  }
}

TEST(Primitives, AFileNamedButNotReadIsABrokenPrecondition) {
  TensegritySpec spec;
  spec.primitives = "measured.json";
  EXPECT_THROW(PrimitiveLibrary::fromSpec(Tensegrity(), spec), InternalError);
  spec.primitives_data = io::parsePrimitives(R"({"format": "tensegrone-primitives/1"})", "m.json");
  EXPECT_TRUE(PrimitiveLibrary::fromSpec(Tensegrity(), spec).calibrated());
}

}  // namespace
}  // namespace tensegrone
