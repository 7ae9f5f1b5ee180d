#include "tamp/domains/hanoi/hanoi_geometry.h"

#include <algorithm>
#include <cassert>
#include <cmath>
#include <map>
#include <memory>
#include <mutex>
#include <optional>
#include <random>
#include <stdexcept>
#include <string>
#include <utility>

#include "tamp/common/stopwatch.h"
#include "tamp/domains/hanoi/hanoi_grasps.h"
#include "tamp/geometry/collision/collision_backend.h"
#include "tamp/geometry/planning/planning_context.h"

namespace tamp::domains::hanoi {

HanoiGeometry::HanoiGeometry(int max_disks)
    : max_disks_(max_disks),
      graspable_(static_cast<std::size_t>(2 * kRods * max_disks * max_disks), 0),
      blocking_(graspable_.size(), {kNever, kNever, kNever}) {}

std::size_t HanoiGeometry::index(Arm arm, int rod, int level, int size) const {
  assert(rod >= 0 && rod < kRods && level >= 0 && level < max_disks_ && size >= 0 &&
         size < max_disks_);
  return static_cast<std::size_t>(
      ((static_cast<int>(arm) * kRods + rod) * max_disks_ + level) * max_disks_ + size);
}

bool HanoiGeometry::graspable(Arm arm, int rod, int level, int size) const {
  if (level >= max_disks_ || size >= max_disks_) return false;
  return graspable_[index(arm, rod, level, size)] != 0;
}

int HanoiGeometry::blockingHeight(Arm arm, int rod, int level, int size, int other) const {
  if (level >= max_disks_ || size >= max_disks_) return kNever;
  return blocking_[index(arm, rod, level, size)][static_cast<std::size_t>(other)];
}

bool HanoiGeometry::approachFree(Arm arm, int rod, int level, int size,
                                 const std::array<int, kRods>& heights) const {
  if (!graspable(arm, rod, level, size)) return false;
  for (int o = 0; o < kRods; ++o)
    if (o != rod &&
        heights[static_cast<std::size_t>(o)] >= blockingHeight(arm, rod, level, size, o))
      return false;
  return true;
}

bool HanoiGeometry::reaches(Arm arm, int rod) const {
  for (int level = 0; level < max_disks_; ++level)
    for (int size = 0; level + size < max_disks_; ++size)
      if (!graspable(arm, rod, level, size)) return false;
  return true;
}

bool HanoiGeometry::everBlocked(Arm arm, int rod) const {
  for (int level = 0; level < max_disks_; ++level)
    for (int size = 0; level + size < max_disks_; ++size)
      for (int o = 0; o < kRods; ++o)
        if (o != rod && blockingHeight(arm, rod, level, size, o) != kNever) return true;
  return false;
}

void HanoiGeometry::setGraspable(Arm arm, int rod, int level, int size, bool value) {
  graspable_[index(arm, rod, level, size)] = value ? 1 : 0;
}

void HanoiGeometry::setBlockingHeight(Arm arm, int rod, int level, int size, int other,
                                      int height) {
  blocking_[index(arm, rod, level, size)][static_cast<std::size_t>(other)] = height;
}

void HanoiGeometry::setCounts(std::uint64_t ik, std::uint64_t checks, double seconds) {
  ik_solves_ = ik;
  collision_checks_ = checks;
  derive_seconds_ = seconds;
}

HanoiGeometry deriveHanoiGeometry(const HanoiScene& scene, int max_disks) {
  const Stopwatch watch;
  HanoiGeometry facts(max_disks);
  const auto robot = scene.robot();
  const Eigen::VectorXd state = scene.robotState(*robot);
  const geometry::Scene fixed = scene.fixedScene();
  const auto context =
      geometry::PlanningContext::of(robot, Eigen::Isometry3d::Identity(), fixed, state);
  const double stack_radius = scene.diskRadius(max_disks - 1);
  std::uint64_t ik_solves = 0, checks = 0;

  // The static world, and one world per (rod, stack height) with that stack added.
  auto checkerWith = [&](int rod, int height) {
    geometry::PlanningContext c = context;
    if (height > 0) {
      geometry::Body stack;
      stack.name = "stack";
      stack.shape = geometry::Shape::cylinder(stack_radius, scene.disk_thickness * height);
      const auto& axis = scene.rods[static_cast<std::size_t>(rod)];
      stack.pose.translation() =
          Eigen::Vector3d(axis.x(), axis.y(), (scene.stackTop(0) + scene.stackTop(height)) / 2);
      c.scene.fixed.push_back(stack);
    }
    return c.checker();
  };
  const auto base_checker = checkerWith(0, 0);

  for (Arm arm : {Arm::kLeft, Arm::kRight}) {
    const geometry::Agent& agent = robot->agent(armAgent(arm));
    const Eigen::Vector3d shoulder =
        robot->linkPose(state, *robot->linkIndex(shoulderLink(arm))).translation();
    // As rimGrasps checks its solutions: the gripper open around the disk.
    Eigen::VectorXd open = state;
    for (int rod = 0; rod < kRods; ++rod)
      for (int level = 0; level < max_disks; ++level)
        for (int size = 0; level + size < max_disks; ++size) {
          const Eigen::Vector3d centre = scene.diskCentre(rod, level);
          const Eigen::Vector3d from = scene.approachFrom(shoulder, centre);
          // A random stream of its own per grasp.
          std::mt19937_64 rng(static_cast<std::uint64_t>(
              (((static_cast<int>(arm) * kRods + rod) * max_disks + level) * max_disks + size) +
              1));
          // The geometric world's grasps of the disk there (every pitch, both flips, two IK
          // branches each), those with a solution valid in `checker`.
          auto grasps = [&](geometry::CollisionChecker& checker) {
            ik_solves += 2 * 2 * scene.approach_pitches.size();
            return rimGrasps(scene, context, agent, centre, from, size, checker, rng);
          };
          std::vector<geometry::Grasp> valid = grasps(*base_checker);
          if (valid.empty()) continue;
          facts.setGraspable(arm, rod, level, size, true);
          if (agent.spec.gripper)
            robot->setGripperOpening(agent, scene.graspChord(size) + 0.015, open);
          for (int other = 0; other < kRods; ++other) {
            if (other == rod) continue;
            std::vector<geometry::Grasp> around = valid;
            int blocking = HanoiGeometry::kNever;
            for (int height = 1; height <= max_disks; ++height) {
              const auto checker = checkerWith(other, height);
              // Still open while one of the solutions so far clears the stack; otherwise the
              // grasps are solved again with the stack, and the height blocks when none has one.
              const bool clear =
                  std::any_of(around.begin(), around.end(), [&](const geometry::Grasp& g) {
                    ++checks;
                    return checker->isValid(geometry::withJoints(agent, open, g.joints));
                  });
              if (clear) continue;
              around = grasps(*checker);
              if (around.empty()) {
                blocking = height;
                break;
              }
            }
            facts.setBlockingHeight(arm, rod, level, size, other, blocking);
          }
        }
  }
  facts.setCounts(ik_solves, checks + base_checker->checkCount(), watch.seconds());
  return facts;
}

const HanoiGeometry& derivedHanoiGeometry(const std::string& scene, int disks) {
  static std::mutex mutex;
  static std::map<std::pair<std::string, int>, std::unique_ptr<HanoiGeometry>> derived;
  const std::lock_guard lock(mutex);
  auto& facts = derived[{scene, disks}];
  if (!facts) {
    const auto s = HanoiScene::named(scene);
    if (!s)
      throw std::invalid_argument("hanoi: unknown scene '" + scene +
                                  "' (expected standard, tight or blocking)");
    facts = std::make_unique<HanoiGeometry>(deriveHanoiGeometry(*s, disks));
  }
  return *facts;
}

}  // namespace tamp::domains::hanoi
