#pragma once
// A point on the monotonic clock past which a whole run must stop: task planning, motion
// planning and execution all check the same one, so a run's overall time limit bounds everything
// it does (the phase limits, such as task planning's, are budgets of their own on top). A
// default-constructed Deadline never expires. In tamp::common, so that idan, baseline_pddl and
// geometry share it without depending on each other.
#include <chrono>
#include <limits>
#include <optional>
#include <stdexcept>

namespace tamp {

class Deadline {
 public:
  using Clock = std::chrono::steady_clock;

  /// Never expires.
  Deadline() = default;
  /// `seconds` from now; <= 0: never expires.
  static Deadline in(double seconds) {
    Deadline d;
    if (seconds > 0)
      d.at_ = Clock::now() +
              std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(seconds));
    return d;
  }

  bool isSet() const { return at_.has_value(); }
  bool expired() const { return at_ && Clock::now() >= *at_; }
  /// Seconds left (0 once expired); +infinity when never expiring.
  double remainingSeconds() const {
    if (!at_) return std::numeric_limits<double>::infinity();
    const double left = std::chrono::duration<double>(*at_ - Clock::now()).count();
    return left > 0 ? left : 0.0;
  }
  /// `budget` capped at what is left: the time one bounded step (an OMPL attempt, a search) may
  /// take without overrunning the deadline.
  double cap(double budget) const {
    const double left = remainingSeconds();
    return budget < left ? budget : left;
  }

 private:
  std::optional<Clock::time_point> at_;
};

/// Thrown by set-up work that has no useful partial result (generating an instance) when its
/// deadline passes; the run that asked for it ends with status time_limit.
struct DeadlinePassed : std::runtime_error {
  using std::runtime_error::runtime_error;
};

}  // namespace tamp
