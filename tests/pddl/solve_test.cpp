// pddl::solve and the tables it reads: searches and heuristics by name, the plan validated, the
// structured operators of the ground task, limits as statuses.
#include "tamp/pddl/solve.h"

#include <gtest/gtest.h>

#include "pddl_test_util.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/search/search_factory.h"

namespace tamp::pddl {
namespace {

using testing::hanoiProblem;
using testing::readHanoiDomain;

struct Parsed {
  Domain domain;
  Problem problem;
};

Parsed hanoi(int discs) {
  Parsed p{parseDomain(readHanoiDomain()), {}};
  p.problem = parseProblem(hanoiProblem(discs), p.domain);
  return p;
}

TEST(Solve, EverySearchAndHeuristicOfTheTablesSolvesAndValidates) {
  const Parsed p = hanoi(3);
  for (const SearchEntry& s : searchTable())
    for (const std::string& h : heuristicNames()) {
      SCOPED_TRACE(std::string(s.name) + " " + h);
      const SolveResult r = solve(p.domain, p.problem, {std::string(s.name), h});
      ASSERT_EQ(r.status, SearchStatus::kSolved);
      EXPECT_TRUE(r.planValidated()) << r.validation.error;
      EXPECT_EQ(r.phase, SolvePhase::kSearch);
      ASSERT_TRUE(r.task);
      EXPECT_GE(r.plan.size(), 7u);  // 2^3 - 1 moves at least
      if (s.name == "astar" && findHeuristic(h).admissible) {
        EXPECT_EQ(r.plan.size(), 7u);
      }
      EXPECT_GT(r.stats.expanded, 0);
      EXPECT_EQ(r.heuristic, s.fixed_heuristic.empty() ? h : std::string(s.fixed_heuristic));
    }
}

TEST(Solve, UniformCostSearchIsBlindAndNamedAlone) {
  const Parsed p = hanoi(2);
  const SolveResult r = solve(p.domain, p.problem, {"ucs", "lmcut"});
  EXPECT_EQ(r.heuristic, "blind");
  EXPECT_EQ(r.stats.evaluated, 0) << "uniform-cost search consults no heuristic";
  // The search fixes its heuristic, so the caller's name is not even looked up.
  EXPECT_EQ(solve(p.domain, p.problem, {"ucs", "no-such-heuristic"}).status, SearchStatus::kSolved);
  EXPECT_EQ((SolveConfig{"ucs", "lmcut"}).plannerName(), "ucs");
  EXPECT_EQ((SolveConfig{"astar", "lmcut"}).plannerName(), "astar-lmcut");
}

TEST(Solve, UnknownNamesAreErrorsNamingTheChoices) {
  const Parsed p = hanoi(2);
  try {
    solve(p.domain, p.problem, {"dijkstra", "ff"});
    FAIL() << "expected PddlError";
  } catch (const PddlError& e) {
    EXPECT_STREQ(e.what(),
                 "unknown search 'dijkstra'; expected astar, gbfs, ucs, wastar, lazy-gbfs, "
                 "lazy-wastar or lama");
  }
  try {
    solve(p.domain, p.problem, {"astar", "magic"});
    FAIL() << "expected PddlError";
  } catch (const PddlError& e) {
    EXPECT_STREQ(
        e.what(),
        "unknown heuristic 'magic'; expected blind, goalcount, hmax, hadd, ff, lmcut or lmcount");
  }
  EXPECT_EQ(lookupSearch("dijkstra"), nullptr);
  EXPECT_EQ(lookupHeuristic("magic"), nullptr);
}

TEST(Solve, AMemoryLimitEndsGroundingWithAStatus) {
  const Parsed p = hanoi(4);
  ResourceLimits limits;
  limits.memory_bytes = 1024;  // far below what any process holds
  const SolveResult r = solve(p.domain, p.problem, {"astar", "ff"}, limits);
  EXPECT_EQ(r.status, SearchStatus::kMemoryLimit);
  EXPECT_EQ(r.phase, SolvePhase::kGrounding);
  EXPECT_FALSE(r.task);
  EXPECT_TRUE(r.plan.empty());
}

TEST(Solve, AnUnsolvableProblemIsReportedAsSuch) {
  Parsed p = hanoi(2);
  // The goal asks for a disc on itself, which no action achieves.
  p.problem = parseProblem(
      "(define (problem self) (:domain hanoi) (:objects peg1 peg2 peg3 d1 d2)"
      " (:init (smaller peg1 d1) (smaller peg1 d2) (smaller peg2 d1) (smaller peg2 d2)"
      " (smaller peg3 d1) (smaller peg3 d2) (smaller d2 d1) (clear peg2) (clear peg3) (clear d1)"
      " (on d2 peg1) (on d1 d2)) (:goal (on d1 d1)))",
      p.domain);
  const SolveResult r = solve(p.domain, p.problem, {"astar", "lmcut"});
  EXPECT_EQ(r.status, SearchStatus::kUnsolvable);
  EXPECT_FALSE(r.planValidated());
}

TEST(HeuristicTable, AdmissibleFlagsAgreeWithTheHeuristics) {
  const Parsed p = hanoi(2);
  const GroundTask task = ground(p.domain, p.problem);
  for (const HeuristicEntry& e : heuristicTable()) {
    SCOPED_TRACE(std::string(e.name));
    const auto h = e.make(task, CostType::kNormal, false);
    EXPECT_EQ(h->name(), e.name);
    EXPECT_EQ(h->isAdmissible(), e.admissible);
  }
}

TEST(GroundTask, OperatorsCarryTheirSchemaAndArguments) {
  const Parsed p = hanoi(3);
  const GroundTask task = ground(p.domain, p.problem);
  ASSERT_EQ(task.numSchemas(), static_cast<int>(p.domain.actions.size()));
  ASSERT_GT(task.numOperators(), 0);
  for (const Operator& op : task.operators()) {
    ASSERT_GE(op.schema, 0);
    ASSERT_LT(op.schema, task.numSchemas());
    EXPECT_EQ(op.args.size(), static_cast<std::size_t>(p.domain.actions[op.schema].num_parameters));
    std::string name = "(" + task.schemaName(op.schema);
    for (int a : op.args) {
      ASSERT_GE(a, 0);
      ASSERT_LT(a, task.numObjects());
      name += " " + task.objectName(a);
    }
    EXPECT_EQ(op.name, name + ")");
  }
}

}  // namespace
}  // namespace tamp::pddl
