#pragma once
// What the symbolic multi_clutter world knows of a Panda's side grasps in the plane of the
// table. The paper (5.2.1) plans, for every grasp angle in [-pi/2, pi/2] around the target (0:
// straight from the robot's side), a motion that ignores the obstacles, and keeps the angles
// with a plan. The symbolic world has no motion planner; it keeps an angle when its pre-grasp
// point lies within the arm's reach and the approach direction turns at most `wrist_limit` away
// from the ray from the base to the pre-grasp point (a side grasp the forearm and wrist can
// still line up with). Like the paper's plans, it ignores every obstacle.

#include <numbers>

namespace tamp::domains::multi_clutter {

struct GraspModel {
  double reach = 0.855;     ///< m: a Panda's reach from its base
  double pre_grasp = 0.10;  ///< m: the pre-grasp point's distance from the object's axis
  double wrist_limit = std::numbers::pi / 3;  ///< rad
  int angle_steps = 19;               ///< angles discretising [-pi/2, pi/2] (10 degree steps)
  double end_effector_radius = 0.08;  ///< m: the gripper's bounding sphere
};

}  // namespace tamp::domains::multi_clutter
