// The simulation commands' contract (docs/trace.md, docs/sim.md): simulate writes the same trace
// bytes for the same seed (timing aside), any run alone equals its record in a campaign, bad input
// exits 2 naming what is wrong, and a robot.physics edit leaves a plan verifiable and simulatable.
#include <gtest/gtest.h>
#include <unistd.h>

#include <filesystem>
#include <fstream>
#include <sstream>

#include "run_command.hpp"
#include "tensegrone/io/files.hpp"
#include "tensegrone/io/gait_json.hpp"
#include "tensegrone/io/physics_read.hpp"
#include "tensegrone/io/plan_json.hpp"
#include "tensegrone/io/scenario_yaml.hpp"
#include "tensegrone/io/trace_json.hpp"
#include "tensegrone/sim/gait.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone {
namespace {

namespace fs = std::filesystem;

using CliRun = testing::CommandRun;

CliRun cli(const std::string& args) {
  return testing::runCommand(std::string(TENSEGRONE_CLI) + " " + args);
}

// One roll on flat ground: from (0, 4, 10) onto (0, 4, 8), the goal where the exact roll ends.
const char* kScenario =
    "format: tensegrone-scenario/1\nname: one-roll\nworld:\n  bounds: {min: [-5, -5, 0], max: [5, "
    "5, 5]}\nrobot:\n  tensegrity: {rod_length: 0.8}\n  modes: [roll]\nstart: {position: [0.5, "
    "0.5], face: [0, 4, 10], yaw_deg: 17.188733853924695}\n";

struct Fixture {
  fs::path dir;
  std::string scenario, plan, gait;
};

// Writes the scenario, a one-roll plan and a one-roll gait table (searched once per process).
const Fixture& fixture() {
  static const Fixture f = [] {
    Fixture x;
    x.dir = fs::temp_directory_path() / ("tensegrone-simcli-" + std::to_string(::getpid()));
    fs::create_directories(x.dir);
    const Tensegrity body(0.8, 45.0);
    const Pose p0 = body.restingPose(kGround, 0.0, {0, 4, 10}, Vec2(0.5, 0.5), 0.3);
    const Pose p1 = body.roll(p0, body.faceIndex({0, 4, 8}));
    std::ostringstream goal;
    goal.precision(17);
    goal << "goal: {position: [" << p1.center.x() << ", " << p1.center.y()
         << "], tolerance: 0.3}\n";
    x.scenario = (x.dir / "one_roll.yaml").string();
    io::writeFileAtomically(x.scenario, std::string(kScenario) + goal.str());
    const Scenario sc = io::readScenarioFile(x.scenario);
    Plan plan;
    plan.scenario = sc.name;
    plan.scenario_sha256 = sc.sha256;
    for (const Vec3& n : body.nodesBody()) plan.robot.nodes_body.push_back(n);
    plan.robot.bounding_radius = body.boundingRadius();
    RollSegment seg;
    for (const auto& [p, t, name] : {std::tuple{p0, 0.0, "start"}, std::tuple{p1, 1.0, "LD"}}) {
      RollStep s;
      s.t = t;
      s.primitive = name;
      s.face = p.face;
      s.center = p.center;
      s.rotation = p.rotation;
      seg.steps.push_back(s);
    }
    plan.segments.push_back(seg);
    x.plan = (x.dir / "plan.json").string();
    io::writeFileAtomically(x.plan, io::writePlanJson(plan));
    const PhysicsSpec physics = io::scenarioPhysics(sc);
    sim::GaitSearchSettings settings;
    settings.max_candidates_per_roll = 12;
    sim::GaitSearch search(body, physics, 7, settings);
    GaitTable g;
    g.robot_sha256 = io::robotPhysicsSha256(sc.robot, physics);
    g.search_settings = "one roll";
    for (std::size_t i = 0; i < body.rolls().size(); ++i) {
      if (body.faces()[body.rolls()[i].from] == FaceNodes{0, 4, 10} &&
          body.faces()[body.rolls()[i].to] == FaceNodes{0, 4, 8}) {
        g.rolls.push_back(search.search(static_cast<int>(i), {}));
      }
    }
    x.gait = (x.dir / "gait.json").string();
    io::writeFileAtomically(x.gait, io::writeGaitJson(g));
    return x;
  }();
  return f;
}

struct SimulateCli : ::testing::Test {
  static void TearDownTestSuite() { fs::remove_all(fixture().dir); }
  std::string out(const std::string& name) const { return (fixture().dir / name).string(); }
  std::string simulate(const std::string& extra, const std::string& trace) const {
    return "simulate " + fixture().scenario + " " + fixture().plan + " -o " + trace + " --gait " +
           fixture().gait + " " + extra;
  }
};

std::string withoutTiming(const std::string& text) {
  return text.substr(0, text.find(",\n \"timing\""));
}

std::string runBytes(const RunTrace& r) {
  Trace t;
  t.runs = {r};
  return io::writeTraceJson(t, false);
}

TEST_F(SimulateCli, SameSeedSameBytesAndAnyRunAlone) {
  const std::string a = out("a.json"), b = out("b.json"), two = out("two.json");
  const CliRun ra = cli(simulate("--runs 3 --seed 5 --perturb default", a));
  ASSERT_EQ(ra.code, 0) << ra.output;
  EXPECT_NE(ra.output.find("3 runs, success"), std::string::npos) << ra.output;
  EXPECT_EQ(ra.output.find("[#"), std::string::npos) << "a progress bar without a terminal";
  ASSERT_EQ(cli(simulate("--runs 3 --seed 5 --perturb default", b)).code, 0);
  const std::string ta = io::readFile(a), tb = io::readFile(b);
  EXPECT_EQ(withoutTiming(ta), withoutTiming(tb));
  EXPECT_NE(ta.find("\"timing\""), std::string::npos);
  const Trace t = io::parseTraceJson(ta, a);
  ASSERT_EQ(t.runs.size(), 3u);
  EXPECT_EQ(t.perturb, "default");
  EXPECT_EQ(t.summary.runs, 3);
  EXPECT_EQ(t.runs[0].rolls.size(), 1u);
  EXPECT_EQ(t.runs[0].parameters.size(), 6u);
  EXPECT_NE(t.runs[0].parameters.at("friction"), t.runs[1].parameters.at("friction"));
  // Run 2 alone, from a campaign of another size: its record, byte for byte.
  ASSERT_EQ(cli(simulate("--runs 50 --run 2 --seed 5 --perturb default", two)).code, 0);
  const Trace alone = io::parseTraceJson(io::readFile(two), two);
  ASSERT_EQ(alone.runs.size(), 1u);
  EXPECT_EQ(runBytes(alone.runs[0]), runBytes(t.runs[1]));
  // The nominal roll lands as planned.
  const CliRun nominal = cli(simulate("", out("nominal.json")));
  ASSERT_EQ(nominal.code, 0) << nominal.output;
  const Trace n = io::parseTraceJson(io::readFile(out("nominal.json")), "nominal.json");
  EXPECT_EQ(n.runs[0].rolls[0].measured.face, (FaceNodes{0, 4, 8}));
  EXPECT_EQ(n.runs[0].verdict, Verdict::kReached) << n.runs[0].reason;
}

// The progress bar is drawn on a terminal only: under a pseudo-terminal (util-linux `script`)
// stderr shows it, run count and all; through a pipe nothing of it appears.
TEST_F(SimulateCli, ProgressBarOnATerminalOnly) {
  if (testing::runCommand("script --version").code != 0) GTEST_SKIP() << "no script(1)";
  const std::string cmd = std::string(TENSEGRONE_CLI) + " " + simulate("--runs 2", out("bar.json"));
  const CliRun tty = testing::runCommand("script -qec '" + cmd + "' /dev/null");
  ASSERT_EQ(tty.code, 0) << tty.output;
  EXPECT_NE(tty.output.find("\r[###############...............] 1/2 runs"), std::string::npos)
      << tty.output;
  EXPECT_NE(tty.output.find("\r[##############################] 2/2 runs"), std::string::npos)
      << tty.output;
  const CliRun piped = cli(simulate("--runs 2", out("bar.json")));
  ASSERT_EQ(piped.code, 0) << piped.output;
  EXPECT_EQ(piped.output.find('\r'), std::string::npos) << piped.output;
  EXPECT_EQ(piped.output.find("] 2/2 runs"), std::string::npos) << piped.output;
}

TEST_F(SimulateCli, BadInputExitsTwoAndWritesNothing) {
  const std::string t = out("never.json");
  CliRun r = cli(simulate("--perturb friction=0.7:1.3,frition=1", t));
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_NE(r.output.find("\"frition=1\": unknown name"), std::string::npos) << r.output;
  // A gait file with a duplicate key.
  std::string g = io::readFile(fixture().gait);
  g.insert(g.find("\"seed\""), "\"seed\": 2,\n ");
  io::writeFileAtomically(out("dup.json"), g);
  r = cli("simulate " + fixture().scenario + " " + fixture().plan + " -o " + t + " --gait " +
          out("dup.json"));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("dup.json:5:2: the key \"seed\" is given twice"), std::string::npos)
      << r.output;
  // The plan of another scenario.
  std::string other = io::readFile(fixture().scenario);
  other.replace(other.find("tolerance: 0.3"), 14, "tolerance: 0.4");
  io::writeFileAtomically(out("other.yaml"), other);
  r = cli("simulate " + out("other.yaml") + " " + fixture().plan + " -o " + t + " --gait " +
          fixture().gait);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("scenario_sha256: does not match"), std::string::npos) << r.output;
  // A gait table made for other physics.
  std::string heavy = io::readFile(fixture().scenario);
  heavy.replace(heavy.find("  modes:"), 0, "  physics:\n    rod_mass_kg: 0.5\n");
  io::writeFileAtomically(out("heavy.yaml"), heavy);
  r = cli("simulate " + out("heavy.yaml") + " " + fixture().plan + " -o " + t + " --gait " +
          fixture().gait);
  EXPECT_EQ(r.code, 2);
  EXPECT_EQ(r.output.find("scenario_sha256"), std::string::npos) << "a physics edit keeps the plan";
  EXPECT_NE(r.output.find("robot_sha256: the table was made for another robot"), std::string::npos)
      << r.output;
  r = cli(simulate("--runs 0", t));
  EXPECT_EQ(r.code, 2);
  r = cli("simulate " + fixture().scenario + " " + fixture().plan + " -o " + fixture().plan +
          " --gait " + fixture().gait);
  EXPECT_EQ(r.code, 2) << r.output;
  EXPECT_FALSE(fs::exists(t));
  r = cli("gait " + std::string(TENSEGRONE_SOURCE_DIR) +
          "/tests/data/bad/physics_bad_values.yaml -o " + t);
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("robot.physics.rod_mass_kg: must be in (0, 1000], got 0"),
            std::string::npos)
      << r.output;
  EXPECT_FALSE(fs::exists(t));
}

