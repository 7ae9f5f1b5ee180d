// Motion planning: RRTConnect success over fixed seeds on a fixed 20-object scene, path validity,
// pose goals through IK, statuses, planner selection, the other arm as an obstacle, the run's
// deadline.
#include <gtest/gtest.h>

#include "planning_fixture.h"
#include "tamp/geometry/collision/fcl/fcl_collision_checker.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/planning/motion_planner.h"
#include "tamp/geometry/planning/planning_context.h"

namespace tg = tamp::geometry;
using tg::testing::pandaReady;
using tg::testing::pandaTableOptions;
using tg::testing::randomValidState;
using tg::testing::robotsDir;

namespace {

class PandaPlanning : public ::testing::Test {
 protected:
  void SetUp() override {
    robot_ = tg::loadRobot("panda", robotsDir());
    scene_ = tg::generateTableScene(pandaTableOptions(20, 42));
    world_ = tg::CollisionWorld::fromScene(robot_, Eigen::Isometry3d::Identity(), scene_);
    checker_ = tg::makeCollisionChecker(world_);
  }

  // Every path state valid and every edge valid when re-checked at 1 cm steps.
  void expectValidPath(const tg::PlanResult& r, const Eigen::VectorXd& start) {
    ASSERT_GE(r.path.size(), 2u);
    EXPECT_TRUE(r.path.front().isApprox(start));
    for (std::size_t k = 0; k + 1 < r.path.size(); ++k) {
      const Eigen::VectorXd& a = r.path[k];
      const Eigen::VectorXd& b = r.path[k + 1];
      const int steps = 1 + static_cast<int>((b - a).norm() / 0.01);
      for (int s = 0; s <= steps; ++s) {
        const Eigen::VectorXd q = a + (b - a) * (static_cast<double>(s) / steps);
        ASSERT_TRUE(robot_->withinLimits(q, 1e-9));
        ASSERT_TRUE(checker_->isValid(q)) << "edge " << k << " step " << s;
      }
    }
  }

  std::shared_ptr<const tg::RobotModel> robot_;
  tg::Scene scene_;
  tg::CollisionWorld world_;
  std::unique_ptr<tg::CollisionChecker> checker_;
  tg::PlanResult plan(const tg::PlanRequest& req) {
    tg::MotionPlanner planner(robot_, Eigen::Isometry3d::Identity(), *checker_);
    return planner.plan(req);
  }
};

}  // namespace

TEST_F(PandaPlanning, RrtConnectSolvesAtLeast95PercentOf50SeededQueries) {
  tg::MotionPlanner planner(robot_, Eigen::Isometry3d::Identity(), *checker_);
  std::mt19937_64 rng(123);
  int solved = 0;
  std::uint64_t checks = 0;
  for (int i = 0; i < 50; ++i) {
    tg::PlanRequest req;
    req.agent = "arm";
    req.start = randomValidState(*robot_, *checker_, rng, robot_->defaultState());
    const Eigen::VectorXd goal = randomValidState(*robot_, *checker_, rng, robot_->defaultState());
    req.goal_joints = goal.head(7);
    req.seed = static_cast<std::uint64_t>(i);
    req.time_limit = 1.0;
    const tg::PlanResult r = planner.plan(req);
    if (!r.solved()) continue;
    ++solved;
    checks += r.collision_checks;
    EXPECT_TRUE(r.path.back().head(7).isApprox(goal.head(7), 1e-9));
    EXPECT_GT(r.collision_checks, 0u);
    if (i < 10) expectValidPath(r, req.start);
  }
  EXPECT_GE(solved, 48);  // 95% of 50 is 47.5
  std::cout << "[ info ] solved " << solved << "/50, " << checks / std::max(solved, 1)
            << " collision checks per solved query\n";
}

