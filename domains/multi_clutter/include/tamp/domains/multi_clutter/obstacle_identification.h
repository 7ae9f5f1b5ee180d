#pragma once
// Identification of the obstacles (paper section 5.2.1), in the plane of the table: for a robot
// and an object x,
//   1. the feasible grasp angles in [-pi/2, pi/2], alpha the largest and beta the smallest: the
//      plane's (GraspModel, the symbolic world's stand-in for the paper's obstacle-free motion
//      plans), or given (the geometric world plans them: geometric_grasp_angles.h);
//   2. two segments from x's centre toward the robot, at the angles alpha and beta, each ending
//      where there are no more obstacles along it (past the last cylinder the line crosses), and
//      at least as long as the gripper's approach (GraspModel::pre_grasp), which it sweeps
//      whatever is there;
//   3. the triangle of x's centre and the two end points, enlarged on every side by the
//      end-effector's bounding-sphere radius (the points within that distance of the triangle);
//   4. O_{r,x}: the objects whose centre lies in the enlarged triangle.
// Two rules of the testbed that the paper leaves open: only objects nearer the robot's base than
// x count (the enlargement reaches behind x, and an object behind x is not in the way of the
// approach; it also keeps "blocks" acyclic), and targets are never obstacles of one another (each
// is what a task retrieves, not something to re-arrange).

#include <optional>
#include <vector>

#include "tamp/domains/multi_clutter/multi_clutter_scene.h"

namespace tamp::domains::multi_clutter {

/// The grasp angles of the model's discretisation with a feasible side grasp of `object` by
/// `robot`, ascending (0: straight from the robot's side; positive: counter-clockwise).
std::vector<double> feasibleGraspAngles(const MultiClutterScene& scene, RobotId robot,
                                        ObjectId object);

/// The unit direction from `object`'s centre at grasp angle `angle` (the robot's side rotated
/// by `angle`).
Point graspDirection(const MultiClutterScene& scene, RobotId robot, ObjectId object, double angle);

/// Step 2: how far the segment from `object`'s centre along `direction` runs until no obstacle
/// (a non-target object other than `object`) crosses it any more, at least the pre-grasp distance.
double segmentLength(const MultiClutterScene& scene, ObjectId object, Point direction);

struct GraspTriangle {
  double alpha = 0.0, beta = 0.0;  ///< the largest and the smallest feasible grasp angle
  Point apex, alpha_end, beta_end;
};

/// Steps 1-3 before the enlargement; nothing when `robot` has no feasible grasp of `object`.
std::optional<GraspTriangle> graspTriangle(const MultiClutterScene& scene, RobotId robot,
                                           ObjectId object);
/// Steps 2-3 for the feasible angles `angles` (ascending); nothing when there are none.
std::optional<GraspTriangle> graspTriangle(const MultiClutterScene& scene, RobotId robot,
                                           ObjectId object, const std::vector<double>& angles);

/// Distance from `p` to the triangle (0 inside; degenerate triangles are their segments).
double distanceToTriangle(Point p, const GraspTriangle& triangle);

/// O_{robot,object}, by object id; nothing when `robot` cannot grasp `object` at all.
std::optional<std::vector<ObjectId>> identifyObstacles(const MultiClutterScene& scene,
                                                       RobotId robot, ObjectId object);
/// O_{robot,object} for the feasible angles `angles` (ascending); nothing when there are none.
std::optional<std::vector<ObjectId>> identifyObstacles(const MultiClutterScene& scene,
                                                       RobotId robot, ObjectId object,
                                                       const std::vector<double>& angles);

}  // namespace tamp::domains::multi_clutter
