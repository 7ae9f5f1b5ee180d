#include "tamp/pddl/plan_validator.h"

#include <algorithm>
#include <cctype>

namespace tamp::pddl {

PlanValidation validatePlan(const GroundTask& task, const std::vector<int>& plan) {
  PlanValidation v;
  std::vector<bool> state(task.numAtoms(), false);
  for (int a : task.initial()) state[a] = true;
  for (std::size_t step = 0; step < plan.size(); ++step) {
    if (plan[step] < 0 || plan[step] >= task.numOperators()) {
      v.error = "step " + std::to_string(step + 1) + ": no such operator";
      return v;
    }
    const Operator& op = task.op(plan[step]);
    const std::string where = "step " + std::to_string(step + 1) + " " + op.name + ": ";
    for (int p : op.precondition)
      if (!state[p]) {
        v.error = where + "precondition " + task.atomName(p) + " is false";
        return v;
      }
    for (int p : op.negative_precondition)
      if (state[p]) {
        v.error = where + "precondition (not " + task.atomName(p) + ") is false";
        return v;
      }
    auto holds = [&](const ConditionalEffect& e) {
      return std::all_of(e.condition.begin(), e.condition.end(), [&](int c) { return state[c]; }) &&
             std::none_of(e.negative_condition.begin(), e.negative_condition.end(),
                          [&](int c) { return state[c]; });
    };
    std::vector<int> adds(op.add), dels(op.del);
    for (const ConditionalEffect& e : op.conditional)
      if (holds(e)) (e.is_add ? adds : dels).push_back(e.atom);
    for (int d : dels) state[d] = false;
    for (int a : adds) state[a] = true;
    v.cost += op.cost;
  }
  if (!task.goalReachable()) {
    v.error = "the goal contains an atom that can never become true";
    return v;
  }
  for (int g : task.goal())
    if (!state[g]) {
      v.error = "after the plan the goal " + task.atomName(g) + " is false";
      return v;
    }
  for (int g : task.negativeGoal())
    if (state[g]) {
      v.error = "after the plan the goal (not " + task.atomName(g) + ") is false";
      return v;
    }
  v.valid = true;
  return v;
}

PlanValidation validatePlanByName(const GroundTask& task, const std::vector<std::string>& plan) {
  std::vector<int> ids;
  for (std::size_t i = 0; i < plan.size(); ++i) {
    std::string name = plan[i];
    std::transform(name.begin(), name.end(), name.begin(),
                   [](unsigned char c) { return static_cast<char>(std::tolower(c)); });
    const int id = task.findOperator(name);
    if (id < 0) {
      PlanValidation v;
      v.error = "step " + std::to_string(i + 1) + ": unknown or unreachable action " + plan[i];
      return v;
    }
    ids.push_back(id);
  }
  return validatePlan(task, ids);
}

}  // namespace tamp::pddl
