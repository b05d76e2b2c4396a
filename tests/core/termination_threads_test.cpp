// Threads that share one Termination (as the rolling planner's callers may: its plan() is
// thread-safe for distinct Rng objects) poll it while it expires. scripts/tsan.sh builds this file
// with ThreadSanitizer, which reports the race a non-atomic stop reason had.
#include <gtest/gtest.h>

#include <atomic>
#include <thread>
#include <vector>

#include "tensegrone/core/termination.hpp"

namespace tensegrone {
namespace {

constexpr int kThreads = 4;

TEST(TerminationThreads, StopFlagSeenByEveryThreadWithOneReason) {
  std::atomic<bool> stop{false};
  const Termination t = Termination().withStopFlag(&stop);
  std::vector<StopReason> seen(kThreads, StopReason::kNone);
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k) {
    threads.emplace_back([&t, &seen, k] {
      while (!t.expired()) std::this_thread::yield();
      seen[k] = t.reason();
    });
  }
  stop = true;
  for (std::thread& th : threads) th.join();
  for (StopReason r : seen) EXPECT_EQ(r, StopReason::kStopRequested);
  EXPECT_EQ(t.reason(), StopReason::kStopRequested);
}

TEST(TerminationThreads, DeadlineAndStopRaceKeepTheFirstReason) {
  // The deadline passes on a shared counter clock at the 1000th reading while the stop flag is
  // raised: whichever reason a thread records first, all threads and the object agree on it.
  std::atomic<long> ticks{0};
  const auto t0 = Termination::Clock::time_point{};
  std::atomic<bool> stop{false};
  const Termination t = Termination(t0 + std::chrono::milliseconds(1000), [&ticks, t0] {
                          return t0 + std::chrono::milliseconds(ticks.fetch_add(1));
                        }).withStopFlag(&stop);
  std::vector<StopReason> seen(kThreads, StopReason::kNone);
  std::vector<std::thread> threads;
  for (int k = 0; k < kThreads; ++k) {
    threads.emplace_back([&, k] {
      while (!t.expired()) {
        if (k == 0 && ticks.load() > 900) stop = true;
      }
      seen[k] = t.reason();
    });
  }
  for (std::thread& th : threads) th.join();
  const StopReason first = t.reason();
  EXPECT_TRUE(first == StopReason::kDeadline || first == StopReason::kStopRequested);
  for (StopReason r : seen) EXPECT_EQ(r, first);
  EXPECT_TRUE(t.expired());
}

TEST(TerminationThreads, CopiesShareTheReason) {
  auto now = Termination::Clock::time_point{};
  const Termination a(now + std::chrono::seconds(1), [&now] { return now; });
  const Termination b = a;  // e.g. handed by value to a worker
  EXPECT_FALSE(a.expired());
  now += std::chrono::seconds(2);
  std::thread worker([&b] { EXPECT_TRUE(b.expired()); });
  worker.join();
  EXPECT_EQ(a.reason(), StopReason::kDeadline);
}

}  // namespace
}  // namespace tensegrone
