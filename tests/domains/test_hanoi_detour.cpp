// A move of the classic solution lost to the motion level (a place without motion, learned for
// both grips) in the blocking scene, where no other way to the goal is open then: the knowledge
// base forgets what it learned and the place is tried again, instead of the lookahead policy
// wandering among the configurations still open until its limit. The geometric world's 5-disk
// run of seed 2 lost this place (its holds after the pick gave no descent, twice in each grip,
// where the prediction before the pick had found one); the symbolic world makes it fail as often.
#include <gtest/gtest.h>

#include <vector>

#include "tamp/domains/hanoi/hanoi_knowledge_base.h"
#include "tamp/domains/hanoi/hanoi_runs.h"

namespace tamp::domains::hanoi {
namespace {

// Five disks, the classic solution's eighth move: disk 3 from rod 1 onto the empty rod 2, disk 4
// under it, disks 0-2 on rod 3. In the blocking scene the stack of three on rod 3 blocks the
// right arm at rod 2; the left arm's place there (picked, or taken after a hand-over) fails.
bool isTheLostPlace(const HanoiState& s, const Primitive& p) {
  if (p.kind != PrimitiveKind::kPlace || p.rod != 1 || s.held(p.arm) != 3) return false;
  return s.rod(0) == std::vector<int>{4} && s.rod(1).empty() &&
         s.rod(2) == std::vector<int>{2, 1, 0};
}

TEST(HanoiDetour, APlaceLostForEveryGripIsTriedAgainWhenItClosedEveryWayToTheGoal) {
  HanoiRunConfig c;
  c.disks = 5;
  c.scene = "blocking";
  c.policy = MovePolicy::kLookahead;
  c.time_limit_s = 0;
  c.depth_limit = 2'000;
  // Its first four executions fail (two per grip: learned for each), as the geometric world's
  // samples did; the fifth succeeds.
  std::size_t faults = 0, executions = 0;
  c.fault = [&](const HanoiState& s, const Primitive& p) {
    return isTheLostPlace(s, p) && faults++ < 4;
  };
  c.after_execution = [&](const HanoiWorld& world, const Primitive& p) {
    ++executions;
    ASSERT_TRUE(world.state().consistent()) << toString(p) << ": " << world.state().key();
  };
  HanoiState final_state(5, 0);
  const RunRecord r = runHanoiIdan(c, &final_state);
  EXPECT_EQ(r.status, RunStatus::kSolved) << toString(r.status);
  EXPECT_TRUE(final_state.allOn(2)) << final_state.key();
  EXPECT_EQ(r.executions, executions);
  EXPECT_EQ(faults, 5u);  // four failed, the fifth was the place made
  EXPECT_GE(r.learned_blockers, 2u);
  // The classic solution, the disk put back twice on the way (not moves); before, the policy
  // wandered past 1,900 moves into the depth limit.
  EXPECT_EQ(r.objects_rearranged, 31u);
}

TEST(HanoiDetour, NothingLostKeepsTheClassicSolutionInTheBlockingScene) {
  for (int n = 3; n <= 5; ++n) {
    HanoiRunConfig c;
    c.disks = n;
    c.scene = "blocking";
    c.policy = MovePolicy::kLookahead;
    c.time_limit_s = 0;
    const RunRecord r = runHanoiIdan(c);
    EXPECT_EQ(r.status, RunStatus::kSolved) << n;
    EXPECT_EQ(r.objects_rearranged, (std::size_t{1} << n) - 1) << n;
    EXPECT_EQ(r.depth, (std::size_t{1} << n) - 1) << n;
  }
}

}  // namespace
}  // namespace tamp::domains::hanoi
