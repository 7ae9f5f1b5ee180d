// Costs near the limits of 32-bit integers: every search and heuristic works with 64-bit sums, the
// dead-end value is distinct from every real cost, and the largest operator cost the parser
// accepts (2^31 - 1) stays solvable under LM-cut.
#include <gtest/gtest.h>

#include "pddl_test_util.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/plan_validator.h"
#include "tamp/pddl/search/eager_search.h"

namespace tamp::pddl {
namespace {

// The IPC Hanoi domain with a cost per move.
std::string costlyHanoiDomain(long long move_cost) {
  return "(define (domain hanoi) (:requirements :strips :action-costs)"
         " (:predicates (clear ?x) (on ?x ?y) (smaller ?x ?y)) (:functions (total-cost) - number)"
         " (:action move :parameters (?disc ?from ?to)"
         "  :precondition (and (smaller ?to ?disc) (on ?disc ?from) (clear ?disc) (clear ?to))"
         "  :effect (and (clear ?from) (on ?disc ?to) (not (on ?disc ?from)) (not (clear ?to))"
         "   (increase (total-cost) " +
         std::to_string(move_cost) + "))))";
}

std::string withMetric(std::string problem) {
  // hanoiProblem() ends with "))))\n" closing the goal's and, the goal, and the problem.
  const auto end = problem.rfind(')');
  problem.insert(end, " (:metric minimize (total-cost))");
  return problem;
}

struct Config {
  const char* search;
  const char* heuristic;
};

void expectOptimalOrValid(long long move_cost, int discs, const Config& c) {
  const auto t = testing::loadTaskFromText(costlyHanoiDomain(move_cost),
                                           withMetric(testing::hanoiProblem(discs)));
  ASSERT_FALSE(t.task->unitCost());
  SearchOptions options;
  options.algorithm = parseSearchAlgorithm(c.search);
  options.limits.time_seconds = 30;
  auto h = makeHeuristic(c.heuristic, *t.task);
  const SearchResult r = eagerSearch(*t.task, h.get(), options);
  ASSERT_EQ(r.status, SearchStatus::kSolved) << c.search << " " << c.heuristic;
  const PlanValidation v = validatePlan(*t.task, r.plan);
  EXPECT_TRUE(v.valid) << v.error;
  EXPECT_EQ(v.cost, r.cost);
  const long long optimal = ((1LL << discs) - 1) * move_cost;
  if (std::string(c.search) != "gbfs")
    EXPECT_EQ(r.cost, optimal) << c.search << " " << c.heuristic;
  else
    EXPECT_GE(r.cost, optimal);
  if (std::string(c.search) != "ucs") {
    EXPECT_GT(r.stats.initial_h, 0);
  }
  EXPECT_NE(r.stats.initial_h, Heuristic::kDeadEnd);
}

constexpr Config kConfigs[] = {{"astar", "blind"}, {"astar", "hmax"},    {"astar", "ff"},
                               {"astar", "lmcut"}, {"ucs", "blind"},     {"gbfs", "ff"},
                               {"gbfs", "hadd"},   {"gbfs", "goalcount"}};

TEST(CostLimits, BillionPerMoveHanoi) {
  // 7 moves of 10^9 overflow a 32-bit g after the third.
  for (const Config& c : kConfigs) expectOptimalOrValid(1'000'000'000, 3, c);
}

TEST(CostLimits, LargestOperatorCostStaysSolvable) {
  // 2^31 - 1 per move: one move equals INT_MAX, a value that once meant "dead end".
  for (const Config& c : kConfigs) expectOptimalOrValid(2'147'483'647, 1, c);
  for (const Config& c : kConfigs) expectOptimalOrValid(2'147'483'647, 4, c);
}

TEST(CostLimits, HeuristicValuesExceedThirtyTwoBits) {
  const auto t = testing::loadTaskFromText(costlyHanoiDomain(2'147'483'647),
                                           withMetric(testing::hanoiProblem(4)));
  const auto space = testing::enumerateStateSpace(*t.task);
  for (const char* name : {"hmax", "lmcut", "blind"}) {
    auto h = makeHeuristic(name, *t.task);
    for (std::size_t i = 0; i < space.states.size(); ++i) {
      const Cost v = h->evaluate(space.states[i].data());
      ASSERT_NE(v, Heuristic::kDeadEnd) << name << " state " << i;  // Hanoi has no dead end
      EXPECT_LE(v, space.h_star[i]) << name << " state " << i;
    }
  }
  auto lmcut = makeHeuristic("lmcut", *t.task);
  EXPECT_GT(lmcut->evaluate(space.states[0].data()), Cost{2'147'483'647});
}

TEST(CostLimits, CostsAbove32BitsAreRejectedWithTheirPosition) {
  try {
    testing::loadTaskFromText(costlyHanoiDomain(2'147'483'648LL),
                              withMetric(testing::hanoiProblem(1)));
    FAIL() << "a cost of 2^31 was accepted";
  } catch (const PddlError& e) {
    EXPECT_NE(std::string(e.what()).find("2147483648"), std::string::npos) << e.what();
    EXPECT_NE(std::string(e.what()).find("domain.pddl:1:"), std::string::npos) << e.what();
  }
}

}  // namespace
}  // namespace tamp::pddl
