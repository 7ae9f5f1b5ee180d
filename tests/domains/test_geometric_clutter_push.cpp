// The geometric clutter world's push, the arm's part of its blocking relation, its failure draws
// and a hand-over that neither arm completes, on scenes built by hand on the generated table
// (robot, storage area, hand-over spot).
#include <gtest/gtest.h>

#include <algorithm>

#include "same_path.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/clutter/geometric_clutter_instance.h"
#include "tamp/domains/clutter/geometric_clutter_motion_planner.h"
#include "tamp/domains/clutter/geometric_clutter_world.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/planning/arm_obstruction.h"

namespace tamp::domains::clutter {
namespace {

namespace tg = tamp::geometry;

tg::Body tallCylinder(const std::string& name, double x, double y, double r, double h = 0.22) {
  tg::Body b;
  b.name = name;
  b.kind = "cylinder";
  b.shape = tg::Shape::cylinder(r, h);
  b.pose.translation() = Eigen::Vector3d(x, y, 0.5 * h);  // the table top is at z = 0
  return b;
}

// The generated world's table, robot and regions with `objects` instead of the generated ones.
std::shared_ptr<GeometricClutterScene> handBuilt(std::vector<tg::Body> objects,
                                                 const std::string& target) {
  GeometricClutterOptions o;
  o.objects = 4;
  o.seed = 1;
  auto g = std::make_shared<GeometricClutterScene>(generateGeometricClutterScene(o));
  g->scene.movable = std::move(objects);
  for (tg::Body& b : g->scene.movable) b.target = b.name == target;
  g->instance = clutterInstanceFromScene(startContext(*g), target, g->grasp, 1);
  return g;
}

ObjectId idOf(const ClutterInstance& inst, const std::string& name) {
  for (ObjectId o = 0; o < inst.objects.size(); ++o)
    if (inst.objects[o].name == name) return o;
  ADD_FAILURE() << name;
  return 0;
}

// Every object on the table (storage included), pushed aside on the table, or in a gripper;
// none fallen or tipped; the simulator agrees with the clutter state.
void expectAccountedFor(const GeometricClutterWorld& world) {
  const ClutterInstance& inst = world.scene().instance;
  EXPECT_TRUE(world.fallen().empty());
  const auto states = world.simulator().objectStates();
  ASSERT_EQ(states.size(), inst.objects.size());
  for (ObjectId o = 0; o < inst.objects.size(); ++o) {
    SCOPED_TRACE(inst.objects[o].name);
    const tg::ObjectState& s = states[o];
    switch (world.state().location(o)) {
      case Location::kTable:
      case Location::kStorage:
      case Location::kPushedAside:
        EXPECT_EQ(s.location, tg::ObjectLocation::OnFixedBody);
        EXPECT_EQ(s.support, "table");
        EXPECT_GT((s.pose.linear() * Eigen::Vector3d::UnitZ()).z(), 0.95) << "upright";
        break;
      case Location::kLeftHand:
        EXPECT_EQ(s.support, "left_arm");
        break;
      case Location::kRightHand:
        EXPECT_EQ(s.support, "right_arm");
        break;
    }
  }
}

// The target behind a large object in front of the right arm; a bystander on the left.
std::shared_ptr<GeometricClutterScene> behindALargeObject() {
  return handBuilt(
      {tallCylinder("target", 0.95, -0.30, 0.015), tallCylinder("big", 0.80, -0.29, 0.021),
       tallCylinder("bystander", 0.85, 0.25, 0.015)},
      "target");
}

TEST(GeometricPush, TheLargeBlockerIsPushedOutOfTheWay) {
  const auto g = behindALargeObject();
  const ClutterInstance& inst = g->instance;
  const ObjectId t = idOf(inst, "target"), big = idOf(inst, "big");
  ASSERT_TRUE(inst.objects[big].large);
  ASSERT_EQ(inst.blockers[t], std::vector<ObjectId>{big});
  GeometricMotionStats stats;
  GeometricClutterWorld world(*g, FailureModel::none(), 1, stats);
  GeometricClutterMotionPlanner planner(world, stats, 2);
  const Arm arm = inst.objects[big].closest_arm;
  EXPECT_EQ(planner.simulate({{PrimitiveKind::kGrasp, t, arm}}, world.state()), 0);
  const std::size_t before = stats.attempts;
  EXPECT_GT(planner.simulate({{PrimitiveKind::kPush, big, arm}}, world.state()), 0);
  EXPECT_GT(stats.attempts, before);
  EXPECT_TRUE(world.stillBlocks(big, world.simulator().scene()));
  const Eigen::Vector3d from = world.simulator().objectStates()[big].pose.translation();
  ASSERT_TRUE(world.execute({PrimitiveKind::kPush, big, arm}));
  EXPECT_EQ(world.state().location(big), Location::kPushedAside);
  const tg::ObjectState pushed = world.simulator().objectStates()[big];
  EXPECT_GT((pushed.pose.translation() - from).head<2>().norm(), 0.05);
  EXPECT_FALSE(world.stillBlocks(big, world.simulator().scene())) << "out of the corridor";
  expectAccountedFor(world);
  ASSERT_TRUE(world.execute({PrimitiveKind::kGrasp, t, inst.objects[t].closest_arm}));
  expectAccountedFor(world);
}

Primitive pushOf(const ClutterInstance& inst, ObjectId o) {
  return {PrimitiveKind::kPush, o, inst.objects[o].closest_arm};
}

TEST(GeometricPush, FbtExecutesTheCheapestSimulatedPushThenTheNextAfterASlip) {
  // Workflow 1: the push's free motion is planned once, in the simulation, and what executes is
  // the cheapest of those plans; when the fingertips slip past the object (nothing moved), the
  // next execution takes the next plan.
  const auto g = behindALargeObject();
  const ObjectId big = idOf(g->instance, "big");
  const Primitive push = pushOf(g->instance, big);
  FailureModel slips;
  slips.push = 1.0;
  GeometricMotionStats stats;
  GeometricClutterWorld world(*g, slips, 1, stats);
  GeometricClutterMotionPlanner planner(world, stats, 3);
  const int candidates = planner.simulate({push}, world.state());
  ASSERT_GE(candidates, 2);
  const std::vector<tg::PlannedPush> offered = world.offeredPushes();
  ASSERT_EQ(offered.size(), static_cast<std::size_t>(candidates));
  for (std::size_t i = 1; i < offered.size(); ++i) EXPECT_LE(offered[i - 1].cost, offered[i].cost);
  const Eigen::Vector3d from = world.simulator().objectStates()[big].pose.translation();
  EXPECT_FALSE(world.execute(push));
  EXPECT_FALSE(world.execute(push));
  ASSERT_EQ(world.executedPushes().size(), 2u);
  EXPECT_TRUE(samePath(world.executedPushes()[0].path, offered[0].path));
  EXPECT_TRUE(samePath(world.executedPushes()[1].path, offered[1].path));
  EXPECT_LT((world.simulator().objectStates()[big].pose.translation() - from).norm(), 0.005);
  EXPECT_EQ(world.state().location(big), Location::kTable);
  expectAccountedFor(world);
}

TEST(GeometricPush, ASimulatedPushThatExecutesLeavesNoPlanBehind) {
  const auto g = behindALargeObject();
  const ObjectId big = idOf(g->instance, "big");
  const Primitive push = pushOf(g->instance, big);
  GeometricMotionStats stats;
  GeometricClutterWorld world(*g, FailureModel::none(), 1, stats);
  GeometricClutterMotionPlanner planner(world, stats, 2);
  ASSERT_GT(planner.simulate({push}, world.state()), 0);
  const std::vector<tg::PlannedPush> offered = world.offeredPushes();
  ASSERT_TRUE(world.execute(push));
  ASSERT_EQ(world.executedPushes().size(), 1u);
  EXPECT_TRUE(samePath(world.executedPushes()[0].path, offered.front().path));
  EXPECT_EQ(world.state().location(big), Location::kPushedAside);
  EXPECT_TRUE(world.offeredPushes().empty());  // the configuration changed
}

TEST(GeometricPush, AnObjectLostBeforeThePushDoesNotMakeItFail) {
  // An object on the floor before the push (e.g. knocked off the storage area by an earlier
  // place) is not the push's doing: the push is judged by what fell or tipped in it.
  std::vector<tg::Body> objects = behindALargeObject()->scene.movable;
  objects.push_back(tallCylinder("lost", 1.6, 0.0, 0.015));
  objects.back().pose.translation().z() -= 0.5;  // standing on the floor, beyond the table
  const auto g = handBuilt(std::move(objects), "target");
  const ClutterInstance& inst = g->instance;
  const ObjectId big = idOf(inst, "big"), lost = idOf(inst, "lost");
  GeometricMotionStats stats;
  GeometricClutterWorld world(*g, FailureModel::none(), 1, stats);
  ASSERT_EQ(world.fallen(), std::vector<std::string>{"lost"});
  const Eigen::Vector3d lost_at = world.simulator().objectStates()[lost].pose.translation();
  ASSERT_TRUE(world.execute({PrimitiveKind::kPush, big, inst.objects[big].closest_arm}));
  EXPECT_EQ(world.state().location(big), Location::kPushedAside);
  EXPECT_LT((world.simulator().objectStates()[lost].pose.translation() - lost_at).norm(), 0.01);
}

TEST(GeometricMotionFailures, APushWithNoRoomCountsAsPushRejected) {
  // The large blocker hemmed in beside and behind (farther from the arm, so not its blockers):
  // every push path meets another object, the push query dies in the push checks, and the
  // record says so.
  const auto g = handBuilt(
      {tallCylinder("target", 0.95, -0.30, 0.015), tallCylinder("big", 0.80, -0.29, 0.021),
       tallCylinder("side_l", 0.83, -0.22, 0.015), tallCylinder("side_r", 0.83, -0.36, 0.015),
       tallCylinder("bystander", 0.85, 0.25, 0.015)},
      "target");
  const ClutterInstance& inst = g->instance;
  const ObjectId big = idOf(inst, "big");
  ASSERT_TRUE(inst.objects[big].large);
  ASSERT_TRUE(inst.blockers[big].empty());
  GeometricMotionStats stats;
  GeometricClutterWorld world(*g, FailureModel::none(), 1, stats);
  GeometricClutterMotionPlanner planner(world, stats, 2);
  EXPECT_EQ(planner.failureCounts().at("push_rejected"), 0u);
  const Arm arm = inst.objects[big].closest_arm;
  EXPECT_TRUE(world.pushes(arm, big, 0).empty());
  EXPECT_EQ(planner.simulate({{PrimitiveKind::kPush, big, arm}}, world.state()), 0);
  std::size_t total = 0;
  for (const auto& [cause, n] : planner.failureCounts()) total += n;
  EXPECT_EQ(planner.failureCounts().at("push_rejected"), 1u);
  EXPECT_EQ(total, 1u) << "one failed query, one cause";
}

TEST(GeometricPush, WhatTheHandMeetsBehindTheObjectIsInThePushsWay) {
  // The large blocker near the table's edge, a cylinder between it and the edge: no push path
  // goes there (pushes towards the edge would leave the table), but a push away from the edge
  // starts with the hand on that side, where it meets the cylinder. That cylinder is a way to
  // clear for the push.
  const auto g = handBuilt(
      {tallCylinder("target", 0.95, 0.33, 0.015), tallCylinder("big", 0.80, 0.33, 0.021),
       tallCylinder("beside", 0.79, 0.40, 0.015), tallCylinder("bystander", 0.85, -0.25, 0.015)},
      "target");
  const ClutterInstance& inst = g->instance;
  const ObjectId big = idOf(inst, "big"), beside = idOf(inst, "beside");
  ASSERT_TRUE(inst.objects[big].large);
  GeometricMotionStats stats;
  GeometricClutterWorld world(*g, FailureModel::none(), 1, stats);
  const auto ways = world.pushObstructions(inst.objects[big].closest_arm, big);
  EXPECT_NE(std::find(ways.begin(), ways.end(), std::vector<ObjectId>{beside}), ways.end());
}

TEST(GeometricPush, BothPlannersRetrieveTheTargetBehindALargeObject) {
  const auto g = behindALargeObject();
  const ClutterInstance& inst = g->instance;
  const ObjectId t = idOf(inst, "target"), big = idOf(inst, "big");
  const ClutterProblem problem(g);
  ClutterRunConfig c;
  // The push is what is tested: the relation decides that the target is blocked (asked, the
  // motion planner finds a grasp of it past the big object).
  c.target_by_motion = false;
  std::vector<Location> idan_final, pddl_final;
  const RunRecord idan = runClutterIdan(problem, c, &idan_final);
  const RunRecord pddl = runClutterPddl(problem, c, *parsePddlPlannerName("astar-ff"), &pddl_final);
  for (const auto& [r, final] : {std::pair{idan, idan_final}, std::pair{pddl, pddl_final}}) {
    SCOPED_TRACE(r.planner);
    EXPECT_EQ(r.status, RunStatus::kSolved);
    ASSERT_EQ(final.size(), inst.objects.size());
    EXPECT_TRUE(final[t] == Location::kLeftHand || final[t] == Location::kRightHand);
    EXPECT_EQ(final[big], Location::kPushedAside);
    EXPECT_EQ(final[idOf(inst, "bystander")], Location::kTable);
    EXPECT_EQ(r.objects_rearranged, 1u);
    EXPECT_GT(r.mp_attempts, 0u);
    EXPECT_GT(r.mp_time_s, 0.0);
    EXPECT_EQ(r.mp_failures.count("no_grasp_ik"), 1u) << "the geometric world counts causes";
  }
  EXPECT_EQ(idan.depth, 2u);
}

TEST(GeometricArmObstruction, ObjectsInTheArmsWayAtEveryAngleAreFound) {
  // Tall posts in an arc in front of the target, on the arm's side: every approach angle of the
  // range passes the arm or the gripper through one of them.
  std::vector<tg::Body> objects{tallCylinder("target", 0.92, -0.30, 0.015)};
  const Eigen::Vector2d t(0.92, -0.30),
      towards_arm = (Eigen::Vector2d(0.06, -0.26) - t).normalized();
  for (int k = -2; k <= 2; ++k) {
    const Eigen::Vector2d p = t + 0.085 * (Eigen::Rotation2Dd(0.4 * k) * towards_arm);
    objects.push_back(tallCylinder("post" + std::to_string(k + 2), p.x(), p.y(), 0.012, 0.26));
  }
  auto g = handBuilt(objects, "target");
  const auto& agent = g->robot->agent("right_arm");
  std::mt19937_64 rng(1);
  const tg::ArmObstruction a =
      tg::identifyArmObstruction(startContext(*g), agent, "target", rng, g->grasp);
  ASSERT_TRUE(a.feasible);
  EXPECT_FALSE(a.obstacles.empty());
  for (const std::string& o : a.obstacles) EXPECT_EQ(o.rfind("post", 0), 0u) << o;
  // The best angle's obstacles are among what the approaches sweep, and every post is: each
  // stands in some angle's way.
  for (const std::string& o : a.obstacles)
    EXPECT_NE(std::find(a.swept.begin(), a.swept.end(), o), a.swept.end()) << o;
  for (const std::string& o : a.swept) EXPECT_EQ(o.rfind("post", 0), 0u) << o;
  // Away from the approach, nothing is in the arm's way.
  g->scene.movable.resize(1);
  const tg::ArmObstruction clear =
      tg::identifyArmObstruction(startContext(*g), agent, "target", rng, g->grasp);
  ASSERT_TRUE(clear.feasible);
  EXPECT_TRUE(clear.obstacles.empty());
  EXPECT_TRUE(clear.swept.empty());
  EXPECT_THROW(tg::identifyArmObstruction(startContext(*g), agent, "nothing", rng, g->grasp),
               tg::GeometryError);
}

TEST(GeometricClutterFailures, DrawsDependOnKindObjectAndCountOnly) {
  const FailureModel half{0.5, 0.5, 0.5, 0.5};
  FailureDraws a(half, 7), b(half, 7);
  // a draws object 1's grasps after draws of other kinds and objects, b without: same outcomes.
  for (int i = 0; i < 4; ++i) {
    a.nextFails(PrimitiveKind::kPush, 2);
    a.nextFails(PrimitiveKind::kGrasp, 3);
  }
  std::vector<bool> grasps_a, grasps_b;
  for (int i = 0; i < 16; ++i) grasps_a.push_back(a.nextFails(PrimitiveKind::kGrasp, 1));
  for (int i = 0; i < 16; ++i) grasps_b.push_back(b.nextFails(PrimitiveKind::kGrasp, 1));
  EXPECT_EQ(grasps_a, grasps_b);
  EXPECT_NE(std::count(grasps_a.begin(), grasps_a.end(), true), 0);
  EXPECT_NE(std::count(grasps_a.begin(), grasps_a.end(), false), 0);
  FailureDraws none(FailureModel::none(), 7);
  EXPECT_FALSE(none.nextFails(PrimitiveKind::kGrasp, 1));
}

TEST(GeometricClutterFailures, TheGeometricWorldFailsWhenTheSymbolicOneDoes) {
  // The same instance, seed and model: the first grasp of the target fails in both or neither.
  const auto g = handBuilt(
      {tallCylinder("target", 0.92, -0.30, 0.015), tallCylinder("other", 0.95, 0.30, 0.015)},
      "target");
  const ObjectId t = idOf(g->instance, "target");
  ASSERT_TRUE(g->instance.blockers[t].empty());
  const FailureModel grasps{0.5, 0.0, 0.0, 0.0};
  std::size_t failed = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    SCOPED_TRACE(seed);
    SymbolicClutterWorld symbolic(g->instance, grasps, seed);
    const bool ok = symbolic.execute({PrimitiveKind::kGrasp, t, Arm::kRight});
    failed += !ok;
    GeometricMotionStats stats;
    GeometricClutterWorld world(*g, grasps, seed, stats);
    EXPECT_EQ(world.execute({PrimitiveKind::kGrasp, t, Arm::kRight}), ok);
    EXPECT_EQ(world.state().location(t), ok ? Location::kRightHand : Location::kTable);
  }
  EXPECT_GT(failed, 0u) << "no seed made the grasp fail: the test shows nothing";
  EXPECT_LT(failed, 3u);
}

TEST(GeometricHandOver, AnExchangeNeitherArmCompletesLeavesTheObjectOnTheTable) {
  // Through the hand-over spot. A left-arm object; grasp failures drawn so that the first grasp
  // succeeds and the four grasps of the exchange (the taker twice, the giver taking it back twice)
  // all fail.
  const auto g = handBuilt(
      {tallCylinder("target", 0.92, 0.30, 0.015), tallCylinder("other", 0.80, -0.30, 0.015)},
      "target");
  const ObjectId o = idOf(g->instance, "target");
  ASSERT_EQ(g->instance.objects[o].closest_arm, Arm::kLeft);
  const FailureModel grasps{0.6, 0.0, 0.0, 0.0};
  std::uint64_t seed = 0;
  for (std::uint64_t s = 1; s < 10000 && seed == 0; ++s) {
    FailureDraws d(grasps, s);
    bool fits = !d.nextFails(PrimitiveKind::kGrasp, o);
    for (int k = 0; k < 4; ++k) fits = fits && d.nextFails(PrimitiveKind::kGrasp, o);
    fits = fits && !d.nextFails(PrimitiveKind::kGrasp, o);  // the grasp again, afterwards
    if (fits) seed = s;
  }
  ASSERT_NE(seed, 0u);
  GeometricMotionStats stats;
  GeometricWorldOptions spot;
  spot.hand_over = "spot";
  GeometricClutterWorld world(*g, grasps, seed, stats, spot);
  ASSERT_TRUE(world.execute({PrimitiveKind::kGrasp, o, Arm::kLeft}));
  EXPECT_FALSE(world.execute({PrimitiveKind::kHandOver, o, Arm::kLeft}));  // no internal error
  EXPECT_EQ(world.state().location(o), Location::kTable);
  EXPECT_FALSE(world.state().held(Arm::kLeft).has_value());
  EXPECT_FALSE(world.state().held(Arm::kRight).has_value());
  const tg::ObjectState s = world.simulator().objectStates()[o];
  EXPECT_EQ(s.location, tg::ObjectLocation::OnFixedBody);
  EXPECT_TRUE(g->handover.contains(s.pose.translation(), 0.2)) << "on the hand-over spot";
  expectAccountedFor(world);
  // On the table and free: graspable again.
  EXPECT_TRUE(world.state().applicable({PrimitiveKind::kGrasp, o, Arm::kLeft}));
  EXPECT_TRUE(world.execute({PrimitiveKind::kGrasp, o, Arm::kLeft}));
  expectAccountedFor(world);
}

TEST(GeometricPush, APushedBoxIsLeftWhereThePushPutItWithSteadyContacts) {
  // The real-Baxter box, turned 0.9 rad by its push under steady contacts, stood beside the
  // closed fingers: a retreat that opened them (at the joint speed) struck it off the table, and
  // TMP-IDAN found no way to the target. The fingers now stay closed as the arm backs off.
  const auto g = std::make_shared<const GeometricClutterScene>(
      loadGeometricClutterScene(TAMP_DOMAINS_DIR "/clutter/scenes/real_baxter.json", 1));
  const ClutterInstance& inst = g->instance;
  const ObjectId t = idOf(inst, "target_cylinder"), box = idOf(inst, "white_box");
  const ClutterProblem problem(g);
  ClutterRunConfig c;
  c.target_by_motion = false;  // the box is in the way (the relation's verdict)
  c.steady_contacts = true;
  std::vector<Location> final;
  const RunRecord r = runClutterIdan(problem, c, &final);
  EXPECT_EQ(r.status, RunStatus::kSolved);
  EXPECT_EQ(r.planner_options.at("contacts"), "steady");
  ASSERT_EQ(final.size(), inst.objects.size());
  EXPECT_TRUE(final[t] == Location::kLeftHand || final[t] == Location::kRightHand);
  EXPECT_EQ(final[box], Location::kPushedAside);
}

TEST(GeometricPush, TheRealBaxterSceneFileIsSolvedByBothPlannersWithTheBoxPushed) {
  // domains/clutter/scenes/real_baxter.json: 7 cylinders and a white box too wide for the
  // gripper between the left arm and the target; the box must be pushed. Seed 1 is one where a
  // lift in another IK branch swept the box off the table; seed 2 is one TMP-IDAN solved before.
  for (std::uint64_t seed : {1u, 2u}) {
    SCOPED_TRACE(seed);
    const auto g = std::make_shared<const GeometricClutterScene>(
        loadGeometricClutterScene(TAMP_DOMAINS_DIR "/clutter/scenes/real_baxter.json", seed));
    const ClutterInstance& inst = g->instance;
    ASSERT_EQ(inst.objects.size(), 8u);
    const ObjectId t = idOf(inst, "target_cylinder"), box = idOf(inst, "white_box");
    EXPECT_EQ(inst.target, t);
    EXPECT_TRUE(inst.objects[box].large);
    EXPECT_EQ(std::count_if(inst.objects.begin(), inst.objects.end(),
                            [](const ClutterObject& o) { return o.large; }),
              1);
    const auto& blockers = inst.blockers[t];
    EXPECT_NE(std::find(blockers.begin(), blockers.end(), box), blockers.end());
    const ClutterProblem problem(g);
    ClutterRunConfig c;
    // The relation decides, so that the box is in the way (docs/results/geometric-target-grasp.md:
    // asked, the motion planner grasps the target with the box in place).
    c.target_by_motion = false;
    std::vector<Location> idan_final, pddl_final;
    const RunRecord idan = runClutterIdan(problem, c, &idan_final);
    const RunRecord pddl =
        runClutterPddl(problem, c, *parsePddlPlannerName("gbfs-ff"), &pddl_final);
    for (const auto& [r, final] : {std::pair{idan, idan_final}, std::pair{pddl, pddl_final}}) {
      SCOPED_TRACE(r.planner);
      EXPECT_EQ(r.status, RunStatus::kSolved);
      ASSERT_EQ(final.size(), inst.objects.size());
      EXPECT_TRUE(final[t] == Location::kLeftHand || final[t] == Location::kRightHand);
      EXPECT_EQ(final[box], Location::kPushedAside);
    }
  }
}

}  // namespace
}  // namespace tamp::domains::clutter
