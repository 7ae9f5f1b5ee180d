// The geometric clutter world: the instance derived from geometry (closest arm, 5.2.1 blockers
// kept acyclic) on hand-built Baxter scenes with known answers, the world's primitives in Bullet,
// and both planners end to end through OMPL and the simulator.
#include <gtest/gtest.h>

#include <algorithm>
#include <map>
#include <optional>
#include <vector>

#include "tamp/domains/clutter/clutter_backend.h"
#include "tamp/domains/clutter/clutter_knowledge_base.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/clutter/geometric_clutter_instance.h"
#include "tamp/domains/clutter/geometric_clutter_motion_planner.h"
#include "tamp/domains/clutter/geometric_clutter_world.h"
#include "tamp/geometry/planning/obstacle_identification.h"
#include "tamp/geometry/robot/robot_library.h"
#include "tamp/geometry/scene/table_scene_generator.h"

namespace tamp::domains::clutter {
namespace {

namespace tg = tamp::geometry;

constexpr double kTop = 0.0;  // the geometric world's table top in Baxter's base frame

tg::Body cylinder(const std::string& name, double x, double y, double r = 0.02) {
  tg::Body b;
  b.name = name;
  b.kind = "cylinder";
  b.shape = tg::Shape::cylinder(r, 0.12);
  b.pose.translation() = Eigen::Vector3d(x, y, kTop + 0.06);
  return b;
}

struct HandBuilt {
  std::shared_ptr<const tg::RobotModel> robot = tg::loadRobot("baxter", defaultRobotsDir());
  tg::Scene scene;
  tg::GraspOptions grasp;
  HandBuilt() {
    grasp.min_angle = -M_PI / 4;
    grasp.max_angle = M_PI / 4;
    grasp.angle_count = 5;
    tg::Body table;
    table.name = "table";
    table.shape = tg::Shape::box(0.45, 0.9, 0.04);
    table.pose.translation() = Eigen::Vector3d(0.8, 0.0, kTop - 0.02);
    scene.fixed.push_back(table);
  }
  ClutterInstance instance(const std::string& target) const {
    return clutterInstanceFromScene(
        tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), scene, robot->defaultState()),
        target, grasp, 1);
  }
  ObjectId id(const ClutterInstance& inst, const std::string& name) const {
    for (ObjectId o = 0; o < inst.objects.size(); ++o)
      if (inst.objects[o].name == name) return o;
    ADD_FAILURE() << name;
    return 0;
  }
};

TEST(GeometricClutterInstance, BlockerInFrontClosestArmAndLargeObjects) {
  HandBuilt h;
  // In front of the right arm: the target, one object between it and the arm, one behind it;
  // one on the left side; one too wide for Baxter's 5.8 cm gripper.
  h.scene.movable = {cylinder("target", 0.85, -0.3), cylinder("front", 0.68, -0.29),
                     cylinder("behind", 0.98, -0.3), cylinder("left", 0.8, 0.3),
                     cylinder("wide", 0.8, 0.05, 0.03)};
  const ClutterInstance inst = h.instance("target");
  const ObjectId t = h.id(inst, "target"), front = h.id(inst, "front");
  EXPECT_EQ(inst.target, t);
  EXPECT_EQ(inst.objects[t].closest_arm, Arm::kRight);
  EXPECT_EQ(inst.objects[h.id(inst, "left")].closest_arm, Arm::kLeft);
  EXPECT_FALSE(inst.objects[t].large);
  EXPECT_TRUE(inst.objects[h.id(inst, "wide")].large);
  EXPECT_EQ(inst.blockers[t], std::vector<ObjectId>{front});
  EXPECT_TRUE(inst.blockers[front].empty());
  EXPECT_EQ(blockingSet(inst, t), std::vector<ObjectId>{front});
  // Table frame of the instance: x to the robot's right, y away from it.
  EXPECT_NEAR(inst.objects[t].x, 0.3, 1e-12);
  EXPECT_NEAR(inst.objects[t].y, 0.85, 1e-12);
  EXPECT_THROW(h.instance("nothing"), std::invalid_argument);
}

