#pragma once
// Obstacle identification of paper section 5.2.1 ("Identification of the Obstacles"): which
// objects must be re-arranged before a robot can grasp a target.
//
// 1. Grasp angles in [-pi/2, pi/2] (sideGrasps' convention: around the target's vertical axis,
//    theta = 0 on the line from the target to the agent's base) that are feasible when every
//    obstacle is ignored; here: the side grasp has an IK solution within the joint limits.
// 2. alpha = the largest, beta = the smallest feasible angle.
// 3. Two segments from the target's centre towards the robot side at alpha and beta; they end
//    "where there are no more obstacles along their paths". Read here as: the paths are the
//    approach sector between the two lines, and both segments get the length L that puts the
//    triangle's far side beyond every object in that sector (footprints grown by the end
//    effector radius): L = max (p . bisector + r) / cos((alpha - beta) / 2), at most
//    reach / max(cos((alpha - beta) / 2), 0.5), reach = distance to the agent base; 0 if the
//    sector is empty.
// 4. The triangle (target centre, both end points), enlarged on all sides by the end effector's
//    bounding radius (Minkowski sum with a disc: rounded corners).
// 5. The objects whose footprint circle meets the enlarged triangle are the obstacles.
// It is the paper's heuristic, approximate by design. When alpha - beta reaches pi the two
// segments are collinear and the triangle degenerates into a strip through the target, as the
// text implies (objects straight in front are then not found).

#include <Eigen/Geometry>
#include <array>
#include <random>
#include <string>
#include <vector>

#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/robot/robot_model.h"
#include "tamp/geometry/scene/scene.h"

namespace tamp::geometry {

struct ObstacleIdentification {
  std::vector<double> feasible_angles;
  double alpha = 0.0;
  double beta = 0.0;
  std::array<Eigen::Vector2d, 3> triangle{};  ///< target centre, end at alpha, end at beta (xy)
  double enlargement = 0.0;                   ///< end effector bounding radius
  std::vector<std::string> obstacles;         ///< movable objects to re-arrange, scene order
  bool reachable() const { return !feasible_angles.empty(); }
};

/// The geometric part (steps 2-5) for given feasible angles; `robot_xy` is the agent base.
ObstacleIdentification identifyObstaclesForAngles(const Scene& scene, const std::string& target,
                                                  const Eigen::Vector2d& robot_xy,
                                                  const std::vector<double>& feasible_angles,
                                                  double end_effector_radius);

/// All steps for `agent` in the context's scene and state; throws GeometryError for an unknown
/// target.
ObstacleIdentification identifyObstacles(const PlanningContext& context, const Agent& agent,
                                         const std::string& target, std::mt19937_64& rng,
                                         const GraspOptions& options = {});

/// Radius of a sphere around the gripper (the tool link's nearest ancestor with geometry and
/// everything below it) that contains its collision shapes, at `state`.
double endEffectorRadius(const RobotModel& robot, const Agent& agent, const Eigen::VectorXd& state);

}  // namespace tamp::geometry
