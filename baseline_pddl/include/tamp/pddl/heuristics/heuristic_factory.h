#pragma once
// The heuristics of the baseline by name, in one table (name, factory, admissible): what
// `tamp plan --heuristic`, the planner names of run records and pddl::solve accept.
#include <memory>
#include <string>
#include <string_view>
#include <vector>

#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/heuristics/heuristic.h"

namespace tamp::pddl {

struct HeuristicEntry {
  std::string_view name;
  /// Never overestimates the optimal cost (A* with it returns optimal plans).
  bool admissible = false;
  /// `cost_type`: the operator cost the heuristic sees (cost.h; goalcount ignores it);
  /// `preferred_operators`: lmcount computes its preferred operators only when asked (they cost
  /// a pass over the applicable operators); h_FF always reports them.
  std::unique_ptr<Heuristic> (*make)(const GroundTask& task, CostType cost_type,
                                     bool preferred_operators);
};

/// Every heuristic, in a stable order.
const std::vector<HeuristicEntry>& heuristicTable();

/// The entry named `name`; throws PddlError naming the valid choices otherwise.
const HeuristicEntry& findHeuristic(std::string_view name);
/// The entry named `name`, or null.
const HeuristicEntry* lookupHeuristic(std::string_view name);

/// The names of heuristicTable(), in its order.
const std::vector<std::string>& heuristicNames();

/// findHeuristic(name).make(task, cost_type, preferred_operators).
std::unique_ptr<Heuristic> makeHeuristic(const std::string& name, const GroundTask& task,
                                         CostType cost_type = CostType::kNormal,
                                         bool preferred_operators = false);

}  // namespace tamp::pddl
