#include "tensegrone/core/termination.hpp"

#include <limits>

namespace tensegrone {

Termination::Termination(Clock::time_point deadline, std::function<Clock::time_point()> now)
    : has_deadline_(true), deadline_(deadline), now_(std::move(now)) {}

Termination Termination::afterSeconds(double seconds) {
  if (!(seconds > 0.0) || seconds > 1e9) return Termination();
  const auto d =
      std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
  return Termination(Clock::now() + d, [] { return Clock::now(); });
}

Termination Termination::withStopFlag(const std::atomic<bool>* flag) const {
  Termination t = *this;
  t.stop_ = flag;
  return t;
}

bool Termination::expired() const {
  if (reason_->load(std::memory_order_acquire) != StopReason::kNone) return true;
  StopReason found = StopReason::kNone;
  if (stop_ != nullptr && stop_->load(std::memory_order_relaxed)) {
    found = StopReason::kStopRequested;
  } else if (has_deadline_ && now_() >= deadline_) {
    found = StopReason::kDeadline;
  } else {
    return false;
  }
  // The first reason found wins; a thread that loses the race keeps the winner's.
  StopReason none = StopReason::kNone;
  reason_->compare_exchange_strong(none, found, std::memory_order_acq_rel);
  return true;
}

double Termination::secondsLeft() const {
  if (!has_deadline_) return std::numeric_limits<double>::infinity();
  return std::chrono::duration<double>(deadline_ - now_()).count();
}

}  // namespace tensegrone