TEST(GeometricClutterInstance, CyclesOfTheRawRelationAreBrokenTowardsTheArm) {
  HandBuilt h;
  // Two objects side by side: each lies inside the other's enlarged triangle (5.2.1 grows it by
  // the gripper's ~0.1 m radius), a cycle; only the one nearer the right arm is kept as blocker.
  h.scene.movable = {cylinder("a", 0.8, -0.33), cylinder("b", 0.83, -0.25)};
  const auto& agent = h.robot->agent("right_arm");
  std::mt19937_64 rng(1);
  const auto context = tg::PlanningContext::of(h.robot, Eigen::Isometry3d::Identity(), h.scene,
                                               h.robot->defaultState());
  const auto raw_a = tg::identifyObstacles(context, agent, "a", rng, h.grasp);
  const auto raw_b = tg::identifyObstacles(context, agent, "b", rng, h.grasp);
  ASSERT_EQ(raw_a.obstacles, std::vector<std::string>{"b"});
  ASSERT_EQ(raw_b.obstacles, std::vector<std::string>{"a"});
  const ClutterInstance inst = h.instance("a");
  const ObjectId a = h.id(inst, "a"), b = h.id(inst, "b");
  ASSERT_EQ(inst.objects[a].closest_arm, Arm::kRight);
  ASSERT_EQ(inst.objects[b].closest_arm, Arm::kRight);
  const bool a_nearer = inst.objects[a].distance_to_arm < inst.objects[b].distance_to_arm;
  EXPECT_EQ(inst.blockers[a].empty(), a_nearer);
  EXPECT_EQ(inst.blockers[b].empty(), !a_nearer);
}

TEST(GeometricClutterInstance, SeededScenesAreAcyclicAndRepeat) {
  std::size_t nontrivial = 0;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) {
    GeometricClutterOptions o;
    o.objects = 8;
    o.seed = seed;
    const GeometricClutterScene g = generateGeometricClutterScene(o);
    const ClutterInstance& inst = g.instance;
    ASSERT_EQ(inst.objects.size(), 8u);
    ASSERT_EQ(g.scene.movable.size(), 8u);
    EXPECT_FALSE(inst.objects[inst.target].large);
    EXPECT_TRUE(g.scene.movable[inst.target].target);
    for (ObjectId o2 = 0; o2 < inst.objects.size(); ++o2) {
      EXPECT_EQ(inst.objects[o2].name, g.scene.movable[o2].name);
      for (ObjectId b : inst.blockers[o2]) {
        EXPECT_NE(b, o2);
        // Acyclic by construction: a blocker is nearer the blocked object's arm.
        const auto& arm =
            g.robot->agent(inst.objects[o2].closest_arm == Arm::kLeft ? "left_arm" : "right_arm");
        const Eigen::Vector2d base =
            g.robot->linkPose(g.robot_state, arm.base_link).translation().head<2>();
        EXPECT_LT((g.scene.movable[b].pose.translation().head<2>() - base).norm(),
                  inst.objects[o2].distance_to_arm);
      }
    }
    nontrivial += !blockingSet(inst, inst.target).empty();
    const GeometricClutterScene again = generateGeometricClutterScene(o);
    EXPECT_EQ(again.instance.blockers, inst.blockers);
    EXPECT_EQ(again.instance.target, inst.target);
  }
  EXPECT_GT(nontrivial, 0u) << "some target must be blocked";
}

// Every object on the table or the storage stand, or in a gripper; none
// fallen; and the simulator agrees with the clutter state about hands and storage.
void expectAccountedFor(const GeometricClutterWorld& world) {
  const ClutterInstance& inst = world.scene().instance;
  EXPECT_TRUE(world.fallen().empty());
  EXPECT_TRUE(world.misplaced().empty());
  const auto states = world.simulator().objectStates();
  ASSERT_EQ(states.size(), inst.objects.size());
  for (ObjectId o = 0; o < inst.objects.size(); ++o) {
    SCOPED_TRACE(inst.objects[o].name);
    const Location l = world.state().location(o);
    const tg::ObjectState& s = states[o];
    EXPECT_EQ(s.name, inst.objects[o].name);
    switch (l) {
      case Location::kTable:
        EXPECT_EQ(s.location, tg::ObjectLocation::OnFixedBody);
        EXPECT_EQ(s.support, "table");
        break;
      case Location::kStorage:
        EXPECT_EQ(s.location, tg::ObjectLocation::OnFixedBody);
        EXPECT_EQ(s.support, "storage_stand");
        EXPECT_TRUE(world.scene().storage.contains(s.pose.translation(), 0.2));
        break;
      case Location::kLeftHand:
      case Location::kRightHand:
        EXPECT_EQ(s.location, tg::ObjectLocation::InGripper);
        EXPECT_EQ(s.support, l == Location::kLeftHand ? "left_arm" : "right_arm");
        break;
      case Location::kPushedAside:  // still on the table, elsewhere
        EXPECT_EQ(s.location, tg::ObjectLocation::OnFixedBody);
        EXPECT_EQ(s.support, "table");
        break;
    }
  }
}

