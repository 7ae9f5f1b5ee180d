#pragma once
// The multi_clutter scene in 3-D for the `geometric` world (geometric_multi_clutter_world.h):
// the plane of multi_clutter_scene.h lifted into geometry's types. The world frame is the
// scene's table frame with z up and the table top at z = 0:
// - two Panda arms (domains/robots/panda.urdf) as one robot team (geometry's loadRobotTeam,
//   agents "robot1", "robot2"), each base at its scene pose on the table's plane, turned to face
//   the table's centre, starting at the Panda's ready configuration;
// - the table; beside each robot, on its right outside the table, its retrieval table (where
//   targets go), and behind it its safe space (where re-arranged objects go), with slots on
//   arcs about the base that stores fill outer arc first (docs/multi_clutter.md, "The geometric
//   world"). Robot 2's are robot 1's turned half a turn about the table's centre, so neither
//   robot's tables are in the other's way;
// - every scene cylinder as a movable body (scene.movable[i] is object i) of one height.
// The instance (obstacle sets, blocking) stays the plane's, on the targets' planned grasp angles
// (geometric_grasp_angles.h): both planners reason with it.

#include <Eigen/Geometry>
#include <memory>
#include <string>
#include <vector>

#include "tamp/domains/multi_clutter/multi_clutter_scene.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/robot/robot_model.h"
#include "tamp/geometry/scene/scene.h"

namespace tamp::domains::multi_clutter {

struct GeometricMultiClutterOptions {
  std::string robots_dir;       ///< folder with panda.urdf; empty: the project's domains/robots
  double object_height = 0.16;  ///< m: every cylinder's
};

struct GeometricMultiClutterScene {
  std::shared_ptr<const geometry::RobotModel> robot;  ///< the team; agents by robot name
  Eigen::VectorXd home;                               ///< every arm at its ready configuration
  geometry::Scene scene;
  std::vector<geometry::Region> safe_space;  ///< by robot
  std::vector<geometry::Region> retrieval;   ///< by robot
  /// By robot: where on its safe space stores put objects (world x, y), in the order they fill
  /// them: a store takes the first free ones.
  std::vector<std::vector<Eigen::Vector2d>> safe_slots;
  geometry::GraspOptions grasp;  ///< the side grasps picks try
};

GeometricMultiClutterScene makeGeometricMultiClutterScene(
    const MultiClutterScene& scene, const GeometricMultiClutterOptions& options = {});

/// The scene's start: both robots at home, nothing held.
geometry::PlanningContext startContext(const GeometricMultiClutterScene& scene);

}  // namespace tamp::domains::multi_clutter
