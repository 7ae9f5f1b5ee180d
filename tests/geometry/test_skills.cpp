// The skills without a domain: base navigation on a small floor plan, the in-air dual-arm
// hand-over on Baxter, the pick's approach in steps, the place skill's opened-finger check, the
// retreat's way out beside a neighbour, the free grasp angles of obstacle identification, a push
// away from a neighbour close behind, and the seed stream every skill's caller draws from.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

#include "planning_fixture.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/planning/seed_stream.h"
#include "tamp/geometry/robot/robot_library.h"
#include "tamp/geometry/simulation/simulator.h"
#include "tamp/geometry/skills/base_navigation.h"
#include "tamp/geometry/skills/free_grasp_angles.h"
#include "tamp/geometry/skills/hand_over.h"
#include "tamp/geometry/skills/pick.h"
#include "tamp/geometry/skills/place.h"
#include "tamp/geometry/skills/push_by_sweep.h"
#include "tamp/geometry/skills/retreat.h"

namespace tg = tamp::geometry;

namespace {

// A 6 m x 4 m room split by a wall at x = 3 with a 1 m door at y in [2.5, 3.5].
tg::FloorPlan roomWithDoor() {
  tg::FloorPlan plan;
  plan.min = Eigen::Vector2d(0, 0);
  plan.max = Eigen::Vector2d(6, 4);
  plan.obstacles.push_back({Eigen::Vector2d(3, 1.25), Eigen::Vector2d(0.05, 1.25), 0.0});
  plan.obstacles.push_back({Eigen::Vector2d(3, 3.75), Eigen::Vector2d(0.05, 0.25), 0.0});
  // A counter at an angle in the left half.
  plan.obstacles.push_back({Eigen::Vector2d(1.5, 2.0), Eigen::Vector2d(0.6, 0.3), 0.5});
  return plan;
}

// A 1 m wide table `depth` deep centred at x, its top at z = 0.
tg::Scene tableAt(double x, double depth) {
  tg::Scene scene;
  tg::Body table;
  table.name = "table";
  table.shape = tg::Shape::box(depth, 1.0, 0.04);
  table.pose.translation() = Eigen::Vector3d(x, 0.0, -0.02);
  scene.fixed.push_back(table);
  return scene;
}

// An upright cylinder standing on the table top at (x, y).
tg::Body standing(const std::string& name, double radius, double height, double x, double y) {
  tg::Body body;
  body.name = name;
  body.shape = tg::Shape::cylinder(radius, height);
  body.pose.translation() = Eigen::Vector3d(x, y, height / 2);
  return body;
}

// A cup (a graspable cylinder) on a table in front of Baxter, by its left arm.
tg::Scene cupOnATable() {
  tg::Scene scene = tableAt(0.85, 0.5);
  scene.movable.push_back(standing("cup", 0.018, 0.22, 0.8, 0.2));
  return scene;
}

}  // namespace

TEST(BaseNavigation, DrivesThroughTheDoor) {
  const tg::FloorPlan plan = roomWithDoor();
  tg::BaseNavigationOptions o;
  o.footprint_radius = 0.35;
  const Eigen::Vector3d start(0.8, 0.8, 0.0), goal(5.0, 1.0, M_PI / 2);
  const tg::BasePath path = tg::planBaseMotion(plan, start, goal, o);
  ASSERT_TRUE(path.solved()) << tg::planStatusName(path.status);
  ASSERT_GE(path.poses.size(), 2u);
  EXPECT_LT((path.poses.front() - start).norm(), 1e-9);
  EXPECT_LT((path.poses.back().head<2>() - goal.head<2>()).norm(), 1e-6);
  bool through_door = false;
  for (std::size_t k = 0; k < path.poses.size(); ++k) {
    const Eigen::Vector3d& p = path.poses[k];
    EXPECT_TRUE(plan.isFree(p.head<2>(), o.footprint_radius)) << "pose " << k;
    if (k > 0) {
      EXPECT_LE((p.head<2>() - path.poses[k - 1].head<2>()).norm(), o.step + 1e-6);
    }
    through_door |= std::abs(p.x() - 3.0) < 0.1 && p.y() > 2.5 && p.y() < 3.5;
  }
  EXPECT_TRUE(through_door);
}

