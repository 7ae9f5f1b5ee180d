#include "tamp/domains/pddl_planner_config.h"

#include "tamp/domains/run_observer.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/search/search_factory.h"

namespace tamp::domains {

std::string PddlPlannerConfig::name() const {
  std::string n = pddl::plannerName(pddl::findSearch(search), heuristic);
  if (encoding != "counts") n += "@" + encoding;
  if (relevant_only) n += "+rel";
  return n;
}

pddl::PddlTampConfig PddlPlannerConfig::loopConfig(const Deadline& deadline,
                                                   std::size_t memory_bytes,
                                                   RunObserver* observer) const {
  pddl::PddlTampConfig loop;
  loop.solve = solveConfig();
  loop.time_limit_s = time_limit_s;
  loop.deadline = deadline;
  loop.memory_bytes = memory_bytes;
  loop.max_replans = max_replans;
  loop.on_plan = planObserver(observer);
  return loop;
}

std::optional<PddlPlannerConfig> parsePddlPlannerName(const std::string& name) {
  PddlPlannerConfig c;
  std::string base = name;
  if (base.size() > 4 && base.substr(base.size() - 4) == "+rel") {
    c.relevant_only = true;
    base.resize(base.size() - 4);
  }
  if (const auto at = base.find('@'); at != std::string::npos) {
    c.encoding = base.substr(at + 1);
    base = base.substr(0, at);
    if (c.encoding != "conditional" && c.encoding != "counts" && c.encoding != "chain")
      return std::nullopt;
  }
  // A search that fixes its heuristic is named alone ("ucs"); any other is "search-heuristic".
  if (const pddl::SearchEntry* s = pddl::lookupSearch(base); s && !s->fixed_heuristic.empty()) {
    c.search = base;
    c.heuristic = std::string(s->fixed_heuristic);
    return c;
  }
  const auto dash = base.find('-');
  if (dash == std::string::npos) return std::nullopt;
  c.search = base.substr(0, dash);
  c.heuristic = base.substr(dash + 1);
  const pddl::SearchEntry* s = pddl::lookupSearch(c.search);
  if (!s || !s->fixed_heuristic.empty() || !pddl::lookupHeuristic(c.heuristic)) return std::nullopt;
  return c;
}

}  // namespace tamp::domains
