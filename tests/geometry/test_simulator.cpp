// The simulated world: settling, pick and place, push, drops, and conservation (every object
// accounted for, identities preserved); the seeded failure model.
#include <gtest/gtest.h>

#include <optional>
#include <random>
#include <set>

#include "planning_fixture.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/robot/kinematic_chain.h"
#include "tamp/geometry/simulation/action_executor.h"
#include "tamp/geometry/simulation/action_failures.h"
#include "tamp/geometry/simulation/scene_perception.h"
#include "tamp/geometry/simulation/simulator.h"

namespace tg = tamp::geometry;

namespace {

constexpr double kTop = 0.0;  // table top height of the fixture's table

tg::Body cylinderOnTable(const std::string& name, double x, double y, double r = 0.03,
                         double h = 0.12) {
  tg::Body b;
  b.name = name;
  b.shape = tg::Shape::cylinder(r, h);
  b.pose.translation() = Eigen::Vector3d(x, y, kTop + h / 2);
  return b;
}

class PandaWorld : public ::testing::Test {
 protected:
  void SetUp() override {
    robot_ = tg::loadRobot("panda", tg::testing::robotsDir());
    tg::TableSceneOptions o = tg::testing::pandaTableOptions(0, 1);
    scene_ = tg::generateTableScene(o);  // the table only
    ready_ = tg::testing::pandaReady(*robot_);
  }

  // Arm joints for a tool pose (world = robot frame here), seeded from `near`.
  Eigen::VectorXd ik(const Eigen::Isometry3d& pose, const Eigen::VectorXd& near, double opening) {
    const tg::Agent& arm = robot_->agent("arm");
    std::mt19937_64 rng(3);
    Eigen::VectorXd seed = near.head(7);
    const tg::IkResult r = arm.chain->inverse(pose, seed, rng);
    EXPECT_TRUE(r.solution.has_value());
    Eigen::VectorXd q = near;
    if (r.solution) q.head(7) = *r.solution;
    robot_->setGripperOpening(arm, opening, q);
    return q;
  }

  static void expectAllAccountedFor(const tg::Simulator& sim, const tg::Scene& original) {
    const auto states = sim.objectStates();
    ASSERT_EQ(states.size(), original.movable.size());
    std::set<std::string> names;
    for (std::size_t i = 0; i < states.size(); ++i) {
      EXPECT_EQ(states[i].name, original.movable[i].name);
      names.insert(states[i].name);
      EXPECT_TRUE(states[i].pose.translation().allFinite());
    }
    EXPECT_EQ(names.size(), original.movable.size());
  }

  std::shared_ptr<const tg::RobotModel> robot_;
  tg::Scene scene_;
  Eigen::VectorXd ready_;
};

}  // namespace

TEST_F(PandaWorld, OnlyAnApproachInTheGraspsIkBranchMovesTheToolStraight) {
  // The executor's approach to a grasp is one unchecked joint-space segment from the pre-grasp.
  // From a pre-grasp in the grasp's branch the tool goes straight in; from another IK solution
  // of the same pre-grasp pose it swings around (what knocked objects away on the Baxter).
  const tg::Agent& arm = robot_->agent("arm");
  const int tool = *robot_->linkIndex(arm.spec.gripper->tool_link);
  const Eigen::Isometry3d grasp = robot_->linkPose(ready_, tool);
  Eigen::Isometry3d pre = grasp;
  pre.translation() -= 0.10 * (grasp.linear() * arm.spec.gripper->approach_axis);
  const Eigen::VectorXd near = ik(pre, ready_, 0.0);
  ASSERT_LT((robot_->linkPose(near, tool).translation() - pre.translation()).norm(), 1e-3);
  EXPECT_TRUE(tg::movesToolStraight(*robot_, tool, near, ready_));

  std::mt19937_64 rng(11);
  std::optional<Eigen::VectorXd> far;
  for (int t = 0; t < 200 && !far; ++t) {
    Eigen::VectorXd seed(7);
    for (int i = 0; i < 7; ++i)
      seed[i] =
          std::uniform_real_distribution<double>(arm.chain->lower()[i], arm.chain->upper()[i])(rng);
    tg::IkOptions one;
    one.max_attempts = 1;
    const tg::IkResult r = arm.chain->inverse(pre, seed, rng, one);
    if (r.solution && (*r.solution - near.head(7)).cwiseAbs().maxCoeff() > 1.5) {
      far = ready_;
      far->head(7) = *r.solution;
    }
  }
  ASSERT_TRUE(far.has_value()) << "no second IK branch for the pre-grasp";
  EXPECT_LT((robot_->linkPose(*far, tool).translation() - pre.translation()).norm(), 1e-3);
  EXPECT_FALSE(tg::movesToolStraight(*robot_, tool, *far, ready_));
}

