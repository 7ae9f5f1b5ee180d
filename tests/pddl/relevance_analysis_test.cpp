// Relevance analysis (relevance_analysis.h): what it drops on a hand-made task, and that it is
// exact on the test domains and the testbed's encodings (same optimal cost; a plan of the reduced
// task is a plan of the original, checked by the validator on the original).
#include "tamp/pddl/relevance_analysis.h"

#include <gtest/gtest.h>

#include <set>

#include "pddl_test_util.h"
#include "tamp/pddl/heuristics/lmcut_heuristic.h"
#include "tamp/pddl/plan_validator.h"
#include "tamp/pddl/search/eager_search.h"

namespace tamp::pddl {
namespace {

using Task = testing::NamedTask;

constexpr const char* kDomain = R"(
(define (domain relevance)
  (:requirements :strips :negative-preconditions :conditional-effects)
  (:predicates (p) (q) (r) (noted) (lamp) (bell) (dark) (goal-reached))
  (:action make-p :parameters () :precondition (not (dark)) :effect (and (p) (noted)))
  (:action make-q :parameters () :precondition (p) :effect (q))
  (:action ring :parameters () :precondition (r) :effect (and (bell) (not (r))))
  (:action switch :parameters () :precondition (lamp) :effect (when (q) (goal-reached)))
  (:action darken :parameters () :precondition (bell) :effect (dark))
  (:action light :parameters () :effect (lamp)))
)";
constexpr const char* kProblem = R"(
(define (problem relevance-1) (:domain relevance)
  (:init (r))
  (:goal (goal-reached)))
)";

std::set<std::string> atomNames(const GroundTask& task) {
  std::set<std::string> names;
  for (int a = 0; a < task.numAtoms(); ++a) names.insert(task.atomName(a));
  return names;
}

std::vector<std::string> operatorNames(const GroundTask& task) {
  std::vector<std::string> names;
  for (const Operator& o : task.operators()) names.push_back(o.name);
  return names;
}

TEST(RelevanceAnalysis, DropsWhatNoGoalDependsOnAndKeepsEffectConditionsAndNegativeOnes) {
  const auto t = testing::loadTaskFromText(kDomain, kProblem);
  const GroundTask reduced = removeIrrelevant(*t.task);
  // (noted) is read by nothing; (bell) only by darken, whose (dark) is read negatively by make-p:
  // both stay, and (r) as ring's precondition. (q) is the condition of the effect on the goal.
  EXPECT_EQ(atomNames(reduced), (std::set<std::string>{"(p)", "(q)", "(r)", "(lamp)", "(bell)",
                                                       "(dark)", "(goal-reached)"}));
  EXPECT_EQ(operatorNames(reduced), operatorNames(*t.task));
  EXPECT_EQ(reduced.stats().irrelevant_atoms, 1);
  EXPECT_EQ(reduced.stats().irrelevant_operators, 0);
  EXPECT_EQ(reduced.stats().fluent_atoms, 7);
  const Operator& make_p = reduced.op(reduced.findOperator("(make-p)"));
  EXPECT_EQ(make_p.add, std::vector<int>{reduced.findAtom("(p)")});
  EXPECT_EQ(make_p.negative_precondition, std::vector<int>{reduced.findAtom("(dark)")});
  EXPECT_EQ(reduced.goal(), std::vector<int>{reduced.findAtom("(goal-reached)")});
  EXPECT_EQ(reduced.initial(), std::vector<int>{reduced.findAtom("(r)")});
}

TEST(RelevanceAnalysis, DropsAnOperatorWithoutRelevantEffectsAndWhatOnlyItReads) {
  // Without the negative precondition, (dark) and with it darken, (bell) and ring go.
  std::string domain = kDomain;
  domain.replace(domain.find("(not (dark))"), std::string("(not (dark))").size(), "(and)");
  const auto t = testing::loadTaskFromText(domain, kProblem);
  const GroundTask reduced = removeIrrelevant(*t.task);
  EXPECT_EQ(atomNames(reduced), (std::set<std::string>{"(p)", "(q)", "(lamp)", "(goal-reached)"}));
  EXPECT_EQ(operatorNames(reduced),
            (std::vector<std::string>{"(make-p)", "(make-q)", "(switch)", "(light)"}));
  EXPECT_EQ(reduced.stats().irrelevant_operators, 2);
  EXPECT_TRUE(reduced.initial().empty());
}

