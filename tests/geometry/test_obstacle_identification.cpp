// Obstacle identification (paper 5.2.1) on hand-built scenes with answers computed by hand.
#include <gtest/gtest.h>

#include "planning_fixture.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/planning/obstacle_identification.h"
#include "test_bodies.h"

namespace tg = tamp::geometry;

using tg::test::cylinderAt;

namespace {

tg::Scene handBuilt(const std::vector<std::pair<std::string, Eigen::Vector2d>>& objects) {
  tg::Scene s;
  for (const auto& [name, xy] : objects)
    s.movable.push_back(cylinderAt(name, Eigen::Vector3d(xy.x(), xy.y(), 0.06), 0.03, 0.12));
  return s;
}

}  // namespace

TEST(ObstacleIdentification, BlockerInFrontNotBehindNorAside) {
  // Robot at the origin, target at (0.6, 0); end effector radius 0.05, objects of radius 0.03.
  const tg::Scene s = handBuilt({{"target", {0.6, 0.0}},
                                 {"front", {0.45, 0.0}},
                                 {"behind", {0.75, 0.0}},
                                 {"aside", {0.6, 0.4}},
                                 {"diagonal", {0.5, 0.3}}});
  const auto r = tg::identifyObstaclesForAngles(s, "target", Eigen::Vector2d::Zero(),
                                                {-M_PI / 4, 0.0, M_PI / 4}, 0.05);
  EXPECT_TRUE(r.reachable());
  EXPECT_DOUBLE_EQ(r.alpha, M_PI / 4);
  EXPECT_DOUBLE_EQ(r.beta, -M_PI / 4);
  EXPECT_EQ(r.obstacles, std::vector<std::string>{"front"});
  // By hand: the far side must pass "front" (0.15 + 0.03 along the bisector): L = 0.18 / cos(pi/4).
  const double l = 0.18 / std::cos(M_PI / 4);
  EXPECT_NEAR((r.triangle[1] - r.triangle[0]).norm(), l, 1e-12);
  EXPECT_NEAR((r.triangle[2] - r.triangle[0]).norm(), l, 1e-12);
  EXPECT_NEAR(r.triangle[1].x(), 0.6 - l * std::cos(M_PI / 4), 1e-12);
}

TEST(ObstacleIdentification, TriangleGrowsToTheLastObjectInTheSector) {
  const tg::Scene s = handBuilt({{"target", {0.6, 0.0}},
                                 {"near", {0.48, 0.02}},
                                 {"far", {0.3, 0.05}},
                                 {"outside", {0.6, -0.3}}});
  const auto r = tg::identifyObstaclesForAngles(s, "target", Eigen::Vector2d::Zero(),
                                                {-M_PI / 4, M_PI / 4}, 0.05);
  EXPECT_EQ(r.obstacles, (std::vector<std::string>{"near", "far"}));
  const auto unreachable =
      tg::identifyObstaclesForAngles(s, "target", Eigen::Vector2d::Zero(), {}, 0.05);
  EXPECT_FALSE(unreachable.reachable());
  EXPECT_TRUE(unreachable.obstacles.empty());
  EXPECT_THROW(tg::identifyObstaclesForAngles(s, "nothing", Eigen::Vector2d::Zero(), {0.0}, 0.05),
               tamp::geometry::GeometryError);
}

TEST(ObstacleIdentification, FullAngleRangeDegeneratesToAStrip) {
  // alpha - beta = pi: both segments lie on the line through the target across the approach
  // direction; an object straight in front (0.15 away > 0.05 + 0.03) is then not found, one
  // beside the target is.
  const tg::Scene s =
      handBuilt({{"target", {0.6, 0.0}}, {"front", {0.45, 0.0}}, {"beside", {0.6, 0.1}}});
  const auto r = tg::identifyObstaclesForAngles(s, "target", Eigen::Vector2d::Zero(),
                                                {-M_PI / 2, 0.0, M_PI / 2}, 0.05);
  EXPECT_EQ(r.obstacles, std::vector<std::string>{"beside"});
}

TEST(ObstacleIdentification, PandaFeasibleAnglesFromIk) {
  auto robot = tg::loadRobot("panda", tg::testing::robotsDir());
  const tg::Agent& arm = robot->agent("arm");
  const tg::Scene s =
      handBuilt({{"target", {0.55, 0.0}}, {"front", {0.42, 0.0}}, {"behind", {0.75, 0.0}}});
  std::mt19937_64 rng(4);
  tg::GraspOptions opt;
  opt.min_angle = -M_PI / 4;
  opt.max_angle = M_PI / 4;
  opt.angle_count = 5;
  const auto r = tg::identifyObstacles(tg::PlanningContext::of(robot, Eigen::Isometry3d::Identity(),
                                                               s, tg::testing::pandaReady(*robot)),
                                       arm, "target", rng, opt);
  ASSERT_EQ(r.feasible_angles.size(), 5u);  // obstacles ignored: every angle has an IK solution
  EXPECT_EQ(r.obstacles, std::vector<std::string>{"front"});
  // The Panda hand (box 0.064 x 0.204 x 0.092 plus fingers) fits in a sphere of about 0.11-0.13.
  EXPECT_GT(r.enlargement, 0.10);
  EXPECT_LT(r.enlargement, 0.14);
}
