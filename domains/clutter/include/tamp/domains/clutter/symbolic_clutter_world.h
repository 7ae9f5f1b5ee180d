#pragma once
// The simulated world of the `symbolic` clutter world: the ground truth ClutterState and the
// seeded failure model for the paper's "actuation or grasping errors".
//
// Failures are drawn per (seed, kind, object, n-th execution) (clutter_failures.h), so both
// planners meet the same failures on the same instance. A failed execution changes nothing: the
// object stays where it was (on the table, or in the hand that held it).

#include <cstdint>

#include "tamp/domains/clutter/clutter_failures.h"
#include "tamp/domains/clutter/clutter_world.h"

namespace tamp::domains::clutter {

class SymbolicClutterWorld final : public ClutterWorld {
 public:
  SymbolicClutterWorld(const ClutterInstance& instance, FailureModel failures, std::uint64_t seed);

  /// Executes `p`: true when it succeeded, false when the failure model made it fail (nothing
  /// changes). Throws std::logic_error when `p` is not applicable: a planner bug, never input.
  bool execute(const Primitive& p) override;

  const ClutterState& state() const override { return state_; }
  std::size_t executions() const override { return executions_; }
  std::size_t failures() const override { return failed_; }

 private:
  ClutterState state_;
  FailureDraws failures_;
  std::size_t executions_ = 0;
  std::size_t failed_ = 0;
};

}  // namespace tamp::domains::clutter