TEST(BaseNavigation, BaseStatesMoveOnlyTheBaseAndTurnTheShortWay) {
  const auto pr2 = tg::loadRobot("pr2", std::string(TAMP_DOMAINS_DIR) + "/robots");
  const tg::Agent& base = pr2->agent("base");
  Eigen::VectorXd state = pr2->defaultState();
  state[*pr2->variableIndex("l_shoulder_pan_joint")] = 1.0;
  tg::setJoints(base, Eigen::Vector3d(1.0, 2.0, 3.0), state);
  EXPECT_LT((tg::basePose(base, state) - Eigen::Vector3d(1.0, 2.0, 3.0)).norm(), 1e-12);
  // Across the +-pi seam: from yaw 3.0 to -3.0 is 0.28 rad the short way, not 6.
  tg::BasePath path;
  path.poses = {{1.0, 2.0, 3.0}, {1.5, 2.0, -3.1}, {2.0, 2.5, -3.0}};
  const std::vector<Eigen::VectorXd> states = tg::baseStates(base, state, path);
  ASSERT_EQ(states.size(), 3u);
  EXPECT_NEAR(tg::basePose(base, states[2]).z(), 3.0 + (2 * M_PI - 6.0), 1e-9);
  EXPECT_LT((tg::basePose(base, states[2]).head<2>() - Eigen::Vector2d(2.0, 2.5)).norm(), 1e-12);
  for (const Eigen::VectorXd& s : states) {
    Eigen::VectorXd others = s;
    tg::setJoints(base, tg::basePose(base, state), others);
    EXPECT_EQ(others, state);  // the arms and everything else as they were
  }
  EXPECT_THROW(tg::basePose(pr2->agent("left_arm"), state), tg::GeometryError);
}

TEST(BaseNavigation, ReportsInvalidAndUnreachableGoals) {
  tg::FloorPlan plan = roomWithDoor();
  const Eigen::Vector3d start(0.8, 0.8, 0.0);
  EXPECT_EQ(tg::planBaseMotion(plan, start, Eigen::Vector3d(3.0, 1.0, 0)).status,
            tg::PlanStatus::InvalidGoal);  // in the wall
  EXPECT_EQ(tg::planBaseMotion(plan, Eigen::Vector3d(0.1, 0.1, 0), start).status,
            tg::PlanStatus::InvalidStart);  // against the room's corner
  // The door closed: the right half cannot be reached.
  plan.obstacles.push_back({Eigen::Vector2d(3, 3.0), Eigen::Vector2d(0.05, 0.5), 0.0});
  tg::BaseNavigationOptions o;
  o.time_limit = 0.2;
  const tg::BasePath none = tg::planBaseMotion(plan, start, Eigen::Vector3d(5.0, 1.0, 0), o);
  EXPECT_EQ(none.status, tg::PlanStatus::Timeout);
  EXPECT_TRUE(none.poses.empty());
}