TEST_F(PandaWorld, ObjectsAtRestStayPut) {
  for (int i = 0; i < 6; ++i)
    scene_.movable.push_back(cylinderOnTable("c" + std::to_string(i), 0.4 + 0.08 * i, -0.3));
  tg::Simulator sim(robot_, Eigen::Isometry3d::Identity(), scene_, ready_);
  sim.step(240);
  expectAllAccountedFor(sim, scene_);
  for (const tg::ObjectState& s : sim.objectStates()) {
    EXPECT_EQ(s.location, tg::ObjectLocation::OnFixedBody) << s.name;
    EXPECT_EQ(s.support, "table");
    EXPECT_LT((s.pose.translation() - scene_.findBody(s.name)->pose.translation()).norm(), 0.005)
        << s.name;
  }
}

// Clutter as the domains build it: cylinders 2.5-3.5 cm in radius, 16 cm tall, and boxes, a few
// cm apart, so that the group is one Bullet island. The hand passes back and forth 3 cm above it,
// touching nothing, which keeps the island awake as a robot working nearby does: 40 passes (over
// 20 s simulated) must move none of them by 0.2 mm with steady contacts (with Bullet's defaults
// they crept up to 10 mm; with steady contacts 0.05 mm before its multi-point contacts, 0.12 mm
// with them). Then the hand sweeps a lone cylinder beside them: what the arm
// touches still moves.
TEST_F(PandaWorld, UntouchedObjectsStayPutOverManyPassesAndAPushedOneMoves) {
  int n = 0;
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      const double x = 0.45 + 0.075 * i, y = -0.075 + 0.075 * j;
      if ((i + j) % 4 == 1) {
        tg::Body b;
        b.name = "box" + std::to_string(n++);
        b.shape = tg::Shape::box(0.05, 0.06, 0.12);
        b.pose.translation() = Eigen::Vector3d(x, y, kTop + 0.06);
        scene_.movable.push_back(b);
      } else {
        scene_.movable.push_back(cylinderOnTable("c" + std::to_string(n++), x, y,
                                                 0.025 + 0.005 * ((i + 2 * j) % 3), 0.16));
      }
    }
  scene_.movable.push_back(cylinderOnTable("lone", 0.5, 0.4, 0.03, 0.16));  // last: the pushed one
  tg::SimulatorOptions options;
  options.steady_contacts = true;
  tg::Simulator sim(robot_, Eigen::Isometry3d::Identity(), scene_, ready_, options);
  sim.settle();
  const std::vector<tg::ObjectState> before = sim.objectStates();
  Eigen::Isometry3d hover = Eigen::Isometry3d::Identity();
  hover.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  hover.translation() = Eigen::Vector3d(0.525, -0.04, kTop + 0.19);
  Eigen::Isometry3d across = hover;
  across.translation().y() = 0.04;
  const Eigen::VectorXd q_hover = ik(hover, ready_, 0.0);
  const Eigen::VectorXd q_across = ik(across, q_hover, 0.0);
  const std::uint64_t start = sim.stepCount();
  for (int pass = 0; pass < 40; ++pass) sim.executePath({q_hover, q_across}, 0.25);
  ASSERT_GT(sim.stepCount() - start, 4800u) << "at least 20 s simulated";
  const std::vector<tg::ObjectState> after = sim.objectStates();
  for (std::size_t m = 0; m + 1 < after.size(); ++m) {
    EXPECT_EQ(after[m].location, tg::ObjectLocation::OnFixedBody) << after[m].name;
    EXPECT_LT((after[m].pose.translation() - before[m].pose.translation()).norm(), 2e-4)
        << after[m].name << " moved untouched";
  }
  // The sweep: fingers closed, the hand pointing down at 6 cm, along +y through the lone one.
  Eigen::Isometry3d from = hover;
  from.translation() = Eigen::Vector3d(0.5, 0.25, kTop + 0.06);
  Eigen::Isometry3d above = from;
  above.translation().z() = kTop + 0.3;
  std::vector<Eigen::VectorXd> sweep{ik(above, q_across, 0.0)};
  sweep.push_back(ik(from, sweep.back(), 0.0));
  for (int i = 1; i <= 10; ++i) {  // Cartesian steps so that the hand stays low
    Eigen::Isometry3d p = from;
    p.translation().y() += 0.03 * i;
    sweep.push_back(ik(p, sweep.back(), 0.0));
  }
  sim.executePath(sweep, 0.25);
  sim.settle();
  const tg::ObjectState pushed = sim.objectStates().back();
  EXPECT_GT(pushed.pose.translation().y() - before.back().pose.translation().y(), 0.02)
      << "pushed along +y";
}

