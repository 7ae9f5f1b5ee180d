#include <gtest/gtest.h>

#include "pddl_test_util.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/plan_validator.h"
#include "tamp/pddl/search/eager_search.h"

namespace tamp::pddl {
namespace {

struct Case {
  std::string name;
  std::string domain;
  std::string problem;  ///< file name, or "hanoi-N" for a generated Hanoi problem
  long long optimal;
};

void PrintTo(const Case& c, std::ostream* os) {
  *os << c.name;
}

testing::LoadedTask load(const Case& c) {
  if (c.problem.rfind("hanoi-", 0) == 0)
    return testing::loadTaskFromText(testing::readHanoiDomain(),
                                     testing::hanoiProblem(std::stoi(c.problem.substr(6))));
  return testing::loadTask(c.domain, c.problem);
}

std::vector<Case> knownOptimalCases() {
  std::vector<Case> cases;
  for (int n = 1; n <= 7; ++n)
    cases.push_back(
        {"hanoi" + std::to_string(n), "", "hanoi-" + std::to_string(n), (1LL << n) - 1});
  cases.push_back({"gripper2", "gripper-domain.pddl", "gripper-2.pddl", 5});
  cases.push_back({"gripper4", "gripper-domain.pddl", "gripper-4.pddl", 11});
  cases.push_back({"sussman", "blocksworld-domain.pddl", "blocksworld-sussman.pddl", 6});
  cases.push_back({"blocks4_0", "blocksworld-domain.pddl", "blocksworld-4-0.pddl", 6});
  cases.push_back({"blocks4_reverse", "blocksworld-domain.pddl", "blocksworld-4-reverse.pddl", 8});
  cases.push_back({"logistics1", "logistics-domain.pddl", "logistics-1.pddl", 9});
  cases.push_back({"logistics2", "logistics-domain.pddl", "logistics-2.pddl", 18});
  cases.push_back({"roads1", "roads-domain.pddl", "roads-1.pddl", 6});
  cases.push_back({"briefcase1", "briefcase-domain.pddl", "briefcase-1.pddl", 5});
  cases.push_back({"briefcase2", "briefcase-domain.pddl", "briefcase-2.pddl", 7});
  return cases;
}

class OptimalCost : public ::testing::TestWithParam<std::tuple<Case, std::string>> {};

TEST_P(OptimalCost, AdmissibleAStarAndUcsReturnTheOptimalCost) {
  const auto& [c, heuristic_name] = GetParam();
  const auto t = load(c);
  SearchOptions options;
  options.algorithm =
      heuristic_name == "ucs" ? SearchAlgorithm::kUniformCost : SearchAlgorithm::kAStar;
  auto h = makeHeuristic(heuristic_name == "ucs" ? "blind" : heuristic_name, *t.task);
  ASSERT_TRUE(heuristic_name == "ucs" || h->isAdmissible());
  const SearchResult r = eagerSearch(*t.task, h.get(), options);
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  EXPECT_EQ(r.cost, c.optimal);
  const PlanValidation v = validatePlan(*t.task, r.plan);
  EXPECT_TRUE(v.valid) << v.error;
  EXPECT_EQ(v.cost, c.optimal);
}

INSTANTIATE_TEST_SUITE_P(KnownTasks, OptimalCost,
                         ::testing::Combine(::testing::ValuesIn(knownOptimalCases()),
                                            ::testing::Values("ucs", "blind", "hmax", "lmcut")),
                         [](const auto& info) {
                           return std::get<0>(info.param).name + "_" + std::get<1>(info.param);
                         });

TEST(OptimalCost, KnownConstantsAgreeWithBruteForce) {
  // Guards the table above against a wrong hand-computed constant.
  for (const Case& c : knownOptimalCases()) {
    const auto t = load(c);
    const auto space = testing::enumerateStateSpace(*t.task);
    EXPECT_EQ(space.h_star[0], c.optimal) << c.name;
  }
}

class InadmissibleSearch
    : public ::testing::TestWithParam<std::tuple<Case, std::string, std::string>> {};

TEST_P(InadmissibleSearch, ReturnsValidPlansNoCheaperThanOptimal) {
  const auto& [c, search, heuristic_name] = GetParam();
  const auto t = load(c);
  SearchOptions options;
  options.algorithm = parseSearchAlgorithm(search);
  auto h = makeHeuristic(heuristic_name, *t.task);
  const SearchResult r = eagerSearch(*t.task, h.get(), options);
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  const PlanValidation v = validatePlan(*t.task, r.plan);
  EXPECT_TRUE(v.valid) << v.error;
  EXPECT_EQ(v.cost, r.cost);
  EXPECT_GE(r.cost, c.optimal);
}

INSTANTIATE_TEST_SUITE_P(KnownTasks, InadmissibleSearch,
                         ::testing::Combine(::testing::ValuesIn(knownOptimalCases()),
                                            ::testing::Values("astar", "gbfs"),
                                            ::testing::Values("goalcount", "hadd", "ff")),
                         [](const auto& info) {
                           return std::get<0>(info.param).name + "_" + std::get<1>(info.param) +
                                  "_" + std::get<2>(info.param);
                         });

const char* kTrapDomain =
    "(define (domain trap) (:requirements :strips :negative-preconditions)"
    " (:predicates (p) (q) (r))"
    " (:action set-p :parameters () :precondition (not (q)) :effect (p))"
    " (:action set-r :parameters () :precondition (r) :effect (not (r)))"
    " (:action set-q :parameters () :precondition (r) :effect (q)))";  // q is fluent, never deleted

TEST(Search, ReportsUnsolvableWhenOnlyTheRelaxationReachesTheGoal) {
  // Relaxed reachability ignores negative preconditions, so (p) is grounded, but q is never
  // deleted.
  const auto t = testing::loadTaskFromText(
      kTrapDomain, "(define (problem t) (:domain trap) (:init (q) (r)) (:goal (p)))");
  ASSERT_TRUE(t.task->goalReachable());
  for (const char* s : {"astar", "gbfs", "ucs"})
    for (const std::string& hn : heuristicNames()) {
      SearchOptions options;
      options.algorithm = parseSearchAlgorithm(s);
      auto h = makeHeuristic(hn, *t.task);
      const SearchResult r = eagerSearch(*t.task, h.get(), options);
      EXPECT_EQ(r.status, SearchStatus::kUnsolvable) << s << " " << hn;
      EXPECT_EQ(r.stats.registered_states, 2) << s << " " << hn;  // {q,r} and {q}
    }
}

TEST(Search, UnreachableGoalIsUnsolvableWithoutSearching) {
  const auto t =
      testing::loadTaskFromText(testing::readHanoiDomain(),
                                "(define (problem x) (:domain hanoi) (:objects p d1)"
                                " (:init (smaller p d1) (on d1 p) (clear d1)) (:goal (on p d1)))");
  const SearchResult r = eagerSearch(*t.task, nullptr, {});
  EXPECT_EQ(r.status, SearchStatus::kUnsolvable);
  EXPECT_EQ(r.stats.expanded, 0);
}

TEST(Search, TimeLimitEndsWithAStatus) {
  const auto t = testing::loadTaskFromText(testing::readHanoiDomain(), testing::hanoiProblem(10));
  SearchOptions options;
  options.limits.time_seconds = 1e-9;  // already exceeded at the first check (before evaluating)
  auto h = makeHeuristic("blind", *t.task);
  const SearchResult r = eagerSearch(*t.task, h.get(), options);
  EXPECT_EQ(r.status, SearchStatus::kTimeout);
  EXPECT_EQ(r.stats.expanded, 0);
  EXPECT_EQ(r.stats.evaluated, 0);
  EXPECT_TRUE(r.plan.empty());
}

TEST(Search, MemoryLimitEndsWithAStatus) {
  const auto t = testing::loadTaskFromText(testing::readHanoiDomain(), testing::hanoiProblem(10));
  SearchOptions options;
  options.limits.memory_bytes = 1;  // the process is larger than that at the first check
  auto h = makeHeuristic("blind", *t.task);
  const SearchResult r = eagerSearch(*t.task, h.get(), options);
  EXPECT_EQ(r.status, SearchStatus::kMemoryLimit);
  EXPECT_EQ(r.stats.expanded, 1024);
}

TEST(Search, IsDeterministic) {
  const auto t = testing::loadTask("logistics-domain.pddl", "logistics-2.pddl");
  for (const char* hn : {"blind", "ff", "lmcut"}) {
    auto h1 = makeHeuristic(hn, *t.task);
    auto h2 = makeHeuristic(hn, *t.task);
    const SearchResult a = eagerSearch(*t.task, h1.get(), {});
    const SearchResult b = eagerSearch(*t.task, h2.get(), {});
    EXPECT_EQ(a.plan, b.plan) << hn;
    EXPECT_EQ(a.stats.expanded, b.stats.expanded) << hn;
    EXPECT_EQ(a.stats.generated, b.stats.generated) << hn;
  }
}

TEST(Search, ReportsPackedStateSize) {
  const auto t = testing::loadTaskFromText(testing::readHanoiDomain(), testing::hanoiProblem(8));
  const SearchResult r = eagerSearch(*t.task, nullptr, {SearchAlgorithm::kUniformCost, true, {}});
  ASSERT_EQ(r.status, SearchStatus::kSolved);
  EXPECT_EQ(r.cost, 255);
  EXPECT_EQ(r.stats.unpacked_bytes_per_state,
            static_cast<std::size_t>(4 * wordsForAtoms(t.task->numAtoms())));
  EXPECT_LE(r.stats.bytes_per_state, r.stats.unpacked_bytes_per_state);
  EXPECT_LE(r.stats.bytes_per_state, 36u);
  EXPECT_LE(r.stats.registered_states, 6561);  // 3^8 states in Hanoi 8
}

// h_add doubles along a chain of AND preconditions: p(i) and q(i) each need both p(i-1) and
// q(i-1), so h_add(p(40)) ~ 2^40. Costs must saturate instead of overflowing (a negative queue
// key crashed the relaxation on 1,024-object clutter problems).
TEST(Search, RelaxationCostsSaturateInsteadOfOverflowing) {
  std::string domain =
      "(define (domain doubling) (:requirements :strips :typing) (:types level)"
      " (:predicates (p ?l - level) (q ?l - level) (next ?l ?m - level))"
      " (:action step-p :parameters (?l ?m - level) :precondition (and (p ?l) (q ?l) (next ?l ?m))"
      "  :effect (p ?m))"
      " (:action step-q :parameters (?l ?m - level) :precondition (and (p ?l) (q ?l) (next ?l ?m))"
      "  :effect (q ?m)))";
  std::string objects, chain;
  for (int i = 0; i <= 40; ++i) objects += " l" + std::to_string(i);
  for (int i = 0; i < 40; ++i)
    chain += " (next l" + std::to_string(i) + " l" + std::to_string(i + 1) + ")";
  const std::string problem = "(define (problem doubling-40) (:domain doubling) (:objects" +
                              objects + " - level) (:init (p l0) (q l0)" + chain +
                              ") (:goal (p l40)))";
  const auto t = testing::loadTaskFromText(domain, problem);
  for (const char* name : {"hadd", "ff"}) {
    auto h = makeHeuristic(name, *t.task);
    SearchOptions options;
    options.algorithm = SearchAlgorithm::kGreedy;
    const SearchResult r = eagerSearch(*t.task, h.get(), options);
    ASSERT_EQ(r.status, SearchStatus::kSolved) << name;
    if (std::string(name) == "hadd") {
      EXPECT_GT(r.stats.initial_h, 1 << 20) << "the estimate is huge but positive";
    }
    EXPECT_TRUE(validatePlan(*t.task, r.plan).valid) << name;
  }
}

}  // namespace
}  // namespace tamp::pddl
