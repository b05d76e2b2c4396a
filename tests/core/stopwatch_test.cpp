#include "tensegrone/core/stopwatch.hpp"

#include <gtest/gtest.h>

#include <chrono>
#include <ctime>
#include <thread>

namespace tensegrone {
namespace {

TEST(Stopwatch, SleepingCountsOnTheWallClockOnly) {
  const Stopwatch w;
  const auto t0 = std::chrono::steady_clock::now();
  std::this_thread::sleep_for(std::chrono::milliseconds(40));
  const double oracle =
      std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count();
  const double wall = w.ms();
  EXPECT_GE(wall, oracle);
  EXPECT_LT(w.cpuMs(), 20.0);  // a sleeping thread spends (almost) no CPU
}

TEST(Stopwatch, SpinningCountsAsThisThreadsCpuTime) {
  const Stopwatch w;
  // The process's CPU clock as the oracle: this test's thread is the one that spins.
  const std::clock_t c0 = std::clock();
  volatile double sink = 0.0;
  while (1e3 * static_cast<double>(std::clock() - c0) / CLOCKS_PER_SEC < 50.0) sink = sink + 1.0;
  const double cpu = w.cpuMs();
  EXPECT_GE(cpu, 40.0);
  EXPECT_GE(w.ms(), cpu - 1.0);  // one thread cannot spend more CPU than wall time
}

}  // namespace
}  // namespace tensegrone