TEST(HandOver, TheRightArmTakesTheObjectInTheAir) {
  auto robot = tg::loadRobot("baxter", tg::testing::robotsDir());
  const tg::Scene scene = cupOnATable();
  tg::Simulator sim(robot, Eigen::Isometry3d::Identity(), scene, robot->defaultState());
  sim.settle();
  std::mt19937_64 rng(3);
  tg::SeedStream seeds(3, {{"plan", {1000003u, 0u}}});
  auto next = [&] { return seeds.next("plan"); };
  tg::PickOptions pick;
  pick.grasp.min_angle = -M_PI / 4;
  pick.grasp.max_angle = M_PI / 4;
  pick.grasp.clearance = 0.02;
  ASSERT_EQ(tg::pick(sim, "left_arm", "cup", pick, rng, next).status, tg::ActionStatus::Done);
  ASSERT_EQ(sim.held("left_arm"), std::optional<std::string>("cup"));

  tg::HandOverOptions o;
  o.grasp.clearance = 0.02;
  const Eigen::Vector3d at(0.75, 0.0, 0.3);
  // A failed exchange leaves the object with the giver.
  const tg::ActionResult failed =
      tg::handOver(sim, "left_arm", "right_arm", at, o, rng, next, true);
  ASSERT_EQ(failed.status, tg::ActionStatus::Failed) << tg::actionStatusName(failed.status);
  EXPECT_EQ(sim.held("left_arm"), std::optional<std::string>("cup"));
  EXPECT_FALSE(sim.held("right_arm").has_value());

  const tg::ActionResult r = tg::handOver(sim, "left_arm", "right_arm", at, o, rng, next);
  ASSERT_EQ(r.status, tg::ActionStatus::Done) << tg::actionStatusName(r.status);
  EXPECT_GE(r.plan_attempts, 2);
  EXPECT_EQ(sim.held("right_arm"), std::optional<std::string>("cup"));
  EXPECT_FALSE(sim.held("left_arm").has_value());
  const tg::ObjectState s = sim.objectStates().front();
  EXPECT_EQ(s.location, tg::ObjectLocation::InGripper);
  EXPECT_LT((s.pose.translation() - at).norm(), 0.05) << "taken where it was handed over";
  // Nothing to give now.
  EXPECT_EQ(tg::handOver(sim, "left_arm", "right_arm", at, o, rng, next).status,
            tg::ActionStatus::NotHolding);
}

TEST(HandOver, AGiverWithNoPoseForTheTurnAskedTurnsTheObjectFurther) {
  // A fixed ball where the giver's wrist would be at the exchange with the object as held (and
  // turned 0.4 rad either way): those turns have no collision-free pose, so the giver turns the
  // object on (turn_steps) and the exchange goes on. With only the turn asked it has no plan,
  // and the giver keeps the cup.
  auto robot = tg::loadRobot("baxter", tg::testing::robotsDir());
  const Eigen::Vector3d at(0.75, 0.0, 0.3);
  auto pickedCup = [&](const tg::Scene& scene) {
    auto sim = std::make_unique<tg::Simulator>(robot, Eigen::Isometry3d::Identity(), scene,
                                               robot->defaultState());
    sim->settle();
    std::mt19937_64 rng(3);
    tg::SeedStream seeds(3, {{"plan", {1000003u, 0u}}});
    tg::PickOptions pick;
    pick.grasp.min_angle = -M_PI / 4;
    pick.grasp.max_angle = M_PI / 4;
    pick.grasp.clearance = 0.02;
    EXPECT_EQ(
        tg::pick(*sim, "left_arm", "cup", pick, rng, [&] { return seeds.next("plan"); }).status,
        tg::ActionStatus::Done);
    return sim;
  };
  const auto free_sim = pickedCup(cupOnATable());
  const tg::PlanningContext held = tg::PlanningContext::observe(*free_sim);
  // The tool frame is at the cup's axis and its z axis points along the fingers: the wrist is
  // behind it, on the horizontal through the cup's centre.
  Eigen::Vector3d to_wrist = -held.toolPose(held.agent("left_arm"), held.state).linear().col(2);
  to_wrist.z() = 0.0;
  tg::Scene scene = cupOnATable();
  tg::Body ball;
  ball.name = "ball";
  ball.shape = tg::Shape::sphere(0.03);
  ball.pose.translation() = at + 0.12 * to_wrist.normalized();
  scene.fixed.push_back(ball);
  tg::HandOverOptions o;
  o.grasp.clearance = 0.02;
  const std::vector<double> turn_steps = o.turn_steps;
  for (bool turn_on : {false, true}) {
    SCOPED_TRACE(turn_on ? "turn on" : "the turn asked only");
    const auto sim = pickedCup(scene);
    ASSERT_EQ(sim->held("left_arm"), std::optional<std::string>("cup"));
    o.turn_steps = turn_on ? turn_steps : std::vector<double>{0.0};
    std::mt19937_64 rng(5);
    tg::SeedStream seeds(5, {{"plan", {1000003u, 0u}}});
    const tg::ActionResult r =
        tg::handOver(*sim, "left_arm", "right_arm", at, o, rng, [&] { return seeds.next("plan"); });
    if (!turn_on) {
      EXPECT_EQ(r.status, tg::ActionStatus::NoPlan) << tg::actionStatusName(r.status);
      EXPECT_EQ(sim->held("left_arm"), std::optional<std::string>("cup"));
      continue;
    }
    ASSERT_EQ(r.status, tg::ActionStatus::Done) << tg::actionStatusName(r.status);
    EXPECT_EQ(sim->held("right_arm"), std::optional<std::string>("cup"));
    const tg::ObjectState s = sim->objectStates().front();
    EXPECT_LT((s.pose.translation() - at).norm(), 0.05) << "taken where it was handed over";
  }
}

