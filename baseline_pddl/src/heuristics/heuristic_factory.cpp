#include "tamp/pddl/heuristics/heuristic_factory.h"

#include "tamp/pddl/heuristics/blind_heuristic.h"
#include "tamp/pddl/heuristics/goal_count_heuristic.h"
#include "tamp/pddl/heuristics/landmark_count_heuristic.h"
#include "tamp/pddl/heuristics/lmcut_heuristic.h"
#include "tamp/pddl/heuristics/relaxation_heuristic.h"
#include "tamp/pddl/pddl_error.h"

namespace tamp::pddl {

const std::vector<std::string>& heuristicNames() {
  static const std::vector<std::string> names = {"blind", "goalcount", "hmax",   "hadd",
                                                 "ff",    "lmcut",     "lmcount"};
  return names;
}

std::unique_ptr<Heuristic> makeHeuristic(const std::string& name, const GroundTask& task,
                                         CostType cost_type, bool preferred_operators) {
  if (name == "blind") return std::make_unique<BlindHeuristic>(task, cost_type);
  if (name == "goalcount") return std::make_unique<GoalCountHeuristic>(task);
  if (name == "hmax")
    return std::make_unique<RelaxationHeuristic>(task, RelaxationKind::kMax, cost_type);
  if (name == "hadd")
    return std::make_unique<RelaxationHeuristic>(task, RelaxationKind::kAdd, cost_type);
  if (name == "ff")
    return std::make_unique<RelaxationHeuristic>(task, RelaxationKind::kFF, cost_type);
  if (name == "lmcut") return std::make_unique<LmCutHeuristic>(task, cost_type);
  if (name == "lmcount")
    return std::make_unique<LandmarkCountHeuristic>(task, cost_type, preferred_operators);
  throw PddlError("unknown heuristic '" + name +
                  "'; expected blind, goalcount, hmax, hadd, ff, lmcut or lmcount");
}

}  // namespace tamp::pddl
