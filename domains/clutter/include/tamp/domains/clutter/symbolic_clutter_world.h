#pragma once
// The simulated world of the `symbolic` clutter world: the ground truth ClutterState and the
// seeded failure model for the paper's "actuation or grasping errors".
//
// Whether the n-th execution of a primitive kind on a given object fails is a pure function of
// (seed, kind, object, n), not of the order in which a planner happens to act, so both planners
// meet the same failures on the same instance. A failed execution changes nothing: the object
// stays where it was (on the table, or in the hand that held it).

#include <cstdint>
#include <unordered_map>

#include "tamp/domains/clutter/clutter_world.h"

namespace tamp::domains::clutter {

struct FailureModel {
  double grasp = 0.0, push = 0.0, place = 0.0, handover = 0.0;
  double probability(PrimitiveKind kind) const;
  /// Off: the default in tests.
  static FailureModel none() { return {}; }
  /// The default of experiments: errors common enough to make retry graphs appear.
  static FailureModel experiments() { return {0.3, 0.3, 0.1, 0.1}; }
};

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
  FailureModel failures_;
  std::uint64_t seed_;
  std::unordered_map<std::uint64_t, std::uint32_t> tries_;  // (kind, object) -> executions
  std::size_t executions_ = 0;
  std::size_t failed_ = 0;
};

}  // namespace tamp::domains::clutter