TEST(Pick, AnApproachInStepsKeepsTheToolOnItsLine) {
  auto robot = tg::loadRobot("baxter", tg::testing::robotsDir());
  const tg::Scene scene = cupOnATable();
  tg::PlanningContext ctx =
      tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), scene, robot->defaultState());
  const tg::Agent& agent = ctx.agent("left_arm");
  robot->setGripperOpening(agent, agent.spec.gripper->max_opening, ctx.state);
  tg::PickOptions o;
  o.grasp.clearance = 0.02;
  o.approach_step = 0.01;
  std::mt19937_64 rng(3);
  auto free_checker = ctx.checker({.without = "cup"});
  auto checker = ctx.checker();
  const int tool = ctx.toolLink(agent);
  int goals = 0;
  for (const tg::Grasp& g :
       tg::sideGrasps(ctx, scene.movable.front(), agent, rng, o.grasp, free_checker.get())) {
    const auto goal = tg::pickGoal(ctx, agent, g, o, *checker, rng);
    if (!goal) continue;
    ++goals;
    ASSERT_GE(goal->approach.size(), 10u) << "10 cm in 1 cm steps";
    EXPECT_EQ(goal->approach.back(), goal->at);
    const Eigen::Vector3d from = robot->linkPose(goal->path.back(), tool).translation();
    const Eigen::Vector3d to = robot->linkPose(goal->at, tool).translation();
    EXPECT_LT((from - g.pre_grasp.translation()).norm(), 1e-3);
    // Every step on the line (the IK's tolerance), clear of the table and the cup.
    Eigen::VectorXd previous = goal->path.back();
    for (const Eigen::VectorXd& q : goal->approach) {
      const Eigen::Vector3d p = robot->linkPose(q, tool).translation();
      const Eigen::Vector3d along = (to - from).normalized();
      EXPECT_LT((p - from - (p - from).dot(along) * along).norm(), 1e-3);
      EXPECT_TRUE(checker->isValid(q));
      EXPECT_TRUE(tg::movesToolStraight(*robot, tool, previous, q, 0.0025));
      previous = q;
    }
  }
  EXPECT_GT(goals, 0);
  // And the pick carried out through one.
  tg::Simulator sim(robot, Eigen::Isometry3d::Identity(), scene, robot->defaultState());
  sim.settle();
  tg::SeedStream seeds(3, {{"plan", {1000003u, 0u}}});
  ASSERT_EQ(tg::pick(sim, "left_arm", "cup", o, rng, [&] { return seeds.next("plan"); }).status,
            tg::ActionStatus::Done);
  EXPECT_EQ(sim.held("left_arm"), std::optional<std::string>("cup"));
}

