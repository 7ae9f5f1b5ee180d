#include "tamp/geometry/planning/plan_attempts.h"

namespace tamp::geometry {

AttemptsOutcome planWithAttempts(MotionPlanner& planner, PlanRequest request,
                                 const std::function<std::uint64_t()>& next_seed,
                                 const AttemptOptions& options) {
  AttemptsOutcome out;
  for (int attempt = 0; attempt < options.attempts; ++attempt) {
    if (options.before) options.before(attempt, request);
    request.seed = next_seed();
    PlanResult r = planner.plan(request);
    if (options.after) options.after(r);
    out.last = r.status;
    if (r.solved()) {
      if (out.solved++ == 0) out.result = std::move(r);
      if (options.stop_when_solved) return out;
      continue;
    }
    out.last_invalid = r.status == PlanStatus::Timeout ? out.last_invalid : r.status;
    const bool invalid = r.status != PlanStatus::Timeout;
    if (out.solved == 0) out.result = std::move(r);
    if (invalid && options.stop_when_invalid) return out;
  }
  return out;
}

}  // namespace tamp::geometry
