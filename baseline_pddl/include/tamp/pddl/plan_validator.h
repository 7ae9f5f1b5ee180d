#pragma once
// The plan validator: applies a ground plan from the initial state with its own plain
// vector<bool> simulation (deliberately not the search's packed states or successor generator,
// so that a bug there cannot hide), checking every precondition and finally the goal.
// Every plan the planner reports goes through validatePlan first.
#include <string>
#include <vector>

#include "tamp/pddl/ground_task.h"

namespace tamp::pddl {

struct PlanValidation {
  bool valid = false;
  long long cost = 0;
  std::string
      error;  ///< empty when valid: e.g. "step 3 (move d1 a b): precondition (clear b) is false"
};

PlanValidation validatePlan(const GroundTask& task, const std::vector<int>& plan);

/// The same for a plan given by operator names such as "(move d1 peg1 peg2)" (case-insensitive).
PlanValidation validatePlanByName(const GroundTask& task, const std::vector<std::string>& plan);

}  // namespace tamp::pddl