// Obstacle identification's first step (free_grasp_angles.h): the clutter is ignored, and what
// decides an angle is a motion to its grasp.
TEST(FreeGraspAngles, IgnoreTheClutterAndKeepOnlyAnglesWithAMotion) {
  auto robot = tg::loadRobot("baxter", tg::testing::robotsDir());
  tg::Scene scene = cupOnATable();
  tg::PickOptions o;
  o.grasp.clearance = 0.02;
  o.grasp.angle_count = 9;
  o.approach_step = 0.01;
  const auto contextOf = [&](const tg::Scene& s) {
    return tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), s, robot->defaultState());
  };
  const tg::PlanningContext alone = contextOf(scene);
  const tg::Agent& agent = alone.agent("left_arm");
  const tg::FreeGraspAngles free = tg::freeGraspAngles(alone, agent, "cup", o, 7);
  ASSERT_FALSE(free.angles.empty());
  EXPECT_TRUE(std::is_sorted(free.angles.begin(), free.angles.end()));
  EXPECT_GE(free.plan_attempts, static_cast<int>(free.angles.size()));

  // Each feasible angle has an IK solution of its grasp (the motion adds to IK, never replaces it).
  tg::PlanningContext open = alone;
  robot->setGripperOpening(agent, agent.spec.gripper->max_opening, open.state);
  std::mt19937_64 rng(7);
  std::vector<double> with_ik;
  auto free_checker = open.checker({.without = "cup"});
  for (const tg::Grasp& g :
       tg::sideGrasps(open, scene.movable.front(), agent, rng, o.grasp, free_checker.get()))
    with_ik.push_back(g.angle);
  for (double a : free.angles)
    EXPECT_TRUE(std::any_of(with_ik.begin(), with_ik.end(), [&](double b) {
      return std::abs(a - b) < 1e-9;
    })) << a;

  // Neighbours close on every side: the same angles, though their grasps now meet them.
  tg::Scene cluttered = scene;
  for (int k = 0; k < 6; ++k) {
    const double phi = k * M_PI / 3;
    cluttered.movable.push_back(standing("n" + std::to_string(k), 0.018, 0.22,
                                         0.8 + 0.045 * std::cos(phi), 0.2 + 0.045 * std::sin(phi)));
  }
  tg::PlanningContext crowded = contextOf(cluttered);
  EXPECT_EQ(tg::freeGraspAngles(crowded, agent, "cup", o, 7).angles, free.angles);
  robot->setGripperOpening(agent, agent.spec.gripper->max_opening, crowded.state);
  auto crowded_checker = crowded.checker({.without = "cup"});
  EXPECT_LT(
      tg::sideGrasps(crowded, cluttered.movable.front(), agent, rng, o.grasp, crowded_checker.get())
          .size(),
      with_ik.size());

  // The same seed, the same answer; beyond the arm's reach, none and no OMPL attempt.
  EXPECT_EQ(tg::freeGraspAngles(alone, agent, "cup", o, 7).angles, free.angles);
  tg::Scene far = scene;
  far.movable.front().pose.translation().x() = 1.9;
  far.fixed.front().pose.translation().x() = 1.9;
  const tg::FreeGraspAngles none = tg::freeGraspAngles(contextOf(far), agent, "cup", o, 7);
  EXPECT_TRUE(none.angles.empty());
  EXPECT_EQ(none.plan_attempts, 0);
  EXPECT_THROW(tg::freeGraspAngles(alone, agent, "table", o, 7), tg::GeometryError);
}

TEST(SeedStream, MixedKeysAreAFunctionOfTheKeysOnly) {
  EXPECT_EQ(tg::SeedStream::mix({1, 0, 3, 2}), tg::SeedStream::mix({1, 0, 3, 2}));
  EXPECT_NE(tg::SeedStream::mix({1, 0, 3, 2}), tg::SeedStream::mix({1, 0, 3, 3}));
  EXPECT_NE(tg::SeedStream::mix({1, 0, 3, 2}), tg::SeedStream::mix({1, 0, 2, 3}));  // order
  EXPECT_NE(tg::SeedStream::mix({1, 0}), tg::SeedStream::mix({1, 0, 0}));
}

