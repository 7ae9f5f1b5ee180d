#pragma once
// The clutter domain's ActionBinding for the PDDL-TAMP loop: grasp and push (arm, object),
// hand-over (object, left to right arm) and store (object, right arm) are world primitives;
// release and check only update counters of the encoding and bind to nothing. Objects are the
// ones the problem writer numbered for the same problem.

#include <vector>

#include "tamp/domains/clutter/clutter_problem_writer.h"
#include "tamp/domains/clutter/clutter_state.h"
#include "tamp/pddl/action_binding.h"

namespace tamp::domains::clutter {

class ClutterActionBinding final : public pddl::ActionBinding<Primitive> {
 public:
  explicit ClutterActionBinding(const ClutterProblemWriter& writer) : writer_(writer) {}

  /// Throws std::logic_error for an action schema the clutter encodings do not have.
  void prepare(const pddl::GroundTask& task) override;
  std::optional<Primitive> bind(int schema, const std::vector<int>& args) const override;

 private:
  enum class Schema { kGrasp, kPush, kHandOver, kStore, kBookkeeping };
  /// A problem object: a KB object, an arm, or neither (a number of the counts encodings).
  struct Object {
    std::optional<ObjectId> object;
    std::optional<Arm> arm;
  };
  ObjectId objectAt(const std::vector<int>& args, std::size_t position) const;
  Arm armAt(const std::vector<int>& args, std::size_t position) const;

  const ClutterProblemWriter& writer_;
  std::vector<Schema> schemas_;
  std::vector<Object> objects_;
};

}  // namespace tamp::domains::clutter
