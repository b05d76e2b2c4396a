#pragma once
// Termination conditions in the spirit of OMPL's PlannerTerminationCondition: algorithms are
// bounded by their own work budgets (samples, iterations, expansions); this object is the safety
// net on top: a deadline on a clock that the caller hands in, and a stop flag.
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>

namespace tensegrone {

enum class StopReason { kNone, kBudget, kDeadline, kStopRequested };

const char* toString(StopReason r);

class Termination {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never expires by itself (budgets alone bound the work: deterministic).
  Termination() = default;
  /// Expires at `deadline` as read from `now` (a clock the caller chooses; tests pass a fake one).
  Termination(Clock::time_point deadline, std::function<Clock::time_point()> now);
  /// Expires `seconds` after construction on the steady clock; seconds <= 0 means never.
  static Termination afterSeconds(double seconds);

  /// Also expires when `*flag` becomes true (owned by the caller, must outlive this object).
  Termination withStopFlag(const std::atomic<bool>* flag) const;

  /// True once the deadline passed or a stop was requested; remembers why.
  bool expired() const;
  /// Why it expired (kNone while it has not).
  StopReason reason() const { return *reason_; }
  /// Seconds left before the deadline (infinity without one).
  double secondsLeft() const;

 private:
  bool has_deadline_ = false;
  Clock::time_point deadline_{};
  std::function<Clock::time_point()> now_;
  const std::atomic<bool>* stop_ = nullptr;
  std::shared_ptr<StopReason> reason_ = std::make_shared<StopReason>(StopReason::kNone);
};

}  // namespace tensegrone
