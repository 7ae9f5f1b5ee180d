// The facts derived from the Hanoi scenes (hanoi_geometry.h) against what the scenes' figures
// give by hand: the PR2's stretched arm length decides which rod an arm reaches, and the
// distance of a rod's axis from an approach line decides whether a stack can be in its way.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>

#include "tamp/domains/hanoi/hanoi_geometry.h"
#include "tamp/domains/hanoi/hanoi_scene.h"

namespace tamp::domains::hanoi {
namespace {

// The PR2 arm from the shoulder pan axis to the tool frame, fully stretched (pr2.urdf: shoulder
// lift offset 0.1, upper arm 0.4, forearm 0.321, tool frame 0.18).
constexpr double kArmLength = 0.1 + 0.4 + 0.321 + 0.18;
// How far the shoulder pan turns towards the other side (pr2.urdf: left -0.7146, right +0.7146).
constexpr double kPanInwards = 0.7146;
// The forearm's collision cylinder radius (pr2.urdf).
constexpr double kForearmRadius = 0.06;

Eigen::Vector2d shoulder(Arm arm) {
  // torso_lift_joint x = -0.05, shoulder pan y = +-0.188 (pr2.urdf).
  return {-0.05, arm == Arm::kLeft ? 0.188 : -0.188};
}

// Horizontal distance from the shoulder to the nearest grasp point of the largest disk on `rod`.
double nearestGraspDistance(const HanoiScene& s, Arm arm, int rod, int disks) {
  return (s.rods[static_cast<std::size_t>(rod)] - shoulder(arm)).norm() - s.diskRadius(disks - 1);
}

// Distance of point p from the segment a-b.
double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / ab.squaredNorm(), 0.0, 1.0);
  return (a + t * ab - p).norm();
}

constexpr int kDisks = 6;

TEST(HanoiGeometry, StandardSceneReachIsTheArmLengthAndStacksAreFarFromEveryApproach) {
  const HanoiScene s = HanoiScene::standard();
  const HanoiGeometry& g = derivedHanoiGeometry("standard", kDisks);
  for (Arm arm : {Arm::kLeft, Arm::kRight}) {
    const int far = arm == Arm::kLeft ? 2 : 0;
    // By hand: the far rod lies beyond the shoulder pan's inward limit, at the stretched arm's
    // length: the arm would have to swing its elbow out sideways, and then falls short.
    const Eigen::Vector2d to_far = s.rods[static_cast<std::size_t>(far)] - shoulder(arm);
    ASSERT_GT(std::abs(std::atan2(to_far.y(), to_far.x())), kPanInwards) << toString(arm);
    ASSERT_GT(nearestGraspDistance(s, arm, far, kDisks), 0.9 * kArmLength) << toString(arm);
    for (int level = 0; level < kDisks; ++level)
      for (int size = 0; level + size < kDisks; ++size)
        EXPECT_FALSE(g.graspable(arm, far, level, size)) << toString(arm) << level << size;
    EXPECT_FALSE(g.reaches(arm, far));
    // The other two rods are well within it, and the arm grasps every disk at every level.
    for (int rod = 0; rod < kRods; ++rod) {
      if (rod == far) continue;
      ASSERT_LT(nearestGraspDistance(s, arm, rod, 1), kArmLength);
      EXPECT_TRUE(g.reaches(arm, rod)) << toString(arm) << " rod " << rod + 1;
    }
  }
  // The encoding's reach: left rods 1-2, right rods 2-3.
  EXPECT_TRUE(g.reaches(Arm::kLeft, 1) && g.reaches(Arm::kRight, 1));
  EXPECT_GT(g.ikSolves(), 0u);

  // No stack is ever in the way.
  for (Arm arm : {Arm::kLeft, Arm::kRight})
    for (int rod = 0; rod < kRods; ++rod) {
      if (!g.reaches(arm, rod)) continue;
      for (int other = 0; other < kRods; ++other) {
        if (other == rod) continue;
        // By hand: the approach line from the shoulder passes farther from the other rod than a
        // stack's radius plus the forearm's, so no stack can touch the arm.
        const double clearance =
            segmentDistance(s.rods[static_cast<std::size_t>(other)], shoulder(arm),
                            s.rods[static_cast<std::size_t>(rod)]);
        ASSERT_GT(clearance, s.diskRadius(kDisks - 1) + kForearmRadius + 0.1);
        for (int level = 0; level < kDisks; ++level)
          for (int size = 0; level + size < kDisks; ++size)
            EXPECT_EQ(g.blockingHeight(arm, rod, level, size, other), HanoiGeometry::kNever);
      }
      EXPECT_FALSE(g.everBlocked(arm, rod));
    }
}

