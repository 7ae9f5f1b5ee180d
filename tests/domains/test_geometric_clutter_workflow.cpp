// Workflow 1 on the geometric clutter world: the in-the-loop simulation's plans are what executes
// (FBT picks the cheapest, a failed execution moves to the next, nothing is planned twice), and a
// motion query's outcome depends on what it asks, not on what the planner asked before it.
#include <gtest/gtest.h>

#include <optional>

#include "same_path.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/clutter/geometric_clutter_instance.h"
#include "tamp/domains/clutter/geometric_clutter_motion_planner.h"
#include "tamp/domains/clutter/geometric_clutter_world.h"

namespace tamp::domains::clutter {
namespace {

namespace tg = tamp::geometry;

// Two free, graspable objects (no blocker) whose closest arm is the right one, in the first seed
// that has them, on the whole far table (area_per_object 0: room around them, not clutter).
struct TwoFree {
  GeometricClutterScene scene;
  ObjectId first = 0, second = 0;
};
std::optional<TwoFree> twoFreeObjects() {
  for (std::uint64_t seed = 1; seed <= 20; ++seed) {
    GeometricClutterOptions o;
    o.objects = 4;
    o.seed = seed;
    o.area_per_object = 0;
    GeometricClutterScene g = generateGeometricClutterScene(o);
    std::vector<ObjectId> free;
    for (ObjectId i = 0; i < g.instance.objects.size(); ++i)
      if (g.instance.objects[i].closest_arm == Arm::kRight && !g.instance.objects[i].large &&
          g.instance.blockers[i].empty())
        free.push_back(i);
    if (free.size() >= 2) return TwoFree{std::move(g), free[0], free[1]};
  }
  return std::nullopt;
}

TEST(GeometricClutterWorkflow, FbtExecutesTheCheapestSimulatedPlanAndPlansNothingTwice) {
  const auto found = twoFreeObjects();
  ASSERT_TRUE(found);
  const Primitive grasp{PrimitiveKind::kGrasp, found->first, Arm::kRight};
  GeometricMotionStats stats;
  // Every grasp execution fails (closes on nothing): the second execution takes the next plan.
  FailureModel always;
  always.grasp = 1.0;
  GeometricClutterWorld world(found->scene, always, 1, stats);
  GeometricClutterMotionPlanner planner(world, stats, 3);
  const int candidates = planner.simulate({grasp}, world.state());
  ASSERT_GE(candidates, 2);
  const std::vector<tg::PickMotion> offered = world.offeredPicks();
  ASSERT_EQ(offered.size(), static_cast<std::size_t>(candidates));
  for (std::size_t i = 1; i < offered.size(); ++i) EXPECT_LE(offered[i - 1].cost, offered[i].cost);
  EXPECT_EQ(stats.attempts, 3u);  // the simulation's three attempts
  const double planned_seconds = stats.seconds;

  EXPECT_FALSE(world.execute(grasp));
  EXPECT_FALSE(world.execute(grasp));
  ASSERT_EQ(world.executedPicks().size(), 2u);
  EXPECT_TRUE(samePath(world.executedPicks()[0].path, offered[0].path));
  EXPECT_TRUE(samePath(world.executedPicks()[1].path, offered[1].path));
  // Executing planned nothing: the motion-planning figures are the simulation's.
  EXPECT_EQ(stats.attempts, 3u);
  EXPECT_EQ(stats.seconds, planned_seconds);
  EXPECT_EQ(world.state().location(found->first), Location::kTable);
}

TEST(GeometricClutterWorkflow, FbtPlanSucceedsWithTheArmWhereThePlanEnds) {
  const auto found = twoFreeObjects();
  ASSERT_TRUE(found);
  const Primitive grasp{PrimitiveKind::kGrasp, found->first, Arm::kRight};
  GeometricMotionStats stats;
  GeometricClutterWorld world(found->scene, FailureModel::none(), 1, stats);
  GeometricClutterMotionPlanner planner(world, stats, 2);
  ASSERT_GT(planner.simulate({grasp}, world.state()), 0);
  const std::vector<tg::PickMotion> offered = world.offeredPicks();
  const std::size_t attempts = stats.attempts;
  ASSERT_TRUE(world.execute(grasp));
  EXPECT_EQ(world.state().location(found->first), Location::kRightHand);
  ASSERT_EQ(world.executedPicks().size(), 1u);
  EXPECT_TRUE(samePath(world.executedPicks()[0].path, offered.front().path));
  EXPECT_EQ(stats.attempts, attempts);
  EXPECT_TRUE(world.offeredPicks().empty());  // used: the configuration changed
}

TEST(GeometricClutterWorkflow, AStoreIsSimulatedAndItsCheapestPlanIsWhatExecutes) {
  const auto found = twoFreeObjects();
  ASSERT_TRUE(found);
  GeometricMotionStats stats;
  GeometricClutterWorld world(found->scene, FailureModel::none(), 1, stats);
  GeometricClutterMotionPlanner planner(world, stats, 3);
  ASSERT_TRUE(world.execute({PrimitiveKind::kGrasp, found->first, Arm::kRight}));
  const Primitive store{PrimitiveKind::kPlaceInStorage, found->first, Arm::kRight};
  const std::size_t before = stats.attempts;
  const int candidates = planner.simulate({store}, world.state());
  ASSERT_GT(candidates, 0);
  EXPECT_EQ(stats.attempts, before + 3);  // planned in the loop: the simulation's attempts
  const std::vector<tg::StoreMotion> offered = world.offeredStores();
  ASSERT_EQ(offered.size(), static_cast<std::size_t>(candidates));
  for (std::size_t i = 1; i < offered.size(); ++i) EXPECT_LE(offered[i - 1].cost, offered[i].cost);
  ASSERT_TRUE(world.execute(store));
  EXPECT_EQ(world.state().location(found->first), Location::kStorage);
  ASSERT_EQ(world.executedStores().size(), 1u);
  EXPECT_TRUE(samePath(world.executedStores()[0].path, offered.front().path));
}

TEST(GeometricClutterWorkflow, AStoreWithNoFreeSlotHasNoMotionAndNothingInTheWayToLearn) {
  auto found = twoFreeObjects();
  ASSERT_TRUE(found);
  // One slot, where the second object stands: no room.
  GeometricClutterScene& g = found->scene;
  g.storage_slots = {g.scene.movable[found->second].pose.translation().head<2>()};
  GeometricMotionStats stats;
  GeometricClutterWorld world(g, FailureModel::none(), 1, stats);
  GeometricClutterMotionPlanner planner(world, stats, 2);
  ASSERT_TRUE(world.execute({PrimitiveKind::kGrasp, found->first, Arm::kRight}));
  const Primitive store{PrimitiveKind::kPlaceInStorage, found->first, Arm::kRight};
  EXPECT_EQ(planner.simulate({store}, world.state()), 0);
  EXPECT_EQ(planner.failureCounts().at("no_place_pose"), 1u);
  const auto obstruction = planner.lastObstruction();
  ASSERT_TRUE(obstruction);
  EXPECT_TRUE(obstruction->ways.empty());
  EXPECT_TRUE(world.offeredStores().empty());
  EXPECT_EQ(world.state().location(found->first), Location::kRightHand);
}

TEST(GeometricClutterWorkflow, TheSameGraspGetsTheSameMotionAndFailureWhateverCameBefore) {
  // Two runs on one scene (TMP-IDAN's and PDDL's, say): the first asked about another object
  // before, the second did not. The grasp both then try is the same query, with the same seeds:
  // the same plans, and the same failure draw when executed.
  const auto found = twoFreeObjects();
  ASSERT_TRUE(found);
  const Primitive other{PrimitiveKind::kGrasp, found->second, Arm::kRight};
  const Primitive grasp{PrimitiveKind::kGrasp, found->first, Arm::kRight};
  FailureModel failures = FailureModel::experiments();
  GeometricMotionStats stats_a, stats_b;
  GeometricClutterWorld world_a(found->scene, failures, 1, stats_a);
  GeometricClutterWorld world_b(found->scene, failures, 1, stats_b);
  GeometricClutterMotionPlanner planner_a(world_a, stats_a, 2);
  GeometricClutterMotionPlanner planner_b(world_b, stats_b, 2);
  ASSERT_GT(planner_a.simulate({other}, world_a.state()), 0);
  ASSERT_GT(planner_a.simulate({other}, world_a.state()), 0);
  const int a = planner_a.simulate({grasp}, world_a.state());
  const int b = planner_b.simulate({grasp}, world_b.state());
  ASSERT_GT(a, 0);
  ASSERT_EQ(a, b);
  const auto offered_a = world_a.offeredPicks(), offered_b = world_b.offeredPicks();
  ASSERT_EQ(offered_a.size(), offered_b.size());
  for (std::size_t i = 0; i < offered_a.size(); ++i) {
    EXPECT_TRUE(samePath(offered_a[i].path, offered_b[i].path)) << "plan " << i;
    EXPECT_EQ(offered_a[i].cost, offered_b[i].cost);
  }
  for (int n = 0; n < a; ++n) {
    const bool ok_a = world_a.execute(grasp);
    EXPECT_EQ(ok_a, world_b.execute(grasp)) << "execution " << n;
    if (ok_a) break;
  }
  EXPECT_EQ(world_a.state().location(found->first), world_b.state().location(found->first));
}

TEST(GeometricClutterWorkflow, BothPlannersAskTheMotionPlannerWhetherTheTargetHasAGrasp) {
  // 8 objects spread over the whole far table, seed 1: the relation calls the target blocked by
  // two objects. Asked once per configuration, the motion planner finds its grasp with both
  // still on the table, for TMP-IDAN and for the PDDL loop alike: they move the same objects.
  ClutterRunConfig c;
  c.instance.objects = 8;
  c.instance.seed = 1;
  c.instance.geometric_area_per_object = 0;
  const ClutterProblem problem = makeClutterProblem(WorldKind::kGeometric, c.instance);
  ASSERT_FALSE(blockingSet(problem.instance, problem.instance.target).empty());
  ASSERT_TRUE(c.target_by_motion);  // the default
  std::vector<Location> idan_final, pddl_final;
  const RunRecord idan = runClutterIdan(problem, c, &idan_final);
  ASSERT_EQ(idan.status, RunStatus::kSolved);
  EXPECT_LT(idan.objects_rearranged, idan.blocking_set_size);
  EXPECT_EQ(idan.depth, idan.objects_rearranged + 1 + idan.retry_graphs);
  EXPECT_EQ(idan.planner_options.at("target_grasp"), "motion");
  const RunRecord pddl = runClutterPddl(problem, c, *parsePddlPlannerName("lama"), &pddl_final);
  ASSERT_EQ(pddl.status, RunStatus::kSolved);
  EXPECT_EQ(pddl.planner_options.at("target_grasp"), "motion");
  EXPECT_EQ(pddl_final, idan_final);
  c.target_by_motion = false;  // the relation decides: its blocking set leaves the table first
  const RunRecord relation = runClutterIdan(problem, c);
  ASSERT_EQ(relation.status, RunStatus::kSolved);
  EXPECT_EQ(relation.objects_rearranged, relation.blocking_set_known);
  EXPECT_EQ(relation.planner_options.at("target_grasp"), "relation");
}

}  // namespace
}  // namespace tamp::domains::clutter