// docs/execute.md: a lost roll command repaired closed loop, the executed plan verifies, the flags'
// bad input exits 2.
TEST_F(SimulateCli, ClosedLoopRepairsALostRollAndWritesWhatTheBodyDid) {
  const std::string t = out("closed.json"), ex = out("executed.json");
  CliRun r = cli(simulate("--closed-loop --faults roll_fail@roll:1 --executed " + ex, t));
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("closed loop: 1 replan"), std::string::npos) << r.output;
  const Trace tr = io::parseTraceJson(io::readFile(t), t);
  ASSERT_EQ(tr.runs.size(), 1u);
  EXPECT_TRUE(tr.runs[0].closed_loop);
  ASSERT_EQ(tr.runs[0].replans.size(), 1u);
  EXPECT_EQ(tr.runs[0].replans[0].scope, "leg");
  EXPECT_EQ(tr.runs[0].verdict, Verdict::kReached) << tr.runs[0].reason;
  const Plan executed = io::readPlanFile(ex);
  EXPECT_TRUE(executed.executed);
  ASSERT_EQ(executed.segments.size(), 1u);
  // The goal's 0.3 m disc already holds the start: the repair is no
  // roll, and the executed plan ends where the body is.
  EXPECT_EQ(executed.segments[0].roll().steps.back().face, tr.runs[0].rolls.back().measured.face);
  // verify's executed rules (docs/verify.md) hold; the only violation is the hand-made plan's robot
  // summary (no takeoff faces), which the executed plan copies.
  r = cli("verify " + fixture().scenario + " " + ex);
  EXPECT_NE(r.output.find("invalid (1 violations)"), std::string::npos) << r.output;
  EXPECT_NE(r.output.find("robot: takeoff_faces differ"), std::string::npos) << r.output;
  // Bad input.
  const std::string never = out("never2.json");
  r = cli(simulate("--closed-loop --faults cable_break:31@roll:1", never));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("cable_break:31@roll:1"), std::string::npos) << r.output;
  r = cli(simulate("--faults roll_fail@roll:1", never));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("need --closed-loop"), std::string::npos) << r.output;
  io::writeFileAtomically(out("unknown.yaml"), "obstacles:\n  - {type: sphere, center: [1, 1]}\n");
  r = cli(simulate("--closed-loop --unknown-obstacles " + out("unknown.yaml"), never));
  EXPECT_EQ(r.code, 2);
  EXPECT_NE(r.output.find("unknown.yaml:2:"), std::string::npos) << r.output;
  EXPECT_FALSE(fs::exists(never));
}