TEST_F(PandaPlanning, ASeedGivesThePathWhateverWasPlannedBefore) {
  // RRT's goal bias and RRTConnect's goal sampling draw from the planner's own generator, which
  // OMPL seeds from a process-wide sequence: seeded by the request instead, a query's path does
  // not depend on how many planners the process made before it.
  std::mt19937_64 rng(7);
  tg::PlanRequest req;
  req.agent = "arm";
  req.start = randomValidState(*robot_, *checker_, rng, robot_->defaultState());
  req.goal_joints = randomValidState(*robot_, *checker_, rng, robot_->defaultState()).head(7);
  req.time_limit = 5.0;
  req.seed = 11;
  for (const std::string name : {"RRT", "RRTConnect"}) {
    SCOPED_TRACE(name);
    req.planner = name;
    tg::MotionPlanner planner(robot_, Eigen::Isometry3d::Identity(), *checker_);
    const tg::PlanResult first = planner.plan(req);
    ASSERT_TRUE(first.solved());
    tg::PlanRequest other = req;
    other.seed = 12;
    for (int i = 0; i < 3; ++i) planner.plan(other);  // OMPL makes (and seeds) other planners
    const tg::PlanResult again = planner.plan(req);
    ASSERT_TRUE(again.solved());
    ASSERT_EQ(again.path.size(), first.path.size());
    for (std::size_t k = 0; k < first.path.size(); ++k)
      EXPECT_TRUE(again.path[k].isApprox(first.path[k], 1e-12)) << "state " << k;
  }
}

TEST_F(PandaPlanning, ARequestPastTheRunsDeadlineEndsTimeoutWithoutPlanning) {
  std::mt19937_64 rng(7);
  tg::PlanRequest req;
  req.agent = "arm";
  req.start = randomValidState(*robot_, *checker_, rng, robot_->defaultState());
  req.goal_joints = randomValidState(*robot_, *checker_, rng, robot_->defaultState()).head(7);
  req.time_limit = 5.0;
  req.seed = 11;
  ASSERT_TRUE(plan(req).solved());  // the same query without a deadline
  req.deadline = tamp::Deadline::in(1e-9);
  const tg::PlanResult late = plan(req);
  EXPECT_EQ(late.status, tg::PlanStatus::Timeout);
  EXPECT_TRUE(late.path.empty());
  EXPECT_EQ(late.planning_time, 0.0);  // OMPL was not started
  EXPECT_EQ(late.goal_configurations, 0);
}

TEST_F(PandaPlanning, GoalStatesSayWhichOneThePathReached) {
  std::mt19937_64 rng(9);
  tg::PlanRequest req;
  req.agent = "arm";
  req.start = randomValidState(*robot_, *checker_, rng, robot_->defaultState());
  Eigen::VectorXd invalid = Eigen::VectorXd::Constant(7, 100.0);  // outside the joint limits
  const Eigen::VectorXd valid =
      randomValidState(*robot_, *checker_, rng, robot_->defaultState()).head(7);
  req.goal_states = {invalid, valid};
  const tg::PlanResult r = plan(req);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.goal_state, 1);
  EXPECT_TRUE(r.path.back().head(7).isApprox(valid, 1e-6));
  req.goal_states = {invalid};
  EXPECT_EQ(plan(req).status, tg::PlanStatus::InvalidGoal);
}

TEST_F(PandaPlanning, PoseGoalReachedThroughIk) {
  tg::MotionPlanner planner(robot_, Eigen::Isometry3d::Identity(), *checker_);
  tg::PlanRequest req;
  req.agent = "arm";
  req.start = pandaReady(*robot_);
  ASSERT_TRUE(checker_->isValid(req.start));
  // 25 cm above the table, in front, gripper pointing down.
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.translation() = Eigen::Vector3d(0.45, 0.1, 0.25);
  pose.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  req.goal_poses = {pose};
  req.simplify = true;
  const tg::PlanResult r = planner.plan(req);
  ASSERT_EQ(r.status, tg::PlanStatus::Solved) << tg::planStatusName(r.status);
  EXPECT_GE(r.goal_configurations, 1);
  const Eigen::Isometry3d reached =
      robot_->linkPose(r.path.back(), *robot_->linkIndex("panda_hand_tcp"));
  EXPECT_LT((reached.translation() - pose.translation()).norm(), 1e-3);
  EXPECT_LT(Eigen::AngleAxisd(reached.linear().transpose() * pose.linear()).angle(), 1e-2);
  expectValidPath(r, req.start);
}

