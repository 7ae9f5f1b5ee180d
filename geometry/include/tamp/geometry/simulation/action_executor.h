#pragma once
// ActionExecutor: carries out pick and place for one agent in the Simulator with the whole
// pipeline (grasps -> IK -> OMPL -> execution), several motion planning attempts per action,
// and the seeded FailureModel. A failed action leaves the simulated world consistent (a pick
// that fails does not close the gripper; a place that fails drops the object from above the
// target), and the caller reads the outcome back through perception.

#include <cstdint>
#include <functional>
#include <memory>
#include <random>
#include <string>
#include <string_view>

#include "tamp/geometry/collision/collision_backend.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/motion_planner.h"
#include "tamp/geometry/simulation/failure_model.h"
#include "tamp/geometry/simulation/simulator.h"

namespace tamp::geometry {

enum class ActionStatus { Done, NoGrasp, NoPlan, NoPlacePose, NotHolding, Failed };
std::string_view actionStatusName(ActionStatus status);

struct ActionResult {
  ActionStatus status = ActionStatus::NoPlan;
  int plan_attempts = 0;
  double planning_time = 0.0;  ///< s, all attempts
  std::uint64_t collision_checks = 0;
  bool ok() const { return status == ActionStatus::Done; }
};

struct ExecutorOptions {
  CollisionBackend backend = CollisionBackend::Fcl;
  int attempts = 3;         ///< motion planning attempts per grasp / place pose
  double time_limit = 1.0;  ///< per attempt (the paper's 1 s)
  double lift = 0.10;       ///< m, straight up after a grasp and above a place pose
  int place_poses = 5;
  GraspOptions grasp;
  std::uint64_t seed = 1;
};

/// Whether the joint-space segment from `from` to `to` keeps link `tool` within
/// `position_tolerance` (m) and `orientation_tolerance` (rad) of the straight line and the slerp
/// between its two end poses. The executor's approach to a grasp is such a segment, run without
/// a collision check: from a pre-grasp in another IK branch it would swing the hand through the
/// object instead of moving straight in.
bool movesToolStraight(const RobotModel& robot, int tool, const Eigen::VectorXd& from,
                       const Eigen::VectorXd& to, double position_tolerance = 0.02,
                       double orientation_tolerance = 0.1);

class ActionExecutor {
 public:
  ActionExecutor(std::shared_ptr<const RobotModel> robot, const Eigen::Isometry3d& robot_base,
                 Simulator& simulator, FailureModel& failures, ExecutorOptions options = {});

  ActionResult pick(const std::string& agent, const std::string& object);
  ActionResult place(const std::string& agent, const Region& region);

 private:
  CollisionWorld worldNow(const std::string& without = "") const;
  bool planAndRun(const std::string& agent, const CollisionWorld& world,
                  const Eigen::VectorXd& goal, ActionResult& result);
  /// IK for the agent's tool at `tool` from `state`; a solution must pass `checker` (if any)
  /// and `accept` (if any), both given the full robot state.
  std::optional<Eigen::VectorXd> solveIk(
      const Agent& agent, const Eigen::VectorXd& state, const Eigen::Isometry3d& tool,
      CollisionChecker* checker, const std::function<bool(const Eigen::VectorXd&)>& accept = {});

  std::shared_ptr<const RobotModel> robot_;
  Eigen::Isometry3d robot_base_;
  Simulator& sim_;
  FailureModel& failures_;
  ExecutorOptions options_;
  std::mt19937_64 rng_;
  std::uint64_t query_ = 0;
};

}  // namespace tamp::geometry