TEST_F(SimulateCli, CalibrateWritesTheMeansAndTheirSpread) {
  const std::string lib2 = out("lib2.json"), lib1 = out("lib1.json");
  const std::string base = "calibrate " + fixture().scenario + " --gait " + fixture().gait +
                           " --samples 2 --perturb friction=0.9:1.1 -o ";
  const CliRun r = cli(base + lib2);
  ASSERT_EQ(r.code, 0) << r.output;
  EXPECT_NE(r.output.find("1 of 1 rolls calibrated from 2 samples"), std::string::npos) << r.output;
  const std::string v2 = io::readFile(lib2);
  EXPECT_NE(v2.find("\"format\": \"tensegrone-primitives/2\""), std::string::npos);
  EXPECT_NE(v2.find("\"spread\""), std::string::npos);
  EXPECT_NE(v2.find("\"provenance\""), std::string::npos);
  ASSERT_EQ(cli(base + lib1 + " --format 1").code, 0);
  // Both files are libraries a scenario may name: the reader accepts them, and a plan made with
  // calibrate's /2 output verifies against it.
  const std::string sc = io::readFile(fixture().scenario);
  for (const std::string lib : {"lib1.json", "lib2.json"}) {
    std::string named = sc;
    named.replace(named.find("{rod_length: 0.8}"), 17,
                  "{rod_length: 0.8, primitives: " + lib + "}");
    io::writeFileAtomically(out("calibrated.yaml"), named);
    const CliRun v = cli("plan " + out("calibrated.yaml") + " -o " + out("cplan.json"));
    EXPECT_NE(v.code, 2) << lib << ": " << v.output;
    if (v.code == 0) {
      EXPECT_EQ(cli("verify " + out("calibrated.yaml") + " " + out("cplan.json")).code, 0);
    }
  }
  EXPECT_EQ(cli("calibrate " + fixture().scenario + " --gait " + fixture().gait +
                " --samples 0 -o " + lib2)
                .code,
            2);
}

