#pragma once
// A multi_clutter motion level for tests: the symbolic in-the-loop simulation, except that a
// transition whose first primitive is one scripted grasp has no way in (while a given object is
// on the table, or always), and the motion level
// reports what it scripts as in the way of that grasp (as the geometric one does with what the
// Panda's hand meets).
#include <optional>
#include <vector>

#include "tamp/domains/multi_clutter/multi_clutter_world.h"
#include "tamp/domains/multi_clutter/symbolic_multi_clutter_world.h"

namespace tamp::domains::multi_clutter {

class ScriptedObstruction final : public MultiClutterMotionPlanner {
 public:
  /// `blocked.grasp` has no way in (while `while_on_table` is on the table, when given);
  /// `blocked` is what the motion level says of it.
  ScriptedObstruction(std::size_t robots, GraspObstruction blocked,
                      std::optional<ObjectId> while_on_table = std::nullopt)
      : symbolic_(robots), blocked_(std::move(blocked)), while_on_table_(while_on_table) {}
  int simulate(const std::vector<Primitive>& plan, const MultiClutterState& state) override {
    obstruction_.reset();
    const Primitive& first = plan.front();
    const Primitive& grasp = blocked_.grasp;
    if (first.kind == grasp.kind && first.object == grasp.object && first.robot == grasp.robot &&
        (!while_on_table_ || state.onTable(*while_on_table_))) {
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
  std::optional<ObjectId> while_on_table_;
  std::optional<GraspObstruction> obstruction_;
};

}  // namespace tamp::domains::multi_clutter
