#pragma once
// MotionPlanner: joint-space planning for one agent of a robot with OMPL (RRTConnect, RRT and a
// few others by name), a time bound per attempt (default 1 s, as in the paper), goals as joint
// values or as tool poses (turned into goal configurations by IK samples that are collision
// free), optional path simplification, and statistics per attempt.
//
// The other agents' joints stay at their values in the start state, so a robot's other arm is
// an obstacle at its current configuration (self-collision); other robots enter the
// CollisionWorld as obstacles (CollisionWorld::addRobotObstacles). OMPL runs with
// solve(timedPlannerTerminationCondition), which does not poll from a helper thread.
// Sampling is seeded per request (PlanRequest::seed). Not thread safe (it owns a clone of the
// collision checker); use one planner per thread.

#include <Eigen/Geometry>
#include <cstdint>
#include <map>
#include <memory>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "tamp/common/deadline.h"
#include "tamp/geometry/collision/collision_checker.h"
#include "tamp/geometry/robot/robot_model.h"

namespace tamp::geometry {

enum class PlanStatus { Solved, Timeout, InvalidStart, InvalidGoal, NoIkSolution };
std::string_view planStatusName(PlanStatus status);

struct PlanRequest {
  std::string agent;
  Eigen::VectorXd start;  ///< all robot variables
  /// The agent's joints, base to tip; empty when only goal_poses are given. (Not an optional:
  /// GCC 12 warns falsely on std::optional<Eigen::VectorXd>.)
  Eigen::VectorXd goal_joints;
  std::vector<Eigen::Isometry3d> goal_poses;  ///< tool poses in the world; any one will do
  /// More goal configurations (the agent's joints, as goal_joints); any one will do, invalid
  /// ones are left out (InvalidGoal when no goal of any kind is left).
  std::vector<Eigen::VectorXd> goal_states;
  std::string planner = "RRTConnect";
  double time_limit = 1.0;  ///< seconds for the planner (IK and simplification not included)
  /// The run's overall deadline: OMPL gets at most what is left of it, and a request made past
  /// it ends Timeout at once, so motion planning never carries a run past its time limit.
  Deadline deadline;
  bool simplify = false;
  std::uint64_t seed = 1;
  int ik_samples_per_pose = 3;  ///< distinct goal configurations tried per goal pose
  /// Passed to the OMPL planner's named parameters, e.g. {"range", "0.5"}.
  std::map<std::string, std::string> planner_params;
};

struct PlanResult {
  PlanStatus status = PlanStatus::Timeout;
  std::vector<Eigen::VectorXd> path;   ///< all robot variables, start to goal (empty unless solved)
  double planning_time = 0.0;          ///< s, OMPL solve
  double ik_time = 0.0;                ///< s, goal sampling
  double simplify_time = 0.0;          ///< s
  std::uint64_t collision_checks = 0;  ///< isValid calls of this attempt (IK filter included)
  int goal_configurations = 0;
  double path_length = 0.0;  ///< joint-space length of the agent's path
  /// Which goal the path reached: its index in goal_states, or -1 (goal_joints or a pose).
  int goal_state = -1;
  /// 1 when the first solution stepped over a contact (MotionPlannerOptions::max_displacement)
  /// and the query was planned again with the bound on every edge; planning_time adds both.
  int replanned_bounded = 0;
  bool solved() const { return status == PlanStatus::Solved; }
};

struct MotionPlannerOptions {
  /// Largest joint-space step (rad, Euclidean over the agent's joints) between two checked
  /// states along an edge.
  double max_step = 0.05;
  /// A solution's edges are checked again so that no point of the agent's links, fingers or held
  /// objects moves more than this (m) between two checked states (edgeChecks); an edge the coarse
  /// joint-space step stepped over a contact on is planned again at that bound. At the end of a
  /// 1 m arm 0.05 rad is 5 cm, more than a slender neighbour's width.
  double max_displacement = 0.01;
  /// Added to the chain's length from a joint to the tool: the fingers and a held object reach
  /// that much further.
  double reach_margin = 0.25;
};

/// How many equal steps the straight joint-space edge `from` -> `to` (the agent's joints) needs
/// so that no point within `lever[i]` of joint i moves more than `max_displacement` per step:
/// ceil(sum_i |dq_i| lever_i / max_displacement), at least 1.
int edgeChecks(const Eigen::VectorXd& from, const Eigen::VectorXd& to, const Eigen::VectorXd& lever,
               double max_displacement);

/// The length of the chain from each of the agent's joints to its tool at `state` (consecutive
/// joint frames are rigidly linked, so this bounds the distance from the joint to any point up to
/// the tool in every configuration), plus `margin` for what lies beyond the tool: edgeChecks'
/// lever arms.
Eigen::VectorXd leverArms(const RobotModel& robot, const Agent& agent, const Eigen::VectorXd& state,
                          double margin);

/// Whether every state of the straight joint-space segment `from` -> `to` (all variables; only
/// the agent's joints differ) is valid in `checker`, checked in edgeChecks' steps: for a
/// segment a skill executes without planning it (a back-off), as the planner checks its edges.
bool segmentValid(const RobotModel& robot, const Agent& agent, CollisionChecker& checker,
                  const Eigen::VectorXd& from, const Eigen::VectorXd& to,
                  double max_displacement = MotionPlannerOptions{}.max_displacement,
                  double reach_margin = MotionPlannerOptions{}.reach_margin);

class MotionPlanner {
 public:
  /// Keeps a clone of `checker`, which must describe the same robot at `robot_base`.
  MotionPlanner(std::shared_ptr<const RobotModel> robot, const Eigen::Isometry3d& robot_base,
                const CollisionChecker& checker, MotionPlannerOptions options = {});
  ~MotionPlanner();

  PlanResult plan(const PlanRequest& request);

  /// Fixes OMPL's process-wide seed and log level, once, before any OMPL use (every planner of
  /// this module calls it).
  static void setUpOmpl();

  /// Planner names accepted in PlanRequest::planner.
  static std::vector<std::string> plannerNames();

  /// Goal configurations for tool pose `pose` (world frame), collision free, within limits;
  /// past `deadline` no further IK is tried (each can take tens of milliseconds of restarts).
  std::vector<Eigen::VectorXd> goalConfigurations(const Agent& agent, const Eigen::VectorXd& start,
                                                  const Eigen::Isometry3d& pose, int count,
                                                  std::uint64_t seed,
                                                  const Deadline& deadline = {});
  CollisionChecker& checker() { return *checker_; }

 private:
  std::shared_ptr<const RobotModel> robot_;
  Eigen::Isometry3d robot_base_;
  std::unique_ptr<CollisionChecker> checker_;
  MotionPlannerOptions options_;
};

}  // namespace tamp::geometry
