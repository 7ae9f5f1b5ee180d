#pragma once
// The multi_clutter ActionBinding for the PDDL-TAMP loop: grasp (robot, object) is a grasp;
// store (robot, object) stores a re-arranged object in the robot's safe space, or retrieves a
// target. `push` never appears in a plan (every multi_clutter object is a graspable cylinder).

#include <vector>

#include "tamp/domains/multi_clutter/multi_clutter_problem_writer.h"
#include "tamp/pddl/action_binding.h"

namespace tamp::domains::multi_clutter {

class MultiClutterActionBinding final : public pddl::ActionBinding<Primitive> {
 public:
  MultiClutterActionBinding(const MultiClutterProblemWriter& writer,
                            const MultiClutterInstance& instance)
      : writer_(writer), instance_(instance) {}

  /// Throws std::logic_error for an action schema the encoding does not have.
  void prepare(const pddl::GroundTask& task) override;
  std::optional<Primitive> bind(int schema, const std::vector<int>& args) const override;

 private:
  enum class Schema { kGrasp, kStore, kPush };
  struct Object {
    std::optional<ObjectId> object;
    std::optional<RobotId> robot;
  };
  const Object& at(const std::vector<int>& args, std::size_t position) const;

  const MultiClutterProblemWriter& writer_;
  const MultiClutterInstance& instance_;
  std::vector<Schema> schemas_;
  std::vector<Object> objects_;
};

}  // namespace tamp::domains::multi_clutter
