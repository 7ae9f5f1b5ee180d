#pragma once
// Several seeded OMPL attempts at one request: the retry policy every skill and in-the-loop
// query shares. An attempt that ends with an invalid start or goal says that no other seed will
// help; a timeout may be luck.

#include <cstdint>
#include <functional>

#include "tamp/geometry/planning/motion_planner.h"

namespace tamp::geometry {

struct AttemptOptions {
  int attempts = 3;
  bool stop_when_solved = true;   ///< false: count the solutions of every attempt
  bool stop_when_invalid = true;  ///< false: an invalid start or goal does not end the attempts
  /// Called before each attempt (its index) to change the request, e.g. another goal.
  std::function<void(int, PlanRequest&)> before;
  /// Called with each attempt's result (accounting).
  std::function<void(const PlanResult&)> after;
};

struct AttemptsOutcome {
  int solved = 0;
  PlanResult result;                      ///< the first solved attempt, else the last one
  PlanStatus last = PlanStatus::Timeout;  ///< status of the last attempt made
  /// Status of the last attempt that failed other than by timeout (Timeout when none did).
  PlanStatus last_invalid = PlanStatus::Timeout;
  bool ok() const { return solved > 0; }
};

/// Up to options.attempts plans of `request`, each seeded by `next_seed()`.
AttemptsOutcome planWithAttempts(MotionPlanner& planner, PlanRequest request,
                                 const std::function<std::uint64_t()>& next_seed,
                                 const AttemptOptions& options = {});

}  // namespace tamp::geometry