// A free, graspable object (no blocker) whose closest arm is `arm`, in the first seed that has one.
// The objects are spread over the whole far table (area_per_object 0): these tests are about one
// primitive with room around it, not about clutter.
std::optional<std::pair<GeometricClutterScene, ObjectId>> freeObject(Arm arm) {
  for (std::uint64_t seed = 1; seed <= 10; ++seed) {
    GeometricClutterOptions o;
    o.objects = 4;
    o.seed = seed;
    o.area_per_object = 0;
    GeometricClutterScene g = generateGeometricClutterScene(o);
    for (ObjectId i = 0; i < g.instance.objects.size(); ++i)
      if (g.instance.objects[i].closest_arm == arm && !g.instance.objects[i].large &&
          g.instance.blockers[i].empty())
        return std::make_pair(std::move(g), i);
  }
  return std::nullopt;
}

TEST(GeometricClutterWorld, RightArmGraspsAndStores) {
  auto found = freeObject(Arm::kRight);
  ASSERT_TRUE(found);
  const auto& [g, o] = *found;
  GeometricMotionStats stats;
  GeometricClutterWorld world(g, FailureModel::none(), 1, stats);
  GeometricClutterMotionPlanner planner(world, stats, 2);
  const std::vector<Primitive> plan{{PrimitiveKind::kGrasp, o, Arm::kRight},
                                    {PrimitiveKind::kPlaceInStorage, o, Arm::kRight}};
  EXPECT_GT(planner.simulate(plan, world.state()), 0);
  EXPECT_GE(stats.attempts, 1u);
  EXPECT_GT(stats.collision_checks, 0u);
  ASSERT_TRUE(world.execute(plan[0]));
  EXPECT_EQ(world.state().location(o), Location::kRightHand);
  expectAccountedFor(world);
  ASSERT_TRUE(world.execute(plan[1]));
  EXPECT_EQ(world.state().location(o), Location::kStorage);
  expectAccountedFor(world);
  EXPECT_EQ(world.failures(), 0u);
}

TEST(GeometricClutterWorld, StoresFillTheStorageSlotsAndEachStoredObjectStandsInOne) {
  // Every free object, grasped by its closest arm (handed over from the left) and stored one
  // after the other: each
  // stands upright on the storage stand, on a slot of its own (the first stores take the outer
  // arc, so the later ones' ways in are clear), nothing on the table or in storage disturbed.
  GeometricClutterOptions o;
  o.objects = 16;
  o.seed = 1;
  o.area_per_object = 0;
  const GeometricClutterScene g = generateGeometricClutterScene(o);
  ASSERT_GE(g.storage_slots.size(), o.objects);
  std::vector<ObjectId> stored;
  GeometricMotionStats stats;
  GeometricClutterWorld world(g, FailureModel::none(), 1, stats);
  // Nearest the arms first: what stood in front of an object may be gone by its turn.
  std::vector<ObjectId> order;
  for (ObjectId i = 0; i < g.instance.objects.size(); ++i)
    if (i != g.instance.target && !g.instance.objects[i].large) order.push_back(i);
  std::sort(order.begin(), order.end(), [&](ObjectId a, ObjectId b) {
    return g.instance.objects[a].distance_to_arm < g.instance.objects[b].distance_to_arm;
  });
  for (ObjectId i : order) {
    const ClutterObject& obj = g.instance.objects[i];
    if (!world.execute({PrimitiveKind::kGrasp, i, obj.closest_arm})) continue;
    if (obj.closest_arm == Arm::kLeft) {
      ASSERT_TRUE(world.execute({PrimitiveKind::kHandOver, i, Arm::kLeft})) << obj.name;
    }
    ASSERT_TRUE(world.execute({PrimitiveKind::kPlaceInStorage, i, Arm::kRight})) << obj.name;
    stored.push_back(i);
    expectAccountedFor(world);
  }
  ASSERT_GE(stored.size(), 5u);
  const auto states = world.simulator().objectStates();
  std::vector<std::size_t> slot_of;
  for (ObjectId i : stored) {
    const Eigen::Vector2d at = states[i].pose.translation().head<2>();
    std::size_t nearest = 0;
    for (std::size_t k = 1; k < g.storage_slots.size(); ++k)
      if ((g.storage_slots[k] - at).norm() < (g.storage_slots[nearest] - at).norm()) nearest = k;
    // Within half the slots' 10 cm pitch: a released object settles a few cm from its slot.
    EXPECT_LT((g.storage_slots[nearest] - at).norm(), 0.04) << g.instance.objects[i].name;
    EXPECT_GT((states[i].pose.linear() * Eigen::Vector3d::UnitZ()).z(), 0.95);
    EXPECT_EQ(std::count(slot_of.begin(), slot_of.end(), nearest), 0);
    slot_of.push_back(nearest);
  }
}

