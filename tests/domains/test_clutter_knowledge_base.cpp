// The knowledge base learns from the motion level (clutter_knowledge_base.h): objects in the way
// become blockers while the relation stays acyclic, an arm with nothing movable in its way is,
// after a few such failures, believed unable to reach the object until the configuration
// changes, and grounding follows.
#include <gtest/gtest.h>

#include "tamp/domains/clutter/clutter_knowledge_base.h"

namespace tamp::domains::clutter {
namespace {

// Target 0, blocked by 1; 2 and 3 free; all by the left arm, 3 nearest it.
ClutterInstance smallInstance() {
  ClutterInstance inst;
  for (int i = 0; i < 4; ++i) {
    ClutterObject o;
    o.name = "o" + std::to_string(i);
    o.x = 0.1 * i;
    o.y = 0.5 - 0.1 * i;
    o.radius = 0.03;
    o.closest_arm = Arm::kLeft;
    o.distance_to_arm = 0.5 - 0.1 * i;
    inst.objects.push_back(o);
  }
  inst.target = 0;
  inst.blockers = {{1}, {}, {}, {}};
  return inst;
}

Primitive grasp(ObjectId o, Arm arm = Arm::kLeft) {
  return {PrimitiveKind::kGrasp, o, arm};
}

MotionObstruction why(const Primitive& p, const std::vector<std::vector<ObjectId>>& ways,
                      const std::vector<ObjectId>& graspable = {}) {
  return {p, ways, graspable};
}

// Reports `p` without motion and with `in_the_way` until the KB gives up on its arm; every report
// must be news until then.
void failUntilUnreachable(ClutterKnowledgeBase& kb, const Primitive& p,
                          const std::vector<std::vector<ObjectId>>& in_the_way = {}) {
  for (int i = 0; i < ClutterKnowledgeBase::kNoMotionTries; ++i) {
    EXPECT_TRUE(kb.reachable(p.object, p.arm)) << "after " << i << " failures";
    EXPECT_TRUE(kb.learn(why(p, in_the_way))) << "failure " << i + 1;
  }
  EXPECT_FALSE(kb.reachable(p.object, p.arm));
  EXPECT_FALSE(kb.learn(why(p, in_the_way))) << "nothing more to learn";
}

TEST(ClutterKnowledgeBase, ObjectsInTheWayBecomeBlockers) {
  const ClutterInstance inst = smallInstance();
  ClutterKnowledgeBase kb(inst);
  EXPECT_EQ(kb.initialBlockingSetSize(), 1u);
  EXPECT_TRUE(kb.learn(why(grasp(1), {{2}})));
  EXPECT_EQ(kb.learnedBlockers(), 1u);
  EXPECT_FALSE(kb.state().isFree(1));
  EXPECT_EQ(blockingSet(kb.instance(), inst.target).size(), 2u);
  // 1 is no longer free: what to remove first is 2, its new blocker.
  EXPECT_EQ(kb.ground("blocking_object_closest_to_arms"), ObjectId{2});
  kb.learn(why(grasp(1), {{2}}));
  EXPECT_EQ(kb.learnedBlockers(), 1u) << "a blocker is learned once";
  EXPECT_TRUE(inst.blockers[1].empty()) << "the world's instance is not changed";
}

TEST(ClutterKnowledgeBase, NoEdgeClosesACycleOrBlocksWithTheTarget) {
  const ClutterInstance inst = smallInstance();
  ClutterKnowledgeBase kb(inst);
  ASSERT_TRUE(kb.learn(why(grasp(1), {{2}})));
  // 1 waits for 2: 1 cannot block 2, nor can the target (it never leaves) block anything;
  // a way is learned whole or not at all (3 alone would not give 2 a way).
  failUntilUnreachable(kb, grasp(2), {{1}, {0}, {1, 3}});
  EXPECT_EQ(kb.learnedBlockers(), 1u);
  EXPECT_TRUE(kb.instance().blockers[2].empty());
  EXPECT_EQ(kb.noMotionNoted(), std::size_t{ClutterKnowledgeBase::kNoMotionTries});
}

TEST(ClutterKnowledgeBase, AnArmThatCannotReachGivesWayToTheOther) {
  const ClutterInstance inst = smallInstance();
  ClutterKnowledgeBase kb(inst);
  EXPECT_EQ(kb.armFor(kb.state(), 2), Arm::kLeft);
  failUntilUnreachable(kb, grasp(2, Arm::kLeft));
  EXPECT_EQ(kb.armFor(kb.state(), 2), Arm::kRight);
  failUntilUnreachable(kb, grasp(2, Arm::kRight));
  EXPECT_EQ(kb.armFor(kb.state(), 2), std::nullopt);
  EXPECT_EQ(kb.noMotionNoted(), 2u * ClutterKnowledgeBase::kNoMotionTries);
  // Neither arm reaches 1 any more: it is no candidate for removal.
  failUntilUnreachable(kb, grasp(1, Arm::kLeft));
  failUntilUnreachable(kb, grasp(1, Arm::kRight));
  EXPECT_EQ(kb.ground("blocking_object_closest_to_target"), std::nullopt);
  EXPECT_EQ(kb.ground("blocking_object_closest_to_arms"), std::nullopt);

  // A new configuration (3 went to storage through the right arm): beliefs about reach are
  // dropped, learned blockers stay.
  ASSERT_TRUE(kb.learn(why(grasp(0), {{3}})));
  ClutterState moved(inst);
  moved.apply(grasp(3, Arm::kRight));
  moved.apply({PrimitiveKind::kPlaceInStorage, 3, Arm::kRight});
  EXPECT_EQ(kb.perceive(moved), 1u);
  EXPECT_TRUE(kb.reachable(1, Arm::kLeft));
  EXPECT_EQ(kb.armFor(kb.state(), 2), Arm::kLeft);
  EXPECT_EQ(kb.instance().blockers[0].size(), 2u);
  EXPECT_EQ(kb.state().location(3), Location::kStorage);
}

TEST(ClutterKnowledgeBase, TheFirstWayThatCanBeClearedIsLearned) {
  const ClutterInstance inst = smallInstance();
  ClutterKnowledgeBase kb(inst);
  ASSERT_TRUE(kb.learn(why(grasp(1), {{2}})));
  // Through 1 closes a cycle, through the target is impossible: the third way is learned.
  EXPECT_TRUE(kb.learn(why(grasp(2), {{1}, {0, 3}, {3}})));
  EXPECT_EQ(kb.instance().blockers[2], std::vector<ObjectId>{3});
  EXPECT_TRUE(kb.reachable(2, Arm::kLeft));
}

// Target 0 behind the large box 1, which blocks 2 as well; 3 is blocked by 2.
ClutterInstance boxInstance() {
  ClutterInstance inst = smallInstance();
  inst.objects[1].large = true;
  inst.blockers = {{1}, {}, {1}, {2}};
  return inst;
}

TEST(ClutterKnowledgeBase, AGraspableObjectInAPushPathIsRemovedFirst) {
  const ClutterInstance inst = boxInstance();
  const Primitive push{PrimitiveKind::kPush, 1, Arm::kLeft};
  {
    // The geometry did not find 2 graspable: 2 cannot block the box that blocks it.
    ClutterKnowledgeBase kb(inst);
    ASSERT_TRUE(kb.learn(why(push, {{2}})));
    EXPECT_TRUE(kb.instance().blockers[1].empty());
    EXPECT_EQ(kb.droppedBlockers(), 0u);
  }
  ClutterKnowledgeBase kb(inst);
  // 2 is graspable with the box in place: it goes first, before the box, and so does 3, which
  // only waited for 2 (transitively for the box) and is graspable too.
  ASSERT_TRUE(kb.learn(why(push, {{3}, {2, 3}}, {2, 3})));
  EXPECT_EQ(kb.instance().blockers[1], std::vector<ObjectId>{3});
  EXPECT_TRUE(kb.instance().blockers[3].empty());
  EXPECT_EQ(kb.instance().blockers[2], std::vector<ObjectId>{1}) << "the first way was enough";
  EXPECT_EQ(kb.droppedBlockers(), 1u);
  // With only 2 graspable, the way through 3 (which waits for 2, which waits for the box) is
  // not possible, and the one through both is.
  ClutterKnowledgeBase kb2(inst);
  ASSERT_TRUE(kb2.learn(why(push, {{3}, {2, 3}}, {2})));
  EXPECT_EQ(kb2.instance().blockers[1], (std::vector<ObjectId>{2, 3}));
  EXPECT_TRUE(kb2.instance().blockers[2].empty());
  EXPECT_EQ(kb2.instance().blockers[3], std::vector<ObjectId>{2});
  EXPECT_EQ(kb2.droppedBlockers(), 1u);
  EXPECT_TRUE(kb2.state().isFree(2));
  EXPECT_FALSE(kb2.state().isFree(1));
  EXPECT_EQ(kb2.ground("blocking_object_closest_to_arms"), ObjectId{2});
  EXPECT_EQ(kb2.state().currentBlockingSet().size(), 3u);
}

TEST(ClutterKnowledgeBase, OnlyObjectsOnTheTableAreLearned) {
  const ClutterInstance inst = smallInstance();
  ClutterKnowledgeBase kb(inst);
  ClutterState s(inst);
  s.apply(grasp(3, Arm::kRight));
  kb.perceive(s);
  failUntilUnreachable(kb, grasp(2), {{3}});  // 3 is in hand: only the arm's failures count
  EXPECT_TRUE(kb.instance().blockers[2].empty());
}

}  // namespace
}  // namespace tamp::domains::clutter