TEST_F(PandaPlanning, StatusesForBadQueries) {
  tg::MotionPlanner planner(robot_, Eigen::Isometry3d::Identity(), *checker_);
  tg::PlanRequest req;
  req.agent = "arm";
  req.start = pandaReady(*robot_);
  Eigen::Isometry3d far = Eigen::Isometry3d::Identity();
  far.translation() = Eigen::Vector3d(2.0, 0, 0.3);
  req.goal_poses = {far};
  EXPECT_EQ(planner.plan(req).status, tg::PlanStatus::NoIkSolution);
  req.goal_poses.clear();
  Eigen::VectorXd into_table = req.start;
  into_table[1] = 1.7;
  into_table[3] = -0.5;
  ASSERT_FALSE(checker_->isValid(into_table));
  req.goal_joints = into_table.head(7);
  EXPECT_EQ(planner.plan(req).status, tg::PlanStatus::InvalidGoal);
  req.goal_joints = pandaReady(*robot_).head(7);
  req.start = into_table;
  EXPECT_EQ(planner.plan(req).status, tg::PlanStatus::InvalidStart);
  req.start = pandaReady(*robot_);
  req.planner = "NoSuchPlanner";
  EXPECT_THROW(planner.plan(req), tg::GeometryError);
  req.planner = "RRTConnect";
  req.planner_params = {{"no_such_param", "1"}};
  EXPECT_THROW(planner.plan(req), tg::GeometryError);
  req.planner_params.clear();
  req.agent = "left_arm";
  EXPECT_THROW(planner.plan(req), tg::GeometryError);
}

TEST_F(PandaPlanning, EveryNamedPlannerSolvesAnEasyQuery) {
  tg::MotionPlanner planner(robot_, Eigen::Isometry3d::Identity(), *checker_);
  Eigen::VectorXd goal = pandaReady(*robot_);
  goal[0] = 0.8;
  ASSERT_TRUE(checker_->isValid(goal));
  for (const std::string name : {"RRTConnect", "RRT", "BiTRRT", "KPIECE1"}) {
    tg::PlanRequest req;
    req.agent = "arm";
    req.start = pandaReady(*robot_);
    req.goal_joints = goal.head(7);
    req.planner = name;
    req.planner_params = name == "RRT" ? std::map<std::string, std::string>{{"goal_bias", "0.2"}}
                                       : std::map<std::string, std::string>{};
    const tg::PlanResult r = planner.plan(req);
    EXPECT_TRUE(r.solved()) << name;
    if (r.solved()) expectValidPath(r, req.start);
  }
}