TEST_F(PandaWorld, PickAndPlaceMovesTheObjectAndNothingElse) {
  scene_.movable.push_back(cylinderOnTable("cup", 0.5, 0.0));
  scene_.movable.push_back(cylinderOnTable("bystander", 0.5, 0.35));
  tg::Simulator sim(robot_, Eigen::Isometry3d::Identity(), scene_, ready_);
  const tg::Agent& arm = robot_->agent("arm");
  tg::Grasp g;
  tg::GraspOptions opt;
  ASSERT_TRUE(tg::sideGraspPose(scene_.movable[0], arm, Eigen::Vector3d::Zero(), 0.0, opt, g));
  const Eigen::VectorXd pre = ik(g.pre_grasp, ready_, g.opening + 0.01);
  const Eigen::VectorXd at = ik(g.tool_pose, pre, g.opening + 0.01);
  sim.executePath({pre, at});
  ASSERT_TRUE(sim.grasp("arm", "cup"));
  Eigen::VectorXd closed = at;
  robot_->setGripperOpening(arm, g.opening - 0.01, closed);
  Eigen::Isometry3d lift = g.tool_pose;
  lift.translation().z() += 0.15;
  Eigen::Isometry3d over = lift;
  over.translation().y() -= 0.25;
  Eigen::Isometry3d down = over;
  down.translation().z() -= 0.15 - 0.002;  // 2 mm above the table
  const Eigen::VectorXd q_lift = ik(lift, at, g.opening - 0.01);
  const Eigen::VectorXd q_over = ik(over, q_lift, g.opening - 0.01);
  const Eigen::VectorXd q_down = ik(down, q_over, g.opening - 0.01);
  sim.executePath({closed, q_lift, q_over, q_down});
  EXPECT_EQ(sim.objectStates()[0].location, tg::ObjectLocation::InGripper);
  ASSERT_TRUE(sim.release("arm"));
  Eigen::VectorXd open = q_down;
  robot_->setGripperOpening(arm, g.opening + 0.01, open);
  Eigen::Isometry3d back = down;
  back.translation() -= 0.12 * (g.tool_pose.linear() * Eigen::Vector3d::UnitZ());  // retreat
  sim.executePath({open, ik(back, open, g.opening + 0.01)});
  sim.settle();
  expectAllAccountedFor(sim, scene_);
  const auto states = sim.objectStates();
  EXPECT_EQ(states[0].location, tg::ObjectLocation::OnFixedBody);
  EXPECT_LT((states[0].pose.translation().head<2>() - Eigen::Vector2d(0.5, -0.25)).norm(), 0.02);
  EXPECT_GT(std::abs((states[0].pose.linear() * Eigen::Vector3d::UnitZ()).z()), 0.99) << "upright";
  EXPECT_LT((states[1].pose.translation() - scene_.movable[1].pose.translation()).norm(), 0.005);
  EXPECT_FALSE(sim.held("arm").has_value());
}

