// Time limits on inputs that need far more than the limit: grounding, the heuristics' set-up and
// the search each stop with the time-limit status, near the limit. The bound asserted is generous
// (2x + 1 s, for a loaded machine); how close the limit is held is measured, not asserted
// (docs/run_records.md).
#include <gtest/gtest.h>

#include "tamp/common/stopwatch.h"
#include "tamp/domains/pddl_problem.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/search/planner_configuration.h"
#include "tamp/pddl/solve.h"

namespace tamp::pddl {
namespace {

struct Parsed {
  Domain domain;
  Problem problem;
};

Parsed clutter(const std::string& encoding, int objects) {
  Parsed p{parseDomainFile(std::string(TAMP_DOMAINS_DIR) + "/" +
                           domains::pddl_writers::domainFile("clutter", encoding)),
           {}};
  p.problem = parseProblem(domains::writePddlProblem({"clutter", encoding, objects, 1}), p.domain,
                           "clutter.pddl");
  return p;
}

double generous(double limit) {
  return 2 * limit + 1.0;
}

TEST(TimeLimit, EndsGroundingOfALargeTask) {
  const Parsed p = clutter("counts", 1024);  // grounding takes seconds
  constexpr double kLimit = 0.05;
  const Stopwatch watch;
  const GroundingResult out = ground(p.domain, p.problem, ResourceLimits{kLimit, 0});
  EXPECT_EQ(out.status, GroundingStatus::kTimeout);
  EXPECT_FALSE(out.task.has_value());
  EXPECT_LT(watch.seconds(), generous(kLimit));
}

TEST(TimeLimit, EndsTheSearchWhateverItsHeuristicCosts) {
  // Cheap expansions (blind) and expensive ones (LM-cut on many operators): both stop.
  const Parsed p = clutter("chain", 64);
  const GroundTask task = ground(p.domain, p.problem);
  for (const char* heuristic : {"blind", "lmcut"}) {
    constexpr double kLimit = 0.2;
    PlannerConfiguration planner(task, PlannerSpec{"astar", heuristic});
    const Stopwatch watch;
    const SearchResult r = planner.search(SearchLimits{kLimit, 0});
    EXPECT_EQ(r.status, SearchStatus::kTimeout) << heuristic;
    EXPECT_LT(r.stats.seconds, generous(kLimit)) << heuristic;
    EXPECT_LT(watch.seconds(), generous(kLimit)) << heuristic;
  }
}

TEST(TimeLimit, SolveHoldsGroundingSetUpAndSearchToOneLimit) {
  const Parsed p = clutter("conditional", 256);
  for (const double limit : {0.05, 0.5}) {
    const Stopwatch watch;
    const SolveResult r =
        solve(p.domain, p.problem, SolveConfig{"astar", "lmcut"}, ResourceLimits{limit, 0});
    EXPECT_EQ(r.status, SearchStatus::kTimeout) << limit;
    EXPECT_LT(r.grounding_seconds + r.search_seconds, generous(limit)) << limit;
    EXPECT_LT(watch.seconds(), generous(limit)) << limit;
  }
}

}  // namespace
}  // namespace tamp::pddl
