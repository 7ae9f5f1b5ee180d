#pragma once
// Satisficing best-first search in the shape of Fast Downward's `lazy` and `eager` searches with
// alternation open lists, the searches that LAMA (Richter & Westphal 2010) is built from:
// - lazy (deferred evaluation): an expanded state's successors enter the open lists with the
//   expanded state's estimates, keyed per heuristic; a state is evaluated when it is taken from
//   the open list, and only then its successors are generated (Richter & Helmert 2009).
// - eager: each new successor is evaluated when generated; preferred operators are those of the
//   expanded state (which is evaluated once more for them, as Fast Downward does).
// - keys: greedy h_i, weighted A* g + W * h_i (g in the options' cost type); one sub-list per
//   heuristic, plus a preferred-only sub-list per heuristic when preferred operators are used,
//   alternated and boosted after progress (a new best value of any heuristic).
// - dead ends: a state is pruned when any heuristic calls it a dead end (all heuristics here are
//   safe: their dead ends are dead ends of the delete relaxation).
// Path-dependent heuristics (landmark counting) get every transition before the child is
// evaluated: in lazy search the first path to reach a state (or a cheaper one when reopening),
// in eager search every path. Ties: first in, first out; successors in the generator's order.
// The goal is tested when a state is expanded. Plans are validated by the caller.
#include <vector>

#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/heuristics/heuristic.h"
#include "tamp/pddl/search/eager_search.h"
#include "tamp/pddl/search/search_result.h"

namespace tamp::pddl {

/// `heuristics` key the open lists (at least one); `preferred` are those whose preferred
/// operators are used (a subset of `heuristics`; ignored unless options.preferred_operators).
/// options.algorithm: kGreedy, kWeightedAStar or kAStar (= weighted A* with weight 1).
SearchResult bestFirstSearch(const GroundTask& task, const std::vector<Heuristic*>& heuristics,
                             const std::vector<Heuristic*>& preferred,
                             const SearchOptions& options);

}  // namespace tamp::pddl