TEST_F(PandaWorld, GraspNeedsTheToolAtTheObject) {
  scene_.movable.push_back(cylinderOnTable("cup", 0.5, 0.0));
  tg::Simulator sim(robot_, Eigen::Isometry3d::Identity(), scene_, ready_);
  EXPECT_FALSE(sim.grasp("arm", "cup"));  // the hand is far away
  EXPECT_FALSE(sim.release("arm"));
  EXPECT_THROW(sim.grasp("arm", "nothing"), tamp::geometry::GeometryError);
}

TEST_F(PandaWorld, ArmPushesAnObjectByContact) {
  scene_.movable.push_back(cylinderOnTable("big", 0.5, 0.0, 0.045, 0.15));
  tg::Simulator sim(robot_, Eigen::Isometry3d::Identity(), scene_, ready_);
  // Hand pointing down, fingers closed, sweeping along +y through the object's place at z 0.06.
  Eigen::Isometry3d from = Eigen::Isometry3d::Identity();
  from.linear() = Eigen::AngleAxisd(M_PI, Eigen::Vector3d::UnitX()).toRotationMatrix();
  from.translation() = Eigen::Vector3d(0.5, -0.2, 0.06);
  Eigen::Isometry3d to = from;
  to.translation().y() = 0.1;
  Eigen::Isometry3d above = from;
  above.translation().z() = 0.3;
  const Eigen::VectorXd q_above = ik(above, ready_, 0.0);
  const Eigen::VectorXd q_from = ik(from, q_above, 0.0);
  std::vector<Eigen::VectorXd> sweep{q_above, q_from};
  Eigen::VectorXd q = q_from;
  for (int i = 1; i <= 10; ++i) {  // Cartesian steps so the hand stays low
    Eigen::Isometry3d p = from;
    p.translation().y() += 0.03 * i;
    q = ik(p, q, 0.0);
    sweep.push_back(q);
  }
  sim.executePath(sweep);
  sim.settle();
  expectAllAccountedFor(sim, scene_);
  const tg::ObjectState s = sim.objectStates()[0];
  EXPECT_GT(s.pose.translation().y() - 0.0, 0.02) << "pushed along +y";
  EXPECT_NE(s.location, tg::ObjectLocation::InGripper);
}

TEST_F(PandaWorld, ASlowerPathTakesMoreStepsToTheSameState) {
  tg::Simulator fast(robot_, Eigen::Isometry3d::Identity(), scene_, ready_);
  tg::Simulator slow(robot_, Eigen::Isometry3d::Identity(), scene_, ready_);
  Eigen::VectorXd q = ready_;
  q[0] += 0.5;
  const std::uint64_t fast0 = fast.stepCount(), slow0 = slow.stepCount();
  fast.executePath({q});
  slow.executePath({q}, 0.1);
  EXPECT_NEAR((slow.robotState() - fast.robotState()).norm(), 0.0, 1e-12);
  EXPECT_GE(slow.stepCount() - slow0, 9 * (fast.stepCount() - fast0));
  EXPECT_THROW(slow.executePath({q}, 0.0), tamp::geometry::GeometryError);
}

