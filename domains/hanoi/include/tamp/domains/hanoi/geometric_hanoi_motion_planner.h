#pragma once
// The in-the-loop simulation of the geometric Hanoi world: whether each primitive of a plan has a
// motion in the configuration it would be executed in (the plan's earlier primitives applied),
// asked of the scene with the disks where that configuration has them: a pick or place has one
// when a rim grasp of the disk at its level has a collision-free IK solution (the disks, rods,
// pedestals and table as obstacles, the robot at its start configuration); a hand-over in the air
// always. The free motions themselves are planned (OMPL) when the world executes the primitive.

#include <array>
#include <optional>
#include <vector>

#include "tamp/domains/hanoi/geometric_hanoi_world.h"

namespace tamp::domains::hanoi {

class GeometricHanoiMotionPlanner final : public HanoiMotionPlanner {
 public:
  /// `world` must outlive the planner (its scene, robot and seeds).
  explicit GeometricHanoiMotionPlanner(const GeometricHanoiWorld& world) : world_(world) {}
  int simulate(const std::vector<Primitive>& plan, const HanoiState& state) override;
  std::size_t attempts() const override { return attempts_[0] + attempts_[1]; }
  double seconds() const override { return seconds_[0] + seconds_[1]; }
  std::size_t attempts(Arm arm) const { return attempts_[static_cast<int>(arm)]; }
  double seconds(Arm arm) const { return seconds_[static_cast<int>(arm)]; }
  std::optional<HanoiObstruction> lastObstruction() const override { return obstruction_; }

 private:
  bool hasMotion(const HanoiState& state, const Primitive& p);

  const GeometricHanoiWorld& world_;
  std::array<std::size_t, 2> attempts_{};
  std::array<double, 2> seconds_{};
  std::optional<HanoiObstruction> obstruction_;
  std::uint64_t queries_ = 0;
};

}  // namespace tamp::domains::hanoi