GeometricWorldOptions handOverWay(const std::string& way) {
  GeometricWorldOptions options;
  options.hand_over = way;
  return options;
}

TEST(GeometricClutterWorld, LeftArmHandsOverInTheAirOrThroughTheSpot) {
  auto found = freeObject(Arm::kLeft);
  ASSERT_TRUE(found);
  const auto& [g, o] = *found;
  for (const char* way : {"in_air", "spot"}) {
    SCOPED_TRACE(way);
    GeometricMotionStats stats;
    GeometricClutterWorld world(g, FailureModel::none(), 1, stats, handOverWay(way));
    ASSERT_TRUE(world.execute({PrimitiveKind::kGrasp, o, Arm::kLeft}));
    ASSERT_TRUE(world.execute({PrimitiveKind::kHandOver, o, Arm::kLeft}));
    EXPECT_EQ(world.state().location(o), Location::kRightHand);
    EXPECT_EQ(world.simulator().held("right_arm"), g.instance.objects[o].name);
    expectAccountedFor(world);
    ASSERT_TRUE(world.execute({PrimitiveKind::kPlaceInStorage, o, Arm::kRight}));
    EXPECT_EQ(world.state().location(o), Location::kStorage);
    expectAccountedFor(world);
  }
}

TEST(GeometricClutterWorld, AFailedExchangeInTheAirLeavesTheObjectWithTheGiver) {
  auto found = freeObject(Arm::kLeft);
  ASSERT_TRUE(found);
  const auto& [g, o] = *found;
  FailureModel exchanges;
  exchanges.handover = 1.0;
  GeometricMotionStats stats;
  GeometricClutterWorld world(g, exchanges, 1, stats, handOverWay("in_air"));
  ASSERT_TRUE(world.execute({PrimitiveKind::kGrasp, o, Arm::kLeft}));
  EXPECT_FALSE(world.execute({PrimitiveKind::kHandOver, o, Arm::kLeft}));
  EXPECT_EQ(world.state().location(o), Location::kLeftHand);
  EXPECT_EQ(world.simulator().held("left_arm"), g.instance.objects[o].name);
  EXPECT_FALSE(world.simulator().held("right_arm").has_value());
  expectAccountedFor(world);
}

TEST(GeometricClutterWorld, AnExchangeInTheAirWithNoMotionGoesThroughTheSpot) {
  // A fixed ball where the object's top would be held above the spot: the giver has no motion
  // to the exchange, and the object is handed over on the spot instead (5 cm below the ball when
  // it stands there). Without that way the hand-over fails and the object stays in hand.
  auto found = freeObject(Arm::kLeft);
  ASSERT_TRUE(found);
  auto [g, o] = *found;
  const double height = 2.0 * g.scene.movable[o].shape.halfHeight();
  tg::Body ball;
  ball.name = "ball";
  ball.shape = tg::Shape::sphere(0.03);
  ball.pose.translation() =
      g.handover.pose.translation() + Eigen::Vector3d(0.0, 0.0, height + 0.08);
  g.scene.fixed.push_back(ball);
  GeometricMotionStats stats;
  GeometricClutterWorld world(g, FailureModel::none(), 1, stats, handOverWay("in_air"));
  ASSERT_TRUE(world.execute({PrimitiveKind::kGrasp, o, Arm::kLeft}));
  ASSERT_TRUE(world.execute({PrimitiveKind::kHandOver, o, Arm::kLeft}));
  EXPECT_EQ(world.state().location(o), Location::kRightHand);
  EXPECT_EQ(world.simulator().held("right_arm"), g.instance.objects[o].name);
  expectAccountedFor(world);
}

TEST(GeometricClutterWorld, ABoxWithNoWayInForTheTakerAtTheTurnAskedIsTurnedFurther) {
  // 16 objects, seed 1: box_14, 3.3 cm wide, is graspable square to a face only. As the left arm
  // holds it after its pick, at the turn asked the taker has side grasps of it but none with a
  // straight pre-grasp; the giver turns it further and the taker takes it in the air. It never
  // stands on the hand-over spot.
  GeometricClutterOptions o;
  o.objects = 16;
  o.seed = 1;
  const GeometricClutterScene g = generateGeometricClutterScene(o);
  const auto& objects = g.instance.objects;
  const auto it = std::find_if(objects.begin(), objects.end(),
                               [](const ClutterObject& c) { return c.name == "box_14"; });
  ASSERT_NE(it, objects.end());
  const ObjectId box = static_cast<ObjectId>(it - objects.begin());
  ASSERT_EQ(g.scene.movable[box].shape.type, tg::ShapeType::Box);
  GeometricMotionStats stats;
  GeometricClutterWorld world(g, FailureModel::none(), 1, stats, handOverWay("in_air"));
  ASSERT_TRUE(world.execute({PrimitiveKind::kGrasp, box, Arm::kLeft}));
  bool put_down = false;
  world.simulator().observeWaypoints([&](const tg::Simulator& sim) {
    for (const tg::ObjectState& s : sim.objectStates())
      if (s.name == "box_14" && s.location != tg::ObjectLocation::InGripper) put_down = true;
  });
  ASSERT_TRUE(world.execute({PrimitiveKind::kHandOver, box, Arm::kLeft}));
  EXPECT_EQ(world.state().location(box), Location::kRightHand);
  EXPECT_FALSE(put_down) << "taken in the air, not through the spot";
  expectAccountedFor(world);
}