TEST_F(PandaWorld, DroppedObjectsAreAccountedFor) {
  scene_.movable.push_back(cylinderOnTable("cup", 0.5, 0.0));
  tg::Simulator sim(robot_, Eigen::Isometry3d::Identity(), scene_, ready_);
  const tg::Agent& arm = robot_->agent("arm");
  tg::Grasp g;
  ASSERT_TRUE(tg::sideGraspPose(scene_.movable[0], arm, Eigen::Vector3d::Zero(), 0.0, {}, g));
  const Eigen::VectorXd pre = ik(g.pre_grasp, ready_, g.opening + 0.01);
  const Eigen::VectorXd at = ik(g.tool_pose, pre, g.opening + 0.01);
  sim.executePath({pre, at});
  ASSERT_TRUE(sim.grasp("arm", "cup"));
  // Carry it beyond the table's front edge (x < 0.2) and let go: it falls to the floor.
  Eigen::Isometry3d off = g.tool_pose;
  off.translation() = Eigen::Vector3d(0.1, -0.45, 0.25);
  sim.executePath({ik(off, at, g.opening)});
  ASSERT_TRUE(sim.release("arm"));
  expectAllAccountedFor(sim, scene_);
  const tg::ObjectState s = sim.objectStates()[0];
  EXPECT_EQ(s.location, tg::ObjectLocation::Fallen);
  EXPECT_TRUE(s.support.empty());
  EXPECT_GT(s.pose.translation().z(), -1.0) << "on the floor, not lost";
}

TEST(ActionFailures, SeededAndOffByDefault) {
  tg::ActionFailures off(7);
  for (int i = 0; i < 1000; ++i) EXPECT_FALSE(off.shouldFail(tg::ActionKind::Pick));
  tg::ActionFailures a(7);
  tg::ActionFailures b(7);
  a.setProbability(tg::ActionKind::Pick, 0.3);
  b.setProbability(tg::ActionKind::Pick, 0.3);
  int failures = 0;
  for (int i = 0; i < 2000; ++i) {
    const bool fa = a.shouldFail(tg::ActionKind::Pick);
    EXPECT_EQ(fa, b.shouldFail(tg::ActionKind::Pick));
    failures += fa ? 1 : 0;
  }
  EXPECT_NEAR(failures / 2000.0, 0.3, 0.04);
  tg::ActionFailures always(1);
  always.setProbability(tg::ActionKind::Place, 1.0);
  EXPECT_TRUE(always.shouldFail(tg::ActionKind::Place));
  EXPECT_FALSE(always.shouldFail(tg::ActionKind::Push));
}

TEST_F(PandaWorld, PerceptionReadsTheWorldWithSeededNoise) {
  scene_.movable.push_back(cylinderOnTable("a", 0.5, 0.0));
  scene_.movable.push_back(cylinderOnTable("b", 0.6, 0.2));
  tg::Simulator sim(robot_, Eigen::Isometry3d::Identity(), scene_, ready_);
  const tg::Scene exact = tg::ScenePerception().observe(sim);
  ASSERT_EQ(exact.movable.size(), 2u);
  for (std::size_t i = 0; i < 2; ++i)
    EXPECT_LT((exact.movable[i].pose.translation() - scene_.movable[i].pose.translation()).norm(),
              1e-4);
  tg::PerceptionOptions noisy{0.01, 0.05, 9};
  const tg::Scene n1 = tg::ScenePerception(noisy).observe(sim);
  const tg::Scene n2 = tg::ScenePerception(noisy).observe(sim);
  double moved = 0;
  for (std::size_t i = 0; i < 2; ++i) {
    EXPECT_TRUE(n1.movable[i].pose.isApprox(n2.movable[i].pose)) << "same seed, same noise";
    const Eigen::Vector3d d =
        n1.movable[i].pose.translation() - exact.movable[i].pose.translation();
    EXPECT_EQ(d.z(), 0.0);
    EXPECT_LT(d.norm(), 0.06);  // 6 sigma
    moved += d.norm();
  }
  EXPECT_GT(moved, 0.0);
}