TEST(DualArmPlanning, OtherArmIsAnObstacleAtItsConfiguration) {
  auto robot = tg::loadRobot("baxter", robotsDir());
  const tg::Scene empty;
  const tg::CollisionWorld world =
      tg::CollisionWorld::fromScene(robot, Eigen::Isometry3d::Identity(), empty);
  tg::FclCollisionChecker checker(world);
  const tg::Agent& left = robot->agent("left_arm");
  const tg::Agent& right = robot->agent("right_arm");
  // Find (seeded) a left-arm configuration that is free alone but hits the right arm at R.
  std::mt19937_64 rng(5);
  Eigen::VectorXd with_right;
  Eigen::VectorXd right_away = robot->defaultState();
  bool found = false;
  for (int t = 0; t < 20000 && !found; ++t) {
    Eigen::VectorXd q = robot->defaultState();
    for (const tg::Agent* a : {&left, &right})
      for (int v : a->variables)
        q[v] =
            std::uniform_real_distribution<double>(robot->lowerLimit(v), robot->upperLimit(v))(rng);
    Eigen::VectorXd q_left_only = right_away;
    for (int v : left.variables) q_left_only[v] = q[v];
    Eigen::VectorXd q_right_only = right_away;
    for (int v : right.variables) q_right_only[v] = q[v];
    if (checker.isValid(q) || !checker.isValid(q_left_only) || !checker.isValid(q_right_only))
      continue;
    bool left_right = false;
    for (const auto& [a, b] : checker.collidingPairs(q))
      left_right |= (a.rfind("left_", 0) == 0) != (b.rfind("left_", 0) == 0);
    if (!left_right) continue;
    with_right = q;
    found = true;
  }
  ASSERT_TRUE(found);
  tg::MotionPlanner planner(robot, Eigen::Isometry3d::Identity(), checker);
  tg::PlanRequest req;
  req.agent = "left_arm";
  req.goal_joints = tg::jointsOf(left, with_right);
  req.start = robot->defaultState();
  for (int v : right.variables) req.start[v] = with_right[v];  // right arm where it blocks
  EXPECT_EQ(planner.plan(req).status, tg::PlanStatus::InvalidGoal);
  req.start = right_away;  // right arm out of the way: the same goal is fine
  const tg::PlanResult r = planner.plan(req);
  EXPECT_TRUE(r.solved()) << tg::planStatusName(r.status);
  for (const Eigen::VectorXd& q : r.path)
    for (int v : right.variables) EXPECT_EQ(q[v], right_away[v]);  // only the left arm moved
}

namespace {

// The scene's checker, plus a contact narrower than the planner's joint-space step: a ball of
// `radius` rad about `centre` (the arm's joints), as a slender neighbour is for a long edge at the
// end of a long arm.
class NarrowContact final : public tg::CollisionChecker {
 public:
  NarrowContact(const tg::CollisionChecker& inner, const tg::Agent& arm, Eigen::VectorXd centre,
                double radius)
      : inner_(inner.clone()), arm_(arm), centre_(std::move(centre)), radius_(radius) {}
  bool isValid(const Eigen::VectorXd& state) override {
    ++checks_;
    return (tg::jointsOf(arm_, state) - centre_).norm() > radius_ && inner_->isValid(state);
  }
  std::vector<std::pair<std::string, std::string>> collidingPairs(
      const Eigen::VectorXd& state) override {
    return isValid(state) ? inner_->collidingPairs(state)
                          : std::vector<std::pair<std::string, std::string>>{{"arm", "slender"}};
  }
  std::unique_ptr<tg::CollisionChecker> clone() const override {
    return std::make_unique<NarrowContact>(*inner_, arm_, centre_, radius_);
  }
  std::string_view backendName() const override { return "narrow-contact"; }

 private:
  std::unique_ptr<tg::CollisionChecker> inner_;
  const tg::Agent& arm_;
  Eigen::VectorXd centre_;
  double radius_;
};

}  // namespace

TEST(EdgeChecks, BoundTheDisplacementOfTheArmsFarthestPoint) {
  const Eigen::VectorXd lever = (Eigen::VectorXd(3) << 1.2, 0.6, 0.3).finished();
  const Eigen::VectorXd a = Eigen::VectorXd::Zero(3);
  // 0.5 rad of the first joint sweeps a point 1.2 m out by 0.6 m: 60 steps of 1 cm.
  EXPECT_EQ(tg::edgeChecks(a, (Eigen::VectorXd(3) << 0.5, 0, 0).finished(), lever, 0.01), 60);
  EXPECT_EQ(tg::edgeChecks(a, (Eigen::VectorXd(3) << 0, 0, -0.5).finished(), lever, 0.01), 15);
  EXPECT_EQ(tg::edgeChecks(a, a, lever, 0.01), 1);
}