TEST(GeometricClutterWorld, AHandOverBesideAnObjectLeftOnTheSpotLeavesTheTakerRoom) {
  // What a failed exchange leaves: an object standing on the hand-over spot. The next object
  // handed over is put down with room for the taker's hand (kHandOverRoom), taken without
  // touching the first, and stored from there; before, it was put 1 cm beside it, taken with it
  // pressed against it, and no place could start.
  auto found = freeObject(Arm::kLeft);
  ASSERT_TRUE(found);
  auto [g, o] = *found;
  const ClutterInstance& inst = g.instance;
  std::optional<ObjectId> left;
  for (ObjectId k = 0; k < inst.objects.size() && !left; ++k)
    if (k != o && !inst.objects[k].large) left = k;
  ASSERT_TRUE(left);
  tg::Body& on_spot = g.scene.movable[*left];
  const double half_width = 0.5 * g.handover.size.y();
  on_spot.pose.translation().head<2>() =
      g.handover.pose.translation().head<2>() +
      Eigen::Vector2d(0.0, half_width - tg::footprintRadius(on_spot) - 0.005);
  const Eigen::Vector3d spot = on_spot.pose.translation();
  GeometricMotionStats stats;
  GeometricClutterWorld world(g, FailureModel::none(), 1, stats, handOverWay("spot"));
  ASSERT_TRUE(world.execute({PrimitiveKind::kGrasp, o, Arm::kLeft}));
  ASSERT_TRUE(world.execute({PrimitiveKind::kHandOver, o, Arm::kLeft}));
  EXPECT_EQ(world.state().location(o), Location::kRightHand);
  const auto states = world.simulator().objectStates();
  const tg::ObjectState& still = states[*left];
  EXPECT_LT((still.pose.translation() - spot).norm(), 0.005) << "the object on the spot moved";
  // Taken where it was put down (the lift is straight up, within 2 cm of the vertical).
  const double gap = (states[o].pose.translation() - spot).head<2>().norm() -
                     tg::footprintRadius(on_spot) -
                     tg::footprintRadius(*g.scene.findBody(inst.objects[o].name));
  EXPECT_GT(gap, GeometricClutterWorld::kHandOverRoom - 0.02);
  ASSERT_TRUE(world.execute({PrimitiveKind::kPlaceInStorage, o, Arm::kRight}));
  EXPECT_EQ(world.state().location(o), Location::kStorage);
  expectAccountedFor(world);
}

bool inHand(Location l) {
  return l == Location::kLeftHand || l == Location::kRightHand;
}

TEST(GeometricClutterWorld, TheGeometryDecidesWhetherABlockedTargetHasAMotion) {
  // The blocking relation is the knowledge base's heuristic (5.2.1's triangle enlarged by the
  // gripper is cautious); asked, the motion planner plans the grasp of a target the relation calls
  // blocked. No motion comes with what was in the way; a motion is one the world executes.
  std::size_t blocked = 0;
  for (std::uint64_t seed = 1; seed <= 10 && blocked < 2; ++seed) {
    GeometricClutterOptions opt;
    opt.objects = 8;
    opt.seed = seed;
    const GeometricClutterScene g = generateGeometricClutterScene(opt);
    const ObjectId t = g.instance.target;
    if (g.instance.blockers[t].empty()) continue;
    SCOPED_TRACE("seed " + std::to_string(seed));
    ++blocked;
    GeometricMotionStats stats;
    GeometricClutterWorld world(g, FailureModel::none(), 1, stats);
    GeometricClutterMotionPlanner planner(world, stats, 2);
    const Primitive grasp{PrimitiveKind::kGrasp, t, g.instance.objects[t].closest_arm};
    // The relation alone says no motion; over a relation without the target's blockers the
    // geometry decides.
    EXPECT_EQ(planner.simulate({grasp}, world.state()), 0);
    ClutterInstance unblocked = g.instance;
    unblocked.blockers[t].clear();
    const int candidates = planner.simulate({grasp}, world.state().over(unblocked));
    if (candidates == 0) {
      ASSERT_TRUE(planner.lastObstruction());
      EXPECT_EQ(planner.lastObstruction()->primitive.object, t);
      EXPECT_TRUE(world.offeredPicks().empty());
      continue;
    }
    EXPECT_EQ(world.offeredPicks().size(), static_cast<std::size_t>(candidates));
    // Asked again before anything executed: answered from the plans the world holds.
    const std::size_t attempts = stats.attempts;
    EXPECT_EQ(planner.simulate({grasp}, world.state().over(unblocked)), candidates);
    EXPECT_EQ(stats.attempts, attempts);
    EXPECT_TRUE(world.execute(grasp));
    EXPECT_TRUE(inHand(world.state().location(t)));
    expectAccountedFor(world);  // nothing knocked over on the way
  }
  EXPECT_EQ(blocked, 2u);
}

