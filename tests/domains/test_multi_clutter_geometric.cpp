// The geometric multi_clutter world: two Pandas in one Bullet world around the table. The scene
// and the robot team as built; the targets' grasp angles planned for obstacle identification; the
// world's checks (robots never touching, every object where the state says) after every motion;
// both planners end to end at 8 objects and 2 targets, each target retrieved by the robot it was
// allotted, every object accounted for; and a hand-built table on which the plane calls the target
// free while its neighbours block every side grasp: the motion level finds them in the way, the
// knowledge base learns them, and both loops re-arrange them before retrieving the target; a traced
// run on that table.
#include <gtest/gtest.h>

#include <cmath>
#include <optional>
#include <set>

#include "tamp/domains/multi_clutter/geometric_multi_clutter_motion_planner.h"
#include "tamp/domains/multi_clutter/geometric_multi_clutter_scene.h"
#include "tamp/domains/multi_clutter/geometric_multi_clutter_world.h"
#include "tamp/domains/multi_clutter/multi_clutter_runs.h"
#include "tamp/domains/multi_clutter/multi_clutter_trace.h"
#include "tamp/domains/multi_clutter/obstacle_identification.h"
#include "tamp/domains/run_trace_recorder.h"
#include "tamp/geometry/planning/agent_contacts.h"
#include "tamp/geometry/planning/seed_stream.h"
#include "tamp/geometry/skills/lift_clear.h"
#include "tamp/geometry/skills/pick.h"

