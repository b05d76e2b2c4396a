#include "tensegrone/core/termination.hpp"

#include <gtest/gtest.h>

namespace tensegrone {
namespace {

TEST(Termination, DefaultNeverExpires) {
  Termination t;
  EXPECT_FALSE(t.expired());
  EXPECT_EQ(t.reason(), StopReason::kNone);
}

TEST(Termination, FakeClockDeadline) {
  auto now = Termination::Clock::time_point{};
  Termination t(now + std::chrono::seconds(2), [&] { return now; });
  EXPECT_FALSE(t.expired());
  now += std::chrono::seconds(3);
  EXPECT_TRUE(t.expired());
  EXPECT_EQ(t.reason(), StopReason::kDeadline);
}

TEST(Termination, StopFlag) {
  std::atomic<bool> stop{false};
  Termination t = Termination().withStopFlag(&stop);
  EXPECT_FALSE(t.expired());
  stop = true;
  EXPECT_TRUE(t.expired());
  EXPECT_EQ(t.reason(), StopReason::kStopRequested);
}

}  // namespace
}  // namespace tensegrone