ClutterRunConfig geometricConfig(std::size_t objects, std::uint64_t seed) {
  ClutterRunConfig c;
  c.instance.objects = objects;
  c.instance.seed = seed;
  c.failures = false;
  return c;
}

// Runs both planners on the first `want` seeds (up to max_seed) (with blocked_only, whose target
// is blocked). The blocking relation is a heuristic: a target it calls free can still have no
// collision-free grasp (objects stored under the forearm, the model's self contacts), and a push
// can fail its check; such runs must end with the clear status no_feasible_transition, and are
// counted but not retried. Returns the runs solved. The relation decides whether the target
// has a grasp (target_by_motion off), so that what leaves the table is its blocking set.
std::size_t expectBothPlannersRetrieve(std::size_t objects, std::uint64_t max_seed,
                                       std::size_t want, bool blocked_only) {
  std::size_t rearranged_total = 0, runs = 0, solved = 0;
  for (std::uint64_t seed = 1; seed <= max_seed && solved < want; ++seed) {
    ClutterRunConfig c = geometricConfig(objects, seed);
    c.target_by_motion = false;
    const ClutterProblem problem = makeClutterProblem(WorldKind::kGeometric, c.instance);
    const ClutterInstance& inst = problem.instance;
    if (blocked_only && blockingSet(inst, inst.target).empty()) continue;
    ++runs;
    SCOPED_TRACE("seed " + std::to_string(seed));
    std::vector<Location> final_idan, final_pddl;
    const RunRecord idan = runClutterIdan(problem, c, &final_idan);
    EXPECT_EQ(idan.world, WorldKind::kGeometric);
    EXPECT_GT(idan.mp_attempts, 0u);
    EXPECT_EQ(final_idan.size(), objects);
    EXPECT_EQ(idan.blocking_set_size, blockingSet(inst, inst.target).size());
    if (idan.status != RunStatus::kSolved) {
      EXPECT_EQ(idan.status, RunStatus::kNoFeasibleTransition);
      continue;
    }
    ++solved;
    EXPECT_GT(idan.mp_time_s, 0.0);
    EXPECT_TRUE(inHand(final_idan[inst.target]));
    // Failures off: what leaves the table is exactly the blocking set the knowledge base
    // identified (at the start, grown by what the motion level found in the way), and every
    // graph but the last either re-arranged one object or was a retry, after such a finding or
    // an execution the simulator did not complete.
    EXPECT_GE(idan.blocking_set_known, idan.blocking_set_size);
    EXPECT_EQ(idan.objects_rearranged, idan.blocking_set_known);
    EXPECT_EQ(idan.depth, idan.objects_rearranged + 1 + idan.retry_graphs);
    EXPECT_LE(idan.retry_graphs,
              idan.learned_blockers + idan.no_motion_noted + idan.execution_failures);
    rearranged_total += idan.objects_rearranged;

    const RunRecord pddl =
        runClutterPddl(problem, c, *parsePddlPlannerName("astar-ff"), &final_pddl);
    EXPECT_EQ(pddl.status, RunStatus::kSolved);
    EXPECT_TRUE(inHand(final_pddl[inst.target]));
    EXPECT_EQ(final_pddl.size(), objects);
    EXPECT_EQ(pddl.objects_rearranged, pddl.blocking_set_known);
    EXPECT_EQ(pddl.blocking_set_size, idan.blocking_set_size);
    EXPECT_GT(pddl.mp_attempts, 0u);
    EXPECT_GT(pddl.mp_time_s, 0.0);
  }
  EXPECT_EQ(solved, want) << runs << " runs";
  if (blocked_only) {
    EXPECT_GT(rearranged_total, 0u);
  }
  return solved;
}

TEST(GeometricClutterRuns, BothPlannersRetrieveTheTargetAt4Objects) {
  expectBothPlannersRetrieve(4, 12, 3, false);
}

