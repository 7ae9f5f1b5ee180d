#include "tamp/domains/clutter/symbolic_motion_planner.h"

#include "tamp/stopwatch.h"

namespace tamp::domains::clutter {

int SymbolicMotionPlanner::simulate(const std::vector<Primitive>& plan, const ClutterState& state) {
  const ScopedTimer timer(seconds_);
  ClutterState scratch = state;
  for (const Primitive& p : plan) {
    if (!scratch.applicable(p)) {
      ++attempts_;  // one query that found nothing
      return 0;
    }
    scratch.apply(p);
  }
  attempts_ += static_cast<std::size_t>(candidates_);
  return candidates_;
}

}  // namespace tamp::domains::clutter
