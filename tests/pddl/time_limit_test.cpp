// Time limits on inputs that need far more than the limit: parsing, grounding, the heuristics'
// set-up, the search and a single heuristic evaluation each stop with the time-limit status
// (parsing: ParseTimeLimit). How close to the limit they stop is a timing, measured in the main
// job's records (docs/results/), not asserted here.
#include <gtest/gtest.h>

#include "pddl_test_util.h"
#include "tamp/domains/pddl_problem.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/s_expression.h"
#include "tamp/pddl/search/eager_search.h"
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

TEST(TimeLimit, EndsParsingOfALargeProblem) {
  const Domain domain = parseDomainFile(std::string(TAMP_DOMAINS_DIR) + "/" +
                                        domains::pddl_writers::domainFile("clutter", "counts"));
  const std::string text = domains::writePddlProblem({"clutter", "counts", 1024, 1});
  ParseOptions late;
  late.deadline = Deadline::in(1e-9);
  EXPECT_THROW(parseProblem(text, domain, "big.pddl", late), ParseTimeLimit);
  EXPECT_THROW(readSExpressions(text, "big.pddl", late.deadline), ParseTimeLimit);
  // The same text parses without the deadline, and with one far away.
  late.deadline = Deadline::in(3600);
  EXPECT_GT(parseProblem(text, domain, "big.pddl", late).init.size(), 1024u);
  EXPECT_GT(parseProblem(text, domain, "big.pddl").objects.size(), 1024u);
}

TEST(TimeLimit, EndsGroundingOfALargeTask) {
  const Parsed p = clutter("counts", 1024);  // grounding takes seconds
  constexpr double kLimit = 0.05;
  const GroundingResult out = ground(p.domain, p.problem, ResourceLimits{kLimit, 0});
  EXPECT_EQ(out.status, GroundingStatus::kTimeout);
  EXPECT_FALSE(out.task.has_value());
}

TEST(TimeLimit, EndsTheSearchWhateverItsHeuristicCosts) {
  // Cheap expansions (blind) and expensive ones (LM-cut on many operators): both stop.
  const Parsed p = clutter("chain", 64);
  const GroundTask task = ground(p.domain, p.problem);
  for (const char* heuristic : {"blind", "lmcut"}) {
    constexpr double kLimit = 0.2;
    PlannerConfiguration planner(task, PlannerSpec{"astar", heuristic});
    const SearchResult r = planner.search(SearchLimits{kLimit, 0});
    EXPECT_EQ(r.status, SearchStatus::kTimeout) << heuristic;
  }
}

/// An evaluation that runs until it is interrupted (within any sensible limit): it only calls
/// the interruption check. With none set it returns 0, so a search that does not set the check
/// solves the task.
class EvaluationUntilInterrupted final : public Heuristic {
 public:
  Cost evaluate(const PackedWord* /*state*/) override {
    for (long long i = 0; i < 4'000'000'000LL; ++i) checkInterruption();
    return 0;
  }
  std::string name() const override { return "until-interrupted"; }
};

TEST(TimeLimit, EndsTheSearchInsideOneEvaluation) {
  // Gripper 2 is solved in microseconds with h = 0: only the check inside the evaluation of the
  // initial state can end the search with a time-out.
  const auto t = testing::loadTask("gripper-domain.pddl", "gripper-2.pddl");
  for (const bool lazy : {false, true}) {
    EvaluationUntilInterrupted h;
    SearchOptions options;
    options.lazy = lazy;  // lazy: bestFirstSearch, else the eager A*
    options.limits = SearchLimits{0.05, 0};
    const SearchResult r = eagerSearch(*t.task, &h, options);
    EXPECT_EQ(r.status, SearchStatus::kTimeout) << (lazy ? "lazy" : "eager");
  }
}

TEST(TimeLimit, SolveHoldsGroundingSetUpAndSearchToOneLimit) {
  const Parsed p = clutter("conditional", 256);
  for (const double limit : {0.05, 0.5}) {
    const SolveResult r =
        solve(p.domain, p.problem, SolveConfig{"astar", "lmcut"}, ResourceLimits{limit, 0});
    EXPECT_EQ(r.status, SearchStatus::kTimeout) << limit;
  }
}

}  // namespace
}  // namespace tamp::pddl
