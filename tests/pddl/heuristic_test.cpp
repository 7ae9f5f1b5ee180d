#include <gtest/gtest.h>

#include <algorithm>

#include "pddl_test_util.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/heuristics/lmcut_heuristic.h"
#include "tamp/pddl/heuristics/relaxation_heuristic.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/successor_generator.h"

namespace tamp::pddl {
namespace {

using SmallTask = testing::NamedTask;

testing::LoadedTask load(const SmallTask& c) {
  return testing::loadNamedTask(c);
}

std::vector<SmallTask> smallTasks() {
  return {{"hanoi3", "", "hanoi-3"},
          {"hanoi4", "", "hanoi-4"},
          {"gripper2", "gripper-domain.pddl", "gripper-2.pddl"},
          {"gripper4", "gripper-domain.pddl", "gripper-4.pddl"},
          {"sussman", "blocksworld-domain.pddl", "blocksworld-sussman.pddl"},
          {"blocks4_reverse", "blocksworld-domain.pddl", "blocksworld-4-reverse.pddl"},
          {"logistics1", "logistics-domain.pddl", "logistics-1.pddl"},
          {"logistics2", "logistics-domain.pddl", "logistics-2.pddl"},
          {"roads1", "roads-domain.pddl", "roads-1.pddl"},
          {"briefcase1", "briefcase-domain.pddl", "briefcase-1.pddl"},
          {"briefcase2", "briefcase-domain.pddl", "briefcase-2.pddl"},
          // The testbed's own encodings, conditional effects included.
          {"clutter_conditional8", "writer:clutter:conditional", "8:2"},
          {"clutter_counts8", "writer:clutter:counts", "8:2"},
          {"clutter_chain8", "writer:clutter:chain", "8:2"},
          {"hanoi_arms3", "writer:hanoi:arms", "3:1"},
          {"multi_clutter8", "writer:multi_clutter:conditional", "8:2"},
          {"kitchen1", "writer:kitchen:strips", "1:1"}};
}

class EveryReachableState : public ::testing::TestWithParam<SmallTask> {};

TEST_P(EveryReachableState, HmaxBelowLmCutBelowHStar) {
  const auto t = load(GetParam());
  const auto space = testing::enumerateStateSpace(*t.task);
  ASSERT_GT(space.states.size(), 1u);
  auto hmax = makeHeuristic("hmax", *t.task);
  auto lmcut = makeHeuristic("lmcut", *t.task);
  auto blind = makeHeuristic("blind", *t.task);
  int strictly_better = 0;
  for (std::size_t i = 0; i < space.states.size(); ++i) {
    const PackedWord* s = space.states[i].data();
    const Cost a = hmax->evaluate(s);
    const Cost b = lmcut->evaluate(s);
    const long long star = space.h_star[i];
    if (star < 0) continue;  // dead end: any estimate is admissible
    ASSERT_NE(a, Heuristic::kDeadEnd) << "state " << i;
    ASSERT_NE(b, Heuristic::kDeadEnd) << "state " << i;
    EXPECT_LE(a, b) << "state " << i;
    EXPECT_LE(b, star) << "state " << i;
    EXPECT_LE(blind->evaluate(s), star) << "state " << i;
    if (star == 0) {
      EXPECT_EQ(b, 0);
    }
    strictly_better += b > a ? 1 : 0;
  }
  RecordProperty("states", static_cast<int>(space.states.size()));
  RecordProperty("lmcut_above_hmax", strictly_better);
}

TEST_P(EveryReachableState, DeadEndVerdictsAreSound) {
  const auto t = load(GetParam());
  const auto space = testing::enumerateStateSpace(*t.task);
  for (const std::string& name : heuristicNames()) {
    auto h = makeHeuristic(name, *t.task);
    for (std::size_t i = 0; i < space.states.size(); ++i)
      if (h->evaluate(space.states[i].data()) == Heuristic::kDeadEnd) {
        EXPECT_LT(space.h_star[i], 0) << name << " state " << i;
      }
  }
}

TEST_P(EveryReachableState, RelaxedPlansOfFFReachTheGoalInTheRelaxation) {
  const auto t = load(GetParam());
  const GroundTask& task = *t.task;
  const auto space = testing::enumerateStateSpace(task);
  RelaxationHeuristic ff(task, RelaxationKind::kFF);
  RelaxationHeuristic hadd(task, RelaxationKind::kAdd);
  for (std::size_t i = 0; i < space.states.size(); ++i) {
    const PackedWord* s = space.states[i].data();
    const Cost h = ff.evaluate(s);
    if (h == Heuristic::kDeadEnd) continue;
    EXPECT_LE(h, hadd.evaluate(s)) << "h_FF counts each operator once, h_add may count it often";
    // Apply the relaxed plan's operators (ignoring deletes) until nothing changes.
    std::vector<bool> reached(task.numAtoms());
    for (int a = 0; a < task.numAtoms(); ++a) reached[a] = testAtom(s, a);
    long long cost = 0;
    for (int op : ff.relaxedPlan()) cost += task.op(op).cost;
    EXPECT_EQ(cost, h);
    for (bool changed = true; changed;) {
      changed = false;
      for (int op : ff.relaxedPlan()) {
        const Operator& o = task.op(op);
        bool ok = true;
        for (int p : o.precondition) ok = ok && reached[p];
        if (!ok) continue;
        auto add = [&](int a) {
          if (!reached[a]) reached[a] = changed = true;
        };
        for (int a : o.add) add(a);
        for (const ConditionalEffect& e : o.conditional) {
          bool fires = e.is_add;
          for (int c : e.condition) fires = fires && reached[c];
          if (fires) add(e.atom);
        }
      }
    }
    for (int g : task.goal())
      EXPECT_TRUE(reached[g]) << "state " << i << " goal " << task.atomName(g);
  }
}

TEST_P(EveryReachableState, PreferredOperatorsOfFFAreApplicableOperatorsOfTheRelaxedPlan) {
  const auto t = load(GetParam());
  const GroundTask& task = *t.task;
  const auto space = testing::enumerateStateSpace(task);
  SuccessorGenerator successors(task);
  std::vector<int> applicable;
  int states_with_preferred = 0;
  for (CostType cost_type : {CostType::kNormal, CostType::kOne}) {
    RelaxationHeuristic ff(task, RelaxationKind::kFF, cost_type);
    ASSERT_TRUE(ff.providesPreferredOperators());
    for (std::size_t i = 0; i < space.states.size(); ++i) {
      const PackedWord* s = space.states[i].data();
      const Cost h = ff.evaluate(s);
      const std::vector<int>& preferred = ff.preferredOperators();
      if (h == Heuristic::kDeadEnd || h == 0) {
        EXPECT_TRUE(preferred.empty()) << "state " << i;
        continue;
      }
      successors.applicable(s, applicable);
      std::vector<int> sorted = preferred;
      std::sort(sorted.begin(), sorted.end());
      EXPECT_TRUE(std::adjacent_find(sorted.begin(), sorted.end()) == sorted.end()) << "dupes";
      for (int op : preferred) {
        EXPECT_NE(std::find(applicable.begin(), applicable.end(), op), applicable.end())
            << "state " << i << ": " << task.op(op).name << " is not applicable";
        EXPECT_NE(std::find(ff.relaxedPlan().begin(), ff.relaxedPlan().end(), op),
                  ff.relaxedPlan().end())
            << "state " << i << ": " << task.op(op).name << " is not in the relaxed plan";
      }
      // At unit cost an atom costs 0 only if it is true, so the relaxed plan's first step is
      // applicable: without negative conditions there is always a preferred operator.
      if (cost_type == CostType::kOne && !task.hasNegativeConditions()) {
        EXPECT_FALSE(preferred.empty()) << "state " << i;
      }
      states_with_preferred += preferred.empty() ? 0 : 1;
    }
  }
  EXPECT_GT(states_with_preferred, 0);
}

INSTANTIATE_TEST_SUITE_P(SmallTasks, EveryReachableState, ::testing::ValuesIn(smallTasks()),
                         [](const auto& info) { return info.param.name; });

TEST(LmCut, IsStrongerThanHmaxOnGripper) {
  // Gripper 4: h_max sees only the longest chain (pick or move, then drop = 2); LM-cut finds
  // one landmark per ball pick and drop, plus the move (h* = 11).
  const auto t = testing::loadTask("gripper-domain.pddl", "gripper-4.pddl");
  std::vector<PackedWord> init(wordsForAtoms(t.task->numAtoms()), 0);
  for (int a : t.task->initial()) setAtom(init.data(), a);
  RelaxationHeuristic hmax(*t.task, RelaxationKind::kMax);
  LmCutHeuristic lmcut(*t.task);
  EXPECT_EQ(hmax.evaluate(init.data()), 2);
  EXPECT_EQ(lmcut.evaluate(init.data()), 9);  // 4 picks + 4 drops + 1 move
  EXPECT_EQ(lmcut.numLandmarks(), 9);
}

TEST(LmCut, AnInterruptionCheckThatThrowsEndsTheEvaluation) {
  // Gripper 4 needs 9 cuts, more than the few between two checks.
  const auto t = testing::loadTask("gripper-domain.pddl", "gripper-4.pddl");
  std::vector<PackedWord> init(wordsForAtoms(t.task->numAtoms()), 0);
  for (int a : t.task->initial()) setAtom(init.data(), a);
  LmCutHeuristic lmcut(*t.task);
  int checks = 0;
  lmcut.setInterruptionCheck([&checks] { ++checks; });
  EXPECT_EQ(lmcut.evaluate(init.data()), 9);
  EXPECT_GE(checks, 1);
  struct Interrupted {};
  lmcut.setInterruptionCheck([] { throw Interrupted{}; });
  EXPECT_THROW(lmcut.evaluate(init.data()), Interrupted);
  // Nothing of the interrupted evaluation is left over.
  lmcut.setInterruptionCheck({});
  EXPECT_EQ(lmcut.evaluate(init.data()), 9);
  EXPECT_EQ(lmcut.numLandmarks(), 9);
}

}  // namespace
}  // namespace tamp::pddl
