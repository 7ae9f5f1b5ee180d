#include "tamp/domains/clutter/symbolic_motion_planner.h"

#include <chrono>

namespace tamp::domains::clutter {

int SymbolicMotionPlanner::simulate(const std::vector<Primitive>& plan, const ClutterState& state) {
  const auto start = std::chrono::steady_clock::now();
  struct AddTime {
    double& total;
    std::chrono::steady_clock::time_point start;
    ~AddTime() {
      total += std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    }
  } add_time{seconds_, start};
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
