#include <algorithm>

#include "tamp/pddl/heuristics/blind_heuristic.h"
#include "tamp/pddl/heuristics/goal_count_heuristic.h"

namespace tamp::pddl {

BlindHeuristic::BlindHeuristic(const GroundTask& task, CostType cost_type) : task_(task) {
  if (task.numOperators() > 0) {
    min_cost_ = kInfiniteCost;
    for (const Operator& o : task.operators())
      min_cost_ = std::min(min_cost_, adjustedCost(o.cost, cost_type));
  }
}

Cost BlindHeuristic::evaluate(const PackedWord* state) {
  for (int g : task_.goal())
    if (!testAtom(state, g)) return min_cost_;
  for (int g : task_.negativeGoal())
    if (testAtom(state, g)) return min_cost_;
  return 0;
}

Cost GoalCountHeuristic::evaluate(const PackedWord* state) {
  Cost count = 0;
  for (int g : task_.goal()) count += testAtom(state, g) ? 0 : 1;
  for (int g : task_.negativeGoal()) count += testAtom(state, g) ? 1 : 0;
  return count;
}

}  // namespace tamp::pddl
