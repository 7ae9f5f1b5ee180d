#include "tamp/pddl/solve.h"

#include <new>

#include "tamp/common/stopwatch.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/relevance_analysis.h"
#include "tamp/pddl/search/planner_configuration.h"
#include "tamp/pddl/search/search_factory.h"

namespace tamp::pddl {

std::string SolveConfig::plannerName() const {
  return pddl::plannerName(findSearch(search), heuristic);
}

SolveResult solve(const Domain& domain, const Problem& problem, const SolveConfig& config,
                  const ResourceLimits& limits) {
  // Names are checked before any work, so a typo costs no grounding.
  const SearchEntry& search = findSearch(config.search);
  if (search.fixed_heuristic.empty()) findHeuristic(config.heuristic);
  const Stopwatch total;
  SolveResult result;
  result.heuristic = effectiveHeuristic(search, config.heuristic);
  result.planner = config.plannerName();

  Stopwatch phase;
  GroundingResult grounded = ground(domain, problem, limits);
  if (grounded.status != GroundingStatus::kGrounded) {
    result.grounding_seconds = phase.seconds();
    result.status = grounded.status == GroundingStatus::kTimeout ? SearchStatus::kTimeout
                                                                 : SearchStatus::kMemoryLimit;
    return result;
  }
  // Linear in the task's size: no limit checks needed. Counted as grounding, as in FD's
  // translator.
  result.task.emplace(removeIrrelevant(*grounded.task));
  grounded.task.reset();
  result.grounding_seconds = phase.seconds();
  const GroundTask& task = *result.task;

  result.phase = SolvePhase::kSearch;
  // What is left of the limit, read again after the heuristics' set-up: that counts too.
  SearchLimits search_limits = limits;
  const auto timeLeft = [&] {
    if (limits.time_seconds <= 0) return true;  // no limit
    search_limits.time_seconds = limits.time_seconds - total.seconds();
    return search_limits.time_seconds > 0;
  };
  if (!timeLeft()) {
    result.status = SearchStatus::kTimeout;
    return result;
  }
  phase.restart();
  SearchResult searched;
  try {
    PlannerConfiguration configured(
        task, PlannerSpec{config.search, result.heuristic, config.weight, config.preferred});
    result.planner = configured.name();
    if (timeLeft())
      searched = configured.search(search_limits);
    else
      searched.status = SearchStatus::kTimeout;
  } catch (const std::bad_alloc&) {
    // Building the heuristic ran out; the search reports this itself.
    searched.status = SearchStatus::kMemoryLimit;
  }
  result.search_seconds = phase.seconds();
  result.status = searched.status;
  result.stats = searched.stats;
  if (searched.status == SearchStatus::kSolved) {
    result.plan = std::move(searched.plan);
    result.cost = searched.cost;
    result.validation = validatePlan(task, result.plan);
  }
  return result;
}

}  // namespace tamp::pddl
