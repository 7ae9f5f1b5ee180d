#pragma once
// What the geometry of a Hanoi scene (hanoi_scene.h) says about the puzzle, derived once at
// set-up with the project's kinematics and collision checking (KDL IK, FCL), so the symbolic world
// runs any number of moves in microseconds with the geometric scene's semantics:
//
// - grasp (reach): for arm a, rod r, level l and disk size k, whether one of the geometric
//   world's rim grasps of disk k at level l of rod r (hanoi_grasps.h: every approach pitch, both
//   flips, two IK branches, the gripper open) has a collision-free IK solution (table and rods
//   as obstacles). A place of disk k at level l is the same pose.
// - blocking: for that grasp and each other rod o, the least height h of a stack on o at which no
//   collision-free IK solution exists any more (the arm or gripper would pass through the stack).
//   A stack of height h is modelled as a cylinder of the largest disk's radius (conservative: the
//   disks on o may be smaller), h * thickness tall. Search: the grasps' solutions are checked
//   against growing stacks; at the first height none clears, the grasps are solved again with that
//   stack as an obstacle, and the scan goes on with the new solutions, so a height counts as
//   blocking only when no grasp found a way around it.
// Left to the geometric world: the grasp's own rod below the disk (the fingers pinch the disk's
// mid-plane; the larger disks below are not checked), the lift over the rod top, the transit
// motions, and the two other stacks together (each is tested alone).

#include <array>
#include <cstdint>
#include <vector>

#include "tamp/domains/hanoi/hanoi_scene.h"
#include "tamp/domains/hanoi/hanoi_state.h"

namespace tamp::domains::hanoi {

class HanoiGeometry {
 public:
  /// A blocking height meaning "no stack on that rod blocks".
  static constexpr int kNever = 1'000;

  explicit HanoiGeometry(int max_disks);

  int maxDisks() const { return max_disks_; }
  /// A collision-free grasp of disk `size` at `level` of `rod` by `arm` exists (static scene).
  bool graspable(Arm arm, int rod, int level, int size) const;
  /// The least stack height on `other` that blocks that grasp; kNever when none does (or the
  /// grasp does not exist).
  int blockingHeight(Arm arm, int rod, int level, int size, int other) const;
  /// The grasp exists and neither other rod's stack (heights[o]) blocks it.
  bool approachFree(Arm arm, int rod, int level, int size,
                    const std::array<int, kRods>& heights) const;
  /// `arm` grasps every disk at every level of `rod` it can occupy (level + size < maxDisks()):
  /// the static `reach` fact of the PDDL encoding.
  bool reaches(Arm arm, int rod) const;
  /// Whether some stack height on some rod blocks some grasp of `arm` at `rod`.
  bool everBlocked(Arm arm, int rod) const;
  /// IK solves and collision checks the derivation made.
  std::uint64_t ikSolves() const { return ik_solves_; }
  std::uint64_t collisionChecks() const { return collision_checks_; }
  double deriveSeconds() const { return derive_seconds_; }

  void setGraspable(Arm arm, int rod, int level, int size, bool value);
  void setBlockingHeight(Arm arm, int rod, int level, int size, int other, int height);
  void setCounts(std::uint64_t ik, std::uint64_t checks, double seconds);

 private:
  std::size_t index(Arm arm, int rod, int level, int size) const;
  int max_disks_;
  std::vector<std::uint8_t> graspable_;
  std::vector<std::array<int, kRods>> blocking_;
  std::uint64_t ik_solves_ = 0, collision_checks_ = 0;
  double derive_seconds_ = 0.0;
};

/// Derives the facts of `scene` for up to `max_disks` disks (header comment): 2 x 3 x d(d+1)/2
/// grasps. Deterministic: IK is seeded per grasp. Throws geometry::GeometryError when the robot
/// cannot be loaded.
HanoiGeometry deriveHanoiGeometry(const HanoiScene& scene, int max_disks);

/// The facts of the scene named `scene` (HanoiScene::named) for `disks` disks, derived on first
/// use and kept for the process (a sweep makes many runs on one scene). Throws
/// std::invalid_argument for an unknown scene name.
const HanoiGeometry& derivedHanoiGeometry(const std::string& scene, int disks);

}  // namespace tamp::domains::hanoi
