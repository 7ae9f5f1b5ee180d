#include "tamp/pddl/search/planner_configuration.h"

#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/search/best_first_search.h"
#include "tamp/pddl/search/search_factory.h"

namespace tamp::pddl {

PlannerConfiguration::PlannerConfiguration(const GroundTask& task, const PlannerSpec& spec)
    : task_(task) {
  findSearch(spec.search);  // an unknown name is refused with the table's list
  if (spec.weight < 1)
    throw PddlError("weight " + std::to_string(spec.weight) + ": expected an integer >= 1");
  const std::string& s = spec.search;
  if (s == "lama") {
    name_ = "lama";
    options_.algorithm = SearchAlgorithm::kGreedy;
    options_.lazy = true;
    options_.preferred_operators = true;
    options_.boost = 1000;
    options_.cost_type = CostType::kOne;
    options_.reopen_closed = false;
    heuristics_.push_back(makeHeuristic("ff", task, CostType::kOne));
    heuristics_.push_back(makeHeuristic("lmcount", task, CostType::kOne, false));
  } else {
    if (s == "astar" || s == "gbfs" || s == "ucs" || s == "wastar")
      options_.algorithm = parseSearchAlgorithm(s);
    else if (s == "lazy-gbfs")
      options_.algorithm = SearchAlgorithm::kGreedy;
    else if (s == "lazy-wastar")
      options_.algorithm = SearchAlgorithm::kWeightedAStar;
    else
      throw PddlError("search '" + s + "' has no configuration");  // a table row without one
    options_.lazy = s.rfind("lazy-", 0) == 0;
    options_.weight = spec.weight;
    const bool ucs = options_.algorithm == SearchAlgorithm::kUniformCost;
    options_.preferred_operators = spec.preferred && !ucs;
    // Fast Downward's lazy_greedy and eager_greedy do not reopen; its wastar searches do.
    options_.reopen_closed = options_.algorithm != SearchAlgorithm::kGreedy;
    heuristics_.push_back(makeHeuristic(ucs ? "blind" : spec.heuristic, task, CostType::kNormal,
                                        options_.preferred_operators));
    const bool weighted = options_.algorithm == SearchAlgorithm::kWeightedAStar;
    name_ = ucs ? "ucs"
                : s + (weighted ? std::to_string(spec.weight) : "") + "-" + spec.heuristic +
                      (options_.preferred_operators ? "+pref" : "");
  }
  for (auto& h : heuristics_) {
    keys_.push_back(h.get());
    if (options_.preferred_operators && h->providesPreferredOperators())
      preferred_.push_back(h.get());
  }
}

PlannerConfiguration::PlannerConfiguration(PlannerConfiguration&&) noexcept = default;
PlannerConfiguration::~PlannerConfiguration() = default;

SearchResult PlannerConfiguration::search(const SearchLimits& limits) {
  SearchOptions o = options_;
  o.limits = limits;
  const bool classic = !o.lazy && !o.preferred_operators && keys_.size() == 1 &&
                       o.algorithm != SearchAlgorithm::kWeightedAStar;
  if (classic) return eagerSearch(task_, keys_[0], o);
  return bestFirstSearch(task_, keys_, preferred_, o);
}

}  // namespace tamp::pddl
