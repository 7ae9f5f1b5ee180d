#pragma once
#include <memory>
#include <string>
#include <vector>

#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/heuristics/heuristic.h"

namespace tamp::pddl {

/// The names accepted by makeHeuristic, in a stable order.
const std::vector<std::string>& heuristicNames();

/// blind, goalcount, hmax, hadd, ff, lmcut, lmcount; throws PddlError naming the valid choices
/// otherwise. `cost_type` is the operator cost the heuristic sees (cost.h); goalcount ignores it.
/// `preferred_operators`: lmcount computes its preferred operators only when asked (they cost a
/// pass over the applicable operators); h_FF always reports them.
std::unique_ptr<Heuristic> makeHeuristic(const std::string& name, const GroundTask& task,
                                         CostType cost_type = CostType::kNormal,
                                         bool preferred_operators = false);

}  // namespace tamp::pddl
