#pragma once
// The outcome of a skill carried out in the Simulator, with its motion-planning figures.

#include <cstdint>
#include <string_view>

#include "tamp/geometry/collision/collision_backend.h"
#include "tamp/geometry/planning/motion_planner.h"
#include "tamp/geometry/planning/planning_context.h"

namespace tamp::geometry {

enum class ActionStatus { Done, NoGrasp, NoPlan, NoPlacePose, NotHolding, Failed };
std::string_view actionStatusName(ActionStatus status);

struct ActionResult {
  ActionStatus status = ActionStatus::NoPlan;
  int plan_attempts = 0;
  double planning_time = 0.0;  ///< s, all attempts: goal IK and OMPL
  std::uint64_t collision_checks = 0;
  bool ok() const { return status == ActionStatus::Done; }
  /// Adds one attempt's figures: its goal sampling (IK, often the larger part for a place
  /// among neighbours) and its OMPL solve.
  void count(const PlanResult& r) {
    ++plan_attempts;
    planning_time += r.ik_time + r.planning_time;
    collision_checks += r.collision_checks;
  }
  /// Adds another result's figures (its status is not taken).
  void add(const ActionResult& r) {
    plan_attempts += r.plan_attempts;
    planning_time += r.planning_time;
    collision_checks += r.collision_checks;
  }
};

/// How a skill plans its free motions.
struct MotionOptions {
  int attempts = 3;         ///< OMPL attempts per goal
  double time_limit = 1.0;  ///< s per attempt (the paper's 1 s)
  Deadline deadline;        ///< the run's overall deadline (PlanRequest::deadline)
  CollisionBackend backend = CollisionBackend::Fcl;
  /// How finely the planner checks its edges (MotionPlannerOptions::max_step, rad): finer where
  /// thin obstacles (a 3 cm disk) could slip between two checked states.
  MotionPlannerOptions planner;
  /// Plan out of the contacts of the start: the robot's self contacts there, and a held object
  /// touching a fixed body (just lifted from it). Unchecked straight moves (lift, IK steps) can
  /// leave a simplified model in a self contact its SRDF does not disable; without the allowance
  /// every later query would fail on an invalid start.
  bool allow_start_contacts = false;
  /// The collision world the skill's free motions are planned in.
  WorldOptions world() const {
    WorldOptions w;
    w.held_may_touch_fixed = allow_start_contacts;
    w.self_contacts_at_state = allow_start_contacts;
    return w;
  }
};

}  // namespace tamp::geometry
