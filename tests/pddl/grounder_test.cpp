#include "tamp/pddl/grounder.h"

#include <gtest/gtest.h>

#include "pddl_test_util.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/pddl_error.h"

namespace tamp::pddl {
namespace {

using testing::loadTask;
using testing::loadTaskFromText;

TEST(Grounder, CompilesStaticAtomsAway) {
  const auto t = loadTaskFromText(testing::readHanoiDomain(), testing::hanoiProblem(3));
  const GroundTask& task = *t.task;
  for (int a = 0; a < task.numAtoms(); ++a)
    EXPECT_EQ(task.atomName(a).find("smaller"), std::string::npos);
  EXPECT_EQ(task.stats().static_atoms, 3 * 3 + 3);  // discs below pegs + discs below discs
  // Relaxed-reachable moves: a disc from any of its supports (pegs, larger discs) to any: d1 has
  // 5 supports, d2 has 4, d3 has 3. from == to survives relaxed reachability (as in Fast
  // Downward; on(d,x) and clear(x) are mutex, so it never applies): 25 + 16 + 9.
  EXPECT_EQ(task.numOperators(), 50);
  EXPECT_EQ(task.findAtom("(on d1 d2)") >= 0, true);
  EXPECT_EQ(task.findAtom("(on d2 d1)"), -1);  // unreachable: a larger disc on a smaller one
}

TEST(Grounder, GroundsTypedGripperExactly) {
  const auto t = loadTask("gripper-domain.pddl", "gripper-2.pddl");
  EXPECT_EQ(t.task->numAtoms(), 2 + 4 + 2 + 4);
  EXPECT_EQ(t.task->numOperators(), 4 + 8 + 8);
  EXPECT_TRUE(t.task->unitCost());
}

TEST(Grounder, EvaluatesEqualityAndCostFunctions) {
  const auto t = loadTask("roads-domain.pddl", "roads-1.pddl");
  const GroundTask& task = *t.task;
  EXPECT_FALSE(task.unitCost());
  ASSERT_EQ(task.numOperators(), 5);
  const int ad = task.findOperator("(drive a d)");
  ASSERT_GE(ad, 0);
  EXPECT_EQ(task.op(ad).cost, 10);
  EXPECT_EQ(task.op(task.findOperator("(drive c d)")).cost, 1);
  EXPECT_EQ(task.op(ad).negative_precondition.size(), 1u);  // (not (visited d))
}

TEST(Grounder, KeepsConditionalEffectsPerQuantifiedObject) {
  const auto t = loadTask("briefcase-domain.pddl", "briefcase-1.pddl");
  const GroundTask& task = *t.task;
  EXPECT_TRUE(task.hasConditionalEffects());
  const int move = task.findOperator("(move-briefcase home office)");
  ASSERT_GE(move, 0);
  EXPECT_EQ(task.op(move).conditional.size(), 4u);  // add and delete `at` for 2 portables
  EXPECT_EQ(task.negativeGoal().size(), 2u);
}

TEST(Grounder, DetectsUnreachableGoal) {
  const auto t =
      loadTaskFromText(testing::readHanoiDomain(),
                       "(define (problem x) (:domain hanoi) (:objects p d1)"
                       " (:init (smaller p d1) (on d1 p) (clear d1)) (:goal (on p d1)))");
  EXPECT_FALSE(t.task->goalReachable());
}

TEST(Grounder, MissingCostValueIsAnError) {
  const Domain d = parseDomainFile(testing::dataPath("roads-domain.pddl"));
  const Problem p = parseProblem(
      "(define (problem r) (:domain roads) (:objects a b - city) (:init (at a) (road a b))"
      " (:goal (at b)) (:metric minimize (total-cost)))",
      d, "r.pddl");
  try {
    ground(d, p);
    FAIL() << "no error";
  } catch (const PddlError& e) {
    EXPECT_STREQ(e.what(),
                 "r.pddl:1:1: the cost of action 'drive' needs the value of (road-length a b), "
                 "which ':init' does not define");
  }
}

}  // namespace
}  // namespace tamp::pddl

namespace tamp::pddl {
namespace {

TEST(Grounder, TimeLimitEndsGroundingWithNoTask) {
  const Domain d = parseDomain(testing::readHanoiDomain(), "hanoi.pddl");
  const Problem p = parseProblem(testing::hanoiProblem(40), d, "hanoi-40.pddl");
  const GroundingResult out = ground(d, p, ResourceLimits{1e-9, 0});  // the first check is past it
  EXPECT_EQ(out.status, GroundingStatus::kTimeout);
  EXPECT_FALSE(out.task.has_value());
  const Problem small = parseProblem(testing::hanoiProblem(3), d, "hanoi-3.pddl");
  const GroundingResult task = ground(d, small, ResourceLimits{60.0, 0});
  ASSERT_EQ(task.status, GroundingStatus::kGrounded);
  ASSERT_TRUE(task.task.has_value());
  EXPECT_EQ(task.task->numOperators(), 50);
}

TEST(Grounder, MemoryLimitEndsGroundingWithAStatus) {
  // Hanoi 40 grounds ~70k operators; a limit below the process's size ends grounding at the
  // first check with the memory-limit status (no bad_alloc, no task). A generous one does not.
  const Domain d = parseDomain(testing::readHanoiDomain(), "hanoi.pddl");
  const Problem p = parseProblem(testing::hanoiProblem(40), d, "hanoi-40.pddl");
  const GroundingResult out = ground(d, p, ResourceLimits{0, 1024});
  EXPECT_EQ(out.status, GroundingStatus::kMemoryLimit);
  EXPECT_FALSE(out.task.has_value());
  const Problem small = parseProblem(testing::hanoiProblem(3), d, "hanoi-3.pddl");
  const GroundingResult fits = ground(d, small, ResourceLimits{0, std::size_t{64} << 30});
  ASSERT_EQ(fits.status, GroundingStatus::kGrounded);
  EXPECT_EQ(fits.task->numOperators(), 50);
}

}  // namespace
}  // namespace tamp::pddl
