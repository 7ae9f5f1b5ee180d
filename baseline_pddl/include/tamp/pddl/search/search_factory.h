#pragma once
// The searches of the baseline by name, in one table: what `tamp plan --search`, the planner
// names of run records ("astar-ff", "ucs") and pddl::solve accept. A search either takes the
// heuristic the caller names or fixes its own (uniform-cost search is blind by definition: it
// never consults one; lama runs its own pair), and that rule lives here only. What each search
// is, with its options, is built by PlannerConfiguration (planner_configuration.h).
#include <string>
#include <string_view>
#include <vector>

#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/search/search_result.h"

namespace tamp::pddl {

struct SearchEntry {
  std::string_view name;
  /// The heuristic this search always runs with, whatever the caller names (its name in planner
  /// names and run records); empty: the caller's, a name of heuristicTable().
  std::string_view fixed_heuristic;
};

/// Every search, in a stable order (the first is the default of the command line).
const std::vector<SearchEntry>& searchTable();

/// The entry named `name`; throws PddlError naming the valid choices otherwise.
const SearchEntry& findSearch(std::string_view name);
/// The entry named `name`, or null.
const SearchEntry* lookupSearch(std::string_view name);

/// The names of searchTable(), in its order.
const std::vector<std::string>& searchNames();

/// The heuristic `search` runs with when the caller asks for `heuristic`.
std::string effectiveHeuristic(const SearchEntry& search, const std::string& heuristic);

/// The planner's name in outputs and run records: "astar-ff", or the search alone ("ucs") when
/// it fixes its heuristic.
std::string plannerName(const SearchEntry& search, const std::string& heuristic);

}  // namespace tamp::pddl