TEST(EdgeChecks, ASegmentASkillExecutesUnplannedIsCheckedInTheSameSteps) {
  // A retreat's back-off is one joint-space line executed without a planner: segmentValid
  // checks it as the planner checks its edges, so a contact between its ends is seen.
  const auto robot = tg::loadRobot("panda", robotsDir());
  const tg::Agent& arm = robot->agents().front();
  const tg::CollisionWorld world =
      tg::CollisionWorld::fromScene(robot, Eigen::Isometry3d::Identity(), tg::Scene{});
  const auto free = tg::makeCollisionChecker(world);
  Eigen::VectorXd from = pandaReady(*robot);
  from[arm.variables[3]] = -1.0;  // the arm stretched out
  Eigen::VectorXd to = from;
  to[arm.variables[0]] += 0.3;
  Eigen::VectorXd centre = tg::jointsOf(arm, from);
  centre[0] += 0.125;
  NarrowContact checker(*free, arm, centre, 0.005);
  ASSERT_TRUE(checker.isValid(from));
  ASSERT_TRUE(checker.isValid(to));
  EXPECT_FALSE(tg::segmentValid(*robot, arm, checker, from, to)) << "1 cm steps meet the contact";
  EXPECT_TRUE(tg::segmentValid(*robot, arm, checker, from, to, 1e3)) << "one step sees the ends";
  Eigen::VectorXd short_of = from;
  short_of[arm.variables[0]] += 0.1;
  EXPECT_TRUE(tg::segmentValid(*robot, arm, checker, from, short_of));
}

TEST(EdgeChecks, ASolutionThatStepsOverANarrowContactIsPlannedAgainAroundIt) {
  // A free scene and a straight 1 rad move of the first joint, which RRT takes in one edge. The
  // contact (1 cm across in joint space) lies between two of OMPL's checks 0.05 rad apart, where
  // the hand 0.6 m out moves 3 cm per check: without the displacement bound the path crosses it.
  const auto robot = tg::loadRobot("panda", robotsDir());
  const tg::Agent& arm = robot->agents().front();
  const tg::CollisionWorld world =
      tg::CollisionWorld::fromScene(robot, Eigen::Isometry3d::Identity(), tg::Scene{});
  const auto free = tg::makeCollisionChecker(world);
  Eigen::VectorXd start = pandaReady(*robot);
  start[arm.variables[3]] = -1.0;  // the arm stretched out
  Eigen::VectorXd goal = tg::jointsOf(arm, start);
  goal[0] += 1.0;
  Eigen::VectorXd centre = tg::jointsOf(arm, start);
  centre[0] += 0.525;
  const NarrowContact checker(*free, arm, centre, 0.005);

  tg::PlanRequest req;
  req.agent = arm.spec.name;
  req.start = start;
  req.goal_joints = goal;
  req.planner = "RRT";
  // Steps of 0.3 rad, half of them towards the goal: the line from the start, whose edge from
  // 0.3 to 0.6 rad is checked at 0.50 and 0.55 rad.
  req.planner_params = {{"range", "0.3"}, {"goal_bias", "0.5"}};
  req.seed = 3;
  auto crosses = [&](const tg::PlanResult& r) {
    NarrowContact check(*free, arm, centre, 0.005);
    for (std::size_t k = 0; k + 1 < r.path.size(); ++k)
      for (int s = 0; s <= 2000; ++s)
        if (!check.isValid(r.path[k] + (r.path[k + 1] - r.path[k]) * (s / 2000.0))) return true;
    return false;
  };
  tg::MotionPlannerOptions unbounded;
  unbounded.max_displacement = 1e3;
  const tg::PlanResult coarse =
      tg::MotionPlanner(robot, Eigen::Isometry3d::Identity(), checker, unbounded).plan(req);
  ASSERT_TRUE(coarse.solved());
  EXPECT_TRUE(crosses(coarse));  // what the bound is for
  EXPECT_EQ(coarse.replanned_bounded, 0);

  const tg::PlanResult r =
      tg::MotionPlanner(robot, Eigen::Isometry3d::Identity(), checker).plan(req);
  ASSERT_TRUE(r.solved());
  EXPECT_EQ(r.replanned_bounded, 1);
  EXPECT_FALSE(crosses(r));
}
