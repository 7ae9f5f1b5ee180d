// Obstacle identification of multi_clutter (paper 5.2.1) on hand-built scenes, step by step (with
// the plane's grasp angles and with given ones), and the blocking closure on generated scenes.
#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <stdexcept>

#include "tamp/domains/multi_clutter/multi_clutter_instance.h"
#include "tamp/domains/multi_clutter/obstacle_identification.h"

namespace tamp::domains::multi_clutter {
namespace {

constexpr double kDeg = std::numbers::pi / 180;

// One robot at the origin looking up the y axis; a far second robot that reaches nothing.
MultiClutterScene handScene(std::vector<Point> centres, std::vector<bool> targets = {}) {
  MultiClutterScene s;
  s.table_side = 1.0;
  s.robots = {{"robot1", {0, 0}}, {"robot2", {0, 50}}};
  for (std::size_t i = 0; i < centres.size(); ++i)
    s.objects.push_back(
        {"o" + std::to_string(i + 1), centres[i], 0.03, i < targets.size() && targets[i]});
  return s;
}

std::vector<int> degrees(const std::vector<double>& angles) {
  std::vector<int> out;
  for (double a : angles) out.push_back(static_cast<int>(std::lround(a / kDeg)));
  return out;
}

TEST(MultiClutterObstacles, FeasibleAnglesFollowTheWristLimit) {
  // With no approach distance the pre-grasp point is the object's centre: the approach turns
  // exactly |angle| from the base's ray, so the 10-degree steps within 60 degrees are feasible.
  MultiClutterScene s = handScene({{0, 0.5}});
  s.grasp.pre_grasp = 0.0;
  EXPECT_EQ(degrees(feasibleGraspAngles(s, 0, 0)),
            (std::vector<int>{-60, -50, -40, -30, -20, -10, 0, 10, 20, 30, 40, 50, 60}));
  EXPECT_TRUE(feasibleGraspAngles(s, 1, 0).empty());  // 49.5 m away
}

TEST(MultiClutterObstacles, FeasibleAnglesNarrowAtTheEdgeOfReach) {
  // D = 0.95, pre-grasp 0.10: the pre-grasp point is sqrt(D^2 + d^2 - 2 D d cos a) from the base:
  // 0.850 at 0, 0.852 at 10 degrees, 0.857 at 20 degrees, past the 0.855 reach.
  MultiClutterScene s = handScene({{0, 0.95}});
  EXPECT_EQ(degrees(feasibleGraspAngles(s, 0, 0)), (std::vector<int>{-10, 0, 10}));
  s.objects[0].center = {0, 0.96};  // 0.86 at 0 degrees
  EXPECT_TRUE(feasibleGraspAngles(s, 0, 0).empty());
}

TEST(MultiClutterObstacles, ASegmentEndsPastTheLastObstacleItCrosses) {
  // From (0, 0.5) toward the robot: crosses (0, 0.4) (ends 0.13) and (0.02, 0.3) (0.02 off the
  // line, radius 0.03: ends 0.23); misses (0.1, 0.2); ignores the target at (0, 0.1) and the
  // object behind at (0, 0.6).
  MultiClutterScene s = handScene({{0, 0.5}, {0, 0.4}, {0.02, 0.3}, {0.1, 0.2}, {0, 0.1}, {0, 0.6}},
                                  {false, false, false, false, true, false});
  EXPECT_NEAR(segmentLength(s, 0, {0, -1}), 0.23, 1e-12);
  // Nothing crosses: the approach distance.
  EXPECT_NEAR(segmentLength(s, 0, {1, 0}), s.grasp.pre_grasp, 1e-12);
}

TEST(MultiClutterObstacles, DistanceToTriangle) {
  GraspTriangle t;
  t.apex = {0, 0};
  t.alpha_end = {1, 0};
  t.beta_end = {0, 1};
  EXPECT_DOUBLE_EQ(distanceToTriangle({0.2, 0.2}, t), 0.0);
  EXPECT_DOUBLE_EQ(distanceToTriangle({2, 0}, t), 1.0);
  EXPECT_NEAR(distanceToTriangle({-1, -1}, t), std::sqrt(2.0), 1e-12);
  EXPECT_NEAR(distanceToTriangle({1, 1}, t), std::sqrt(0.5), 1e-12);
  t.beta_end = t.apex;  // degenerate: the segment (0,0)-(1,0)
  EXPECT_DOUBLE_EQ(distanceToTriangle({0.5, 0.3}, t), 0.3);
}

// x at (0, 0.6); the wrist limit of 45 degrees keeps 30 (turn 35.6 degrees) but not 40 (47.0):
// alpha = 30, beta = -30 degrees. B on the alpha segment at 0.25 stretches it to 0.28; the beta
// segment crosses nothing (0.10). The triangle (0, 0.6), (0.14, 0.3575), (-0.05, 0.5134):
// C (0, 0.48) is inside, D (0, 0.41) 0.048 outside (within the 0.08 enlargement), E (0, 0.33)
// 0.110 away; F (0, 0.66) is within 0.08 of the apex but behind x; the target T (0.06, 0.5) is
// inside but never an obstacle.
MultiClutterScene identificationScene() {
  MultiClutterScene s = handScene({{0, 0.6},
                                   {0.25 * 0.5, 0.6 - 0.25 * std::sqrt(3.0) / 2},
                                   {0, 0.48},
                                   {0, 0.41},
                                   {0, 0.33},
                                   {0, 0.66},
                                   {0.06, 0.5}},
                                  {false, false, false, false, false, false, true});
  s.grasp.wrist_limit = std::numbers::pi / 4;
  return s;
}

TEST(MultiClutterObstacles, TheTriangleOfTheExtremeAngles) {
  const MultiClutterScene s = identificationScene();
  const auto t = graspTriangle(s, 0, 0);
  ASSERT_TRUE(t);
  EXPECT_NEAR(t->alpha, 30 * kDeg, 1e-12);
  EXPECT_NEAR(t->beta, -30 * kDeg, 1e-12);
  EXPECT_NEAR(t->alpha_end.x, 0.28 * 0.5, 1e-9);
  EXPECT_NEAR(t->alpha_end.y, 0.6 - 0.28 * std::sqrt(3.0) / 2, 1e-9);
  EXPECT_NEAR(t->beta_end.x, -0.10 * 0.5, 1e-9);
  EXPECT_NEAR(t->beta_end.y, 0.6 - 0.10 * std::sqrt(3.0) / 2, 1e-9);
  EXPECT_FALSE(graspTriangle(s, 1, 0));
}

TEST(MultiClutterObstacles, ObjectsInTheEnlargedTriangleNearerTheRobot) {
  MultiClutterScene s = identificationScene();
  EXPECT_EQ(identifyObstacles(s, 0, 0), (std::vector<ObjectId>{1, 2, 3}));
  // With a 1 cm enlargement D is out too (B lies on the alpha segment, C inside).
  s.grasp.end_effector_radius = 0.01;
  EXPECT_EQ(identifyObstacles(s, 0, 0), (std::vector<ObjectId>{1, 2}));
  EXPECT_FALSE(identifyObstacles(s, 1, 0));
}

// Given angles (the geometric world plans them) replace the plane's: with 0 degrees alone the
// triangle is the segment from x towards the robot, as long as the objects on it (E at 0.33 ends
// it at 0.30), so C, D and E are in the way and B (0.125 off the line) no longer is.
TEST(MultiClutterObstacles, GivenAnglesReplaceThePlanes) {
  const MultiClutterScene s = identificationScene();
  EXPECT_EQ(identifyObstacles(s, 0, 0, {0.0}), (std::vector<ObjectId>{2, 3, 4}));
  EXPECT_FALSE(identifyObstacles(s, 0, 0, {}));
  GivenGraspAngles given;
  given.source = "test";
  given.angles.assign(2, std::vector<std::vector<double>>(s.objects.size()));
  for (ObjectId o = 0; o < s.objects.size(); ++o) given.angles[0][o] = feasibleGraspAngles(s, 0, o);
  given.angles[0][0] = {0.0};
  const MultiClutterInstance instance(s, given);
  EXPECT_EQ(instance.obstacles(0, 0), (std::vector<ObjectId>{2, 3, 4}));
  EXPECT_FALSE(instance.reachable(1, 0));
  EXPECT_EQ(instance.obstacles(0, 1), identifyObstacles(s, 0, 1));
  ASSERT_TRUE(instance.givenAngles());
  EXPECT_EQ(instance.givenAngles()->source, "test");
  given.angles.pop_back();
  EXPECT_THROW(MultiClutterInstance(s, given), std::invalid_argument);
}

TEST(MultiClutterObstacles, ClosuresListBlockersFirstOnGeneratedScenes) {
  for (std::uint64_t seed = 1; seed <= 4; ++seed) {
    MultiClutterSceneOptions options;
    options.objects = 64;
    options.targets = 4;
    options.seed = seed;
    const MultiClutterInstance instance(generateMultiClutterScene(options));
    ASSERT_EQ(instance.numTasks(), 4u);
    std::size_t nonempty = 0;
    for (RobotId r = 0; r < 2; ++r)
      for (ObjectId x = 0; x < instance.numObjects(); ++x) {
        const auto closure = instance.blockingClosure(r, x);
        ASSERT_EQ(closure.has_value(), instance.reachable(r, x));
        if (!closure) continue;
        nonempty += !closure->empty();
        std::vector<int> position(instance.numObjects(), -1);
        for (std::size_t k = 0; k < closure->size(); ++k)
          position[(*closure)[k]] = static_cast<int>(k);
        EXPECT_EQ(position[x], -1);
        for (ObjectId b : *instance.obstacles(r, x)) EXPECT_GE(position[b], 0);
        for (std::size_t k = 0; k < closure->size(); ++k) {
          const ObjectId o = (*closure)[k];
          ASSERT_TRUE(instance.reachable(r, o));
          EXPECT_FALSE(instance.isTarget(o));
          for (ObjectId b : *instance.obstacles(r, o))
            EXPECT_LT(position[b], static_cast<int>(k)) << "a blocker after what it blocks";
        }
      }
    EXPECT_GT(nonempty, 0u) << "seed " << seed << ": no object is blocked at all";
    // Every target is graspable by some robot.
    for (std::size_t t = 0; t < instance.numTasks(); ++t)
      EXPECT_TRUE(instance.reachable(0, instance.target(t)) ||
                  instance.reachable(1, instance.target(t)));
  }
}

TEST(MultiClutterScene, SeededAndWithoutOverlap) {
  MultiClutterSceneOptions options;
  options.objects = 200;
  options.targets = 8;
  options.seed = 3;
  const MultiClutterScene a = generateMultiClutterScene(options);
  const MultiClutterScene b = generateMultiClutterScene(options);
  ASSERT_EQ(a.objects.size(), 200u);
  EXPECT_EQ(a.targets, b.targets);
  for (std::size_t i = 0; i < a.objects.size(); ++i) {
    EXPECT_EQ(a.objects[i].center.x, b.objects[i].center.x);
    for (std::size_t j = i + 1; j < a.objects.size(); ++j)
      EXPECT_GE(std::hypot(a.objects[i].center.x - a.objects[j].center.x,
                           a.objects[i].center.y - a.objects[j].center.y),
                a.objects[i].radius + a.objects[j].radius);
  }
  options.targets = 0;
  EXPECT_THROW(generateMultiClutterScene(options), std::invalid_argument);
}

}  // namespace
}  // namespace tamp::domains::multi_clutter
