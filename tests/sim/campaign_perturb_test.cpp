// Perturbation specs, per-run draws and the campaign loop, with a stand-in for sim::runPlan
// (fakeRunPlan below: the physics engine is tested elsewhere; here only what surrounds it).
#include <gtest/gtest.h>

#include <cmath>
#include <set>

#include "tensegrone/core/error.hpp"
#include "tensegrone/io/trace_json.hpp"
#include "tensegrone/sim/campaign.hpp"
#include "tensegrone/sim/perturb.hpp"

namespace tensegrone::sim {
namespace {

PhysicsSpec nominal() {
  PhysicsSpec p;
  p.rod_mass_kg = 0.2;
  p.friction = 0.8;
  p.cable_stiffness_n_per_m = 500;
  p.pretension_n = 10;
  p.drone_inertia_kgm2 = Vec3(0.1, 0.2, 0.3);
  return p;
}

std::string refusal(const std::string& spec) {
  try {
    parsePerturb(spec);
  } catch (const InputError& e) {
    return e.what();
  }
  return "(accepted)";
}

TEST(Perturb, DefaultIsTheDocumentedSet) {
  const PerturbSpec d = parsePerturb("default");
  EXPECT_EQ(d.text, "default");
  ASSERT_EQ(d.ranges.size(), 6u);
  EXPECT_EQ(d.ranges[0].name, "friction");
  EXPECT_EQ(d.ranges[0].low, 0.7);
  EXPECT_EQ(d.ranges[0].high, 1.3);
  EXPECT_EQ(d.ranges[5].name, "actuator_delay_s");
  EXPECT_EQ(d.ranges[5].high, 0.05);
  EXPECT_TRUE(parsePerturb("").ranges.empty());
  const PerturbSpec one = parsePerturb(" rod_mass_kg = 0.25 , ground_tilt_deg=1:2");
  EXPECT_EQ(one.ranges[0].low, 0.25);
  EXPECT_EQ(one.ranges[0].high, 0.25);
}

TEST(Perturb, BadSpecNamesTheToken) {
  EXPECT_NE(refusal("friction").find("\"friction\": expected name=low:high"), std::string::npos);
  EXPECT_NE(refusal("friction=1,frition=1:2").find("\"frition=1:2\": unknown name \"frition\""),
            std::string::npos);
  EXPECT_NE(refusal("friction=1:x").find("\"friction=1:x\": high is not a number"),
            std::string::npos);
  EXPECT_NE(refusal("friction=2:1").find("low is above high"), std::string::npos);
  EXPECT_NE(refusal("friction=0:1").find("\"friction=0:1\": must lie in (0, 10]"),
            std::string::npos);
  EXPECT_NE(refusal("friction=1,friction=1.1").find("friction is given twice"), std::string::npos);
  EXPECT_NE(refusal("rod_mass=1,rod_mass_kg=0.2").find("names the same parameter as rod_mass"),
            std::string::npos);
  EXPECT_NE(refusal("ground_tilt_deg=0:45").find("must lie in [0, 30]"), std::string::npos);
  EXPECT_NE(refusal("friction=1,,rod_mass=1").find("an empty item"), std::string::npos);
  EXPECT_NE(refusal("friction=nan").find("not a number"), std::string::npos);
}

TEST(Perturb, DrawsStayInRangeAndApplyToThePhysics) {
  const PerturbSpec spec = parsePerturb(
      "friction=0.7:1.3,rod_mass_kg=0.1:0.3,drone_inertia=2,ground_tilt_deg=0:2,"
      "actuator_delay_s=0:0.05");
  for (int k = 1; k <= 200; ++k) {
    const RunSettings s = drawRun(nominal(), spec, 42, k);
    const double f = s.parameters.at("friction");
    EXPECT_GE(f, 0.7);
    EXPECT_LT(f, 1.3);
    EXPECT_DOUBLE_EQ(s.physics.friction, 0.8 * f);
    EXPECT_EQ(s.physics.rod_mass_kg, s.parameters.at("rod_mass_kg"));
    EXPECT_GE(s.physics.rod_mass_kg, 0.1);
    EXPECT_LT(s.physics.rod_mass_kg, 0.3);
    EXPECT_EQ(s.physics.drone_inertia_kgm2, Vec3(0.2, 0.4, 0.6));
    EXPECT_EQ(s.ground_tilt_deg, s.parameters.at("ground_tilt_deg"));
    EXPECT_EQ(s.actuator_delay_s, s.parameters.at("actuator_delay_s"));
    EXPECT_EQ(s.physics.pretension_n, 10.0);  // not named: nominal
    EXPECT_EQ(s.seed, runSeed(42, k));
    EXPECT_EQ(s.run, k);
  }
}

TEST(Perturb, DrawsAreUniform) {
  // Mean and variance of U(0.7, 1.3): 1.0 and 0.6^2 / 12 = 0.03; 4000 draws put the sample mean
  // within 0.01 of it (3.7 standard errors).
  const PerturbSpec spec = parsePerturb("friction=0.7:1.3");
  double sum = 0.0, sq = 0.0;
  const int n = 4000;
  int low_half = 0;
  for (int k = 1; k <= n; ++k) {
    const double v = drawRun(nominal(), spec, 9, k).parameters.at("friction");
    sum += v;
    sq += v * v;
    low_half += v < 1.0;
  }
  const double mean = sum / n;
  EXPECT_NEAR(mean, 1.0, 0.01);
  EXPECT_NEAR(sq / n - mean * mean, 0.03, 0.003);
  EXPECT_NEAR(low_half, n / 2, 130);
}

TEST(Perturb, RunSeedsDependOnSeedAndRunOnly) {
  std::set<std::uint64_t> seen;
  for (int k = 1; k <= 1000; ++k) {
    const std::uint64_t s = runSeed(5, k);
    EXPECT_LT(s, std::uint64_t{1} << 53);
    seen.insert(s);
  }
  EXPECT_EQ(seen.size(), 1000u);
  EXPECT_NE(runSeed(5, 1), runSeed(6, 1));
  // The SPEC's order does not change a name's draw.
  const RunSettings a = drawRun(nominal(), parsePerturb("friction=0.5:2,pretension=0.9:1.1"), 3, 7);
  const RunSettings b = drawRun(nominal(), parsePerturb("pretension=0.9:1.1,friction=0.5:2"), 3, 7);
  EXPECT_EQ(a.parameters, b.parameters);
}

TEST(CampaignSummary, QuantilesInterpolateOrderStatistics) {
  const Quantiles q = quantiles({5, 1, 4, 2, 3});
  EXPECT_DOUBLE_EQ(q.median, 3.0);
  EXPECT_DOUBLE_EQ(q.p95, 4.8);  // 4 + 0.8 * (5 - 4)
  EXPECT_EQ(quantiles({}).median, 0.0);
  EXPECT_EQ(quantiles({2.5}).p95, 2.5);
  EXPECT_DOUBLE_EQ(quantiles({1, 2}).median, 1.5);
}

TEST(CampaignSummary, FiguresFromHandMadeRuns) {
  std::vector<RunTrace> runs(2);
  runs[0].verdict = Verdict::kReached;
  runs[0].end_error_m = 0.2;
  runs[0].rolled_m = 20.0;
  runs[0].sim_s = 10.0;
  RollRecord r;
  r.planned_center = Vec3(0, 0, 0.3);
  r.measured.center = Vec3(3, 4, 0.1);  // horizontal error 5
  r.planned_yaw_deg = 170;
  r.measured.yaw_deg = -170;  // 20 degrees apart across the wrap
  r.measured.face_known = true;
  runs[0].rolls.push_back(r);
  r.measured.face_known = false;  // no yaw error counted
  r.measured.center = Vec3(1, 0, 0);
  runs[0].rolls.push_back(r);
  runs[1].verdict = Verdict::kTimeout;
  runs[1].end_error_m = 1.0;
  runs[1].rolled_m = 0.0;  // no error per 10 m
  runs[1].sim_s = 2.5;
  const TraceSummary s = summarize(runs);
  EXPECT_EQ(s.runs, 2);
  EXPECT_EQ(s.success_rate, 0.5);
  EXPECT_DOUBLE_EQ(s.end_error_m.median, 0.6);
  EXPECT_DOUBLE_EQ(s.roll_center_error_m.median, 3.0);
  EXPECT_DOUBLE_EQ(s.roll_yaw_error_deg.median, 20.0);
  // The last roll's horizontal error (1 m) over 20 m rolled, not the end's 0.2 m.
  EXPECT_DOUBLE_EQ(s.error_per_10m_rolled_m.median, 0.5);
  EXPECT_EQ(s.sim_s, 12.5);
}

Plan twoStepPlan() {
  Plan p;
  RollSegment s;
  s.steps.resize(3);
  for (int i = 0; i < 3; ++i) s.steps[i].center = Vec3(i * 0.5, 0, 0.3);
  p.segments.push_back(s);
  return p;
}

// The stand-in: a result that depends on the drawn physics and the run's seed only.
RunTrace fakeRunPlan(const Scenario&, const Plan& plan, const GaitTable&, const RunSettings& s) {
  RunTrace t;
  for (std::size_t i = 1; i < plan.segments[0].roll().steps.size(); ++i) {
    RollRecord r;
    r.step = static_cast<int>(i);
    r.planned_center = plan.segments[0].roll().steps[i].center;
    r.measured.center = r.planned_center + Vec3(s.physics.friction * 0.01 * i, 0, 0);
    r.measured.face_known = true;
    t.rolls.push_back(r);
  }
  t.end_error_m = s.physics.friction * 0.02 + static_cast<double>(s.seed % 1000) * 1e-6;
  t.verdict = t.end_error_m < 0.018 ? Verdict::kReached : Verdict::kOffTolerance;
  t.rolled_m = 1.0;
  t.sim_s = 2.0;
  t.steps = 2000;
  return t;
}

TEST(Campaign, SameSeedSameBytesAndAnyRunAlone) {
  Scenario sc;
  sc.name = "fake";
  sc.sha256 = std::string(64, 'e');
  CampaignSettings cs;
  cs.runs = 6;
  cs.seed = 11;
  cs.perturb = parsePerturb("default");
  int calls = 0;
  cs.progress = [&calls](int done, int total) {
    EXPECT_EQ(done, ++calls);
    EXPECT_EQ(total, 6);
  };
  const Trace a = runCampaign(sc, twoStepPlan(), {}, nominal(), cs, fakeRunPlan);
  EXPECT_EQ(calls, 6);
  cs.progress = nullptr;
  const Trace b = runCampaign(sc, twoStepPlan(), {}, nominal(), cs, fakeRunPlan);
  EXPECT_EQ(io::writeTraceJson(a, false), io::writeTraceJson(b, false));
  ASSERT_EQ(a.runs.size(), 6u);
  EXPECT_EQ(a.summary.runs, 6);
  EXPECT_EQ(a.scenario_sha256, sc.sha256);
  EXPECT_EQ(a.perturb, "default");
  EXPECT_GT(a.timing.steps_per_s, 0.0);
  // Run 4 alone, from a campaign of another size: the same record.
  cs.only_run = 4;
  cs.runs = 100;
  const Trace four = runCampaign(sc, twoStepPlan(), {}, nominal(), cs, fakeRunPlan);
  ASSERT_EQ(four.runs.size(), 1u);
  Trace one_a = a, one_four = four;
  one_a.runs = {a.runs[3]};
  one_a.summary = summarize(one_a.runs);
  EXPECT_EQ(io::writeTraceJson(one_a, false), io::writeTraceJson(one_four, false));
  EXPECT_EQ(four.runs[0].run, 4);
  EXPECT_EQ(four.runs[0].seed, runSeed(11, 4));
  // Perturbed runs differ from each other.
  EXPECT_NE(a.runs[0].parameters.at("friction"), a.runs[1].parameters.at("friction"));
}

TEST(Campaign, RefusesBadCounts) {
  CampaignSettings cs;
  cs.runs = 0;
  EXPECT_THROW(runCampaign({}, twoStepPlan(), {}, nominal(), cs, fakeRunPlan), InputError);
  cs.runs = 1;
  cs.only_run = -2;
  EXPECT_THROW(runCampaign({}, twoStepPlan(), {}, nominal(), cs, fakeRunPlan), InputError);
}

TEST(Campaign, GaitFacesMustBeAdjacentHullFaces) {
  Scenario sc;
  GaitTable g;
  g.rolls.push_back({{0, 4, 8}, {0, 4, 10}, {3}, {-0.1}, 0.05, 5.0, true});
  EXPECT_NO_THROW(checkGait(g, sc, "g.json"));
  g.rolls.push_back({{0, 1, 2}, {0, 4, 10}, {3}, {-0.1}, 0.05, 5.0, true});
  g.rolls.push_back({{0, 4, 8}, {7, 9, 11}, {3}, {-0.1}, 0.05, 5.0, true});
  try {
    checkGait(g, sc, "g.json");
    FAIL();
  } catch (const InputError& e) {
    EXPECT_EQ(std::string(e.what()),
              "g.json: rolls[1].from: is not a face of the robot's hull\n"
              "g.json: rolls[2]: from and to are not adjacent faces");
  }
}

}  // namespace
}  // namespace tensegrone::sim
