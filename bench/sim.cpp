// The simulator's speed (docs/benchmarks.md, Execution): MuJoCo steps per second of CPU on one
// core, at the documented time step, for the body resting, rolling (cables moving) and flying
// (merged, thrust on), with a world of obstacles around. Real-time factor = steps/s x time step.
#include <benchmark/benchmark.h>

#include "tensegrone/sim/body.hpp"
#include "tensegrone/tensegrity/geometry.hpp"

namespace {

using namespace tensegrone;

WorldSpec world(int obstacles) {
  WorldSpec w;
  w.bounds = Aabb{Vec3(-10, -10, 0), Vec3(10, 10, 6)};
  for (int k = 0; k < obstacles; ++k) {
    Obstacle o;
    o.type = k % 2 ? ShapeType::kCylinder : ShapeType::kBox;
    o.center = Vec3(-8.0 + 4.0 * (k % 5), 3.0 + 2.0 * (k / 5), 0.5);
    o.size = Vec3(1, 1, 1);
    o.yaw_deg = 20.0 * k;
    o.radius = 0.5;
    o.z_min = 0.0;
    o.z_max = 1.0;
    w.obstacles.push_back(o);
  }
  return w;
}

void run(benchmark::State& state, int mode) {
  const Tensegrity body(0.8, 45.0);
  const PhysicsSpec p = physicsDefaults(0.8);
  sim::SimBody s(world(static_cast<int>(state.range(0))), body, p);
  s.place(body.restingPose(kGround, 0.0, {0, 9, 10}, Vec2::Zero(), 0.0));
  for (int i = 0; i < 500; ++i) s.step();  // settled
  if (mode == 1) {                         // a cable contracting and coming back, over and over
    sim::RestLengths r = s.nominalRestLengths();
    r[13] -= 0.1;
    s.commandRestLengths(r);
  }
  if (mode == 2) {
    s.setMerged(true);
    s.setDroneWrench(Vec3(0, 0, 1.05 * 9.81 * s.totalMass()), Vec3::Zero());
  }
  long steps = 0;
  for (auto _ : state) {
    s.step();
    ++steps;
    if (mode == 1 && steps % 1500 == 0) s.commandRestLengths(s.nominalRestLengths());
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(steps), benchmark::Counter::kIsRate);
  state.counters["real_time_x"] =
      benchmark::Counter(static_cast<double>(steps) * p.time_step_s, benchmark::Counter::kIsRate);
}

void BM_Resting(benchmark::State& state) { run(state, 0); }
void BM_Rolling(benchmark::State& state) { run(state, 1); }
void BM_Flying(benchmark::State& state) { run(state, 2); }

}  // namespace

BENCHMARK(BM_Resting)->Arg(0)->Arg(20);
BENCHMARK(BM_Rolling)->Arg(0)->Arg(20);
BENCHMARK(BM_Flying)->Arg(0)->Arg(20);