TEST(GeometricClutterRuns, BothPlannersRearrangeTheBlockersAt8Objects) {
  expectBothPlannersRetrieve(8, 16, 1, true);
}

// Every object after the run's last execution, as its trace would list them.
class LastObjects final : public RunObserver {
 public:
  void afterExecution(TraceStep step) override { after = std::move(step.after); }
  std::vector<TraceObjectState> after;
};

// What a run left where: each pushed-aside object stands with its whole footprint on the table
// top, each stored one upright in the storage area (not knocked over or off the table).
void expectPushedOnTableAndStoredUpright(const GeometricClutterScene& g,
                                         const std::vector<TraceObjectState>& after) {
  const tg::Region* top = g.scene.findRegion("table_top");
  ASSERT_NE(top, nullptr);
  for (const TraceObjectState& o : after) {
    const tg::Body* body = g.scene.findBody(o.name);
    ASSERT_NE(body, nullptr) << o.name;
    const Eigen::Vector3d at(o.pose.xyz[0], o.pose.xyz[1], o.pose.xyz[2]);
    const Eigen::Quaterniond q(o.pose.quat[0], o.pose.quat[1], o.pose.quat[2], o.pose.quat[3]);
    if (o.location == "pushed_aside") {
      EXPECT_TRUE(top->containsFootprint(at.head<2>(), tg::footprintRadius(*body)))
          << o.name << " pushed to " << at.transpose();
    }
    if (o.location == "storage") {
      EXPECT_TRUE(g.storage.contains(at, 0.2)) << o.name << " stored at " << at.transpose();
      EXPECT_GT((q * Eigen::Vector3d::UnitZ()).z(), 0.95) << o.name << " stored, not upright";
    }
  }
}

// Both planners (TMP-IDAN and lama) solve every one of `seeds` at `objects` generated objects,
// failures off, as `tamp run --objects N --seed S --clutter-area A` does (the seeds of 1-5 that
// one of them does not solve, and why: docs/results/geometric-density.md).
void expectBothPlannersSolve(std::size_t objects, const std::vector<std::uint64_t>& seeds,
                             double area_per_object = kGeometricAreaPerObject) {
  for (std::uint64_t seed : seeds) {
    SCOPED_TRACE("seed " + std::to_string(seed));
    ClutterRunConfig c = geometricConfig(objects, seed);
    c.instance.geometric_area_per_object = area_per_object;
    const ClutterProblem problem = makeClutterProblem(WorldKind::kGeometric, c.instance);
    const ClutterInstance& inst = problem.instance;
    std::vector<Location> final_idan, final_pddl;
    LastObjects idan_end, pddl_end;
    c.observer = &idan_end;
    const RunRecord idan = runClutterIdan(problem, c, &final_idan);
    EXPECT_EQ(idan.status, RunStatus::kSolved);
    ASSERT_EQ(final_idan.size(), objects);
    EXPECT_TRUE(inHand(final_idan[inst.target]));
    // What left the table was in the target's blocking set when it left: there at the start or
    // added by what the motion level found in the way (one object per learned edge at most).
    EXPECT_LE(idan.objects_rearranged, idan.blocking_set_size + idan.learned_blockers);
    expectPushedOnTableAndStoredUpright(*problem.scene, idan_end.after);
    c.observer = &pddl_end;
    const RunRecord pddl = runClutterPddl(problem, c, *parsePddlPlannerName("lama"), &final_pddl);
    EXPECT_EQ(pddl.status, RunStatus::kSolved);
    ASSERT_EQ(final_pddl.size(), objects);
    EXPECT_TRUE(inHand(final_pddl[inst.target]));
    expectPushedOnTableAndStoredUpright(*problem.scene, pddl_end.after);
  }
}

TEST(GeometricClutterRuns, BothPlannersSolveFixedSeedsAt8Objects) {
  expectBothPlannersSolve(8, {1, 4});
}

TEST(GeometricClutterRuns, BothPlannersSolveFixedSeedsAt16Objects) {
  // Spread over the whole far table (area 0): at the default density TMP-IDAN solves none of
  // seeds 1-5 yet and lama seeds 1 and 5 only (docs/results/geometric-density.md).
  expectBothPlannersSolve(16, {1, 3}, 0.0);
}

// The generated scene of 8 objects and `seed` with no storage slot, and a run config for it
// that a depth limit of 100 graphs ends.
std::pair<ClutterProblem, ClutterRunConfig> eightObjectsWithoutStorage(std::uint64_t seed) {
  ClutterRunConfig c = geometricConfig(8, seed);
  c.depth_limit = 100;
  GeometricClutterOptions o;
  o.objects = 8;
  o.seed = seed;
  auto g = std::make_shared<GeometricClutterScene>(generateGeometricClutterScene(o));
  g->storage_slots.clear();
  return {ClutterProblem{std::shared_ptr<const GeometricClutterScene>(g)}, c};
}

