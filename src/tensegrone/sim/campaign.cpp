#include "tensegrone/sim/campaign.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>

#include "tensegrone/core/error.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace tensegrone::sim {
namespace {

constexpr int kMaxRuns = 1'000'000;

double wrapDeg(double d) {
  d = std::fmod(d, 360.0);
  if (d > 180.0) d -= 360.0;
  if (d < -180.0) d += 360.0;
  return d;
}

}  // namespace

void checkGait(const GaitTable& gait, const Scenario& scenario, const std::string& file) {
  const Tensegrity body(scenario.robot.tensegrity);
  std::vector<Fault> faults;
  for (std::size_t i = 0; i < gait.rolls.size(); ++i) {
    const std::string p = "rolls[" + std::to_string(i) + "]";
    const int from = body.faceIndex(gait.rolls[i].from), to = body.faceIndex(gait.rolls[i].to);
    if (from < 0) faults.push_back({file, 0, 0, p + ".from", "is not a face of the robot's hull"});
    if (to < 0) faults.push_back({file, 0, 0, p + ".to", "is not a face of the robot's hull"});
    if (from >= 0 && to >= 0 && body.findRoll(from, to) == nullptr) {
      faults.push_back({file, 0, 0, p, "from and to are not adjacent faces"});
    }
  }
  if (!faults.empty()) throw InputError(std::move(faults));
}

Quantiles quantiles(std::vector<double> v) {
  if (v.empty()) return {};
  std::sort(v.begin(), v.end());
  const auto at = [&v](double p) {
    const double h = (static_cast<double>(v.size()) - 1.0) * p;
    const std::size_t lo = static_cast<std::size_t>(std::floor(h));
    const std::size_t hi = std::min(lo + 1, v.size() - 1);
    return v[lo] + (h - static_cast<double>(lo)) * (v[hi] - v[lo]);
  };
  return {at(0.5), at(0.95)};
}

TraceSummary summarize(const std::vector<RunTrace>& runs) {
  TraceSummary s;
  s.runs = static_cast<int>(runs.size());
  std::vector<double> end, center, yaw, per10;
  int reached = 0;
  for (const RunTrace& r : runs) {
    if (r.verdict == Verdict::kReached) ++reached;
    end.push_back(r.end_error_m);
    // Open-loop drift: where the last roll ended against where the plan has it, per 10 m rolled
    // (not the end's distance to the goal, which mixes in where a run stopped).
    if (r.rolled_m > 0.0 && !r.rolls.empty()) {
      const RollRecord& last = r.rolls.back();
      per10.push_back(10.0 * (last.measured.center - last.planned_center).head<2>().norm() /
                      r.rolled_m);
    }
    s.sim_s += r.sim_s;
    for (const RollRecord& x : r.rolls) {
      center.push_back((x.measured.center - x.planned_center).head<2>().norm());
      if (x.measured.face_known) {
        yaw.push_back(std::abs(wrapDeg(x.measured.yaw_deg - x.planned_yaw_deg)));
      }
    }
  }
  s.success_rate = runs.empty() ? 0.0 : static_cast<double>(reached) / s.runs;
  s.end_error_m = quantiles(end);
  s.roll_center_error_m = quantiles(center);
  s.roll_yaw_error_deg = quantiles(yaw);
  s.error_per_10m_rolled_m = quantiles(per10);
  return s;
}

Trace runCampaign(const Scenario& scenario, const Plan& plan, const GaitTable& gait,
                  const PhysicsSpec& nominal, const CampaignSettings& settings,
                  const RunPlanFn& run) {
  if (settings.runs < 1 || settings.runs > kMaxRuns) {
    throw InputError("--runs must be from 1 to " + std::to_string(kMaxRuns) + ", got " +
                     std::to_string(settings.runs));
  }
  if (settings.only_run < 0 || settings.only_run > kMaxRuns) {
    throw InputError("--run must be from 1 to " + std::to_string(kMaxRuns) + ", got " +
                     std::to_string(settings.only_run));
  }
  Trace t;
  t.scenario = scenario.name;
  t.scenario_sha256 = scenario.sha256;
  t.plan_sha256 = settings.plan_sha256;
  t.gait_sha256 = settings.gait_sha256;
  t.seed = settings.seed;
  t.perturb = settings.perturb.text;
  const int first = settings.only_run > 0 ? settings.only_run : 1;
  const int last = settings.only_run > 0 ? settings.only_run : settings.runs;
  const auto start = std::chrono::steady_clock::now();
  long steps = 0;
  for (int k = first; k <= last; ++k) {
    RunSettings rs = drawRun(nominal, settings.perturb, settings.seed, k);
    rs.max_steps = settings.max_steps_per_run;
    RunTrace r = run(scenario, plan, gait, rs);
    r.run = k;
    r.seed = rs.seed;
    r.parameters = rs.parameters;
    steps += r.steps;
    t.runs.push_back(std::move(r));
    if (settings.progress) settings.progress(k - first + 1, last - first + 1);
  }
  t.summary = summarize(t.runs);
  const double wall =
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  t.timing.wall_s = wall;
  t.timing.real_time_factor = wall > 0.0 ? t.summary.sim_s / wall : 0.0;
  t.timing.steps_per_s = wall > 0.0 ? static_cast<double>(steps) / wall : 0.0;
  return t;
}

}  // namespace tensegrone::sim
