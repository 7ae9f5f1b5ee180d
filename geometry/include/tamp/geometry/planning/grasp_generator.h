#pragma once
// Side grasps and place poses (paper section 5.2.1). A side grasp approaches an upright cylinder
// or box horizontally at its mid-height. Its angle theta in [-pi/2, pi/2] is measured around the
// object's vertical axis from the line that joins the object's centre to the agent's base
// (theta = 0: straight from the robot's side). Grasps are kept when IK finds joint values within
// the limits (and, given a checker, collision-free ones with the object not in its world, from
// the opening until the fingers close on the object).

#include <Eigen/Geometry>
#include <cmath>
#include <cstdint>
#include <random>
#include <vector>

#include "tamp/geometry/collision/collision_checker.h"
#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/robot/kinematic_chain.h"
#include "tamp/geometry/robot/robot_model.h"
#include "tamp/geometry/scene/scene.h"

namespace tamp::geometry {

struct Grasp {
  double angle = 0.0;
  Eigen::Isometry3d tool_pose = Eigen::Isometry3d::Identity();  ///< world frame
  Eigen::Isometry3d pre_grasp = Eigen::Isometry3d::Identity();  ///< backed off along the approach
  double opening = 0.0;    ///< gripper gap to open to before closing
  Eigen::VectorXd joints;  ///< the agent's joints at tool_pose (empty if not checked)
  /// Distance of the tool frame from the object's axis at the grasp: 0 for the side grasps
  /// below (through the axis); a rim grasp of a wide disk holds it at its radius.
  double axis_distance = 0.0;
};

struct GraspOptions {
  int angle_count = 9;  ///< discretisation of [min_angle, max_angle] (endpoints included)
  double min_angle = -M_PI / 2;
  double max_angle = M_PI / 2;
  double standoff = 0.10;   ///< pre-grasp distance along the approach
  double clearance = 0.01;  ///< extra opening and palm clearance
  double height = 0.0;      ///< m of the grasp above the object's mid-height
  bool require_ik = true;   ///< drop grasps without an IK solution
  /// For a box, also the angles in [min_angle, max_angle] whose approach is square to one of
  /// its faces (after the grid's): the narrowest grip, which a grid misses by up to half its
  /// step (a 3.2 cm box 11 deg off square needs 3.8 cm of opening instead of 3.2).
  bool square_to_box_faces = false;
  IkOptions ik;
};

/// The angles of options' grid: angle_count (at least 1) over [min_angle, max_angle], endpoints
/// included; one angle: the middle.
std::vector<double> gridAngles(const GraspOptions& options);

/// Side grasps of `object` for `agent` with the robot at the context's state (only the agent's
/// joints vary). `checker`, when not null, filters IK solutions (it should not contain the
/// object itself): the gripper is checked open and while it closes on the object.
std::vector<Grasp> sideGrasps(const PlanningContext& context, const Body& object,
                              const Agent& agent, std::mt19937_64& rng,
                              const GraspOptions& options = {},
                              CollisionChecker* checker = nullptr);

/// Whether `object` is a box lying on one of its long sides: its longest axis within `tolerance`
/// (rad) of horizontal, one of the other two within it of vertical (a box that toppled).
bool liesOnALongSide(const Body& object, double tolerance = 0.17);

/// Grasps of a box lying on a long side (liesOnALongSide) that right it: the approach straight
/// down onto its upper face at its middle, the fingers square to its faces, closing across its
/// horizontal short axis, both ways round (raised by options.height: the fingertips above the
/// support). Turned a quarter about the closing axis, such a grip is
/// a side grasp of the box standing on its end (the hand level, at the box's middle). With IK
/// joints as sideGrasps (`checker` as there); empty for a box that does not lie on a long side or
/// is wider than the gripper opens.
std::vector<Grasp> rightingGrasps(const PlanningContext& context, const Body& object,
                                  const Agent& agent, std::mt19937_64& rng,
                                  const GraspOptions& options = {},
                                  CollisionChecker* checker = nullptr);

/// Tool pose of one side grasp at `angle` (no IK), and the gap it needs; false if the object is
/// wider than the gripper opens along the closing axis.
bool sideGraspPose(const Body& object, const Agent& agent, const Eigen::Vector3d& agent_base,
                   double angle, const GraspOptions& options, Grasp& grasp);

/// Up to `count` poses for `object` standing upright in `region`, its footprint inside the
/// region and clear (by `clearance`) of `others`' footprints. Seeded; may return fewer.
std::vector<Eigen::Isometry3d> placePoses(const Body& object, const Region& region,
                                          const std::vector<Body>& others, int count,
                                          std::mt19937_64& rng, double clearance = 0.01);

}  // namespace tamp::geometry
