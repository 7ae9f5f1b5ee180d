#pragma once
// What the Hanoi loops need of a world and of a motion planner, and the symbolic ones: the
// ground truth HanoiState, and the in-the-loop simulation answering from the facts derived from
// the geometric scene (hanoi_geometry.h) whether a primitive has a motion in a configuration.
//
// Hand-overs happen in the air in front of the robot, away from the rods: the symbolic planner
// finds every hand-over feasible (its geometry is the geometric world's, not derived here).
// Every feasible execution succeeds in the symbolic world, except those the run's failure model
// draws to fail (hanoi_failures.h: actuation errors) and those a test's HanoiExecutionFault makes
// fail (as the geometric world's IK and OMPL sampling sometimes does).

#include <cstddef>
#include <functional>
#include <optional>
#include <vector>

#include "tamp/domains/hanoi/hanoi_failures.h"
#include "tamp/domains/hanoi/hanoi_geometry.h"
#include "tamp/domains/hanoi/hanoi_state.h"

namespace tamp::domains::hanoi {

class HanoiWorld {
 public:
  virtual ~HanoiWorld() = default;
  /// Executes `p`: true when it succeeded.
  virtual bool execute(const Primitive& p) = 0;
  /// Whether the last execution failed by the failure model's draw (an actuation error, which says
  /// nothing about the motion: the knowledge base learns nothing from it), not for want of a
  /// motion.
  virtual bool lastFailureDrawn() const = 0;
  virtual const HanoiState& state() const = 0;
  virtual std::size_t executions() const = 0;
  virtual std::size_t failures() const = 0;
};

/// What the motion level found: `primitive` has no motion in `configuration`, the one it was
/// asked in (its grasp does not exist, a stack on another rod is in the way, or the arm cannot
/// lift or lower the disk straight over the rod's top).
struct HanoiObstruction {
  Primitive primitive;
  HanoiState configuration;
  /// How the held disk was held there (a place or hand-over) when the plan's earlier primitives
  /// decided it (picked or taken in the plan); nothing: as held when the plan started.
  std::optional<Grip> grip = std::nullopt;
};

class HanoiMotionPlanner {
 public:
  virtual ~HanoiMotionPlanner() = default;
  /// Candidate motions realising `plan` from `state`; 0 when a primitive has none.
  virtual int simulate(const std::vector<Primitive>& plan, const HanoiState& state) = 0;
  virtual std::size_t attempts() const = 0;
  virtual double seconds() const = 0;
  /// Why the last simulate() that returned 0 found no motion; nothing when a precondition of the
  /// puzzle failed (not a geometric obstruction).
  virtual std::optional<HanoiObstruction> lastObstruction() const = 0;
};

/// Whether the derived geometry gives `p` a motion in `state` (p must be possible there): the
/// grasp of the disk at its level exists and no other rod's stack blocks it; hand-overs always.
bool geometricallyFeasible(const HanoiGeometry& geometry, const HanoiState& state,
                           const Primitive& p);

/// Executions the symbolic world makes fail although the derived facts give them a motion, as
/// the geometric world's IK and OMPL sampling sometimes does: true for a (configuration,
/// primitive) to fail there. A failed execution changes nothing (a place leaves the disk in the
/// hand). Empty: none.
using HanoiExecutionFault = std::function<bool(const HanoiState& state, const Primitive& p)>;

/// The ground truth. Throws std::logic_error for a primitive that is not possible or has no motion
/// (a planner bug: the loops simulate before they execute). `draws`: the failure model's, one per
/// execution (none: nothing drawn).
class SymbolicHanoiWorld final : public HanoiWorld {
 public:
  SymbolicHanoiWorld(const HanoiGeometry& geometry, HanoiState start,
                     HanoiExecutionFault fault = {},
                     std::optional<HanoiFailureDraws> draws = std::nullopt);
  bool execute(const Primitive& p) override;
  bool lastFailureDrawn() const override { return last_failure_drawn_; }
  const HanoiState& state() const override { return state_; }
  std::size_t executions() const override { return executions_; }
  std::size_t failures() const override { return failures_; }

 private:
  const HanoiGeometry& geometry_;
  HanoiState state_;
  HanoiExecutionFault fault_;
  std::optional<HanoiFailureDraws> draws_;
  std::size_t executions_ = 0;
  std::size_t failures_ = 0;
  bool last_failure_drawn_ = false;
};

/// The in-the-loop simulation on the derived facts: one candidate motion per feasible plan.
class SymbolicHanoiMotionPlanner final : public HanoiMotionPlanner {
 public:
  explicit SymbolicHanoiMotionPlanner(const HanoiGeometry& geometry) : geometry_(geometry) {}
  int simulate(const std::vector<Primitive>& plan, const HanoiState& state) override;
  std::size_t attempts() const override { return attempts_; }
  double seconds() const override { return seconds_; }
  std::optional<HanoiObstruction> lastObstruction() const override { return obstruction_; }

 private:
  const HanoiGeometry& geometry_;
  std::size_t attempts_ = 0;
  double seconds_ = 0.0;
  std::optional<HanoiObstruction> obstruction_;
};

}  // namespace tamp::domains::hanoi
