#pragma once
// The clutter problem of the `geometric` world (paper 6.1.1): a seeded table scene in front of a
// Baxter-like robot (cylinders and boxes, some too wide for the gripper), a storage area by the
// right arm and a hand-over spot on the table's strip nearest the robot, and the ClutterInstance
// both planners reason with, derived from that geometry: each object's closest arm is the nearer
// shoulder (arm mount) in the table plane, and `blockers[o]` (geometricBlockers) is the union of
// - the obstacle identification of paper 5.2.1 (geometry/obstacle_identification.h) for o with
//   its closest arm, IK deciding the feasible grasp angles, and
// - the movable objects that arm touches at its best feasible grasp angle (fewest touched) at
//   the pre-grasp and grasp configurations and the approach between them, checked with FCL
//   (geometry/arm_obstruction.h): what a 2-D test can miss (tall objects by the forearm).
//
// The relation can have cycles (two objects side by side each inside the other's enlarged
// triangle). The loops need an acyclic relation (every object must become free once its
// blockers leave), so only obstacles strictly nearer the object's arm than the object itself are
// kept: a blocker stands between the arm and the object, which is what a side grasp from the
// robot's side must clear. Distance to the arm is a strict order, so no cycle survives.

#include <Eigen/Geometry>
#include <cstdint>
#include <memory>
#include <random>
#include <string>
#include <vector>

#include "tamp/domains/clutter/clutter_instance.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/planning/seed_stream.h"
#include "tamp/geometry/robot/robot_model.h"
#include "tamp/geometry/scene/scene.h"

namespace tamp::domains::clutter {

struct GeometricClutterOptions {
  std::size_t objects = 4;
  std::uint64_t seed = 1;
  std::string robots_dir;  ///< folder with baxter.urdf; empty: the project's domains/robots
  /// Grasp angles tried by 5.2.1 (and by the executor), around the line object -> arm base. A
  /// range narrower than [-pi/2, pi/2] gives the wedge of the paper's figure; the full range
  /// degenerates into a strip (obstacle_identification.h).
  double max_grasp_angle = M_PI / 4;
  int grasp_angles = 5;
  double table_top = 0.0;  ///< z of the table top in the robot's base frame (see the .cpp)
  /// Table area per object (m^2) of the clutter area: its depth is fixed by the arms' reach, its
  /// width is `objects` times this over the depth (at least kMinClutterWidth), so every size is
  /// as dense as the next. 0: the fixed 0.36 x 0.9 m area, however few the objects.
  double area_per_object = kGeometricAreaPerObject;
};

/// The narrowest clutter area of a density-scaled scene (m): room for the hand-over spot and a
/// few objects side by side.
inline constexpr double kMinClutterWidth = 0.2;

/// Everything the geometric world needs besides the instance.
struct GeometricClutterScene {
  std::shared_ptr<const geometry::RobotModel> robot;
  Eigen::Isometry3d robot_base = Eigen::Isometry3d::Identity();
  Eigen::VectorXd robot_state;  ///< start configuration (all variables)
  geometry::Scene scene;        ///< scene.movable[i] is instance.objects[i]
  geometry::Region storage;     ///< by the right arm
  /// The storage area's slots in the order stores fill them (world frame, in its plane).
  std::vector<Eigen::Vector2d> storage_slots;
  geometry::Region handover;  ///< a table spot both arms reach (hand-over via it)
  geometry::GraspOptions grasp;
  ClutterInstance instance;
};

/// The scene's start: its robot at its start configuration, nothing held.
geometry::PlanningContext startContext(const GeometricClutterScene& scene);

/// The grasps execution (and its simulation) tries: twice as many angles as 5.2.1 discretises,
/// so that more grasps survive the collision-filtered IK among neighbours.
geometry::GraspOptions executionGrasp(geometry::GraspOptions grasp);

/// The seeds of the geometric world's and its motion planner's queries, by name (seed_stream.h);
/// the world and the planner each draw from their own stream, so each counts its own queries.
geometry::SeedStream clutterSeeds(std::uint64_t base);

/// A seeded scene and its instance: the same options give the same problem.
GeometricClutterScene generateGeometricClutterScene(const GeometricClutterOptions& options);

/// A hand-built scene from a scene file (geometry/scene_json.h) with `robot` (model "baxter",
/// its base pose), a fixed body "table" with the region "table_top", the regions "storage" and
/// "handover", and exactly one movable object marked `"target": true` that is not too large to
/// grasp. `seed` seeds the instance's blocking test and the run's queries. Throws GeometryError
/// naming the file and the field for what is missing or wrong.
GeometricClutterScene loadGeometricClutterScene(const std::string& path, std::uint64_t seed,
                                                const std::string& robots_dir = "");

/// The ClutterInstance of the context's scene (objects = scene.movable in order; target named
/// `target`): closest arms, large objects (no side grasp fits the gripper), blockers by 5.2.1
/// kept acyclic as described above. Throws std::invalid_argument when `target` is not a movable
/// object.
ClutterInstance clutterInstanceFromScene(const geometry::PlanningContext& context,
                                         const std::string& target,
                                         const geometry::GraspOptions& grasp, std::uint64_t seed);

/// The blocking test of the instance: the objects of the context's scene in the way of grasping
/// `object` with `arm`: 5.2.1's obstacles and the objects the arm touches at its best grasp
/// angle (geometry/arm_obstruction.h), kept when strictly nearer the arm's base than `object`
/// (all of them when `nearer_only` is false). Scene order. Throws std::invalid_argument for an
/// unknown object.
std::vector<std::string> geometricBlockers(const geometry::PlanningContext& context,
                                           const std::string& object, Arm arm,
                                           const geometry::GraspOptions& grasp,
                                           std::mt19937_64& rng, bool nearer_only = true);

/// Baxter's robots folder of this source tree.
std::string defaultRobotsDir();

}  // namespace tamp::domains::clutter
