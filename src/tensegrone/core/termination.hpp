#pragma once
// Termination conditions in the spirit of OMPL's PlannerTerminationCondition: algorithms are
// bounded by their own work budgets (samples, iterations, expansions); this object is the safety
// net on top: a deadline on a clock that the caller hands in, and a stop flag. Copies share one
// reason; every member is safe to call from several threads at once (the first reason found wins).
#include <atomic>
#include <chrono>
#include <functional>
#include <memory>

#include "tensegrone/core/status.hpp"

namespace tensegrone {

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

  /// True once the deadline passed or a stop was requested; remembers why (atomically: threads
  /// that share this object, or copies of it, may all poll it).
  bool expired() const;
  /// Why it expired (kNone while it has not).
  StopReason reason() const { return reason_->load(std::memory_order_acquire); }
  /// Seconds left before the deadline (infinity without one).
  double secondsLeft() const;

 private:
  bool has_deadline_ = false;
  Clock::time_point deadline_{};
  std::function<Clock::time_point()> now_;
  const std::atomic<bool>* stop_ = nullptr;
  std::shared_ptr<std::atomic<StopReason>> reason_ =
      std::make_shared<std::atomic<StopReason>>(StopReason::kNone);
};

}  // namespace tensegrone