SearchResult optimal(const GroundTask& task) {
  LmCutHeuristic h(task);
  SearchOptions options;
  options.limits.time_seconds = 60;
  return eagerSearch(task, &h, options);
}

class RelevanceAnalysisExact : public ::testing::TestWithParam<Task> {};

TEST_P(RelevanceAnalysisExact, SameOptimalCostAndItsPlanValidatesOnTheOriginal) {
  const auto t = testing::loadNamedTask(GetParam());
  const GroundTask& original = *t.task;
  const GroundTask reduced = removeIrrelevant(original);
  // What remains is all read: every atom is a goal, a precondition or an effect condition, and
  // every operator changes something.
  std::vector<char> read(reduced.numAtoms(), 0);
  for (int g : reduced.goal()) read[g] = 1;
  for (int g : reduced.negativeGoal()) read[g] = 1;
  for (const Operator& o : reduced.operators()) {
    for (int p : o.precondition) read[p] = 1;
    for (int p : o.negative_precondition) read[p] = 1;
    for (const ConditionalEffect& e : o.conditional) {
      for (int p : e.condition) read[p] = 1;
      for (int p : e.negative_condition) read[p] = 1;
    }
    EXPECT_FALSE(o.add.empty() && o.del.empty() && o.conditional.empty()) << o.name;
  }
  for (int a = 0; a < reduced.numAtoms(); ++a) EXPECT_TRUE(read[a]) << reduced.atomName(a);
  EXPECT_EQ(reduced.numAtoms() + reduced.stats().irrelevant_atoms, original.numAtoms());
  EXPECT_EQ(reduced.numOperators() + reduced.stats().irrelevant_operators, original.numOperators());

  const SearchResult before = optimal(original);
  const SearchResult after = optimal(reduced);
  ASSERT_EQ(before.status, SearchStatus::kSolved);
  ASSERT_EQ(after.status, SearchStatus::kSolved);
  EXPECT_EQ(after.cost, before.cost);
  std::vector<std::string> names;
  for (int op : after.plan) names.push_back(reduced.op(op).name);
  const PlanValidation v = validatePlanByName(original, names);
  EXPECT_TRUE(v.valid) << v.error;
  EXPECT_EQ(v.cost, after.cost);
  EXPECT_LE(after.stats.bytes_per_state, before.stats.bytes_per_state);
}

INSTANTIATE_TEST_SUITE_P(
    Tasks, RelevanceAnalysisExact,
    ::testing::Values(Task{"hanoi4", "", "hanoi-4"},
                      Task{"gripper2", "gripper-domain.pddl", "gripper-2.pddl"},
                      Task{"sussman", "blocksworld-domain.pddl", "blocksworld-sussman.pddl"},
                      Task{"logistics1", "logistics-domain.pddl", "logistics-1.pddl"},
                      Task{"briefcase2", "briefcase-domain.pddl", "briefcase-2.pddl"},
                      Task{"roads1", "roads-domain.pddl", "roads-1.pddl"},
                      Task{"clutter_conditional8", "writer:clutter:conditional", "8:2"},
                      Task{"clutter_counts8", "writer:clutter:counts", "8:2"},
                      Task{"clutter_chain8", "writer:clutter:chain", "8:2"},
                      Task{"hanoi_arms3", "writer:hanoi:arms", "3:1"},
                      Task{"kitchen1", "writer:kitchen:strips", "1:1"},
                      Task{"multi_clutter6", "writer:multi_clutter:conditional", "6:2"}),
    [](const auto& info) { return info.param.name; });

}  // namespace
}  // namespace tamp::pddl
