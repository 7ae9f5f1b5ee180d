#pragma once
// The multi-robot clutter scene of the paper's fourth experiment (sections 5.2 and 6.2), in the
// plane of the table: two single-arm robots (Panda-like, side grasps only) on opposite sides of
// a square table of cylinders, T target cylinders among them. Both worlds' planners read this
// plane (obstacle_identification.h); the geometric world lifts it into 3-D with two Pandas
// (geometric_multi_clutter_scene.h).
//
// The table grows with the number of objects (constant density), so the symbolic world reaches
// thousands of objects; the robots' reach stays a Panda's, so on large tables each robot reaches
// only the near part. Targets are drawn among the objects that some robot can grasp.

#include <cstdint>
#include <string>
#include <vector>

#include "tamp/domains/multi_clutter/grasp_model.h"

namespace tamp::domains::multi_clutter {

using ObjectId = std::uint32_t;
using RobotId = std::uint32_t;

struct Point {
  double x = 0.0, y = 0.0;
};

struct SceneObject {
  std::string name;
  Point center;  ///< table frame: the table is [0, side] x [0, side]
  double radius = 0.0;
  bool target = false;
};

struct SceneRobot {
  std::string name;  ///< "robot1", "robot2" (the PDDL encoding's objects)
  Point base;        ///< the arm's base, beside the table
};

struct MultiClutterScene {
  std::vector<SceneObject> objects;
  std::vector<SceneRobot> robots;
  std::vector<ObjectId> targets;  ///< in index order: task t retrieves targets[t]
  double table_side = 0.0;
  GraspModel grasp;
  std::uint64_t seed = 0;
};

struct MultiClutterSceneOptions {
  std::size_t objects = 8;
  std::size_t targets = 2;
  std::uint64_t seed = 1;
  double area_per_object = 0.009;                 ///< m^2 of table per cylinder (about 40% covered)
  double min_table_side = 0.5;                    ///< m: a small table is cluttered too
  double min_radius = 0.025, max_radius = 0.035;  ///< cylinder radii, m
  double gap = 0.01;                              ///< least free space between two cylinders, m
  double base_offset = 0.15;  ///< the bases stand this far from their table edge, m
  GraspModel grasp;
};

/// A seeded scene: robot1 at the middle of the edge y = 0, robot2 facing it at y = side. The
/// same options give the same scene. Throws std::invalid_argument when fewer than `targets`
/// objects are graspable by some robot, or targets is 0, or more than objects.
MultiClutterScene generateMultiClutterScene(const MultiClutterSceneOptions& options);

}  // namespace tamp::domains::multi_clutter
