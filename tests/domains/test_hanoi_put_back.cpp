// A disk left in a hand by a failed place, where none of its moves on has a motion, is put back
// on the rod it came from, by both loops alike, and the run goes on to the goal. The symbolic
// world makes one place fail (HanoiExecutionFault) as the geometric world's IK sampling
// sometimes does: always, or its first two executions (then learned infeasible all the same).
#include <gtest/gtest.h>

#include <string>
#include <vector>

#include "tamp/domains/hanoi/hanoi_knowledge_base.h"
#include "tamp/domains/hanoi/hanoi_runs.h"

namespace tamp::domains::hanoi {
namespace {

// Three disks, the standard scene (the left arm reaches rods 1-2, the right arm rods 2-3), the
// classic solution's sixth move: disk 1 from rod 2 onto disk 2 on rod 3, disk 0 on rod 1. The
// right arm holds disk 1; its place on rod 3 fails. The left arm does not reach rod 3 (no
// hand-over helps) and disk 0 on rod 1 is smaller: putting it back on rod 2 is the only way.
HanoiState held() {
  return HanoiState(3, {std::vector<int>{0}, std::vector<int>{}, std::vector<int>{2}}, std::nullopt,
                    1);
}
const Primitive kFailingPlace{PrimitiveKind::kPlace, Arm::kRight, 2};
const Primitive kPutBack{PrimitiveKind::kPlace, Arm::kRight, 1};

// The executions a run makes, with the configuration before each and whether it succeeded.
struct Execution {
  HanoiState before;
  Primitive p;
  bool done;
};

struct Recorder {
  std::vector<Execution> executions;
  HanoiState last = HanoiState(3, 0);
  std::size_t faults = 0;
  /// The failing place fails its first `times` executions.
  HanoiRunConfig config(std::size_t times) {
    HanoiRunConfig c;
    c.disks = 3;
    c.policy = MovePolicy::kLookahead;
    c.time_limit_s = 0;
    c.fault = [this, times](const HanoiState& s, const Primitive& p) {
      return s == held() && p == kFailingPlace && faults++ < times;
    };
    c.after_execution = [this](const HanoiWorld& world, const Primitive& p) {
      ASSERT_TRUE(world.state().consistent()) << toString(p) << ": " << world.state().key();
      HanoiState expected = last;
      expected.apply(p);
      executions.push_back({last, p, world.state() == expected});
      last = world.state();
    };
    return c;
  }
  // The failed executions of the failing place with the disk taken in a hand-over (another grip
  // than the right arm's pick).
  std::size_t failedAfterAHandOver() const {
    std::size_t n = 0;
    bool taken = false;
    for (const Execution& e : executions) {
      if (e.done && e.p.kind != PrimitiveKind::kPlace) taken = e.p.kind == PrimitiveKind::kHandOver;
      if (e.p == kFailingPlace && !e.done && taken) ++n;
    }
    return n;
  }
  // Whether the held disk was put back in the configuration where its place failed.
  bool putBack() const {
    for (const Execution& e : executions)
      if (e.before == held() && e.p == kPutBack && e.done) return true;
    return false;
  }
};

// `grips`: how many grips of the disk the place is tried in (each learned on its own).
void expectPutBackAndSolved(const RunRecord& r, const HanoiState& final_state, const Recorder& rec,
                            std::size_t grips = 1) {
  EXPECT_EQ(r.status, RunStatus::kSolved) << toString(r.status);
  EXPECT_TRUE(final_state.allOn(2)) << final_state.key();
  EXPECT_EQ(rec.executions.size(), r.executions);
  EXPECT_TRUE(rec.putBack());
  // Failed twice per grip (once may be chance), then learned: never tried again there so held.
  EXPECT_EQ(r.execution_failures,
            grips * static_cast<std::size_t>(HanoiKnowledgeBase::kExecutionTries));
  EXPECT_GE(r.objects_rearranged, 7u);  // the put-back is not a move
}

TEST(HanoiPutBack, TmpIdanPutsTheHeldDiskBackAndGoesAroundThePlace) {
  // The place always fails there: the run reaches the goal by a way that never comes back to it.
  // The lookahead policy (the geometric runs'); schedule and oracle keep their rule after the
  // put-back and end at the depth limit, uniform's walk does not come by that place.
  Recorder rec;
  HanoiState final_state(0, 0);
  const RunRecord r = runHanoiIdan(rec.config(1'000), &final_state);
  // Learned for the right arm's pick, the place is tried again once the disk comes back to that
  // configuration taken from the left arm in a hand-over (another hold), and learned for it too.
  expectPutBackAndSolved(r, final_state, rec, 2);
  EXPECT_EQ(rec.failedAfterAHandOver(),
            static_cast<std::size_t>(HanoiKnowledgeBase::kExecutionTries));
  EXPECT_GT(r.objects_rearranged, 7u);  // around: disk 1 goes to rod 3 from rod 1
}

TEST(HanoiPutBack, PddlLoopPutsTheHeldDiskBackAndGoesOn) {
  Recorder rec;
  clutter::PddlPlannerConfig planner;
  planner.search = "astar";
  planner.heuristic = "lmcut";
  planner.time_limit_s = 10;
  HanoiState final_state(0, 0);
  // Its problems know the learned obstruction only while they start in that configuration, and
  // the optimal plan from where the disk was put back goes through it again (docs/hanoi.md): it
  // meets the place again, which now succeeds.
  const RunRecord r = runHanoiPddl(rec.config(2), planner, &final_state);
  expectPutBackAndSolved(r, final_state, rec);
}

TEST(HanoiPutBack, PddlLoopLearnsAPlaceThatAlwaysFailsAndGoesAround) {
  // The place always fails there. After the put-back the problem starts with the hands free,
  // where (blocked ...) cannot say it (the pick deletes it): (no-place ...) does, so the plans
  // from there go around it instead of picking the disk for that place again.
  Recorder rec;
  clutter::PddlPlannerConfig planner;
  planner.search = "gbfs";
  planner.heuristic = "ff";
  planner.time_limit_s = 10;
  planner.max_replans = 50;  // a cycle through the put-back ends here
  HanoiState final_state(0, 0);
  const RunRecord r = runHanoiPddl(rec.config(1'000), planner, &final_state);
  expectPutBackAndSolved(r, final_state, rec);
  EXPECT_GT(r.objects_rearranged, 7u);  // around it
}

TEST(HanoiPutBack, TheKnowledgeBaseOffersItOnlyForTheRodTheDiskCameFrom) {
  const HanoiGeometry& g = derivedHanoiGeometry("standard", 3);
  // Before the pick: disk 1 alone on rod 2.
  HanoiState before = held();
  before.apply(kPutBack);
  HanoiKnowledgeBase kb(g, before, 0, 2, MovePolicy::kLookahead);
  for (int rod = 0; rod < kRods; ++rod)
    EXPECT_EQ(kb.putBackCost(rod), HanoiKnowledgeBase::kInfeasible) << "hands free";
  kb.perceive(held());
  const auto on = kb.planFor(Move{1, 2});
  ASSERT_TRUE(on);
  EXPECT_LT(kb.moveCosts()[3], kb.putBackCost(1)) << "on is preferred while it has a motion";
  for (int i = 0; i < HanoiKnowledgeBase::kExecutionTries; ++i)
    kb.executionFailed(held(), kFailingPlace);
  EXPECT_FALSE(kb.planFor(Move{1, 2}));
  EXPECT_FALSE(kb.planFor(Move{1, 0}));  // onto the smaller disk 0
  const auto back = kb.planFor(Move{1, 1});
  ASSERT_TRUE(back);
  EXPECT_EQ(back->primitives(), std::vector<Primitive>{kPutBack});
  EXPECT_LT(kb.putBackCost(1), HanoiKnowledgeBase::kInfeasible);
  EXPECT_EQ(kb.putBackCost(0), HanoiKnowledgeBase::kInfeasible);
  EXPECT_EQ(kb.putBackCost(2), HanoiKnowledgeBase::kInfeasible);
  const std::size_t moves = kb.movesMade();
  kb.perceive(before);
  EXPECT_EQ(kb.movesMade(), moves);
  EXPECT_EQ(kb.putBacks(), 1u);
}

}  // namespace
}  // namespace tamp::domains::hanoi
