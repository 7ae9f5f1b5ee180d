#pragma once
// The time and memory limits of one search (private to search/). The time limit counts from the
// checker's construction, so the search's own set-up is inside it. The clock is read at every
// expansion and before every heuristic evaluation: one LM-cut evaluation on a large clutter task
// costs milliseconds, so reading it only every 64th expansion lets a 3 s limit overshoot by
// seconds, while a read costs tens of nanoseconds. The resident size is read every
// 1024 expansions (a few microseconds each).
#include <optional>

#include "tamp/common/memory_usage.h"
#include "tamp/common/stopwatch.h"
#include "tamp/pddl/search/search_result.h"

namespace tamp::pddl::detail {

/// Thrown by LimitChecker::checkTime() from inside an evaluation; the search's run() turns it
/// into SearchStatus::kTimeout.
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

}  // namespace tamp::pddl::detail
