#pragma once
// Base navigation for a mobile base: OMPL planning in SE(2) (x, y, yaw) on a floor plan, the
// base a disc of the robot's footprint radius (so yaw never makes a pose invalid: the base turns
// on the spot; the arms are assumed tucked inside the footprint while it drives). Obstacles are
// rectangles (walls, counters, tables) at any yaw. Sampling is seeded per request; RRTConnect,
// a time bound, the path simplified and densified to `step`.

#include <Eigen/Core>
#include <cstdint>
#include <vector>

#include "tamp/geometry/planning/motion_planner.h"
#include "tamp/geometry/robot/robot_model.h"

namespace tamp::geometry {

/// A rectangle on the floor: centre, half extents along its own axes, yaw.
struct FloorObstacle {
  Eigen::Vector2d centre = Eigen::Vector2d::Zero();
  Eigen::Vector2d half_extents = Eigen::Vector2d::Zero();
  double yaw = 0.0;
};

struct FloorPlan {
  Eigen::Vector2d min = Eigen::Vector2d::Zero();  ///< the room's corners
  Eigen::Vector2d max = Eigen::Vector2d::Zero();
  std::vector<FloorObstacle> obstacles;
  /// Whether a disc of `radius` at `xy` lies inside the room and clear of every obstacle.
  bool isFree(const Eigen::Vector2d& xy, double radius) const;
};

struct BaseNavigationOptions {
  double footprint_radius = 0.35;  ///< m (a PR2 base is 0.67 m square: 0.35 with tucked arms)
  double time_limit = 1.0;         ///< s for OMPL
  std::uint64_t seed = 1;
  double step = 0.05;  ///< m (and rad / footprint radius) between checked states, and path states
};

struct BasePath {
  PlanStatus status = PlanStatus::Timeout;
  std::vector<Eigen::Vector3d> poses;  ///< (x, y, yaw), start to goal
  double planning_time = 0.0;
  bool solved() const { return status == PlanStatus::Solved; }
};

/// A collision-free path of the base from `start` to `goal` (x, y, yaw) on `plan`.
BasePath planBaseMotion(const FloorPlan& plan, const Eigen::Vector3d& start,
                        const Eigen::Vector3d& goal, const BaseNavigationOptions& options = {});

/// The planar base agent's pose (x, y, yaw: its three variables) in the full robot state `state`
/// (e.g. the PR2's "base" agent of robot_library.h).
Eigen::Vector3d basePose(const Agent& base, const Eigen::VectorXd& state);
/// The full robot states along `path` for Simulator::executePath: `state` with the base agent's
/// variables at each pose, everything else (the arms) as in `state`. The yaw is unwrapped from
/// the state's, so the base turns the short way instead of spinning through the +-pi seam.
/// Arm planning from the pose reached needs nothing else: a chain rooted on the base (the PR2's
/// arms on its torso) takes its base pose from the full state (PlanningContext::chainBase).
std::vector<Eigen::VectorXd> baseStates(const Agent& base, const Eigen::VectorXd& state,
                                        const BasePath& path);

}  // namespace tamp::geometry
