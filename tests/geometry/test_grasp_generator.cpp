// Side grasps (angles, geometry, IK filter) and place poses.
#include <gtest/gtest.h>

#include "planning_fixture.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "test_bodies.h"

namespace tg = tamp::geometry;

using tg::test::cylinderAt;

TEST(SideGrasps, GeometryAndIkOfEveryAngle) {
  auto robot = tg::loadRobot("panda", tg::testing::robotsDir());
  const tg::Agent& arm = robot->agent("arm");
  const tg::Body cup = cylinderAt("cup", Eigen::Vector3d(0.5, 0.0, 0.06), 0.03, 0.12);
  std::mt19937_64 rng(1);
  tg::GraspOptions opt;
  opt.angle_count = 9;
  const Eigen::VectorXd state = tg::testing::pandaReady(*robot);
  const auto grasps = tg::sideGrasps(
      tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), {}, state), cup, arm, rng, opt);
  // The object is straight ahead, well within reach: every angle has an IK solution.
  ASSERT_EQ(grasps.size(), 9u);
  const int tcp = *robot->linkIndex("panda_hand_tcp");
  for (std::size_t k = 0; k < grasps.size(); ++k) {
    const tg::Grasp& g = grasps[k];
    EXPECT_NEAR(g.angle, -M_PI / 2 + M_PI * static_cast<double>(k) / 8, 1e-12);
    const Eigen::Vector3d approach =
        g.tool_pose.linear() * Eigen::Vector3d::UnitZ();  // Panda TCP z
    EXPECT_NEAR(approach.z(), 0.0, 1e-12) << "side grasps approach horizontally";
    // theta turns the approach from straight away from the robot (+x here) counter-clockwise.
    EXPECT_NEAR(approach.x(), std::cos(g.angle), 1e-9);
    EXPECT_NEAR(approach.y(), std::sin(g.angle), 1e-9);
    EXPECT_NEAR(g.tool_pose.translation().z(), 0.06, 1e-12);  // mid-height
    EXPECT_NEAR(g.opening, 0.06 + opt.clearance, 1e-12);
    // The TCP sits on the approach line, backed off just enough to keep the palm clear.
    const Eigen::Vector3d rel = g.tool_pose.translation() - cup.pose.translation();
    EXPECT_NEAR(rel.cross(approach).norm(), 0.0, 1e-12);
    EXPECT_NEAR(rel.norm(), 0.03 + opt.clearance - arm.spec.gripper->palm_depth, 1e-12);
    EXPECT_NEAR((g.pre_grasp.translation() - g.tool_pose.translation()).norm(), opt.standoff,
                1e-12);
    Eigen::VectorXd q = state;
    tg::setJoints(arm, g.joints, q);
    EXPECT_TRUE(robot->linkPose(q, tcp).isApprox(g.tool_pose, 1e-3));
  }
}

TEST(SideGrasps, ABoxBetweenGridAnglesIsGraspedSquareToAFace) {
  // A 6 cm box turned 0.2 rad: the grid's nearest angles (0 and 0.39 rad) are 0.2 rad off
  // square and need 7.1 cm of opening plus the clearance, more than the Panda's 8 cm; square to
  // its face it needs 6 cm plus the clearance.
  auto robot = tg::loadRobot("panda", tg::testing::robotsDir());
  const tg::Agent& arm = robot->agent("arm");
  tg::Body box;
  box.name = "box";
  box.shape = tg::Shape::box(0.06, 0.06, 0.12);
  box.pose.translation() = Eigen::Vector3d(0.5, 0.0, 0.06);
  box.pose.linear() = Eigen::AngleAxisd(0.2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  const tg::PlanningContext ctx = tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), {},
                                                          tg::testing::pandaReady(*robot));
  tg::GraspOptions opt;
  opt.angle_count = 5;
  opt.min_angle = -M_PI / 4;
  opt.max_angle = M_PI / 4;
  std::mt19937_64 rng(1);
  EXPECT_TRUE(tg::sideGrasps(ctx, box, arm, rng, opt).empty());
  opt.square_to_box_faces = true;
  const auto grasps = tg::sideGrasps(ctx, box, arm, rng, opt);
  ASSERT_EQ(grasps.size(), 1u);
  EXPECT_NEAR(grasps[0].angle, 0.2, 1e-9);
  EXPECT_NEAR(grasps[0].opening, 0.06 + opt.clearance, 1e-9);
  const Eigen::Vector3d approach = grasps[0].tool_pose.linear() * Eigen::Vector3d::UnitZ();
  EXPECT_NEAR(std::abs(approach.dot(box.pose.linear() * Eigen::Vector3d::UnitX())), 1.0, 1e-9);
  // A cylinder has no faces: the grid alone.
  const tg::Body cup = cylinderAt("cup", Eigen::Vector3d(0.5, 0.0, 0.06), 0.03, 0.12);
  EXPECT_EQ(tg::sideGrasps(ctx, cup, arm, rng, opt).size(), 5u);
}