TEST(Place, AReleasePoseWhoseOpenedFingersTouchANeighbourIsRefused) {
  // A side grasp of a cup in front of Baxter's left arm; a neighbour beside the cup, on the
  // fingers' closing axis, clear of the closed fingers but where they open to.
  auto robot = tg::loadRobot("baxter", tg::testing::robotsDir());
  const tg::Scene scene = tableAt(0.85, 0.5);
  const tg::Body cup = standing("cup", 0.015, 0.2, 0.8, 0.2);
  const tg::PlanningContext free_table =
      tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), scene, robot->defaultState());
  const tg::Agent& agent = free_table.agent("left_arm");
  std::mt19937_64 rng(5);
  tg::GraspOptions grasp;
  grasp.min_angle = grasp.max_angle = 0.0;
  grasp.angle_count = 1;
  const std::vector<tg::Grasp> grasps = tg::sideGrasps(free_table, cup, agent, rng, grasp);
  ASSERT_FALSE(grasps.empty());
  const Eigen::Isometry3d tool = grasps.front().tool_pose;
  const Eigen::Vector3d closing = tool.linear() * agent.spec.gripper->closing_axis;

  // The hand closed (as when it holds the cup), a neighbour `gap` from the tool centre.
  auto clearWithNeighbourAt = [&](double gap, double clearance = 0.0) {
    tg::Scene with = scene;
    tg::Body neighbour;
    neighbour.name = "neighbour";
    neighbour.shape = tg::Shape::cylinder(0.012, 0.2);
    neighbour.pose.translation() = tool.translation() + gap * closing;
    neighbour.pose.translation().z() = 0.1;
    with.movable.push_back(neighbour);
    Eigen::VectorXd closed = robot->defaultState();
    robot->setGripperOpening(agent, 0.0, closed);
    const tg::PlanningContext context =
        tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), with, closed);
    auto checker = context.checker();
    auto open_checker = tg::neighbourClearance(context, clearance).checker();
    std::mt19937_64 ik_rng(7);
    return tg::fingersOpenClear(context, agent, *checker, *open_checker, tool, ik_rng);
  };
  EXPECT_FALSE(clearWithNeighbourAt(0.045)) << "the opened finger reaches the neighbour";
  EXPECT_FALSE(clearWithNeighbourAt(-0.045)) << "on the other finger's side too";
  EXPECT_TRUE(clearWithNeighbourAt(0.09)) << "a neighbour out of the fingers' reach";
  // The nearest neighbour (in 1 mm steps) the opened fingers miss: within 1 cm of them it is not
  // clear with the clearance the place keeps.
  double nearest_clear = 0.09;
  while (nearest_clear > 0.045 && clearWithNeighbourAt(nearest_clear - 0.001))
    nearest_clear -= 0.001;
  ASSERT_GT(nearest_clear, 0.046);
  EXPECT_FALSE(clearWithNeighbourAt(nearest_clear, 0.01)) << "a neighbour 1 mm from the finger";
  EXPECT_TRUE(clearWithNeighbourAt(nearest_clear + 0.012, 0.01)) << "and one beyond the clearance";
}

TEST(SeedStream, NamedStreamsShareOneCounter) {
  tg::SeedStream seeds(
      7, {{"place", {1000003u, 55711u}}, {"retreat", {1000003u, 99991u}}, {"spots", {31u, 0u}}});
  EXPECT_EQ(seeds.next("place"), 7u * 1000003u + 55711u);
  EXPECT_EQ(seeds.peek("retreat"), 7u * 1000003u + 99991u + 1u);
  EXPECT_EQ(seeds.next("retreat"), 7u * 1000003u + 99991u + 1u);
  EXPECT_EQ(seeds.count(), 2u);
  EXPECT_EQ(seeds.at("spots", 5), 7u * 31u + 5u);
  EXPECT_EQ(seeds.count(), 2u);
  EXPECT_THROW(seeds.next("pick"), std::invalid_argument);
}