TEST(HanoiGeometry, TightSceneStacksBlockTheApproachToTheMiddleRod) {
  constexpr int disks = 12;
  const HanoiScene s = HanoiScene::tight();
  const HanoiGeometry& g = derivedHanoiGeometry("tight", disks);
  for (Arm arm : {Arm::kLeft, Arm::kRight}) {
    const int near = arm == Arm::kLeft ? 0 : 2, far = 2 - near;
    // By hand: the approach to rod 2 passes closer to the near rod's axis than the largest
    // stack's radius plus the forearm's, and farther from the far rod than that.
    const Eigen::Vector2d a = shoulder(arm), b = s.rods[1];
    ASSERT_LT(segmentDistance(s.rods[static_cast<std::size_t>(near)], a, b),
              s.diskRadius(disks - 1) + kForearmRadius);
    ASSERT_GT(segmentDistance(s.rods[static_cast<std::size_t>(far)], a, b),
              s.diskRadius(disks - 1) + kForearmRadius);
    int blocked = 0, grasps = 0;
    for (int level = 0; level < disks; ++level)
      for (int size = 0; level + size < disks; ++size) {
        if (!g.graspable(arm, 1, level, size)) continue;
        ++grasps;
        const int h = g.blockingHeight(arm, 1, level, size, near);
        if (h != HanoiGeometry::kNever) {
          ++blocked;
          EXPECT_GE(h, 1);
          EXPECT_LE(h, disks);
        }
        EXPECT_EQ(g.blockingHeight(arm, 1, level, size, far), HanoiGeometry::kNever);
      }
    EXPECT_GT(grasps, 0);
    // Nearly every grasp of rod 2 is blocked by a tall enough stack on the near rod.
    EXPECT_GE(blocked * 10, grasps * 8) << toString(arm) << ": " << blocked << "/" << grasps;
    EXPECT_TRUE(g.everBlocked(arm, 1));
  }
}

TEST(HanoiGeometry, BlockingSceneStacksTwoLevelsTallerBlockTheMiddleRod) {
  constexpr int disks = 4;
  const HanoiGeometry& g = derivedHanoiGeometry("blocking", disks);
  for (Arm arm : {Arm::kLeft, Arm::kRight}) {
    const int near = arm == Arm::kLeft ? 0 : 2, far = 2 - near;
    for (int rod = 0; rod < kRods; ++rod) EXPECT_TRUE(g.reaches(arm, rod)) << rod;
    // Rod 2's grasp at level l is blocked by the near stack once it is l + 2 disks tall (it
    // stands across the approach), never by the far one; no other rod's grasp is ever blocked.
    for (int level = 0; level < disks; ++level)
      for (int size = 0; level + size < disks; ++size) {
        const int expected = level + 2 <= disks ? level + 2 : HanoiGeometry::kNever;
        EXPECT_EQ(g.blockingHeight(arm, 1, level, size, near), expected) << level << size;
        EXPECT_EQ(g.blockingHeight(arm, 1, level, size, far), HanoiGeometry::kNever);
      }
    EXPECT_FALSE(g.everBlocked(arm, 0));
    EXPECT_FALSE(g.everBlocked(arm, 2));
  }
}

TEST(HanoiGeometry, DerivationIsDeterministic) {
  const HanoiScene s = HanoiScene::tight();
  const HanoiGeometry a = deriveHanoiGeometry(s, 3), b = deriveHanoiGeometry(s, 3);
  for (Arm arm : {Arm::kLeft, Arm::kRight})
    for (int rod = 0; rod < kRods; ++rod)
      for (int level = 0; level < 3; ++level)
        for (int size = 0; level + size < 3; ++size) {
          EXPECT_EQ(a.graspable(arm, rod, level, size), b.graspable(arm, rod, level, size));
          for (int o = 0; o < kRods; ++o)
            EXPECT_EQ(a.blockingHeight(arm, rod, level, size, o),
                      b.blockingHeight(arm, rod, level, size, o));
        }
}

TEST(HanoiGeometry, UnknownSceneIsRefused) {
  EXPECT_THROW(derivedHanoiGeometry("nosuch", 3), std::invalid_argument);
}

}  // namespace
}  // namespace tamp::domains::hanoi