TEST(SideGrasps, TooWideOrOutOfReach) {
  auto robot = tg::loadRobot("panda", tg::testing::robotsDir());
  const tg::Agent& arm = robot->agent("arm");
  std::mt19937_64 rng(1);
  const Eigen::VectorXd state = tg::testing::pandaReady(*robot);
  const tg::Body wide = cylinderAt("drum", Eigen::Vector3d(0.5, 0, 0.1), 0.05, 0.2);  // 0.1 > 0.08
  EXPECT_TRUE(
      tg::sideGrasps(tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), {}, state), wide,
                     arm, rng)
          .empty());
  const tg::Body far = cylinderAt("far", Eigen::Vector3d(1.5, 0, 0.1), 0.02, 0.2);
  tg::GraspOptions opt;
  opt.ik.max_attempts = 5;
  EXPECT_TRUE(
      tg::sideGrasps(tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), {}, state), far,
                     arm, rng, opt)
          .empty());
  opt.require_ik = false;
  EXPECT_EQ(tg::sideGrasps(tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), {}, state),
                           far, arm, rng, opt)
                .size(),
            9u);
  // A box is graspable only where its width along the closing axis fits the opening.
  tg::Body box = wide;
  box.shape = tg::Shape::box(0.04, 0.12, 0.2);  // narrow along x (towards the robot)
  const auto box_grasps = tg::sideGrasps(
      tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), {}, state), box, arm, rng, opt);
  for (const tg::Grasp& g : box_grasps) EXPECT_LE(g.opening, 0.08);
  EXPECT_FALSE(box_grasps.empty());
  EXPECT_LT(box_grasps.size(), 9u);  // from the side (theta = +-pi/2) it is 0.12 wide
}

TEST(SideGrasps, NoGraspWhoseFingersWouldSqueezeANeighbourBehindTheObject) {
  // A slim pen with a slimmer one just behind it, on the robot's side: the open fingers of the
  // straight grasp pass on both sides of the second pen, and close on it with the first.
  auto robot = tg::loadRobot("panda", tg::testing::robotsDir());
  const tg::Agent& arm = robot->agent("arm");
  const tg::Body pen = cylinderAt("pen", Eigen::Vector3d(0.5, 0.0, 0.06), 0.01, 0.12);
  const tg::Body behind = cylinderAt("behind", Eigen::Vector3d(0.475, 0.0, 0.06), 0.0105, 0.12);
  const Eigen::VectorXd state = tg::testing::pandaReady(*robot);
  tg::GraspOptions straight;
  straight.angle_count = 1;  // theta = 0: the approach passes over `behind`
  std::mt19937_64 rng(1);
  const tg::PlanningContext empty =
      tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), {}, state);
  const auto alone = tg::sideGrasps(empty, pen, arm, rng, straight, empty.checker().get());
  ASSERT_EQ(alone.size(), 1u);

  tg::Scene with_behind;
  with_behind.movable = {behind};
  const tg::PlanningContext ctx =
      tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), with_behind, state);
  auto checker = ctx.checker();
  Eigen::VectorXd at = tg::withJoints(arm, state, alone.front().joints);
  robot->setGripperOpening(arm, alone.front().opening, at);
  EXPECT_TRUE(checker->isValid(at)) << "open, the fingers pass beside the second pen";
  robot->setGripperOpening(arm, 2 * pen.shape.radius, at);
  EXPECT_FALSE(checker->isValid(at)) << "closed on the first pen, they squeeze the second";
  EXPECT_TRUE(tg::sideGrasps(ctx, pen, arm, rng, straight, checker.get()).empty());
}

