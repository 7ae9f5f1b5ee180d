#pragma once
// What the clutter loops need of a world and of a motion planner, so the same TMP-IDAN and PDDL
// loops run on the symbolic world (blocking structure) and on the geometric one (geometry/).
//
// ClutterWorld: the ground truth that executes primitives (possibly failing) and reports where
// every object is. ClutterMotionPlanner: the in-the-loop simulation of Workflow 1, answering how
// many candidate motions realise a sequence of primitives from a state (0: no motion).

#include <map>
#include <memory>
#include <optional>
#include <string>
#include <vector>

#include "tamp/domains/clutter/clutter_state.h"

namespace tamp::domains::clutter {

class ClutterWorld {
 public:
  virtual ~ClutterWorld() = default;
  /// Executes `p`: true when it succeeded; false when it failed and the world stayed consistent.
  /// A failure may still change the state (the geometric hand-over that neither arm completes
  /// leaves the object on the table): retry `p` only while state().possible(p).
  virtual bool execute(const Primitive& p) = 0;
  /// Where every object is now (what scene perception reads).
  virtual const ClutterState& state() const = 0;
  virtual std::size_t executions() const = 0;
  virtual std::size_t failures() const = 0;
};

/// What the motion level found in the way of a grasp or push it had no motion for: ways to give
/// it one, most promising first, each the movable objects that would have to leave (those the
/// arm meets at its best grasp; those on one push path). No ways: nothing movable was in the way
/// (the robot itself, a fixed body, or no way at all).
struct MotionObstruction {
  Primitive primitive;
  std::vector<std::vector<ObjectId>> ways;
  /// Objects of `ways` that have a collision-free grasp now (by their closest arm, everything
  /// else in place): whatever the blocking relation says, nothing blocks them.
  std::vector<ObjectId> graspable;
};

class ClutterMotionPlanner {
 public:
  virtual ~ClutterMotionPlanner() = default;
  /// Candidate motions realising `plan` from `state`, in order; 0 when there is none.
  virtual int simulate(const std::vector<Primitive>& plan, const ClutterState& state) = 0;
  virtual std::size_t attempts() const = 0;
  /// Seconds spent planning motions (the paper's MP time).
  virtual double seconds() const = 0;
  /// Failed motion queries by cause (the run record's mp_failures); empty when not counted.
  virtual std::map<std::string, std::size_t> failureCounts() const { return {}; }
  /// Whether simulate() plans grasps against the real scene, so that it, not the blocking
  /// relation, decides whether a grasp of the target has a motion (the geometric world); the
  /// symbolic world's feasibility is the relation itself.
  virtual bool decidesGraspFeasibility() const { return false; }
  /// Whether simulate() plans only the first motion of a plan (the geometric world: a later one
  /// starts where executing the earlier ones leaves the world), so that a caller simulates each
  /// later motion once that is reached, before executing it.
  virtual bool simulatesFirstMotionOnly() const { return false; }
  /// Why the last simulate() that returned 0 found no motion for its grasp or push; nothing
  /// when it stopped before planning (a precondition failed) or the planner cannot tell (the
  /// symbolic world, whose feasibility is the blocking relation itself).
  virtual std::optional<MotionObstruction> lastObstruction() const { return std::nullopt; }
};

}  // namespace tamp::domains::clutter
