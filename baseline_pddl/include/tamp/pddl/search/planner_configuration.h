#pragma once
// Named search configurations of the baseline, built for one ground task: the one place where a
// search name, a heuristic name and their options become a search with its heuristics, for
// `tamp plan` and the PDDL loops of the domains alike.
//   astar, gbfs, ucs       eager search (eager_search.h); with `preferred`: the heuristic's
//                          preferred operators in alternation open lists (best_first_search.h)
//   wastar                 eager weighted A* (key g + W * h)
//   lazy-gbfs, lazy-wastar lazy search (deferred evaluation)
//   lama                   Fast Downward's `lama-first` alias: lazy greedy search over
//                          [h_FF, landmark count] alternating, both at unit cost
//                          (`adapt_costs(one)`), preferred operators of h_FF (the landmark
//                          heuristic's are off: `pref=false` in that alias), preferred-only lists
//                          boosted by 1000 after progress, `cost_type=one`, no reopening.
//                          The heuristic name is ignored.
#include <memory>
#include <string>
#include <vector>

#include "tamp/pddl/ground_task.h"
#include "tamp/pddl/heuristics/heuristic.h"
#include "tamp/pddl/search/eager_search.h"
#include "tamp/pddl/search/search_result.h"

namespace tamp::pddl {

struct PlannerSpec {
  std::string search = "astar";
  std::string heuristic = "ff";
  int weight = 1;          ///< wastar, lazy-wastar
  bool preferred = false;  ///< use the heuristic's preferred operators
};

class PlannerConfiguration {
 public:
  /// Throws PddlError for an unknown search or heuristic or a weight below 1.
  PlannerConfiguration(const GroundTask& task, const PlannerSpec& spec);
  PlannerConfiguration(PlannerConfiguration&&) noexcept;
  ~PlannerConfiguration();

  /// Runs the search once (the heuristics keep per-state data: build one per search).
  SearchResult search(const SearchLimits& limits);
  /// "lama", "astar-lmcut", "ucs", "lazy-gbfs-ff+pref", "wastar5-ff".
  const std::string& name() const { return name_; }
  const SearchOptions& options() const { return options_; }

 private:
  const GroundTask& task_;
  std::string name_;
  SearchOptions options_;
  std::vector<std::unique_ptr<Heuristic>> heuristics_;
  std::vector<Heuristic*> keys_;
  std::vector<Heuristic*> preferred_;
};

}  // namespace tamp::pddl