namespace tamp::domains::multi_clutter {
namespace {

namespace tg = tamp::geometry;

MultiClutterRunConfig geometricConfig(std::uint64_t seed) {
  MultiClutterRunConfig c;
  c.scene.objects = 8;
  c.scene.targets = 2;
  c.scene.seed = seed;
  c.world = WorldKind::kGeometric;
  c.time_limit_s = 60;
  return c;
}

// Where the run's final locations put every object: every target retrieved by the robot it was
// allotted (the joint PDDL problem: the one that took it), or still in its hand when it was the
// PDDL loop's last goal (a goal is a target grasped), every re-arranged object stored or still in
// the hand that took it, and the simulator agreeing (nothing lost) with the robots never touching.
void expectAccounted(const MultiClutterRun& run, const MultiClutterInstance& instance) {
  ASSERT_TRUE(run.geometric.has_value());
  EXPECT_EQ(run.geometric->robot_contacts, 0u) << run.geometric->first_contact;
  EXPECT_TRUE(run.geometric->lost.empty()) << run.geometric->lost.front();
  ASSERT_EQ(run.final_locations.size(), instance.numObjects());
  for (std::size_t t = 0; t < instance.numTasks(); ++t) {
    const Location l = run.final_locations[instance.target(t)];
    EXPECT_TRUE(l.kind == Location::Kind::kRetrieved || l.kind == Location::Kind::kHand)
        << "target " << t;
    if (l.kind == Location::Kind::kTable) continue;
    ASSERT_TRUE(run.retrieved_by[t].has_value());
    EXPECT_EQ(*run.retrieved_by[t], l.robot);
  }
  if (run.allocation) {
    for (const idan::AllocationStep& s : run.allocation->steps) {
      EXPECT_EQ(run.retrieved_by[s.task], static_cast<RobotId>(s.robot)) << "task " << s.task;
    }
  }
  std::size_t off_the_table = 0;  // re-arranged: stored, or still in the hand that took it
  for (ObjectId o = 0; o < instance.numObjects(); ++o) {
    const Location l = run.final_locations[o];
    if (instance.isTarget(o)) continue;
    if (l.kind != Location::Kind::kTable) ++off_the_table;
    EXPECT_NE(l.kind, Location::Kind::kRetrieved) << "only targets are retrieved";
  }
  EXPECT_EQ(off_the_table, run.record.objects_rearranged);
}

TEST(GeometricMultiClutterScene, TwoPandasFacingTheTableClearOfEachOther) {
  const MultiClutterInstance instance = makeMultiClutterInstance(geometricConfig(1));
  const GeometricMultiClutterScene g = makeGeometricMultiClutterScene(instance.scene());
  ASSERT_EQ(g.robot->agents().size(), 2u);
  EXPECT_EQ(g.robot->variableCount(), 2 * 9);  // 7 joints and 2 fingers each
  const tg::PlanningContext start = startContext(g);
  const tg::Agent& r1 = start.agent("robot1");
  const tg::Agent& r2 = start.agent("robot2");
  EXPECT_TRUE(tg::agentContacts(start, r1, r2).empty());
  EXPECT_TRUE(start.checker()->isValid(start.state));
  // Each base where the scene has it, turned to the table's centre.
  for (const auto& [agent, robot] : {std::pair{&r1, 0}, std::pair{&r2, 1}}) {
    const Eigen::Isometry3d base = start.chainBase(*agent);
    EXPECT_NEAR(base.translation().x(), instance.scene().robots[robot].base.x, 1e-9);
    EXPECT_NEAR(base.translation().y(), instance.scene().robots[robot].base.y, 1e-9);
    const Eigen::Vector3d forward = base.linear() * Eigen::Vector3d::UnitX();
    EXPECT_NEAR(forward.y(), robot == 0 ? 1.0 : -1.0, 1e-9);
  }
  // The side tables are off the main table and apart.
  std::set<std::string> names;
  for (const tg::Region& r : g.safe_space) names.insert(r.name);
  for (const tg::Region& r : g.retrieval) names.insert(r.name);
  EXPECT_EQ(names.size(), 4u);
  const tg::Region& table = *g.scene.findRegion("table_top");
  for (const auto* regions : {&g.safe_space, &g.retrieval})
    for (const tg::Region& r : *regions)
      EXPECT_FALSE(table.contains(r.pose.translation())) << r.name;
  // Each safe space's slots lie on it (a cylinder's footprint there too), far enough apart for
  // a cylinder beside the hand.
  double largest_radius = 0.0;
  for (const SceneObject& o : instance.scene().objects)
    largest_radius = std::max(largest_radius, o.radius);
  for (std::size_t r = 0; r < 2; ++r) {
    const auto& slots = g.safe_slots[r];
    EXPECT_GE(slots.size(), 30u);
    for (std::size_t i = 0; i < slots.size(); ++i) {
      EXPECT_TRUE(g.safe_space[r].containsFootprint(slots[i], largest_radius - 1e-9)) << i;
      for (std::size_t j = i + 1; j < slots.size(); ++j)
        EXPECT_GE((slots[i] - slots[j]).norm(), 0.09) << i << " " << j;
    }
  }
  // Moved into each other, the arms touch: the check sees it.
  tg::PlanningContext reaching = start;
  Eigen::VectorXd stretched = Eigen::VectorXd::Zero(7);
  stretched[1] = 1.5;  // shoulder forward: the arm lies over the table towards the other robot
  tg::setJoints(r1, stretched, reaching.state);
  tg::setJoints(r2, stretched, reaching.state);
  EXPECT_FALSE(tg::agentContacts(reaching, r1, r2).empty());
}

TEST(GeometricMultiClutterWorld, APickAndAStoreAccountForTheObject) {
  const MultiClutterRunConfig config = geometricConfig(1);
  const MultiClutterInstance instance = makeMultiClutterInstance(config);
  const GeometricMultiClutterScene g = makeGeometricMultiClutterScene(instance.scene());
  std::vector<RobotMotionStats> stats;
  GeometricMultiClutterWorld world(instance, g, clutter::FailureModel::none(), 1, stats);
  GeometricMultiClutterMotionPlanner planner(world, stats);
  // An object robot 1 can take now: free for it, and a way in the geometry says there is.
  std::optional<ObjectId> free;
  for (ObjectId o = 0; o < instance.numObjects() && !free; ++o)
    if (!instance.isTarget(o) && world.state().isFree(0, o) &&
        planner.simulate({{Primitive::Kind::kGrasp, o, 0}}, world.state()) > 0)
      free = o;
  ASSERT_TRUE(free.has_value());
  ASSERT_TRUE(world.execute({Primitive::Kind::kGrasp, *free, 0}));
  EXPECT_EQ(world.simulator().held("robot1"), instance.scene().objects[*free].name);
  ASSERT_TRUE(world.execute({Primitive::Kind::kStore, *free, 0}));
  EXPECT_EQ(world.state().location(*free), (Location{Location::Kind::kSafeSpace, 0}));
  for (const tg::ObjectState& s : world.simulator().objectStates())
    if (s.name == instance.scene().objects[*free].name) {
      EXPECT_EQ(s.support, "robot1_safe_space");
    }
  EXPECT_TRUE(world.lost().empty());
  EXPECT_EQ(world.robotContacts(), 0u);
  EXPECT_GT(stats[0].attempts, 0u);
  EXPECT_EQ(stats[1].attempts, 0u);
  EXPECT_EQ(world.executions(0), 2u);
}

// Rows of cylinders 12 cm apart in front of robot1, so that each is free once the nearer ones
// are gone; the target at the far edge, for robot2.
MultiClutterScene rowsBeforeRobot1(std::size_t count) {
  MultiClutterScene s;
  s.table_side = 0.5;
  s.seed = 1;
  s.robots = {{"robot1", {0.25, -0.15}}, {"robot2", {0.25, 0.65}}};
  for (std::size_t i = 0; i < count; ++i)
    s.objects.push_back({"o" + std::to_string(i),
                         {0.07 + 0.12 * static_cast<double>(i % 4), 0.05 + 0.12 * (i / 4)},
                         0.025,
                         false});
  s.objects.push_back({"target", {0.25, 0.46}, 0.025, true});
  s.targets = {static_cast<ObjectId>(count)};
  return s;
}

TEST(GeometricMultiClutterWorld, TheSafeSpaceHoldsEveryObjectARobotStores) {
  // More objects than a safe space beside the robot held (11 or 12 on a 68 cm side table, then
  // the place skill found no motion), each taken off the table and stored in turn.
  constexpr std::size_t kStored = 16;
  const MultiClutterInstance instance(rowsBeforeRobot1(kStored));
  const GeometricMultiClutterScene g = makeGeometricMultiClutterScene(instance.scene());
  ASSERT_GE(g.safe_slots[0].size(), kStored);
  std::vector<RobotMotionStats> stats;
  GeometricMultiClutterWorld world(instance, g, clutter::FailureModel::none(), 1, stats);
  for (ObjectId o = 0; o < kStored; ++o) {
    ASSERT_TRUE(world.execute({Primitive::Kind::kGrasp, o, 0})) << o;
    ASSERT_TRUE(world.execute({Primitive::Kind::kStore, o, 0})) << o;
  }
  // Every object where the state has it: the stored ones on robot1's safe space, each upright on
  // a slot of its own (within 1 cm: released, it settles a little off the pose planned; a stored
  // object a later store knocks over lies farther off), the target still on the table; nothing
  // lost, the robots never touched.
  EXPECT_TRUE(world.lost().empty()) << world.lost().front();
  EXPECT_EQ(world.robotContacts(), 0u);
  std::set<std::size_t> slots_used;
  for (const tg::ObjectState& s : world.simulator().objectStates()) {
    if (s.name == "target") {
      EXPECT_EQ(s.support, "table");
      continue;
    }
    EXPECT_EQ(s.location, tg::ObjectLocation::OnFixedBody) << s.name;
    EXPECT_EQ(s.support, "robot1_safe_space") << s.name;
    // Upright: its axis within 0.02 rad of the vertical.
    EXPECT_GT(s.pose.linear()(2, 2), std::cos(0.02)) << s.name;
    const auto& slots = g.safe_slots[0];
    for (std::size_t k = 0; k < slots.size(); ++k)
      if ((slots[k] - s.pose.translation().head<2>()).norm() < 0.01) slots_used.insert(k);
  }
  EXPECT_EQ(slots_used.size(), kStored);
  for (ObjectId o = 0; o < kStored; ++o)
    EXPECT_EQ(world.state().location(o), (Location{Location::Kind::kSafeSpace, 0}));
}

// Obstacle identification's first step in this world (geometric_grasp_angles.h): the targets'
// grasp angles from the Pandas' obstacle-free motion plans, the other objects' the plane's, and
// the sets identified on them.
TEST(GeometricMultiClutterInstance, TargetsGraspAnglesArePlannedTheOthersThePlanes) {
  const MultiClutterRunConfig config = geometricConfig(6);
  const MultiClutterInstance instance = makeMultiClutterInstance(config);
  const MultiClutterScene& plane = instance.scene();
  ASSERT_TRUE(instance.givenAngles());
  const GivenGraspAngles& given = *instance.givenAngles();
  EXPECT_EQ(given.source, "motion plans (targets)");
  for (RobotId r = 0; r < instance.numRobots(); ++r) {
    EXPECT_GT(given.plan_attempts[r], 0);
    for (ObjectId o = 0; o < instance.numObjects(); ++o) {
      if (!instance.isTarget(o)) {
        EXPECT_EQ(given.angles[r][o], feasibleGraspAngles(plane, r, o)) << r << " " << o;
        EXPECT_EQ(instance.obstacles(r, o), identifyObstacles(plane, r, o));
        continue;
      }
      EXPECT_EQ(instance.obstacles(r, o), identifyObstacles(plane, r, o, given.angles[r][o]));
      // Angles of the plane's discretisation, 10 degrees apart.
      for (double a : given.angles[r][o]) {
        const double k = (a + M_PI / 2) / (M_PI / (plane.grasp.angle_steps - 1));
        EXPECT_NEAR(k, std::round(k), 1e-9) << a;
      }
    }
  }
  // Seeded: the same instance plans the same angles.
  EXPECT_EQ(makeMultiClutterInstance(config).givenAngles()->angles, given.angles);
  // The symbolic world keeps the plane's.
  MultiClutterRunConfig symbolic = config;
  symbolic.world = WorldKind::kSymbolic;
  EXPECT_FALSE(makeMultiClutterInstance(symbolic).givenAngles());
  // So does the geometric world asked for the plane's (to compare the two on one scene).
  MultiClutterRunConfig plane_angles = config;
  plane_angles.plan_grasp_angles = false;
  const MultiClutterInstance on_plane = makeMultiClutterInstance(plane_angles);
  EXPECT_FALSE(on_plane.givenAngles());
  for (RobotId r = 0; r < on_plane.numRobots(); ++r)
    for (ObjectId o = 0; o < on_plane.numObjects(); ++o)
      EXPECT_EQ(on_plane.obstacles(r, o), identifyObstacles(plane, r, o)) << r << " " << o;
}

TEST(GeometricMultiClutterRuns, BothPlannersRetrieveEveryTargetWithItsRobot) {
  // Seed 6: each robot is allotted one target, and one object is in robot1's way (the relation,
  // on the targets' planned grasp angles), which the geometry lets both planners clear.
  const MultiClutterRunConfig config = geometricConfig(6);
  const MultiClutterInstance instance = makeMultiClutterInstance(config);
  const MultiClutterRun idan = runMultiClutterIdan(instance, config);
  EXPECT_EQ(idan.record.status, RunStatus::kSolved);
  EXPECT_EQ(idan.record.world, WorldKind::kGeometric);
  expectAccounted(idan, instance);
  // The targets' grasp angles were planned before the run, and the run counts those plans.
  ASSERT_TRUE(instance.givenAngles());
  std::size_t planned = 0;
  for (int n : instance.givenAngles()->plan_attempts) planned += static_cast<std::size_t>(n);
  EXPECT_GT(planned, 0u);
  EXPECT_GT(idan.record.mp_attempts, planned);
  // TMP-IDAN's networks end with every target retrieved, and re-arrange what the decomposition
  // planned (failures off).
  for (std::size_t t = 0; t < instance.numTasks(); ++t)
    EXPECT_EQ(idan.final_locations[instance.target(t)].kind, Location::Kind::kRetrieved);
  EXPECT_EQ(idan.record.objects_rearranged, idan.record.blocking_set_size);
  EXPECT_GT(idan.record.objects_rearranged, 0u);
  for (const std::string name : {"gbfs-ff+alloc", "gbfs-ff"}) {
    const MultiClutterRun pddl =
        runMultiClutterPddl(instance, config, *parseMultiClutterPddlPlanner(name));
    EXPECT_EQ(pddl.record.status, RunStatus::kSolved) << name;
    expectAccounted(pddl, instance);
  }
}

TEST(GeometricMultiClutterRuns, NoMotionStartsInCollisionAfterAPick) {
  // Seed 3: with the pick's approach in one unchecked segment, the lift left robot1's first
  // object touching a neighbour, where every motion started in collision (the store found no
  // motion twice and the run was unsolvable until the held object was lifted clear). The checked
  // approach takes other grasps and the lift leaves nothing touching; liftClear itself is tested
  // on a hand-built scene (LiftClear, below).
  const MultiClutterRunConfig config = geometricConfig(3);
  const MultiClutterInstance instance = makeMultiClutterInstance(config);
  const MultiClutterRun pddl =
      runMultiClutterPddl(instance, config, *parseMultiClutterPddlPlanner("gbfs-ff"));
  EXPECT_EQ(pddl.record.status, RunStatus::kSolved);
  EXPECT_EQ(pddl.record.mp_failures.count("carry_no_motion_invalid_start"), 0u);
  EXPECT_EQ(pddl.record.mp_failures.count("lift_clear_no_rise"), 0u);
  expectAccounted(pddl, instance);
}

// A cylinder close to robot1's base, where the arm grasps it folded (joint 4 near its limit)
// and cannot raise the tool straight: its pick's lift leaves it standing where it was; the
// target for robot2 at the far edge.
MultiClutterScene nearRobot1() {
  MultiClutterScene s;
  s.table_side = 0.5;
  s.seed = 1;
  s.robots = {{"robot1", {0.25, -0.15}}, {"robot2", {0.25, 0.65}}};
  s.objects = {{"near", {0.25, 0.12}, 0.025, false},
               {"other", {0.10, 0.40}, 0.025, false},
               {"target", {0.25, 0.46}, 0.025, true}};
  s.targets = {2};
  return s;
}

TEST(LiftClear, AHeldObjectTouchingANeighbourWhereTheArmCannotRiseStraightIsBackedOut) {
  const MultiClutterInstance instance(nearRobot1());
  const GeometricMultiClutterScene g = makeGeometricMultiClutterScene(instance.scene());
  tg::Simulator sim(g.robot, Eigen::Isometry3d::Identity(), g.scene, g.home, simulatorOptions());
  sim.settle();
  tg::PickOptions pick;  // as the world's
  pick.grasp = g.grasp;
  std::mt19937_64 rng(1);
  std::uint64_t seed = 1;
  ASSERT_EQ(tg::pick(sim, "robot1", "near", pick, rng, [&] { return seed++; }).status,
            tg::ActionStatus::Done);
  ASSERT_EQ(sim.held("robot1"), std::optional<std::string>("near"));
  // The lift found no straight way up: the object still stands on the table. A neighbour
  // touching it from behind (2 mm into it), as a pick among neighbours can leave it.
  tg::PlanningContext ctx = tg::PlanningContext::observe(sim);
  const tg::Body& near = *ctx.scene.findBody("near");
  ASSERT_LT(near.pose.translation().z(), 0.09);
  const tg::Agent& agent = ctx.agent("robot1");
  const Eigen::Vector3d base = ctx.chainBase(agent).translation();
  Eigen::Vector3d away = near.pose.translation() - base;
  away.z() = 0.0;
  for (tg::Body& b : ctx.scene.movable)
    if (b.name == "other")
      b.pose.translation() = near.pose.translation() + (0.05 - 0.002) * away.normalized();
  tg::MotionOptions motion;
  motion.allow_start_contacts = true;
  const auto checker = ctx.checker(motion.world());
  ASSERT_FALSE(checker->isValid(ctx.state));
  // Straight up, IK loses the line before the object clears its neighbour.
  tg::LiftClearOptions straight;
  straight.back_off = {0.0};
  EXPECT_FALSE(tg::liftClearPath(ctx, agent, *checker, straight, rng).has_value());
  // Backing out along the approach as it rises, it ends above every other object, clear.
  const auto path = tg::liftClearPath(ctx, agent, *checker, {}, rng);
  ASSERT_TRUE(path.has_value());
  EXPECT_TRUE(checker->isValid(path->back()));
  const Eigen::Isometry3d start_tool = ctx.toolPose(agent, ctx.state);
  const Eigen::Isometry3d end_tool = ctx.toolPose(agent, path->back());
  EXPECT_GT(end_tool.translation().z() - start_tool.translation().z(),
            0.16 - (near.pose.translation().z() - 0.08) + 0.02 - 1e-3);
  // Its orientation kept: the cylinder stays upright.
  EXPECT_LT(Eigen::AngleAxisd(start_tool.linear().transpose() * end_tool.linear()).angle(), 0.1);
}

// The target with a neighbour 1 cm off on each side, a hair farther from robot1 than the target
// (the plane counts only objects nearer the base: robot1's obstacle set of the target is empty),
// where the open fingers meet one at every side grasp; one object in front of the target for
// robot2, so that the allocation gives the target to robot1.
MultiClutterScene neighboursBesideTheTarget() {
  MultiClutterScene s;
  s.table_side = 0.5;
  s.seed = 1;
  s.robots = {{"robot1", {0.25, -0.15}}, {"robot2", {0.25, 0.65}}};
  s.objects = {{"target", {0.25, 0.20}, 0.03, true},
               {"left", {0.18, 0.20}, 0.03, false},
               {"right", {0.32, 0.20}, 0.03, false},
               {"for_robot2", {0.25, 0.34}, 0.03, false}};
  s.targets = {0};
  return s;
}

TEST(GeometricMultiClutterRuns, NeighboursTheHandMeetsAreLearntAndReArrangedFirst) {
  const MultiClutterInstance instance(neighboursBesideTheTarget());
  ASSERT_TRUE(instance.obstacles(0, 0)->empty());
  ASSERT_EQ(*instance.obstacles(1, 0), (std::vector<ObjectId>{3}));
  MultiClutterRunConfig config = geometricConfig(1);
  {
    // At the start the plane says free, the geometry finds no way in and names neighbours.
    const GeometricMultiClutterScene g = makeGeometricMultiClutterScene(instance.scene());
    std::vector<RobotMotionStats> stats;
    GeometricMultiClutterWorld world(instance, g, clutter::FailureModel::none(), 1, stats);
    GeometricMultiClutterMotionPlanner planner(world, stats);
    const Primitive grasp{Primitive::Kind::kGrasp, 0, 0};
    ASSERT_TRUE(world.state().applicable(grasp));
    EXPECT_EQ(planner.simulate({grasp}, world.state()), 0);
    const auto obstruction = planner.lastObstruction();
    ASSERT_TRUE(obstruction.has_value());
    ASSERT_FALSE(obstruction->in_the_way.empty());
    for (ObjectId o : obstruction->in_the_way) EXPECT_TRUE(o == 1 || o == 2) << o;
    // Asked again in the same configuration, only the grasp itself is asked of the scene; what
    // is in its way, and which objects have a way in, are this configuration's answers.
    const std::size_t asked = planner.sceneQueries();
    EXPECT_EQ(planner.simulate({grasp}, world.state()), 0);
    EXPECT_EQ(planner.sceneQueries(), asked + 1);
    ASSERT_TRUE(planner.lastObstruction().has_value());
    EXPECT_EQ(planner.lastObstruction()->in_the_way, obstruction->in_the_way);
    EXPECT_EQ(planner.lastObstruction()->graspable_now, obstruction->graspable_now);
    // Once a neighbour has left, the grasp is asked in the new scene: the hand has a way in.
    ASSERT_FALSE(obstruction->graspable.empty());
    const ObjectId moved = obstruction->graspable.front();
    ASSERT_TRUE(world.execute({Primitive::Kind::kGrasp, moved, 0}));
    ASSERT_TRUE(world.execute({Primitive::Kind::kStore, moved, 0}));
    EXPECT_GT(planner.simulate({grasp}, world.state()), 0);
  }
  const MultiClutterRun idan = runMultiClutterIdan(instance, config);
  EXPECT_EQ(idan.record.status, RunStatus::kSolved);
  ASSERT_TRUE(idan.allocation.has_value());
  ASSERT_EQ(idan.allocation->steps.size(), 1u);
  EXPECT_EQ(idan.allocation->steps[0].robot, 0u);
  expectAccounted(idan, instance);
  EXPECT_EQ(idan.final_locations[0], (Location{Location::Kind::kRetrieved, 0}));
  EXPECT_GT(idan.record.learned_blockers, 0u);
  // What it re-arranged are neighbours, into robot1's safe space; the object in robot2's way
  // stays.
  EXPECT_GT(idan.record.objects_rearranged, 0u);
  for (ObjectId o : {1u, 2u})
    EXPECT_TRUE(idan.final_locations[o].kind == Location::Kind::kTable ||
                idan.final_locations[o] == (Location{Location::Kind::kSafeSpace, 0}))
        << o;
  EXPECT_EQ(idan.final_locations[3].kind, Location::Kind::kTable);
  // The PDDL loop learns the same and replans.
  const MultiClutterRun pddl =
      runMultiClutterPddl(instance, config, *parseMultiClutterPddlPlanner("gbfs-ff+alloc"));
  EXPECT_EQ(pddl.record.status, RunStatus::kSolved);
  expectAccounted(pddl, instance);
  EXPECT_GT(pddl.record.learned_blockers, 0u);
  EXPECT_GT(pddl.record.objects_rearranged, 0u);
}

TEST(GeometricMultiClutterTrace, ARunsTraceHasItsPathsAndTheSimulatedPoses) {
  const MultiClutterInstance instance(neighboursBesideTheTarget());
  const GeometricMultiClutterScene g = makeGeometricMultiClutterScene(instance.scene());
  MultiClutterRunConfig config = geometricConfig(1);
  RunTraceRecorder recorder(traceSceneOf(instance, g));
  config.observer = &recorder;
  const MultiClutterRun traced = runMultiClutterIdan(instance, config);
  ASSERT_EQ(traced.record.status, RunStatus::kSolved);
  const RunTrace trace = recorder.finish(traced.record);
  EXPECT_EQ(trace.scene.world, "geometric");
  ASSERT_EQ(trace.scene.objects.size(), 4u);
  EXPECT_EQ(trace.scene.objects[0].role, "target");
  EXPECT_EQ(trace.scene.arm_bases.size(), 2u);
  // Every execution with the states its path commanded, each of the team's variables.
  ASSERT_FALSE(trace.steps.empty());
  for (const TraceStep& step : trace.steps) {
    ASSERT_FALSE(step.path.empty()) << step.kind << " " << step.object;
    EXPECT_EQ(step.path.front().q.size(), static_cast<std::size_t>(g.robot->variableCount()));
  }
  // The target's last pose is the simulator's, on robot1's retrieval table, not a drawing's.
  const TraceStep& last = trace.steps.back();
  EXPECT_EQ(last.kind, "retrieve");
  EXPECT_EQ(last.agent, "robot1");
  ASSERT_EQ(last.after[0].name, "target");
  EXPECT_EQ(last.after[0].location, "retrieved_robot1");
  const auto& xyz = last.after[0].pose.xyz;
  EXPECT_TRUE(g.retrieval[0].contains(Eigen::Vector3d(xyz[0], xyz[1], xyz[2])));
  // Observing changes nothing in the run.
  config.observer = nullptr;
  const MultiClutterRun untraced = runMultiClutterIdan(instance, config);
  EXPECT_EQ(untraced.record.depth, traced.record.depth);
  EXPECT_EQ(untraced.record.mp_attempts, traced.record.mp_attempts);
  EXPECT_EQ(untraced.final_locations, traced.final_locations);
}

// A neighbour 6.4 cm to the right of the target and 3 cm nearer robot1: beside the line the hand
// comes in on, clear of the pre-grasp and of the grasp.
MultiClutterScene neighbourBesideTheApproach() {
  MultiClutterScene s;
  s.table_side = 0.5;
  s.seed = 1;
  s.robots = {{"robot1", {0.25, -0.15}}, {"robot2", {0.25, 0.65}}};
  s.objects = {{"target", {0.25, 0.28}, 0.025, true}, {"beside", {0.314, 0.25}, 0.025, false}};
  s.targets = {0};
  return s;
}

TEST(GeometricMultiClutterWorld, APicksApproachLeavesTheNeighbourBesideItWhereItStood) {
  const MultiClutterInstance instance(neighbourBesideTheApproach());
  const GeometricMultiClutterScene g = makeGeometricMultiClutterScene(instance.scene());
  std::vector<RobotMotionStats> stats;
  GeometricMultiClutterWorld world(instance, g, clutter::FailureModel::none(), 1, stats);
  const Eigen::Vector3d before = world.simulator().objectStates()[1].pose.translation();
  ASSERT_TRUE(world.execute({Primitive::Kind::kGrasp, 0, 0}));
  // The approach in one unchecked joint-space segment strayed into it and pushed it 5 to 6 mm;
  // the stepped approach keeps the fingers clear (what is left is the simulator's settling).
  const Eigen::Vector3d after = world.simulator().objectStates()[1].pose.translation();
  EXPECT_LT((after - before).norm(), 0.002);
}

}  // namespace
}  // namespace tamp::domains::multi_clutter
