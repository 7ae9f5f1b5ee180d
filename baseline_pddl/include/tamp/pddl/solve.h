#pragma once
// One PDDL solve: ground a parsed problem, drop what the goal does not depend on
// (relevance_analysis.h), search it with a search and heuristic named in their
// tables (search_factory.h, heuristic_factory.h) and check the plan with the project's own
// validator. Everything that plans with the baseline goes through here: `tamp plan`, and every
// domain's PDDL-TAMP loop (pddl_tamp_loop.h), so a new search or heuristic needs only its table
// entry to be available everywhere.
//
// Expected outcomes are values: a time or memory limit ends grounding or search with a status,
// and says in which phase it did.
#include <optional>
#include <string>
#include <vector>

#include "tamp/pddl/ast.h"
#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/plan_validator.h"
#include "tamp/pddl/resource_limits.h"
#include "tamp/pddl/search/search_result.h"

namespace tamp::pddl {

struct SolveConfig {
  std::string search = "astar";  ///< a name of searchTable()
  /// A name of heuristicTable(); a search that fixes its own heuristic ignores it.
  std::string heuristic = "ff";
  int weight = 1;          ///< wastar, lazy-wastar
  bool preferred = false;  ///< use the heuristic's preferred operators
  /// "astar-ff", or "ucs" for a search that fixes its heuristic (search_factory.h).
  std::string plannerName() const;
};

enum class SolvePhase { kGrounding, kSearch };

struct SolveResult {
  SearchStatus status = SearchStatus::kUnsolvable;
  SolvePhase phase = SolvePhase::kGrounding;  ///< the phase that decided the status
  std::optional<GroundTask> task;  ///< set once grounding finished; after relevance analysis
  std::vector<int> plan;           ///< operator ids of `task`, when solved
  long long cost = 0;
  SearchStatistics stats;     ///< of the search; zero when grounding ended the solve
  PlanValidation validation;  ///< of `plan`, when solved
  std::string heuristic;      ///< the heuristic that ran (the search's own, if it fixes one)
  std::string planner;        ///< the configuration's full name ("wastar5-ff+pref", "lama")
  double grounding_seconds = 0.0;
  double search_seconds = 0.0;  ///< heuristic construction and search

  /// Solved, and the validator confirmed the plan and its cost (anything else is a bug).
  bool planValidated() const {
    return status == SearchStatus::kSolved && validation.valid && validation.cost == cost;
  }
};

/// Grounds and solves `problem` within `limits`: time counts from this call over grounding and
/// search (a search that has no time left is not started), memory is the process's resident
/// size. Throws PddlError for an unknown search or heuristic name, or a problem the grounder
/// rejects.
SolveResult solve(const Domain& domain, const Problem& problem, const SolveConfig& config,
                  const ResourceLimits& limits = {});

}  // namespace tamp::pddl
