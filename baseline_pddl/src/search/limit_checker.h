#pragma once
// The time and memory limits of one search (private to search/): time is read every 64
// expansions and the resident size every 1024, so checking costs nothing measurable.
#include <chrono>
#include <optional>

#include "tamp/pddl/memory_usage.h"
#include "tamp/pddl/search/search_result.h"

namespace tamp::pddl::detail {

class LimitChecker {
 public:
  explicit LimitChecker(const ResourceLimits& limits)
      : limits_(limits), start_(std::chrono::steady_clock::now()) {}

  /// Starts the clock again (the search proper begins after its set-up).
  void restart() { start_ = std::chrono::steady_clock::now(); }
  double elapsed() const {
    return std::chrono::duration<double>(std::chrono::steady_clock::now() - start_).count();
  }
  /// After `expanded` expansions: the limit status if a limit is exceeded now.
  std::optional<SearchStatus> check(long long expanded) const {
    if ((expanded & 63) != 0) return std::nullopt;
    if (limits_.time_seconds > 0 && elapsed() > limits_.time_seconds) return SearchStatus::kTimeout;
    if ((expanded & 1023) == 0 && limits_.memory_bytes > 0 &&
        currentResidentBytes() > limits_.memory_bytes)
      return SearchStatus::kMemoryLimit;
    return std::nullopt;
  }

 private:
  ResourceLimits limits_;
  std::chrono::steady_clock::time_point start_;
};

}  // namespace tamp::pddl::detail
