// The symbolic clutter instances: seeded, overlap-free, an acyclic blocking relation, and a
// blocking set that lists blockers first.
#include <gtest/gtest.h>

#include <cmath>

#include "tamp/domains/clutter/clutter_instance.h"
#include "tamp/domains/clutter/clutter_state.h"

namespace tamp::domains::clutter {
namespace {

ClutterInstance make(std::size_t objects, std::uint64_t seed) {
  ClutterInstanceOptions options;
  options.objects = objects;
  options.seed = seed;
  return generateClutterInstance(options);
}

TEST(ClutterInstance, SameSeedSameInstance) {
  const ClutterInstance a = make(32, 5), b = make(32, 5), c = make(32, 6);
  ASSERT_EQ(a.objects.size(), 32u);
  for (std::size_t o = 0; o < a.objects.size(); ++o) {
    EXPECT_EQ(a.objects[o].x, b.objects[o].x);
    EXPECT_EQ(a.objects[o].y, b.objects[o].y);
  }
  EXPECT_EQ(a.blockers, b.blockers);
  EXPECT_NE(a.objects[0].x, c.objects[0].x);
}

TEST(ClutterInstance, ObjectsOnTableWithoutOverlap) {
  for (std::uint64_t seed = 1; seed <= 5; ++seed) {
    const ClutterInstance inst = make(64, seed);
    for (std::size_t i = 0; i < inst.objects.size(); ++i) {
      const ClutterObject& a = inst.objects[i];
      EXPECT_LE(std::abs(a.x) + a.radius, inst.table_width / 2 + 1e-9);
      EXPECT_GE(a.y - a.radius, -1e-9);
      EXPECT_LE(a.y + a.radius, inst.table_depth + 1e-9);
      for (std::size_t j = i + 1; j < inst.objects.size(); ++j) {
        const ClutterObject& b = inst.objects[j];
        EXPECT_GE(std::hypot(a.x - b.x, a.y - b.y), a.radius + b.radius) << i << " " << j;
      }
    }
    EXPECT_FALSE(inst.objects[inst.target].large) << "the target must be graspable";
  }
}

TEST(ClutterInstance, BlockersAreNearerTheRobotSoTheRelationIsAcyclic) {
  const ClutterInstance inst = make(200, 3);
  std::size_t blocked = 0;
  for (ObjectId o = 0; o < inst.objects.size(); ++o) {
    blocked += !inst.blockers[o].empty();
    for (ObjectId b : inst.blockers[o]) EXPECT_LT(inst.objects[b].y, inst.objects[o].y);
  }
  EXPECT_GT(blocked, 20u) << "a cluttered table has blocked objects";
}

TEST(ClutterInstance, BlockingSetListsBlockersFirstAndIsClosed) {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    const ClutterInstance inst = make(64, seed);
    const auto set = blockingSet(inst, inst.target);
    std::vector<int> position(inst.objects.size(), -1);
    for (std::size_t k = 0; k < set.size(); ++k) position[set[k]] = static_cast<int>(k);
    EXPECT_EQ(position[inst.target], -1);
    // Closed: every blocker of the target or of a member is a member, listed earlier.
    for (ObjectId b : inst.blockers[inst.target]) EXPECT_GE(position[b], 0);
    for (ObjectId o : set)
      for (ObjectId b : inst.blockers[o]) {
        ASSERT_GE(position[b], 0);
        EXPECT_LT(position[b], position[o]);
      }
  }
}

TEST(ClutterInstance, GenerationStopsPastItsDeadlineAndIsOtherwiseUnchanged) {
  ClutterInstanceOptions options;
  options.objects = 3000;
  options.seed = 2;
  const ClutterInstance unbounded = generateClutterInstance(options);
  options.deadline = Deadline::in(1e-9);
  while (!options.deadline.expired()) {
  }
  EXPECT_THROW(generateClutterInstance(options), DeadlinePassed);
  ClutterInstance passed = unbounded;
  EXPECT_THROW(computeBlockers(passed, options.gripper_clearance, options.deadline),
               DeadlinePassed);
  options.deadline = Deadline::in(3600);
  const ClutterInstance bounded = generateClutterInstance(options);
  ASSERT_EQ(bounded.objects.size(), unbounded.objects.size());
  for (ObjectId o = 0; o < bounded.objects.size(); ++o) {
    EXPECT_EQ(bounded.objects[o].x, unbounded.objects[o].x);
    EXPECT_EQ(bounded.objects[o].y, unbounded.objects[o].y);
  }
  EXPECT_EQ(bounded.blockers, unbounded.blockers);
  EXPECT_EQ(bounded.target, unbounded.target);
}

TEST(ClutterState, RemovingTheBlockingSetFreesTheTarget) {
  const ClutterInstance inst = make(64, 11);
  ClutterState state(inst);
  for (ObjectId o : blockingSet(inst, inst.target)) {
    ASSERT_TRUE(state.isFree(o));
    const Arm arm = inst.objects[o].closest_arm;
    if (inst.objects[o].large) {
      state.apply({PrimitiveKind::kPush, o, arm});
    } else {
      state.apply({PrimitiveKind::kGrasp, o, arm});
      if (arm == Arm::kLeft) state.apply({PrimitiveKind::kHandOver, o, Arm::kLeft});
      state.apply({PrimitiveKind::kPlaceInStorage, o, Arm::kRight});
    }
  }
  EXPECT_TRUE(state.isFree(inst.target));
  EXPECT_TRUE(state.applicable({PrimitiveKind::kGrasp, inst.target, Arm::kLeft}));
  EXPECT_TRUE(state.currentBlockingSet().empty());
}

}  // namespace
}  // namespace tamp::domains::clutter
