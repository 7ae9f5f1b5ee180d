// The knowledge base learns from the motion level (clutter_knowledge_base.h): objects in the way
// become blockers while the relation stays acyclic, an arm with nothing movable in its way is,
// after a few such failures, believed unable to reach the object until the configuration
// changes, and grounding follows.
#include <gtest/gtest.h>

#include <cmath>
#include <limits>
#include <random>

#include "tamp/domains/clutter/clutter_knowledge_base.h"
#include "tamp/domains/clutter/target_blocking_set.h"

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

TEST(ClutterKnowledgeBase, AGraspableObjectInAGraspsWayGoesFirstWhateverTheRelationSays) {
  // The relation has 2 wait for 1 (in 1's triangle); the arm's way to 1 meets 2, which the
  // motion level found graspable with 1 in place: the geometry contradicts 2's blocker.
  ClutterInstance inst = smallInstance();
  inst.blockers = {{1}, {}, {1}, {}};
  {
    ClutterKnowledgeBase kb(inst);
    failUntilUnreachable(kb, grasp(1), {{2}});  // not graspable: 2 -> 1 would close a cycle
    EXPECT_TRUE(kb.instance().blockers[1].empty());
  }
  ClutterKnowledgeBase kb(inst);
  ASSERT_TRUE(kb.learn(why(grasp(1), {{2}}, {2})));
  EXPECT_EQ(kb.instance().blockers[1], std::vector<ObjectId>{2});
  EXPECT_TRUE(kb.instance().blockers[2].empty());
  EXPECT_EQ(kb.droppedBlockers(), 1u);
  EXPECT_EQ(kb.ground("blocking_object_closest_to_arms"), ObjectId{2});
}

