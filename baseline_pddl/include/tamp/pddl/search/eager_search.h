#pragma once
// Eager best-first search over the ground task (the shape of Fast Downward's `eager_search`):
// a state is evaluated once when first generated, the open list is ordered by a key, the goal is
// tested when a state is expanded (so A* with an admissible heuristic returns an optimal plan).
//   A*:  key (g + h, h), re-opens closed states reached more cheaply (needed when h is
//        admissible but inconsistent, e.g. after dead-end pruning or with LM-cut).
//   GBFS: key (h).           UCS: key (g), heuristic not consulted.
// Remaining ties: first in, first out (insertion order), and successors are generated in the
// deterministic order of successor_generator.h, so every run expands the same states.
// Search data: integer state ids from the StateRegistry; g, parent, parent operator and the
// open/closed flag are side arrays indexed by id.
#include <memory>

#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/heuristics/heuristic.h"
#include "tamp/pddl/search/search_result.h"

namespace tamp::pddl {

enum class SearchAlgorithm { kAStar, kGreedy, kUniformCost };

/// "astar", "gbfs", "ucs"; throws PddlError otherwise.
SearchAlgorithm parseSearchAlgorithm(const std::string& name);

struct SearchOptions {
  SearchAlgorithm algorithm = SearchAlgorithm::kAStar;
  bool reopen_closed = true;
  SearchLimits limits;
};

/// Runs one search. `heuristic` may be null for uniform-cost search.
SearchResult eagerSearch(const GroundTask& task, Heuristic* heuristic,
                         const SearchOptions& options);

}  // namespace tamp::pddl
