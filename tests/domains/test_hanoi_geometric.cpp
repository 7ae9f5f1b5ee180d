// Both planners end to end on the geometric Hanoi world (the PR2 in Bullet, OMPL, the skills) at
// 3 disks: solved, the simulated world legal after every execution (read back from the
// simulator: every disk upright on a rod at its level or in a hand, no larger disk on a smaller
// one), every disk on the goal rod at the end, hand-overs where one arm does not reach.
#include <gtest/gtest.h>

#include <string>

#include "tamp/domains/hanoi/geometric_hanoi_world.h"
#include "tamp/domains/hanoi/hanoi_runs.h"

namespace tamp::domains::hanoi {
namespace {

// After every execution: the world's configuration is the simulator's, and legal.
struct SimulatedLegality {
  std::size_t seen = 0, hand_overs = 0;
  HanoiExecutionObserver observer() {
    return [this](const HanoiWorld& world, const Primitive& p) {
      ++seen;
      if (p.kind == PrimitiveKind::kHandOver) ++hand_overs;
      const auto* geometric = dynamic_cast<const GeometricHanoiWorld*>(&world);
      ASSERT_NE(geometric, nullptr);
      const HanoiState read = geometric->readState();
      ASSERT_TRUE(read.consistent()) << "after " << toString(p) << ": " << read.key();
      ASSERT_EQ(read, world.state()) << "after " << toString(p);
    };
  }
};

HanoiRunConfig geometricConfig(SimulatedLegality& check) {
  HanoiRunConfig c;
  c.disks = 3;
  c.seed = 1;
  c.world = WorldKind::kGeometric;
  c.policy = MovePolicy::kLookahead;
  c.time_limit_s = 0;
  c.after_execution = check.observer();
  return c;
}

void expectSolvedInSimulation(const RunRecord& r, const HanoiState& final_state,
                              const SimulatedLegality& check) {
  EXPECT_EQ(r.status, RunStatus::kSolved) << r.error;
  EXPECT_EQ(r.world, WorldKind::kGeometric);
  EXPECT_TRUE(final_state.allOn(2)) << final_state.key();
  EXPECT_TRUE(final_state.handsFree());
  EXPECT_EQ(check.seen, r.executions);
  EXPECT_GE(r.objects_rearranged, 7u);
  // Rods 1 and 3 are each out of one arm's reach: the disks that go between them change hands.
  EXPECT_GT(check.hand_overs, 0u);
  EXPECT_GT(r.mp_attempts, r.executions);  // OMPL at every execution, queries in the loop
  EXPECT_GT(r.mp_time_s, 0.0);
}

TEST(HanoiGeometric, StartsWithEveryDiskOnTheStartRod) {
  const HanoiState start(3, 0);
  const GeometricHanoiWorld world(HanoiScene::standard(), start, 1);
  EXPECT_EQ(world.readState(), start);
}

TEST(HanoiGeometric, TmpIdanSolvesThreeDisksWithLegalMovesOnly) {
  SimulatedLegality check;
  HanoiState final_state(0, 0);
  const RunRecord r = runHanoiIdan(geometricConfig(check), &final_state);
  expectSolvedInSimulation(r, final_state, check);
  // One graph per move, and one more for each selected move whose place, asked again with the
  // disk as the pick left it, had no motion (learned: the retry graph goes on from the hand).
  EXPECT_EQ(r.depth, r.objects_rearranged + r.retry_graphs);
  EXPECT_EQ(r.execution_failures, 0u);  // the offered motions execute
}

TEST(HanoiGeometric, GreedyPddlSolvesThreeDisksWithLegalMovesOnly) {
  SimulatedLegality check;
  clutter::PddlPlannerConfig planner;
  planner.search = "gbfs";
  planner.heuristic = "ff";
  HanoiState final_state(0, 0);
  const RunRecord r = runHanoiPddl(geometricConfig(check), planner, &final_state);
  expectSolvedInSimulation(r, final_state, check);
}

}  // namespace
}  // namespace tamp::domains::hanoi
