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

}  // namespace tamp::geometry
