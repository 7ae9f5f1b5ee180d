#include <gtest/gtest.h>

#include <random>

#include "clutter_test_config.h"
#include "tamp/domains/clutter/clutter_instance.h"
#include "tamp/domains/clutter/clutter_state.h"
#include "tamp/domains/clutter/symbolic_motion_planner.h"

namespace tamp::domains::clutter {
namespace {

// A free graspable object of the instance (one with no blocker left on the table).
std::optional<ObjectId> freeGraspable(const ClutterInstance& inst, const ClutterState& state) {
  for (ObjectId o = 0; o < inst.objects.size(); ++o)
    if (!inst.objects[o].large && state.isFree(o)) return o;
  return std::nullopt;
}

TEST(SymbolicMotionPlanner, ATransitionCostsWhatItsPrimitivesCostOneByOne) {
  const ClutterInstance inst = generateClutterInstance(testConfig(8, 3, false).instance);
  const ClutterState start(inst);
  const auto o = freeGraspable(inst, start);
  ASSERT_TRUE(o);
  // Grasp with the left arm, hand over to the right, store: TMP-IDAN asks for the last two in one
  // query (one hyper-arc), the PDDL loop for each ground action separately.
  const Primitive grasp{PrimitiveKind::kGrasp, *o, Arm::kLeft};
  const Primitive hand_over{PrimitiveKind::kHandOver, *o, Arm::kLeft};
  const Primitive store{PrimitiveKind::kPlaceInStorage, *o, Arm::kRight};

  SymbolicMotionPlanner together(2), one_by_one(2);
  ClutterState state = start;
  ASSERT_EQ(together.simulate({grasp}, state), 2);
  ASSERT_EQ(one_by_one.simulate({grasp}, state), 2);
  state.apply(grasp);
  ASSERT_EQ(together.simulate({hand_over, store}, state), 2);
  ASSERT_EQ(one_by_one.simulate({hand_over}, state), 2);
  state.apply(hand_over);
  ASSERT_EQ(one_by_one.simulate({store}, state), 2);
  EXPECT_EQ(together.attempts(), one_by_one.attempts());
  EXPECT_EQ(together.attempts(), 6u);  // three primitives, two candidate motions each
}

TEST(SymbolicMotionPlanner, AQueryWithoutMotionCostsOneAttempt) {
  const ClutterInstance inst = generateClutterInstance(testConfig(8, 3, false).instance);
  const ClutterState start(inst);
  const auto o = freeGraspable(inst, start);
  ASSERT_TRUE(o);
  SymbolicMotionPlanner planner(3);
  // Storing an object that no hand holds cannot apply: the first primitive's query finds nothing.
  EXPECT_EQ(planner.simulate({{PrimitiveKind::kPlaceInStorage, *o, Arm::kRight}}, start), 0);
  EXPECT_EQ(planner.attempts(), 1u);
  // A grasp that applies followed by a store from the wrong arm: one query paid in full, one empty.
  EXPECT_EQ(planner.simulate({{PrimitiveKind::kGrasp, *o, Arm::kLeft},
                              {PrimitiveKind::kPlaceInStorage, *o, Arm::kRight}},
                             start),
            0);
  EXPECT_EQ(planner.attempts(), 1u + 3u + 1u);
}

// End to end, failures off: every executed primitive was simulated once with its candidate
// motions before it ran, whichever loop executed it, so a run pays `candidates` attempts per
// executed primitive plus one per query that found no motion. The PDDL loop plans from an exact
// knowledge base here and never asks for a primitive that cannot apply.
TEST(SymbolicMotionPlanner, BothLoopsPayTheCandidatesOfEveryExecutedPrimitive) {
  std::mt19937_64 rng(5);
  for (int k = 0; k < 40; ++k) {
    const ClutterRunConfig c = testConfig(4 + rng() % 12, 2000 + k, false);
    const ClutterInstance inst = generateClutterInstance(c.instance);
    const RunRecord idan = runClutterIdan(inst, c);
    const RunRecord astar = runClutterPddl(inst, c, *parsePddlPlannerName("astar-ff@chain+rel"));
    SCOPED_TRACE("instance " + std::to_string(k));
    ASSERT_EQ(idan.status, RunStatus::kSolved);
    ASSERT_EQ(astar.status, RunStatus::kSolved);
    const auto per_primitive = static_cast<std::size_t>(c.candidates);
    EXPECT_GE(idan.mp_attempts, per_primitive * idan.executions);
    EXPECT_EQ(astar.mp_attempts, per_primitive * astar.executions);
  }
}

}  // namespace
}  // namespace tamp::domains::clutter
