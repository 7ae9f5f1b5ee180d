#pragma once
// The symbolic multi_clutter world: the ground truth MultiClutterState with the clutter domain's
// seeded failure model (clutter_failures.h: grasp, store as place, retrieve as lift), so both
// planners meet the same failures; and its motion planner, whose feasibility is the blocking
// relation (the in-the-loop simulation of Workflow 1 on the state). Figures are kept per robot.

#include <cstdint>
#include <functional>
#include <optional>
#include <vector>

#include "tamp/domains/clutter/clutter_failures.h"
#include "tamp/domains/multi_clutter/multi_clutter_state.h"

namespace tamp::domains::multi_clutter {

class SymbolicMultiClutterWorld {
 public:
  SymbolicMultiClutterWorld(const MultiClutterInstance& instance, clutter::FailureModel failures,
                            std::uint64_t seed);

  /// Executes `p`: true when it succeeded, false when the failure model made it fail (nothing
  /// changes). Throws std::logic_error when `p` is not applicable: a planner bug.
  bool execute(const Primitive& p);
  /// Called after every execution with the primitive and whether it succeeded (run traces);
  /// empty: none.
  void observeExecutions(std::function<void(const Primitive&, bool)> observer) {
    observer_ = std::move(observer);
  }
  const MultiClutterState& state() const { return state_; }
  std::size_t executions(RobotId r) const { return executions_[r]; }
  std::size_t failures(RobotId r) const { return failed_[r]; }
  std::size_t executions() const;
  std::size_t failures() const;

 private:
  MultiClutterState state_;
  clutter::FailureDraws failures_;
  std::vector<std::size_t> executions_, failed_;  // by robot
  std::function<void(const Primitive&, bool)> observer_;
};

/// What the symbolic motion level can say about a primitive without motion: nothing (its
/// feasibility is the blocking relation the planners already read).
struct NoObstruction {};

/// The in-the-loop simulation: a transition's primitives must apply in order from the state;
/// each is one motion query, `candidates` attempts when it applies and one when it does not.
class SymbolicMultiClutterMotionPlanner {
 public:
  explicit SymbolicMultiClutterMotionPlanner(std::size_t robots, int candidates = 2);
  /// Candidate motions for `plan` from `state`, 0 when some primitive cannot apply.
  int simulate(const std::vector<Primitive>& plan, const MultiClutterState& state);
  std::optional<NoObstruction> lastObstruction() const { return std::nullopt; }
  std::size_t attempts(RobotId r) const { return attempts_[r]; }
  double seconds(RobotId r) const { return seconds_[r]; }
  std::size_t attempts() const;
  double seconds() const;

 private:
  int candidates_;
  std::vector<std::size_t> attempts_;  // by robot
  std::vector<double> seconds_;
};

}  // namespace tamp::domains::multi_clutter