TEST(GeometricClutterRuns, AStoreWithNoRoomIsNotAskedForAgainAndAgain) {
  // 8 objects, seed 4 (four objects to store) with no storage slot: the store is simulated in
  // the loop, has no motion, and after kNoMotionTries such queries in one configuration both
  // planners stop asking; the runs end with a clear status, not at a limit after thousands of
  // failed places.
  auto [problem, c] = eightObjectsWithoutStorage(4);
  const RunRecord idan = runClutterIdan(problem, c);
  const RunRecord pddl = runClutterPddl(problem, c, *parsePddlPlannerName("lama"));
  for (const RunRecord& r : {idan, pddl}) {
    SCOPED_TRACE(r.planner);
    EXPECT_EQ(r.status, RunStatus::kNoFeasibleTransition);
    EXPECT_GE(r.mp_failures.at("no_place_pose"), 1u);
    // The PDDL loop learns that from the query after the last one the knowledge base counts.
    EXPECT_LE(r.mp_failures.at("no_place_pose"),
              static_cast<std::size_t>(ClutterKnowledgeBase::kNoMotionTries) + 1);
    EXPECT_EQ(r.execution_failures, 0u);  // no store was executed without a motion
  }
}

// The kinds of the steps a run executed, in order, and whether each succeeded.
class ExecutedSteps final : public RunObserver {
 public:
  void afterExecution(TraceStep step) override { steps.push_back({step.kind, step.succeeded}); }
  std::vector<std::pair<std::string, bool>> steps;
};

TEST(GeometricClutterRuns, AStoreAfterAHandOverIsSimulatedBeforeItExecutes) {
  // 8 objects, seed 5, no storage slot: TMP-IDAN's first transition grasps an object with the
  // left arm, hands it over and stores it. The store starts where the hand-over leaves the
  // world, so it is simulated once the hand-over is done: it has no motion, the answer is NULL
  // (a new graph), and no store is executed, as for a store that comes first.
  auto [problem, c] = eightObjectsWithoutStorage(5);
  ExecutedSteps executed;
  c.observer = &executed;
  const RunRecord idan = runClutterIdan(problem, c);
  ASSERT_GE(executed.steps.size(), 2u);
  EXPECT_EQ(executed.steps[1], std::make_pair(std::string("hand_over"), true));
  for (const auto& [kind, succeeded] : executed.steps) EXPECT_NE(kind, "place_in_storage");
  EXPECT_EQ(idan.execution_failures, 0u);
  EXPECT_EQ(idan.status, RunStatus::kNoFeasibleTransition);
  EXPECT_GE(idan.mp_failures.at("no_place_pose"), 1u);
}

TEST(GeometricClutterRuns, APlaceThatCannotStartIsNotAskedForAgainAndAgain) {
  // 8 objects, seed 3: a failed hand-over leaves a box on the hand-over spot. Without room for
  // the taker's hand beside it, the next object handed over was picked there with the box pressed
  // against it and no place could start (the place skill does not plan out of a contact with a
  // movable object); such a place is asked for at most kNoMotionTries times in a configuration.
  // Now the next object is stored and the run ends on grasps without motion; either way unsolved
  // with a clear status, not at the depth limit after thousands of graphs.
  ClutterRunConfig c = geometricConfig(8, 3);
  c.depth_limit = 100;
  const ClutterProblem problem = makeClutterProblem(WorldKind::kGeometric, c.instance);
  const RunRecord idan = runClutterIdan(problem, c);
  EXPECT_NE(idan.status, RunStatus::kDepthLimit);
  EXPECT_NE(idan.status, RunStatus::kTimeLimit);
  EXPECT_LE(idan.mp_failures.at("invalid_start"),
            static_cast<std::size_t>(ClutterKnowledgeBase::kNoMotionTries));
  EXPECT_LT(idan.depth, 30u);
}

TEST(GeometricClutterRuns, UnknownWorldIsRefused) {
  EXPECT_FALSE(parseWorldKind("nowhere"));
  EXPECT_EQ(parseWorldKind("geometric"), WorldKind::kGeometric);
  ClutterProblem problem(generateClutterInstance({}));
  problem.world = WorldKind::kGeometric;  // a symbolic instance has no geometric scene
  EXPECT_THROW(makeClutterBackend(problem, {}), std::invalid_argument);
}

}  // namespace
}  // namespace tamp::domains::clutter