TEST(PlacePoses, InsideTheRegionAndClearOfOthers) {
  tg::Region storage;
  storage.name = "storage";
  storage.pose.translation() = Eigen::Vector3d(0.3, -0.5, 0.0);
  storage.size = Eigen::Vector2d(0.3, 0.2);
  std::vector<tg::Body> others = {cylinderAt("a", Eigen::Vector3d(0.3, -0.5, 0.05), 0.04, 0.1)};
  const tg::Body cup = cylinderAt("cup", Eigen::Vector3d(0.0, 0.0, 0.05), 0.03, 0.1);
  std::mt19937_64 rng(8);
  const auto poses = tg::placePoses(cup, storage, others, 5, rng);
  ASSERT_EQ(poses.size(), 5u);
  for (std::size_t i = 0; i < poses.size(); ++i) {
    const Eigen::Vector3d p = poses[i].translation();
    EXPECT_NEAR(p.z(), 0.05, 1e-12);
    EXPECT_LE(std::abs(p.x() - 0.3), 0.15 - 0.03 + 1e-12);
    EXPECT_LE(std::abs(p.y() + 0.5), 0.10 - 0.03 + 1e-12);
    EXPECT_GE((p - others[0].pose.translation()).head<2>().norm(), 0.07 + 0.01 - 1e-12);
    for (std::size_t j = 0; j < i; ++j)
      EXPECT_GE((p - poses[j].translation()).head<2>().norm(), 0.06 + 0.01 - 1e-12);
  }
  tg::Region tiny = storage;
  tiny.size = Eigen::Vector2d(0.04, 0.04);
  EXPECT_TRUE(tg::placePoses(cup, tiny, {}, 3, rng).empty());
}

// A box lying on a long side is gripped from above at its middle, the fingers across its
// horizontal short axis (square to its faces); an upright box has no righting grasp.
TEST(RightingGrasps, FromAboveSquareToTheFacesOfABoxLyingOnALongSide) {
  auto robot = tg::loadRobot("panda", tg::testing::robotsDir());
  const tg::Agent& arm = robot->agent("arm");
  tg::Body box;
  box.name = "box";
  box.shape = tg::Shape::box(0.04, 0.05, 0.12);
  box.pose = Eigen::Isometry3d::Identity();
  box.pose.translation() = Eigen::Vector3d(0.5, 0.0, 0.1);
  EXPECT_FALSE(tg::liesOnALongSide(box));
  const Eigen::VectorXd state = tg::testing::pandaReady(*robot);
  const tg::PlanningContext ctx =
      tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), {}, state);
  std::mt19937_64 rng(1);
  tg::GraspOptions opt;
  EXPECT_TRUE(tg::rightingGrasps(ctx, box, arm, rng, opt).empty());
  // On its 4 cm side, its long axis along y turned 0.3 rad about the vertical: the 5 cm axis is
  // the horizontal short one.
  box.pose.linear() = (Eigen::AngleAxisd(0.3, Eigen::Vector3d::UnitZ()) *
                       Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()))
                          .toRotationMatrix() *
                      Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitZ()).toRotationMatrix();
  ASSERT_TRUE(tg::liesOnALongSide(box));
  const Eigen::Vector3d across = box.pose.linear().col(1);  // the 5 cm axis
  ASSERT_NEAR(across.z(), 0.0, 1e-9);
  const auto grasps = tg::rightingGrasps(ctx, box, arm, rng, opt);
  ASSERT_EQ(grasps.size(), 2u) << "both ways round, each with IK";
  for (const tg::Grasp& g : grasps) {
    const Eigen::Vector3d approach = g.tool_pose.linear() * arm.spec.gripper->approach_axis;
    const Eigen::Vector3d closing = g.tool_pose.linear() * arm.spec.gripper->closing_axis;
    EXPECT_NEAR(approach.z(), -1.0, 1e-9) << "straight down";
    EXPECT_NEAR(std::abs(closing.dot(across)), 1.0, 1e-9) << "square to the faces";
    EXPECT_NEAR(g.opening, 0.05 + opt.clearance, 1e-12);
    EXPECT_NEAR((g.tool_pose.translation() - box.pose.translation()).head<2>().norm(), 0.0, 1e-12);
    EXPECT_NEAR(g.pre_grasp.translation().z() - g.tool_pose.translation().z(), opt.standoff, 1e-12);
    EXPECT_FALSE(g.joints.size() == 0);
  }
}
