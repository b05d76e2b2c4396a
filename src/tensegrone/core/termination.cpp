#include "tensegrone/core/termination.hpp"

#include <limits>

namespace tensegrone {

const char* toString(StopReason r) {
  switch (r) {
    case StopReason::kNone:
      return "none";
    case StopReason::kBudget:
      return "budget";
    case StopReason::kDeadline:
      return "deadline";
    case StopReason::kStopRequested:
      return "stop";
  }
  return "none";
}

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
  if (*reason_ != StopReason::kNone) return true;
  if (stop_ != nullptr && stop_->load(std::memory_order_relaxed)) {
    *reason_ = StopReason::kStopRequested;
    return true;
  }
  if (has_deadline_ && now_() >= deadline_) {
    *reason_ = StopReason::kDeadline;
    return true;
  }
  return false;
}

double Termination::secondsLeft() const {
  if (!has_deadline_) return std::numeric_limits<double>::infinity();
  return std::chrono::duration<double>(deadline_ - now_()).count();
}

}  // namespace tensegrone
