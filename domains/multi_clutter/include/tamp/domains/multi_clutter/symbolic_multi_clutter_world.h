#pragma once
// The symbolic multi_clutter world: the ground truth MultiClutterState with the clutter domain's
// seeded failure model (clutter_failures.h: grasp, store as place, retrieve as lift), so both
// planners meet the same failures; and its motion planner, whose feasibility is the blocking
// relation (the in-the-loop simulation of Workflow 1 on the state).

#include <cstdint>
#include <vector>

#include "tamp/domains/clutter/clutter_failures.h"
#include "tamp/domains/multi_clutter/multi_clutter_world.h"

namespace tamp::domains::multi_clutter {

/// The failure kind of the clutter model a multi_clutter primitive draws (both worlds).
clutter::PrimitiveKind failureKind(Primitive::Kind kind);

class SymbolicMultiClutterWorld final : public MultiClutterWorld {
 public:
  SymbolicMultiClutterWorld(const MultiClutterInstance& instance, clutter::FailureModel failures,
                            std::uint64_t seed);

  bool execute(const Primitive& p) override;
  const MultiClutterState& state() const override { return state_; }

 private:
  MultiClutterState state_;
  clutter::FailureDraws failures_;
};

/// The in-the-loop simulation: a transition's primitives must apply in order from the state;
/// each is one motion query, `candidates` attempts when it applies and one when it does not.
class SymbolicMultiClutterMotionPlanner final : public MultiClutterMotionPlanner {
 public:
  explicit SymbolicMultiClutterMotionPlanner(std::size_t robots, int candidates = 2);
  int simulate(const std::vector<Primitive>& plan, const MultiClutterState& state) override;
  std::size_t attempts(RobotId r) const override { return attempts_[r]; }
  double seconds(RobotId r) const override { return seconds_[r]; }

 private:
  int candidates_;
  std::vector<std::size_t> attempts_;  // by robot
  std::vector<double> seconds_;
};

}  // namespace tamp::domains::multi_clutter
