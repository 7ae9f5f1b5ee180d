// The geometric Hanoi world executes what the in-the-loop query found: the query of a pick and of
// a place in the configuration the world is in offers its motions (grasp, IK solutions, lift,
// descent), and the next execution carries out those, planning only the free motion to them.
#include <gtest/gtest.h>

#include <optional>
#include <vector>

#include "tamp/domains/hanoi/geometric_hanoi_motion_planner.h"
#include "tamp/domains/hanoi/geometric_hanoi_world.h"

namespace tamp::domains::hanoi {
namespace {

namespace tg = tamp::geometry;

// The arm's joints in the simulator now.
Eigen::VectorXd armJoints(const GeometricHanoiWorld& world, Arm arm) {
  const tg::Simulator& sim = world.simulator();
  return tg::jointsOf(sim.robot()->agent(armAgent(arm)), sim.robotState());
}

TEST(HanoiOfferedMotions, ThePickAndPlaceExecutedAreTheOnesTheQueryFound) {
  GeometricHanoiWorld world(HanoiScene::standard(), HanoiState(3, 0), 1);
  GeometricHanoiMotionPlanner planner(world);
  // The left arm reaches rods 1 and 2: the smallest disk from rod 1 to rod 2.
  const Primitive pick{PrimitiveKind::kPick, Arm::kLeft, 0};
  const Primitive place{PrimitiveKind::kPlace, Arm::kLeft, 1};
  ASSERT_EQ(planner.simulate({pick, place}, world.state()), 1);
  const std::vector<tg::PickMotion> picks = world.offeredPicks();
  ASSERT_FALSE(picks.empty());
  EXPECT_TRUE(world.offeredPlaces().empty()) << "the place is not asked in this configuration";
  // Asked again alone (as the pick's arc asks it), the offer stays the one the move chose.
  ASSERT_EQ(planner.simulate({pick}, world.state()), 1);
  ASSERT_EQ(world.offeredPicks().size(), picks.size());
  EXPECT_TRUE(world.offeredPicks().front().at.isApprox(picks.front().at));

  ASSERT_TRUE(world.execute(pick));
  ASSERT_EQ(world.executedPicks().size(), 1u);
  const std::vector<tg::PickMotion>& executed = world.executedPicks().front();
  ASSERT_EQ(executed.size(), picks.size());
  for (std::size_t i = 0; i < picks.size(); ++i) {
    EXPECT_TRUE(executed[i].at.isApprox(picks[i].at)) << i;
    EXPECT_EQ(executed[i].lift.size(), picks[i].lift.size()) << i;
  }
  // The arm ends at the end of one of the offered lifts: no IK of its own.
  const tg::Agent& left = world.simulator().robot()->agent(armAgent(Arm::kLeft));
  bool at_an_offered_lift = false;
  for (const tg::PickMotion& m : picks)
    if (!m.lift.empty() &&
        (tg::jointsOf(left, m.lift.back()) - armJoints(world, Arm::kLeft)).norm() < 1e-3)
      at_an_offered_lift = true;
  EXPECT_TRUE(at_an_offered_lift);
  EXPECT_TRUE(world.offeredPicks().empty()) << "used up";

  ASSERT_EQ(planner.simulate({place}, world.state()), 1);
  const std::vector<tg::DescentGoal> places = world.offeredPlaces();
  ASSERT_FALSE(places.empty());
  ASSERT_TRUE(world.execute(place));
  ASSERT_EQ(world.executedPlaces().size(), 1u);
  const std::vector<tg::DescentGoal>& descended = world.executedPlaces().front();
  ASSERT_EQ(descended.size(), places.size());
  for (std::size_t i = 0; i < places.size(); ++i) {
    EXPECT_TRUE(descended[i].top.isApprox(places[i].top)) << i;
    ASSERT_EQ(descended[i].down.size(), places[i].down.size()) << i;
  }
  EXPECT_EQ(world.state().top(1), 0);
  EXPECT_EQ(world.state().height(0), 2);
}

TEST(HanoiOfferedMotions, AnOfferAppliesOnlyInTheConfigurationItWasFoundIn) {
  GeometricHanoiWorld world(HanoiScene::standard(), HanoiState(3, 0), 1);
  GeometricHanoiMotionPlanner planner(world);
  const Primitive pick{PrimitiveKind::kPick, Arm::kLeft, 0};
  const Primitive place{PrimitiveKind::kPlace, Arm::kLeft, 1};
  ASSERT_EQ(planner.simulate({pick}, world.state()), 1);
  ASSERT_FALSE(world.offeredPicks().empty());
  ASSERT_TRUE(world.execute(pick));
  ASSERT_TRUE(world.execute(place));  // not simulated: the skill samples its own
  EXPECT_TRUE(world.executedPlaces().empty());
  EXPECT_TRUE(world.offeredPicks().empty());
  EXPECT_EQ(world.state().top(1), 0);
}

// The place asked before its pick, with the disk as each of the pick's motions would hold it, is
// the place asked after the pick: it has a descent before exactly when it has one after. Disk 0
// on rod 3, disk 1 on rod 2, disk 2 on rod 1, the right arm's place of disk 0 onto disk 1: with
// some IK samples (world seeds) none of the pick's holds gives it a descent, although the
// idealised query (the scene's holds from home, the held disk left out) finds one.
TEST(HanoiOfferedMotions, ThePlaceAskedBeforeItsPickIsThePlaceAskedAfterIt) {
  const HanoiState start(3, {std::vector<int>{2}, std::vector<int>{1}, std::vector<int>{0}},
                         std::nullopt, std::nullopt);
  const Primitive pick{PrimitiveKind::kPick, Arm::kRight, 2};
  const Primitive place{PrimitiveKind::kPlace, Arm::kRight, 1};
  int without_descent = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    GeometricHanoiWorld world(HanoiScene::standard(), start, seed);
    GeometricHanoiMotionPlanner planner(world);
    ASSERT_EQ(planner.simulate({pick}, world.state()), 1) << seed;
    const int before = planner.simulate({pick, place}, world.state());
    if (before == 0) {
      ASSERT_TRUE(planner.lastObstruction().has_value());
      EXPECT_EQ(planner.lastObstruction()->primitive, place) << seed;
      ++without_descent;
    }
    ASSERT_TRUE(world.execute(pick)) << seed;
    EXPECT_EQ(planner.simulate({place}, world.state()), before) << "seed " << seed;
  }
  EXPECT_GT(without_descent, 0) << "no seed shows a place without descent";
}

}  // namespace
}  // namespace tamp::domains::hanoi
