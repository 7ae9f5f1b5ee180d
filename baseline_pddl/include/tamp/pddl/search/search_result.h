#pragma once
// What a search returns: expected outcomes are values (SearchStatus), with the plan and the
// statistics the CLI and the run records print.
#include <cstddef>
#include <string>
#include <vector>

#include "tamp/pddl/resource_limits.h"

namespace tamp::pddl {

/// Printed and recorded as the run status it maps to (domains' RunStatus: time_limit, ...).
enum class SearchStatus { kSolved, kUnsolvable, kTimeout, kMemoryLimit };

struct SearchStatistics {
  long long expanded = 0;
  long long generated = 0;
  long long evaluated = 0;  ///< heuristic evaluations (one per registered state)
  long long reopened = 0;
  long long dead_ends = 0;
  int registered_states = 0;
  std::size_t bytes_per_state = 0;           ///< packed state only, as Fast Downward reports it
  std::size_t unpacked_bytes_per_state = 0;  ///< one bit per atom, for comparison
  int state_variables = 0;                   ///< variables after merging mutex groups
  std::size_t search_bytes = 0;              ///< registry + side arrays + open list at the end
  long long initial_h = 0;                   ///< a Cost; Heuristic::kDeadEnd for a dead end
  double seconds = 0.0;
};

struct SearchResult {
  SearchStatus status = SearchStatus::kUnsolvable;
  std::vector<int> plan;  ///< ground operator ids
  long long cost = 0;     ///< the plan's real cost (a Cost)
  SearchStatistics stats;
};

using SearchLimits = ResourceLimits;

}  // namespace tamp::pddl
