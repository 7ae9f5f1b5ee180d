#include "tamp/pddl/heuristics/heuristic_factory.h"

#include "../name_table.h"
#include "tamp/pddl/heuristics/blind_heuristic.h"
#include "tamp/pddl/heuristics/goal_count_heuristic.h"
#include "tamp/pddl/heuristics/landmark_count_heuristic.h"
#include "tamp/pddl/heuristics/lmcut_heuristic.h"
#include "tamp/pddl/heuristics/relaxation_heuristic.h"
#include "tamp/pddl/pddl_error.h"

namespace tamp::pddl {
namespace {

template <class H>
std::unique_ptr<Heuristic> make(const GroundTask& task, CostType cost_type, bool) {
  return std::make_unique<H>(task, cost_type);
}

std::unique_ptr<Heuristic> makeGoalCount(const GroundTask& task, CostType, bool) {
  return std::make_unique<GoalCountHeuristic>(task);
}

template <RelaxationKind kKind>
std::unique_ptr<Heuristic> makeRelaxation(const GroundTask& task, CostType cost_type, bool) {
  return std::make_unique<RelaxationHeuristic>(task, kKind, cost_type);
}

std::unique_ptr<Heuristic> makeLandmarkCount(const GroundTask& task, CostType cost_type,
                                             bool preferred_operators) {
  return std::make_unique<LandmarkCountHeuristic>(task, cost_type, preferred_operators);
}

}  // namespace

const std::vector<HeuristicEntry>& heuristicTable() {
  static const std::vector<HeuristicEntry> table = {
      {"blind", true, &make<BlindHeuristic>},
      {"goalcount", false, &makeGoalCount},
      {"hmax", true, &makeRelaxation<RelaxationKind::kMax>},
      {"hadd", false, &makeRelaxation<RelaxationKind::kAdd>},
      {"ff", false, &makeRelaxation<RelaxationKind::kFF>},
      {"lmcut", true, &make<LmCutHeuristic>},
      {"lmcount", false, &makeLandmarkCount},
  };
  return table;
}

const std::vector<std::string>& heuristicNames() {
  static const std::vector<std::string> names = detail::namesOf(heuristicTable());
  return names;
}

const HeuristicEntry* lookupHeuristic(std::string_view name) {
  return detail::entryNamed(heuristicTable(), name);
}

const HeuristicEntry& findHeuristic(std::string_view name) {
  if (const HeuristicEntry* e = lookupHeuristic(name)) return *e;
  throw PddlError("unknown heuristic '" + std::string(name) + "'; expected " +
                  detail::nameList(heuristicNames()));
}

std::unique_ptr<Heuristic> makeHeuristic(const std::string& name, const GroundTask& task,
                                         CostType cost_type, bool preferred_operators) {
  return findHeuristic(name).make(task, cost_type, preferred_operators);
}

}  // namespace tamp::pddl
