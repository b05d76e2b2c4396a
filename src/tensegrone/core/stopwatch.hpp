#pragma once
// A stopwatch for the timing figures of plans and benchmarks: wall clock (steady) and this thread's
// CPU time, which a loaded machine's wall clock hides.
#include <chrono>

namespace tensegrone {

class Stopwatch {
 public:
  using Clock = std::chrono::steady_clock;

  /// Starts now.
  Stopwatch() : wall0_(Clock::now()), cpu0_(threadCpuMs()) {}

  /// Wall-clock milliseconds since the start.
  double ms() const {
    return std::chrono::duration<double, std::milli>(Clock::now() - wall0_).count();
  }
  /// Milliseconds of this thread's CPU time since the start (call it on the starting thread).
  double cpuMs() const { return threadCpuMs() - cpu0_; }

  /// This thread's CPU time in milliseconds, from an arbitrary origin.
  static double threadCpuMs();

 private:
  Clock::time_point wall0_;
  double cpu0_;
};

}  // namespace tensegrone
