#pragma once
// What the multi_clutter loops need of a world and of a motion planner, so that TMP-IDAN and the
// PDDL loop run on the symbolic world (symbolic_multi_clutter_world.h) and on the geometric one
// (geometric_multi_clutter_world.h) alike. Figures are kept per robot.
//
// MultiClutterWorld: the ground truth that executes primitives (possibly failing) and reports
// where every object is. MultiClutterMotionPlanner: the in-the-loop simulation of Workflow 1,
// answering how many candidate motions realise a sequence of primitives from a state (0: none),
// and, when none, what was in the way.

#include <cstdint>
#include <functional>
#include <map>
#include <optional>
#include <vector>

#include "tamp/domains/multi_clutter/multi_clutter_state.h"

namespace tamp::domains::multi_clutter {

class MultiClutterWorld {
 public:
  explicit MultiClutterWorld(std::size_t robots) : executions_(robots, 0), failed_(robots, 0) {}
  virtual ~MultiClutterWorld() = default;

  /// Executes `p`: true when it succeeded, false when it failed (the state is unchanged).
  /// Throws std::logic_error when `p` is not applicable: a planner bug.
  virtual bool execute(const Primitive& p) = 0;
  virtual const MultiClutterState& state() const = 0;
  /// `observer` is called after every execution from now on, after those added before, with the
  /// primitive and whether it succeeded (run traces, the knowledge base's learning).
  void observeExecutions(std::function<void(const Primitive&, bool)> observer) {
    observers_.push_back(std::move(observer));
  }
  /// Whether the last execution failed by the failure model's draw (an actuation error), not for
  /// want of a motion.
  bool lastFailureDrawn() const { return last_failure_drawn_; }
  std::size_t executions(RobotId r) const { return executions_[r]; }
  std::size_t failures(RobotId r) const { return failed_[r]; }
  std::size_t executions() const;
  std::size_t failures() const;

 protected:
  /// Counts one execution of `p` and tells the observers; `drawn`: it failed by the failure
  /// model's draw.
  void executed(const Primitive& p, bool succeeded, bool drawn);

 private:
  std::vector<std::size_t> executions_, failed_;  // by robot
  bool last_failure_drawn_ = false;
  std::vector<std::function<void(const Primitive&, bool)>> observers_;
};

/// What the motion level found in the way of a grasp that had no motion: the movable objects the
/// arm, the open hand and its fingers meet at the robot's least obstructed side grasp now
/// (geometry's arm_obstruction.h), by object id; empty when nothing movable was in the way.
struct GraspObstruction {
  Primitive grasp;
  std::vector<ObjectId> in_the_way;
  /// Those of in_the_way the same robot has a way in to now, as they stand.
  std::vector<ObjectId> graspable;
  /// For each of the others (no way in now): the movable objects in its own way, found the same
  /// way; an object not listed was not asked.
  std::map<ObjectId, std::vector<ObjectId>> their_way;
  /// The other objects on the table the same robot reaches and has a way in to now, as they
  /// stand (the motion level's answer to what could go first); empty when it was not asked.
  std::vector<ObjectId> graspable_now;
};

class MultiClutterMotionPlanner {
 public:
  virtual ~MultiClutterMotionPlanner() = default;
  /// Candidate motions for `plan` from `state`, 0 when some primitive has none.
  virtual int simulate(const std::vector<Primitive>& plan, const MultiClutterState& state) = 0;
  /// After a simulate() that returned 0: what was in the way, when the planner can tell (the
  /// symbolic world's feasibility is the blocking relation the loops already read: never).
  virtual std::optional<GraspObstruction> lastObstruction() const { return std::nullopt; }
  /// Motion queries and their seconds of robot `r` (the geometric world's include the planning
  /// inside its executions).
  virtual std::size_t attempts(RobotId r) const = 0;
  virtual double seconds(RobotId r) const = 0;
  std::size_t totalAttempts(std::size_t robots) const;
  double totalSeconds(std::size_t robots) const;
};

}  // namespace tamp::domains::multi_clutter
