#include "planner/core/manipulation_planner.hpp"

namespace planner {

Termination Termination::after(double seconds) {
  Termination t;
  const auto now = std::chrono::steady_clock::now();
  const double room = std::chrono::duration<double>(std::chrono::steady_clock::time_point::max() - now).count();
  if (seconds < room)
    t.deadline_ = now + std::chrono::duration_cast<std::chrono::steady_clock::duration>(
                            std::chrono::duration<double>(std::max(0.0, seconds)));
  return t;
}

Termination& Termination::orWhen(std::function<bool()> cancelled) {
  if (cancelled_)
    cancelled_ = [before = std::move(cancelled_), also = std::move(cancelled)] { return before() || also(); };
  else
    cancelled_ = std::move(cancelled);
  return *this;
}

bool Termination::timedOut() const {
  return deadline_ != std::chrono::steady_clock::time_point::max() && std::chrono::steady_clock::now() >= deadline_;
}

bool Termination::cancelled() const {
  return cancelled_ && cancelled_();
}

const char* toString(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved:
      return "solved";
    case PlanStatus::NoPath:
      return "no path";
    case PlanStatus::InvalidProblem:
      return "invalid problem";
    case PlanStatus::TimedOut:
      return "timed out";
    case PlanStatus::Cancelled:
      return "cancelled";
  }
  return "?";
}

}  // namespace planner
