#include "tamp/domains/clutter/symbolic_motion_planner.h"

#include "tamp/common/stopwatch.h"

namespace tamp::domains::clutter {

int SymbolicMotionPlanner::simulate(const std::vector<Primitive>& plan, const ClutterState& state) {
  const ScopedTimer timer(seconds_);
  // One motion query per primitive, whichever planner asks: TMP-IDAN asks once for a hyper-arc
  // of several primitives (hand-over + place), the PDDL loop once per ground action, and both
  // pay the same for the same primitives.
  ClutterState scratch = state;
  for (const Primitive& p : plan) {
    if (!scratch.applicable(p)) {
      ++attempts_;  // one query that found nothing
      return 0;
    }
    attempts_ += static_cast<std::size_t>(candidates_);
    scratch.apply(p);
  }
  return candidates_;
}

}  // namespace tamp::domains::clutter
