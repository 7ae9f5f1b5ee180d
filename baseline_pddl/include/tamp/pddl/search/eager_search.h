#pragma once
// Eager best-first search over the ground task (the shape of Fast Downward's `eager_search`):
// a state is evaluated once when first generated, the open list is ordered by a key, the goal is
// tested when a state is expanded (so A* with an admissible heuristic returns an optimal plan).
//   A*:  key (g + h, h), re-opens closed states reached more cheaply (needed when h is
//        admissible but inconsistent, e.g. after dead-end pruning or with LM-cut).
//   GBFS: key (h).           UCS: key (g), heuristic not consulted.
// Lazy search, preferred operators, several heuristics and weighted A* are best_first_search.h.
// Remaining ties: first in, first out (insertion order), and successors are generated in the
// deterministic order of successor_generator.h, so every run expands the same states.
// Search data: integer state ids from the StateRegistry; g, parent, parent operator and the
// open/closed flag are side arrays indexed by id.
#include <memory>
#include <string>

#include "tamp/pddl/cost.h"
#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/heuristics/heuristic.h"
#include "tamp/pddl/search/search_result.h"

namespace tamp::pddl {

enum class SearchAlgorithm { kAStar, kGreedy, kUniformCost, kWeightedAStar };

/// "astar", "gbfs", "ucs", "wastar"; throws PddlError otherwise.
SearchAlgorithm parseSearchAlgorithm(const std::string& name);

struct SearchOptions {
  SearchAlgorithm algorithm = SearchAlgorithm::kAStar;
  bool reopen_closed = true;
  SearchLimits limits;
  /// Deferred evaluation (Fast Downward's lazy search): successors enter the open list with
  /// their parent's estimate and are evaluated only when expanded (best_first_search.h).
  bool lazy = false;
  int weight = 1;  ///< weighted A*: key g + weight * h
  /// Use the heuristics' preferred operators: preferred-only open lists, alternated with the
  /// others and boosted by `boost` after each new best estimate.
  bool preferred_operators = false;
  int boost = 1000;
  /// The operator cost that g sums (cost.h); plans are reported at their real cost.
  CostType cost_type = CostType::kNormal;
};

/// Runs one search. `heuristic` may be null for uniform-cost search. With `lazy`,
/// `preferred_operators`, weighted A* or a cost type other than normal, this is
/// bestFirstSearch(task, {heuristic}, options).
SearchResult eagerSearch(const GroundTask& task, Heuristic* heuristic,
                         const SearchOptions& options);

}  // namespace tamp::pddl
