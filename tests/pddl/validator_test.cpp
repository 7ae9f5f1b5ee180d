#include <gtest/gtest.h>

#include "pddl_test_util.h"
#include "tamp/pddl/plan_validator.h"

namespace tamp::pddl {
namespace {

const std::vector<std::string> kSussmanPlan = {"(unstack c a)", "(put-down c)", "(pick-up b)",
                                               "(stack b c)",   "(pick-up a)",  "(stack a b)"};

TEST(Validator, AcceptsACorrectPlanAndSumsItsCost) {
  const auto t = testing::loadTask("blocksworld-domain.pddl", "blocksworld-sussman.pddl");
  const PlanValidation v = validatePlanByName(*t.task, kSussmanPlan);
  EXPECT_TRUE(v.valid) << v.error;
  EXPECT_EQ(v.cost, 6);
}

TEST(Validator, RejectsAMissingStep) {
  const auto t = testing::loadTask("blocksworld-domain.pddl", "blocksworld-sussman.pddl");
  auto plan = kSussmanPlan;
  plan.erase(plan.begin() + 1);  // no put-down: the hand is still full
  const PlanValidation v = validatePlanByName(*t.task, plan);
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.error, "step 2 (pick-up b): precondition (handempty) is false");
}

TEST(Validator, RejectsSwappedSteps) {
  const auto t = testing::loadTask("blocksworld-domain.pddl", "blocksworld-sussman.pddl");
  auto plan = kSussmanPlan;
  std::swap(plan[4], plan[5]);
  const PlanValidation v = validatePlanByName(*t.task, plan);
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.error, "step 5 (stack a b): precondition (holding a) is false");
}

TEST(Validator, RejectsAPlanThatMissesTheGoal) {
  const auto t = testing::loadTask("blocksworld-domain.pddl", "blocksworld-sussman.pddl");
  auto plan = kSussmanPlan;
  plan.pop_back();
  const PlanValidation v = validatePlanByName(*t.task, plan);
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.error, "after the plan the goal (on a b) is false");
}

TEST(Validator, RejectsUnknownActions) {
  const auto t = testing::loadTask("blocksworld-domain.pddl", "blocksworld-sussman.pddl");
  const PlanValidation v = validatePlanByName(*t.task, {"(fly c a)"});
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.error, "step 1: unknown or unreachable action (fly c a)");
}

TEST(Validator, ChecksNegativePreconditionsAndConditionalEffects) {
  const auto t = testing::loadTask("briefcase-domain.pddl", "briefcase-1.pddl");
  // Moving without putting the dictionary in leaves it at home.
  PlanValidation v = validatePlanByName(
      *t.task, {"(put-in paper home)", "(move-briefcase home office)", "(take-out paper)"});
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.error, "after the plan the goal (at dictionary office) is false");
  // Putting the paper in twice violates (not (in paper)).
  v = validatePlanByName(*t.task, {"(put-in paper home)", "(put-in paper home)"});
  EXPECT_FALSE(v.valid);
  EXPECT_EQ(v.error, "step 2 (put-in paper home): precondition (not (in paper)) is false");
  v = validatePlanByName(
      *t.task, {"(put-in paper home)", "(put-in dictionary home)", "(move-briefcase home office)",
                "(take-out paper)", "(take-out dictionary)"});
  EXPECT_TRUE(v.valid) << v.error;
}

}  // namespace
}  // namespace tamp::pddl