TEST(Retreat, RisesStraightWhenTheWayBackAlongTheApproachIsBlocked) {
  // A Panda's side grasp of a cup, the fingers opened around it as at a release, and a post
  // standing beside the wrist: every back-off along the approach (the arm's joint-space line to
  // it) sweeps the wrist into the post, rising straight up does not.
  auto robot = tg::loadRobot("panda", tg::testing::robotsDir());
  tg::Scene scene = tableAt(0.55, 0.6);
  const tg::Body cup = standing("cup", 0.02, 0.2, 0.55, 0.0);
  scene.movable.push_back(cup);
  const Eigen::VectorXd ready = tg::testing::pandaReady(*robot);
  const tg::PlanningContext free_table =
      tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), scene, ready);
  const tg::Agent& agent = robot->agents().front();
  std::mt19937_64 rng(5);
  tg::GraspOptions grasp;
  grasp.min_angle = grasp.max_angle = 0.0;
  grasp.angle_count = 1;
  auto without_cup = free_table.checker({.without = "cup"});
  const std::vector<tg::Grasp> grasps =
      tg::sideGrasps(free_table, cup, agent, rng, grasp, without_cup.get());
  ASSERT_FALSE(grasps.empty());
  Eigen::VectorXd released = tg::withJoints(agent, ready, grasps.front().joints);
  robot->setGripperOpening(agent, agent.spec.gripper->max_opening, released);

  // The post 15 cm back along the approach from the cup and 8 cm to the side: level with the
  // wrist (panda_link7), 4 cm from its axis.
  const Eigen::Vector3d approach =
      free_table.toolPose(agent, released).linear() * agent.spec.gripper->approach_axis;
  const Eigen::Vector3d side = Eigen::Vector3d::UnitZ().cross(approach).normalized();
  const Eigen::Vector3d post_at = cup.pose.translation() - 0.15 * approach - 0.08 * side;
  scene.movable.push_back(standing("post", 0.015, 0.12, post_at.x(), post_at.y()));
  const tg::PlanningContext with_post =
      tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), scene, released);
  ASSERT_TRUE(with_post.checker()->isValid(released)) << "the post clear of the arm at the start";

  tg::Simulator sim(robot, Eigen::Isometry3d::Identity(), scene, released);
  sim.settle();
  const std::vector<tg::ObjectState> before = sim.objectStates();
  tg::SeedStream seeds(5, {{"plan", {1000003u, 0u}}});
  const tg::ActionResult r = tg::retreat(sim, agent.spec.name, tg::RetreatOptions{}, rng,
                                         [&] { return seeds.next("plan"); });
  ASSERT_EQ(r.status, tg::ActionStatus::Done);
  sim.settle();
  const std::vector<tg::ObjectState> after = sim.objectStates();
  ASSERT_EQ(after.size(), before.size());
  for (std::size_t i = 0; i < after.size(); ++i)
    EXPECT_LT((after[i].pose.translation() - before[i].pose.translation()).norm(), 0.002)
        << after[i].name << " left where it stood";
  const tg::PlanningContext now = tg::PlanningContext::observe(sim, tg::CollisionBackend::Fcl);
  const Eigen::Vector3d from = free_table.toolPose(agent, released).translation();
  const Eigen::Vector3d to = now.toolPose(agent, sim.robotState()).translation();
  EXPECT_GT(to.z() - from.z(), 0.02) << "the tool rose";
  EXPECT_LT((to - from).head<2>().norm(), 0.01) << "straight up";
  EXPECT_TRUE(now.checker()->isValid(sim.robotState())) << "and ended clear of everything";
}

TEST(PushBySweep, ANeighbourCloseBehindLeavesThePushAwayFromItFree) {
  // A wide cylinder before Baxter's left arm and a low puck close behind it and to the far side,
  // nearer than the path clearance: every push towards the puck meets it, a push away from it
  // only leaves it further behind, with room for the hand beside it.
  auto robot = tg::loadRobot("baxter", tg::testing::robotsDir());
  tg::Scene scene = tableAt(0.85, 0.5);
  tg::Region top;
  top.name = "table_top";
  top.size = Eigen::Vector2d(0.5, 1.0);
  top.pose.translation() = Eigen::Vector3d(0.85, 0.0, 0.0);
  scene.regions.push_back(top);
  const Eigen::Vector2d wide_at(0.8, 0.2), puck_at(0.84, 0.228);
  scene.movable.push_back(standing("wide", 0.025, 0.2, wide_at.x(), wide_at.y()));
  scene.movable.push_back(standing("puck", 0.015, 0.03, puck_at.x(), puck_at.y()));
  const tg::PushOptions options;
  ASSERT_LT((puck_at - wide_at).norm() - 0.025 - 0.015, options.clearance);
  const tg::PlanningContext context =
      tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), scene, robot->defaultState());
  std::mt19937_64 rng(3);
  const std::vector<tg::PushMotion> pushes = tg::planPushes(
      context, robot->agent("left_arm"), "wide", {}, [](const tg::Scene&) { return false; }, rng,
      options);
  ASSERT_FALSE(pushes.empty());
  for (const tg::PushMotion& m : pushes) {
    const Eigen::Vector2d end = wide_at + m.distance * m.direction;
    EXPECT_GT((end - puck_at).norm(), (wide_at - puck_at).norm()) << "away from the puck";
  }
}
