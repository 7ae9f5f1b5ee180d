// What the Hanoi knowledge base learns from the motion level (a query without motion, an
// execution that failed) changes its next choice for both loops alike: the best arm of a move
// (TMP-IDAN's select_move), the move costs, and the PDDL problem's (blocked ?a ?r). A disk left
// in a hand by a failed place goes on from there.
#include <gtest/gtest.h>

#include <string>

#include "tamp/domains/hanoi/hanoi_geometry.h"
#include "tamp/domains/hanoi/hanoi_knowledge_base.h"
#include "tamp/domains/hanoi/hanoi_problem_writer.h"

namespace tamp::domains::hanoi {
namespace {

constexpr Move kRod2ToRod3{1, 2};

// Three disks: the two larger on rod 1, the smallest on rod 2 (both arms reach rod 2, only the
// right arm rod 3).
HanoiState smallestOnRod2() {
  HanoiState s(3, 0);
  s.apply({PrimitiveKind::kPick, Arm::kLeft, 0});
  s.apply({PrimitiveKind::kPlace, Arm::kLeft, 1});
  return s;
}

TEST(HanoiLearning, AFailedPickMakesTheOtherArmPickAndHandOver) {
  const HanoiGeometry& g = derivedHanoiGeometry("standard", 3);
  const HanoiState s = smallestOnRod2();
  HanoiKnowledgeBase kb(g, s, 0, 2, MovePolicy::kLookahead);
  const auto direct = kb.planFor(kRod2ToRod3);
  ASSERT_TRUE(direct);
  EXPECT_EQ(direct->arm, Arm::kRight);
  EXPECT_FALSE(direct->hand_over);
  EXPECT_FALSE(kb.blockedNow(Arm::kRight, 1));

  const Primitive pick{PrimitiveKind::kPick, Arm::kRight, 1};
  kb.executionFailed(s, pick);
  EXPECT_FALSE(kb.knownInfeasible(s, pick));  // once may be chance: the same plan again
  EXPECT_EQ(kb.planFor(kRod2ToRod3), direct);
  kb.executionFailed(s, pick);
  EXPECT_TRUE(kb.knownInfeasible(s, pick));
  EXPECT_EQ(kb.obstructionsLearned(), 1u);
  const auto other = kb.planFor(kRod2ToRod3);
  ASSERT_TRUE(other);
  EXPECT_EQ(other->arm, Arm::kLeft);
  EXPECT_TRUE(other->hand_over);
  // The PDDL loop sees it too: its next problem says the right arm cannot pick from rod 2.
  EXPECT_TRUE(kb.blockedNow(Arm::kRight, 1));
  EXPECT_FALSE(kb.blockedNow(Arm::kLeft, 1));
  EXPECT_NE(writeHanoiProblem(kb).find("(blocked right rod2)"), std::string::npos);
  // Known already, but the problem written now says it: planning again avoids it.
  EXPECT_TRUE(kb.learn({pick, s}));
  // Only in that configuration: elsewhere the right arm still picks from rod 2.
  HanoiState elsewhere = s;
  elsewhere.apply({PrimitiveKind::kPick, Arm::kLeft, 0});
  elsewhere.apply({PrimitiveKind::kPlace, Arm::kLeft, 2});
  EXPECT_FALSE(kb.knownInfeasible(elsewhere, pick));
  // Learned there once; the second time it is neither news nor in the problem written now.
  EXPECT_TRUE(kb.learn({pick, elsewhere}));
  EXPECT_FALSE(kb.learn({pick, elsewhere}));
  EXPECT_EQ(kb.obstructionsLearned(), 3u);
}

TEST(HanoiLearning, ObstructionsOfEveryWayLeaveTheMoveWithoutPlan) {
  const HanoiGeometry& g = derivedHanoiGeometry("standard", 3);
  const HanoiState s = smallestOnRod2();
  HanoiKnowledgeBase kb(g, s, 0, 2, MovePolicy::kLookahead);
  const std::size_t move = 3;  // kMoves[3] is rod 2 -> rod 3
  ASSERT_EQ(kMoves[move], kRod2ToRod3);
  ASSERT_LT(kb.moveCosts()[move], HanoiKnowledgeBase::kInfeasible);
  EXPECT_TRUE(kb.learn({{PrimitiveKind::kPick, Arm::kRight, 1}, s}));
  HanoiState held = s;
  held.apply({PrimitiveKind::kPick, Arm::kLeft, 1});
  // The left arm's pick is fine, the hand-over to the right arm is not.
  EXPECT_TRUE(kb.learn({{PrimitiveKind::kHandOver, Arm::kLeft, 1}, held}));
  EXPECT_FALSE(kb.planFor(kRod2ToRod3));
  EXPECT_EQ(kb.moveCosts()[move], HanoiKnowledgeBase::kInfeasible);
  // Moving it back to rod 1 is still open.
  EXPECT_TRUE(kb.planFor(Move{1, 0}));
}

TEST(HanoiLearning, AMoveWhosePlaceFailedGoesOnFromTheHand) {
  const HanoiGeometry& g = derivedHanoiGeometry("standard", 3);
  HanoiState s(3, 0);
  HanoiKnowledgeBase kb(g, s, 0, 2, MovePolicy::kLookahead);
  const auto first = kb.planFor(Move{0, 1});
  ASSERT_TRUE(first);
  kb.select(*first);
  ASSERT_EQ(first->arm, Arm::kLeft);
  ASSERT_FALSE(first->hand_over);
  s.apply({PrimitiveKind::kPick, Arm::kLeft, 0});
  kb.perceive(s);
  // The left arm's place on rod 2 failed: the disk is still in its hand.
  const Primitive place{PrimitiveKind::kPlace, Arm::kLeft, 1};
  for (int i = 0; i < HanoiKnowledgeBase::kExecutionTries; ++i) kb.executionFailed(s, place);
  kb.perceive(s);
  EXPECT_FALSE(kb.selected());  // the next graph selects again
  EXPECT_TRUE(kb.blockedNow(Arm::kLeft, 1));
  EXPECT_FALSE(kb.blockedNow(Arm::kRight, 1));
  const auto on = kb.planFor(Move{0, 1});
  ASSERT_TRUE(on);
  EXPECT_TRUE(on->picked);
  EXPECT_EQ(on->arm, Arm::kLeft);
  EXPECT_TRUE(on->hand_over);
  const std::vector<Primitive> expected{{PrimitiveKind::kHandOver, Arm::kLeft, 0},
                                        {PrimitiveKind::kPlace, Arm::kRight, 1}};
  EXPECT_EQ(on->primitives(), expected);
  // Only the held disk's move from the rod it came from, and no larger disk on a smaller one.
  EXPECT_FALSE(kb.planFor(Move{1, 2}));
  EXPECT_FALSE(kb.planFor(Move{2, 0}));
  const auto costs = kb.moveCosts();
  EXPECT_LT(costs[0], HanoiKnowledgeBase::kInfeasible);  // rod 1 -> rod 2
  EXPECT_LT(costs[1], HanoiKnowledgeBase::kInfeasible);  // rod 1 -> rod 3
  for (std::size_t m = 2; m < kMoves.size(); ++m)
    EXPECT_EQ(costs[m], HanoiKnowledgeBase::kInfeasible) << m;
}

}  // namespace
}  // namespace tamp::domains::hanoi