TEST(ClutterKnowledgeBase, AChoiceAmongAPushsWaysGivesWayToAnObjectItBlocks) {
  // The box 1 in front of the target; its push met 2 on one path and 3 on another, and the KB
  // chose 2. Then 2's grasp meets the box: 2 can only go after it, and the box takes its other
  // way.
  ClutterInstance inst = smallInstance();
  inst.objects[1].large = true;
  const Primitive push{PrimitiveKind::kPush, 1, Arm::kLeft};
  {
    ClutterKnowledgeBase kb(inst);
    ASSERT_TRUE(kb.learn(why(push, {{2}, {3}})));
    ASSERT_EQ(kb.instance().blockers[1], std::vector<ObjectId>{2});
    ASSERT_TRUE(kb.learn(why(grasp(2), {{1}})));
    EXPECT_EQ(kb.instance().blockers[1], std::vector<ObjectId>{3});
    EXPECT_EQ(kb.instance().blockers[2], std::vector<ObjectId>{1});
    EXPECT_EQ(kb.droppedBlockers(), 1u);
    EXPECT_EQ(kb.learnedBlockers(), 3u);
    EXPECT_EQ(kb.ground("blocking_object_closest_to_arms"), ObjectId{3});
    // Once per pair, and only where the other had a choice: 2's grasp had one way.
    failUntilUnreachable(kb, push, {{2}});
    EXPECT_EQ(kb.instance().blockers[1], std::vector<ObjectId>{3});
  }
  {
    // The box's other way is clear by now (3 went to storage): it has no blocker left.
    ClutterKnowledgeBase kb(inst);
    ASSERT_TRUE(kb.learn(why(push, {{2}, {3}})));
    ClutterState moved(inst);
    moved.apply(grasp(3, Arm::kRight));
    moved.apply({PrimitiveKind::kPlaceInStorage, 3, Arm::kRight});
    kb.perceive(moved);
    ASSERT_TRUE(kb.learn(why(grasp(2), {{1}})));
    EXPECT_TRUE(kb.instance().blockers[1].empty());
    EXPECT_EQ(kb.ground("largest_blocking_object"), ObjectId{1});
  }
  {
    // The box's every other way meets 2 too: nothing changes.
    ClutterKnowledgeBase kb(inst);
    ASSERT_TRUE(kb.learn(why(push, {{2}, {2, 3}})));
    failUntilUnreachable(kb, grasp(2), {{1}});
    EXPECT_EQ(kb.instance().blockers[1], std::vector<ObjectId>{2});
    EXPECT_TRUE(kb.instance().blockers[2].empty());
  }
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

// ---- The incremental blocking set against the scan it replaces, on random instances and orders

using Order = TargetBlockingSet::Order;
constexpr Order kOrders[] = {Order::kLargest, Order::kClosestToArms, Order::kClosestToTarget};
constexpr const char* kArguments[] = {"largest_blocking_object", "blocking_object_closest_to_arms",
                                      "blocking_object_closest_to_target"};

// The first free blocker by a scan of the whole blocking set, as the knowledge base once did it:
// the specification TargetBlockingSet::first must meet, ties included.
std::optional<ObjectId> scanFirst(const ClutterState& s, Order order,
                                  const std::function<bool(ObjectId)>& accept) {
  const ClutterInstance& inst = s.instance();
  const ClutterObject& t = inst.objects[inst.target];
  std::optional<ObjectId> best;
  double best_key = std::numeric_limits<double>::infinity();
  auto consider = [&](ObjectId o, double key) {
    if (accept(o) && key < best_key) best_key = key, best = o;
  };
  const std::vector<ObjectId> set = s.currentBlockingSet();
  switch (order) {
    case Order::kLargest:
      for (ObjectId o : set)
        if (inst.objects[o].large && s.isFree(o)) consider(o, -inst.objects[o].radius);
      break;
    case Order::kClosestToArms:
      for (ObjectId o : set)
        if (!inst.objects[o].large && s.isFree(o)) consider(o, inst.objects[o].distance_to_arm);
      break;
    case Order::kClosestToTarget:
      for (ObjectId o : inst.blockers[inst.target])
        if (s.location(o) == Location::kTable && !inst.objects[o].large && s.isFree(o))
          consider(o, std::hypot(inst.objects[o].x - t.x, inst.objects[o].y - t.y));
      break;
  }
  return best;
}

// A seeded instance; every third one with keys rounded so that ties are common.
ClutterInstance randomInstance(std::mt19937_64& rng, std::uint64_t seed) {
  ClutterInstanceOptions options;
  options.objects = 6 + rng() % 150;
  options.seed = seed;
  options.large_fraction = 0.25;
  ClutterInstance inst = generateClutterInstance(options);
  if (seed % 3 == 0)
    for (ClutterObject& o : inst.objects) {
      o.radius = std::round(o.radius * 50) / 50;
      o.distance_to_arm = std::round(o.distance_to_arm * 5) / 5;
      o.x = std::round(o.x * 5) / 5;
      o.y = std::round(o.y * 5) / 5;
    }
  return inst;
}

// Takes `o` off the table (pushed when large, else stored through the right arm); hands stay empty.
void takeOff(ClutterState& s, ObjectId o) {
  if (s.instance().objects[o].large) {
    s.apply({PrimitiveKind::kPush, o, Arm::kRight});
  } else {
    s.apply({PrimitiveKind::kGrasp, o, Arm::kRight});
    s.apply({PrimitiveKind::kPlaceInStorage, o, Arm::kRight});
  }
}

// Mostly a member of the blocking set (free or not), sometimes any object but the target.
ObjectId pick(std::mt19937_64& rng, const ClutterState& s) {
  const ClutterInstance& inst = s.instance();
  const std::vector<ObjectId> set = s.currentBlockingSet();
  if (!set.empty() && rng() % 4 != 0) return set[rng() % set.size()];
  ObjectId o = inst.target;
  while (o == inst.target) o = static_cast<ObjectId>(rng() % inst.objects.size());
  return o;
}

TEST(TargetBlockingSet, AgreesWithTheScanOverRandomInstancesAndRemovalOrders) {
  std::mt19937_64 rng(20261217);
  std::size_t kept = 0, rebuilt = 0, compared = 0;
  for (std::uint64_t seed = 1; seed <= 120; ++seed) {
    const ClutterInstance inst = randomInstance(rng, seed);
    ClutterState s(inst);
    std::optional<TargetBlockingSet> set(std::in_place, s);
    for (std::size_t step = 0; step < 2 * inst.objects.size(); ++step) {
      const ObjectId o = pick(rng, s);
      if (s.location(o) == Location::kTable) {
        takeOff(s, o);
        if (set->leaveTable(o)) {
          ++kept;
        } else {
          set.emplace(s), ++rebuilt;
        }
      } else {
        s.putOnTable(o);  // the knowledge base builds the set again then
        set.emplace(s), ++rebuilt;
      }
      ASSERT_EQ(set->members(), s.currentBlockingSet()) << "seed " << seed << " step " << step;
      ASSERT_EQ(set->size(), set->members().size());
      std::vector<char> rejected(inst.objects.size());
      for (char& r : rejected) r = rng() % 6 == 0;
      for (const auto& accept :
           {std::function<bool(ObjectId)>([](ObjectId) { return true; }),
            std::function<bool(ObjectId)>([&](ObjectId x) { return !rejected[x]; })})
        for (Order order : kOrders) {
          ASSERT_EQ(set->first(order, accept), scanFirst(s, order, accept))
              << "seed " << seed << " step " << step << " order " << static_cast<int>(order);
          ++compared;
        }
    }
  }
  // Both paths were taken often: the test compares the incremental one, not only rebuilds.
  EXPECT_GT(kept, 2000u);
  EXPECT_GT(rebuilt, 500u);
  EXPECT_GT(compared, 50000u);
}

TEST(ClutterKnowledgeBase, GroundsAsTheScanWhileObjectsMoveAndItLearns) {
  std::mt19937_64 rng(7);
  std::size_t learned = 0, grounded = 0;
  for (std::uint64_t seed = 1; seed <= 60; ++seed) {
    const ClutterInstance inst = randomInstance(rng, seed);
    ClutterKnowledgeBase kb(inst);
    ClutterState world(inst);
    for (std::size_t step = 0; step < 2 * inst.objects.size(); ++step) {
      const ObjectId o = pick(rng, kb.state());
      switch (rng() % 6) {
        case 0: {  // a motion failure on o: an object in the way, or nothing movable
          std::vector<std::vector<ObjectId>> ways;
          if (rng() % 2) ways.push_back({static_cast<ObjectId>(rng() % inst.objects.size())});
          kb.learn(why(grasp(o, rng() % 2 ? Arm::kLeft : Arm::kRight), ways));
          break;
        }
        case 1:
          if (world.location(o) != Location::kTable) world.putOnTable(o);
          kb.perceive(world);
          break;
        default:
          if (world.location(o) == Location::kTable) takeOff(world, o);
          kb.perceive(world);
      }
      ASSERT_EQ(kb.currentBlockingSet(), kb.state().currentBlockingSet())
          << "seed " << seed << " step " << step;
      auto reached = [&](ObjectId x) {
        return kb.reachable(x, Arm::kLeft) || kb.reachable(x, Arm::kRight);
      };
      for (int k = 0; k < 3; ++k) {
        ASSERT_EQ(kb.ground(kArguments[k]), scanFirst(kb.state(), kOrders[k], reached))
            << "seed " << seed << " step " << step << " " << kArguments[k];
        ++grounded;
      }
    }
    learned += kb.learnedBlockers();
  }
  EXPECT_GT(learned, 100u);
  EXPECT_GT(grounded, 10000u);
}

}  // namespace
}  // namespace tamp::domains::clutter