namespace {

tg::Region storageRegion() {
  tg::Region r;
  r.name = "storage";
  r.pose.translation() = Eigen::Vector3d(0.45, -0.45, kTop);
  r.size = Eigen::Vector2d(0.2, 0.2);
  return r;
}

}  // namespace

class PandaExecution : public PandaWorld {
 protected:
  void SetUp() override {
    PandaWorld::SetUp();
    scene_.movable.push_back(cylinderOnTable("cup", 0.5, 0.0));
    scene_.movable.push_back(cylinderOnTable("left", 0.5, 0.15));
    scene_.movable.push_back(cylinderOnTable("back", 0.65, -0.08));
    scene_.movable.push_back(cylinderOnTable("corner", 0.35, 0.3));
  }
};

TEST_F(PandaExecution, PickAndPlaceThroughPlanning) {
  tg::Simulator sim(robot_, Eigen::Isometry3d::Identity(), scene_, ready_);
  tg::ActionFailures failures(3);  // all probabilities 0
  tg::ActionExecutor exec(sim, failures);
  const tg::ActionResult picked = exec.pick("arm", "cup");
  ASSERT_EQ(picked.status, tg::ActionStatus::Done) << tg::actionStatusName(picked.status);
  EXPECT_GE(picked.plan_attempts, 1);
  EXPECT_GT(picked.collision_checks, 0u);
  EXPECT_EQ(sim.held("arm"), std::optional<std::string>("cup"));
  EXPECT_GT(sim.objectStates()[0].pose.translation().z(), 0.06 + 0.05) << "lifted";
  const tg::ActionResult placed = exec.place("arm", storageRegion());
  ASSERT_EQ(placed.status, tg::ActionStatus::Done) << tg::actionStatusName(placed.status);
  EXPECT_FALSE(sim.held("arm").has_value());
  sim.settle();
  expectAllAccountedFor(sim, scene_);
  const auto states = sim.objectStates();
  EXPECT_EQ(states[0].location, tg::ObjectLocation::OnFixedBody);
  EXPECT_TRUE(storageRegion().contains(states[0].pose.translation(), 0.1));
  EXPECT_GT(std::abs((states[0].pose.linear() * Eigen::Vector3d::UnitZ()).z()), 0.99) << "upright";
  for (std::size_t i = 1; i < states.size(); ++i)
    EXPECT_LT((states[i].pose.translation() - scene_.movable[i].pose.translation()).norm(), 0.02)
        << states[i].name << " was disturbed";
  EXPECT_EQ(exec.place("arm", storageRegion()).status, tg::ActionStatus::NotHolding);
}

TEST_F(PandaExecution, FailuresLeaveAConsistentWorld) {
  tg::Simulator sim(robot_, Eigen::Isometry3d::Identity(), scene_, ready_);
  tg::ActionFailures failures(3);
  failures.setProbability(tg::ActionKind::Pick, 1.0);
  tg::ActionExecutor exec(sim, failures);
  EXPECT_EQ(exec.pick("arm", "cup").status, tg::ActionStatus::Failed);
  EXPECT_FALSE(sim.held("arm").has_value());
  sim.settle();
  expectAllAccountedFor(sim, scene_);
  EXPECT_EQ(sim.objectStates()[0].location, tg::ObjectLocation::OnFixedBody);
  // Now the pick works and the place fails: the cup is dropped where the arm holds it.
  failures.setProbability(tg::ActionKind::Pick, 0.0);
  failures.setProbability(tg::ActionKind::Place, 1.0);
  ASSERT_EQ(exec.pick("arm", "cup").status, tg::ActionStatus::Done);
  EXPECT_EQ(exec.place("arm", storageRegion()).status, tg::ActionStatus::Failed);
  EXPECT_FALSE(sim.held("arm").has_value());
  expectAllAccountedFor(sim, scene_);
  EXPECT_NE(sim.objectStates()[0].location, tg::ObjectLocation::InGripper);
}
