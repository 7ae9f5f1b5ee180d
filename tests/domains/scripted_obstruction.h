#pragma once
// A multi_clutter motion level for tests: the symbolic in-the-loop simulation, except that a
// transition whose first primitive is one scripted grasp has no way in, and the motion level
// reports what it scripts as in the way of that grasp (as the geometric one does with what the
// Panda's hand meets).
#include <optional>
#include <vector>

#include "tamp/domains/multi_clutter/multi_clutter_world.h"
#include "tamp/domains/multi_clutter/symbolic_multi_clutter_world.h"

namespace tamp::domains::multi_clutter {

class ScriptedObstruction final : public MultiClutterMotionPlanner {
 public:
  /// `blocked.grasp` never has a way in; `blocked` is what the motion level says of it.
  ScriptedObstruction(std::size_t robots, GraspObstruction blocked)
      : symbolic_(robots), blocked_(std::move(blocked)) {}
  int simulate(const std::vector<Primitive>& plan, const MultiClutterState& state) override {
    obstruction_.reset();
    const Primitive& first = plan.front();
    const Primitive& grasp = blocked_.grasp;
    if (first.kind == grasp.kind && first.object == grasp.object && first.robot == grasp.robot) {
      obstruction_ = blocked_;
      return 0;
    }
    return symbolic_.simulate(plan, state);
  }
  std::optional<GraspObstruction> lastObstruction() const override { return obstruction_; }
  std::size_t attempts(RobotId r) const override { return symbolic_.attempts(r); }
  double seconds(RobotId r) const override { return symbolic_.seconds(r); }

 private:
  SymbolicMultiClutterMotionPlanner symbolic_;
  GraspObstruction blocked_;
  std::optional<GraspObstruction> obstruction_;
};

}  // namespace tamp::domains::multi_clutter