// A plan made before a robot.physics edit still verifies; any other edit makes it stale.
TEST(PhysicsEdit, APlanMadeBeforeStillVerifies) {
  const fs::path dir =
      fs::temp_directory_path() / ("tensegrone-physedit-" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string sc = (dir / "g.yaml").string(), plan = (dir / "p.json").string();
  const std::string text =
      io::readFile(std::string(TENSEGRONE_SOURCE_DIR) + "/scenarios/ground_only.yaml");
  io::writeFileAtomically(sc, text);
  ASSERT_EQ(cli("plan " + sc + " -o " + plan).code, 0);
  std::string edited = text;
  edited.replace(edited.find("  modes:"), 0,
                 "  physics:\n    friction: 0.6\n    # wet\n    rod_mass_kg: 0.3\n");
  io::writeFileAtomically(sc, edited);
  CliRun v = cli("verify " + sc + " " + plan);
  EXPECT_EQ(v.code, 0) << v.output;
  edited.replace(edited.find("friction: 0.6"), 13, "friction: 0.9");
  io::writeFileAtomically(sc, edited);
  EXPECT_EQ(cli("verify " + sc + " " + plan).code, 0);
  edited.replace(edited.find("  modes:"), 0, "  aerial: {max_vel: 2.0}\n");
  io::writeFileAtomically(sc, edited);
  v = cli("verify " + sc + " " + plan);
  EXPECT_EQ(v.code, 1);
  EXPECT_NE(v.output.find("scenario_sha256 does not match"), std::string::npos) << v.output;
  fs::remove_all(dir);
}

}  // namespace
}  // namespace tensegrone
