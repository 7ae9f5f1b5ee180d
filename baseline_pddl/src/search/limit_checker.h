#pragma once
// The time and memory limits of one search (private to search/). The time limit counts from the
// checker's construction, so the search's own set-up is inside it. The clock is read at every
// expansion, before every heuristic evaluation and now and then inside one (LM-cut: every few
// cuts; InterruptibleEvaluations): one LM-cut evaluation on a large clutter task costs
// milliseconds, so reading it only every 64th expansion lets a 3 s limit overshoot by seconds,
// while a read costs tens of nanoseconds. The resident size is read every 1024 expansions (a few
// microseconds each).
#include <optional>
#include <vector>

#include "tamp/common/memory_usage.h"
#include "tamp/common/stopwatch.h"
#include "tamp/pddl/heuristics/heuristic.h"
#include "tamp/pddl/search/search_result.h"

namespace tamp::pddl::detail {

/// Thrown by LimitChecker::checkTime() before or from inside an evaluation; the search's run()
/// turns it into SearchStatus::kTimeout.
struct TimeLimitReached {};

class LimitChecker {
 public:
  explicit LimitChecker(const ResourceLimits& limits) : limits_(limits) {}

  /// Starts the statistics' clock again (the search proper begins after its set-up); the limit
  /// still counts from construction.
  void restart() { search_.restart(); }
  /// Seconds since restart(): the search's own time (SearchStatistics::seconds).
  double elapsed() const { return search_.seconds(); }
  /// After `expanded` expansions: the limit status if a limit is exceeded now.
  std::optional<SearchStatus> check(long long expanded) const {
    if (timeUp()) return SearchStatus::kTimeout;
    if ((expanded & 1023) == 0 && limits_.memory_bytes > 0 &&
        currentResidentBytes() > limits_.memory_bytes)
      return SearchStatus::kMemoryLimit;
    return std::nullopt;
  }
  /// Throws TimeLimitReached when the time limit has passed (before an evaluation).
  void checkTime() const {
    if (timeUp()) throw TimeLimitReached{};
  }

 private:
  bool timeUp() const {
    return limits_.time_seconds > 0 && since_start_.seconds() > limits_.time_seconds;
  }

  ResourceLimits limits_;
  Stopwatch since_start_;  // the limit's clock
  Stopwatch search_;       // the statistics' clock
};

/// While it lives, the heuristics' evaluations check the time limit of `limits` (they outlive
/// the search, so the check is removed again).
class InterruptibleEvaluations {
 public:
  InterruptibleEvaluations(const std::vector<Heuristic*>& heuristics, const LimitChecker& limits)
      : heuristics_(heuristics) {
    for (Heuristic* h : heuristics_) h->setInterruptionCheck([&limits] { limits.checkTime(); });
  }
  ~InterruptibleEvaluations() {
    for (Heuristic* h : heuristics_) h->setInterruptionCheck({});
  }
  InterruptibleEvaluations(const InterruptibleEvaluations&) = delete;
  InterruptibleEvaluations& operator=(const InterruptibleEvaluations&) = delete;

 private:
  std::vector<Heuristic*> heuristics_;
};

}  // namespace tamp::pddl::detail
