// Lazy and eager best-first search with several heuristics, preferred operators and weighted A*
// (best_first_search.h), checked against brute-force optimal costs.
#include "tamp/pddl/search/best_first_search.h"

#include <gtest/gtest.h>

#include "pddl_test_util.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/plan_validator.h"
#include "tamp/pddl/search/planner_configuration.h"

namespace tamp::pddl {
namespace {

using Task = testing::NamedTask;

testing::LoadedTask load(const Task& c) {
  return testing::loadNamedTask(c);
}

std::vector<Task> tasks() {
  return {{"hanoi3", "", "hanoi-3"},
          {"hanoi5", "", "hanoi-5"},
          {"gripper4", "gripper-domain.pddl", "gripper-4.pddl"},
          {"sussman", "blocksworld-domain.pddl", "blocksworld-sussman.pddl"},
          {"blocks4_reverse", "blocksworld-domain.pddl", "blocksworld-4-reverse.pddl"},
          {"logistics2", "logistics-domain.pddl", "logistics-2.pddl"},
          {"briefcase2", "briefcase-domain.pddl", "briefcase-2.pddl"},
          {"roads1", "roads-domain.pddl", "roads-1.pddl"},
          {"clutter_conditional8", "writer:clutter:conditional", "8:2"},
          {"clutter_counts8", "writer:clutter:counts", "8:2"},
          {"clutter_chain8", "writer:clutter:chain", "8:2"},
          {"hanoi_arms3", "writer:hanoi:arms", "3:1"},
          {"kitchen1", "writer:kitchen:strips", "1:1"},
          {"multi_clutter6", "writer:multi_clutter:conditional", "6:2"}};
}

SearchResult solve(const GroundTask& task, const std::vector<std::string>& heuristic_names,
                   SearchOptions options, CostType heuristic_cost = CostType::kNormal) {
  std::vector<std::unique_ptr<Heuristic>> owned;
  std::vector<Heuristic*> hs;
  for (const std::string& n : heuristic_names) {
    owned.push_back(makeHeuristic(n, task, heuristic_cost));
    hs.push_back(owned.back().get());
  }
  options.limits.time_seconds = 30;
  return bestFirstSearch(task, hs, hs, options);
}

void expectValid(const GroundTask& task, const SearchResult& r, const std::string& what) {
  ASSERT_EQ(r.status, SearchStatus::kSolved) << what;
  const PlanValidation v = validatePlan(task, r.plan);
  EXPECT_TRUE(v.valid) << what << ": " << v.error;
  EXPECT_EQ(v.cost, r.cost) << what;
}

class BestFirst : public ::testing::TestWithParam<Task> {};

TEST_P(BestFirst, LazyAndEagerWithTheBlindHeuristicFindTheOptimalCost) {
  const auto t = load(GetParam());
  const long long optimal = testing::enumerateStateSpace(*t.task).h_star[0];
  ASSERT_GE(optimal, 0);
  for (bool lazy : {false, true}) {
    SearchOptions o;
    o.algorithm = SearchAlgorithm::kWeightedAStar;
    o.weight = 1;
    o.lazy = lazy;
    const SearchResult r = solve(*t.task, {"blind"}, o);
    expectValid(*t.task, r, lazy ? "lazy" : "eager");
    EXPECT_EQ(r.cost, optimal) << (lazy ? "lazy" : "eager");
  }
  // The same through eagerSearch's dispatch, against its own A*.
  auto blind = makeHeuristic("blind", *t.task);
  SearchOptions lazy;
  lazy.lazy = true;
  const SearchResult a = eagerSearch(*t.task, blind.get(), {});
  const SearchResult b = eagerSearch(*t.task, blind.get(), lazy);
  EXPECT_EQ(a.cost, optimal);
  EXPECT_EQ(b.cost, optimal);
}

TEST_P(BestFirst, SatisficingConfigurationsReturnValidPlans) {
  const auto t = load(GetParam());
  const long long optimal = testing::enumerateStateSpace(*t.task).h_star[0];
  for (bool lazy : {false, true})
    for (bool preferred : {false, true})
      for (SearchAlgorithm a : {SearchAlgorithm::kGreedy, SearchAlgorithm::kWeightedAStar}) {
        SearchOptions o;
        o.algorithm = a;
        o.weight = 3;
        o.lazy = lazy;
        o.preferred_operators = preferred;
        o.reopen_closed = a != SearchAlgorithm::kGreedy;
        const std::string what = std::string(lazy ? "lazy " : "eager ") +
                                 (a == SearchAlgorithm::kGreedy ? "gbfs" : "wastar3") +
                                 (preferred ? " pref" : "");
        for (const auto& hs :
             {std::vector<std::string>{"ff"}, std::vector<std::string>{"ff", "goalcount"}}) {
          const SearchResult r = solve(*t.task, hs, o);
          expectValid(*t.task, r, what);
          EXPECT_GE(r.cost, optimal) << what;
          EXPECT_GT(r.stats.evaluated, 0);
        }
        // Cost type one: g and the heuristic count operators; the plan keeps its real cost.
        o.cost_type = CostType::kOne;
        const SearchResult r = solve(*t.task, {"ff"}, o, CostType::kOne);
        expectValid(*t.task, r, what + " cost one");
      }
}

TEST_P(BestFirst, IsDeterministic) {
  const auto t = load(GetParam());
  SearchOptions o;
  o.algorithm = SearchAlgorithm::kGreedy;
  o.lazy = true;
  o.preferred_operators = true;
  const SearchResult a = solve(*t.task, {"ff", "hadd"}, o);
  const SearchResult b = solve(*t.task, {"ff", "hadd"}, o);
  EXPECT_EQ(a.plan, b.plan);
  EXPECT_EQ(a.stats.expanded, b.stats.expanded);
  EXPECT_EQ(a.stats.evaluated, b.stats.evaluated);
}

TEST_P(BestFirst, LamaSolvesAndItsPlansValidate) {
  const auto t = load(GetParam());
  const long long optimal = testing::enumerateStateSpace(*t.task).h_star[0];
  PlannerConfiguration lama(*t.task, {"lama", "ignored", 1, false});
  EXPECT_EQ(lama.name(), "lama");
  EXPECT_TRUE(lama.options().lazy);
  EXPECT_EQ(lama.options().cost_type, CostType::kOne);
  const SearchResult r = lama.search({});
  expectValid(*t.task, r, "lama");
  EXPECT_GE(r.cost, optimal);
}

INSTANTIATE_TEST_SUITE_P(SmallTasks, BestFirst, ::testing::ValuesIn(tasks()),
                         [](const auto& info) { return info.param.name; });

TEST(BestFirstSearch, LazySearchEvaluatesFewerStatesThanItGenerates) {
  const auto t = load({"logistics2", "logistics-domain.pddl", "logistics-2.pddl"});
  SearchOptions o;
  o.algorithm = SearchAlgorithm::kGreedy;
  o.lazy = true;
  const SearchResult r = solve(*t.task, {"ff"}, o);
  expectValid(*t.task, r, "lazy gbfs");
  // Each evaluation is one expansion, a dead end or the goal; successors are not evaluated.
  EXPECT_EQ(r.stats.evaluated, r.stats.expanded + r.stats.dead_ends + 1);
  EXPECT_LT(r.stats.evaluated, r.stats.generated);
}

TEST(BestFirstSearch, PreferredOperatorsCutTheSearchOnClutter) {
  // The zero-cost bookkeeping of `counts` is what preferred operators and unit costs handle.
  const auto t = load({"clutter_counts16", "writer:clutter:counts", "16:1"});
  SearchOptions o;
  o.algorithm = SearchAlgorithm::kGreedy;
  o.lazy = true;
  o.reopen_closed = false;
  o.cost_type = CostType::kOne;
  const SearchResult plain = solve(*t.task, {"ff"}, o, CostType::kOne);
  o.preferred_operators = true;
  const SearchResult pref = solve(*t.task, {"ff"}, o, CostType::kOne);
  expectValid(*t.task, pref, "lazy gbfs ff pref");
  EXPECT_LT(pref.stats.expanded, plain.stats.expanded);
}

TEST(BestFirstSearch, LamaSolvesTheLargerEncodings) {
  // Sizes whose state spaces brute force cannot enumerate; the plans are validated.
  for (const Task& c :
       std::vector<Task>{{"counts32", "writer:clutter:counts", "32:1"},
                         {"chain32", "writer:clutter:chain", "32:1"},
                         {"conditional32", "writer:clutter:conditional", "32:1"},
                         {"hanoi_arms5", "writer:hanoi:arms", "5:1"},
                         {"hanoi_classic6", "writer:hanoi:classic", "6:1"},
                         {"kitchen3", "writer:kitchen:strips", "3:1"},
                         {"multi_clutter16", "writer:multi_clutter:conditional", "16:1"}}) {
    const auto t = load(c);
    PlannerConfiguration lama(*t.task, {"lama", "", 1, false});
    SearchLimits limits;
    limits.time_seconds = 30;
    expectValid(*t.task, lama.search(limits), c.name);
  }
}

TEST(BestFirstSearch, TimeLimitEndsWithAStatus) {
  const auto t = testing::loadTaskFromText(testing::readHanoiDomain(), testing::hanoiProblem(10));
  auto h = makeHeuristic("blind", *t.task);
  for (bool lazy : {false, true}) {
    SearchOptions o;
    o.algorithm = SearchAlgorithm::kWeightedAStar;
    o.lazy = lazy;
    o.limits.time_seconds = 1e-9;  // already exceeded at the first check (before evaluating)
    const SearchResult r = bestFirstSearch(*t.task, {h.get()}, {}, o);
    EXPECT_EQ(r.status, SearchStatus::kTimeout);
    EXPECT_EQ(r.stats.expanded, 0);
    EXPECT_EQ(r.stats.evaluated, 0);
  }
}

TEST(BestFirstSearch, ReportsUnsolvable) {
  const auto t = testing::loadTaskFromText(
      "(define (domain trap) (:requirements :strips :negative-preconditions)"
      " (:predicates (p) (q) (r))"
      " (:action set-p :parameters () :precondition (not (q)) :effect (p))"
      " (:action set-r :parameters () :precondition (r) :effect (not (r)))"
      " (:action set-q :parameters () :precondition (r) :effect (q)))",
      "(define (problem t) (:domain trap) (:init (q) (r)) (:goal (p)))");
  auto h = makeHeuristic("ff", *t.task);
  for (bool lazy : {false, true}) {
    SearchOptions o;
    o.algorithm = SearchAlgorithm::kGreedy;
    o.lazy = lazy;
    o.preferred_operators = true;
    EXPECT_EQ(bestFirstSearch(*t.task, {h.get()}, {h.get()}, o).status, SearchStatus::kUnsolvable);
  }
}

}  // namespace
}  // namespace tamp::pddl
