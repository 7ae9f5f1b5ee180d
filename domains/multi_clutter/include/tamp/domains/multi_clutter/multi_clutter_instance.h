#pragma once
// A multi_clutter problem reduced to what the symbolic world and both planners read: the scene,
// and for every robot and object the obstacle set O_{r,x} (obstacle_identification.h), which is
// also the world's blocking relation: robot r grasps x once every object of O_{r,x} has left the
// table. Sets are identified on first use and kept (objects only ever leave the table, so they
// never change), so a run on a large table costs the objects its tasks touch. The feasible grasp
// angles are the plane's (GraspModel) unless the instance is given them (the geometric world plans
// them for the targets before a run: geometric_grasp_angles.h). The knowledge base's
// copy revises the sets with what the motion level finds (addObstacles, clearObstacles).

#include <optional>
#include <string>
#include <vector>

#include "tamp/domains/multi_clutter/multi_clutter_scene.h"
#include "tamp/idan/task_allocator.h"

namespace tamp::domains::multi_clutter {

/// Feasible grasp angles found for every robot and object, and what finding them cost.
struct GivenGraspAngles {
  std::string source;                                    ///< how they were found, for the record
  std::vector<std::vector<std::vector<double>>> angles;  ///< [robot][object], ascending
  std::vector<double> seconds;                           ///< by robot
  std::vector<int> plan_attempts;                        ///< by robot
};

class MultiClutterInstance {
 public:
  explicit MultiClutterInstance(MultiClutterScene scene);
  /// With `given` angles instead of the plane's; every robot and object must have an entry.
  MultiClutterInstance(MultiClutterScene scene, GivenGraspAngles given);

  const MultiClutterScene& scene() const { return scene_; }
  std::size_t numObjects() const { return scene_.objects.size(); }
  std::size_t numRobots() const { return scene_.robots.size(); }
  std::size_t numTasks() const { return scene_.targets.size(); }
  ObjectId target(std::size_t task) const { return scene_.targets[task]; }
  bool isTarget(ObjectId o) const { return scene_.objects[o].target; }

  /// O_{robot,object}; nothing when the robot cannot grasp the object.
  const std::optional<std::vector<ObjectId>>& obstacles(RobotId robot, ObjectId object) const;
  bool reachable(RobotId robot, ObjectId object) const {
    return obstacles(robot, object).has_value();
  }
  /// Every object that must leave the table before `robot` can grasp `object` (the obstacles,
  /// their obstacles, ...), blockers before what they block; `object` itself is not in it.
  /// Objects `gone` says have left already are neither listed nor followed (their own obstacles
  /// are not needed for them any more). Nothing when the robot cannot grasp the object.
  std::optional<std::vector<ObjectId>> blockingClosure(RobotId robot, ObjectId object,
                                                       const std::vector<bool>& gone = {}) const;
  double distanceToRobot(RobotId robot, ObjectId object) const;

  /// Adds `objects` to O_{robot,object} (those not in it yet): what the motion level found in the
  /// way of a grasp the plane calls free. The caller keeps the relation acyclic and every added
  /// object reachable by the robot (blockingClosure relies on both). Requires reachable().
  void addObstacles(RobotId robot, ObjectId object, const std::vector<ObjectId>& objects);
  /// Empties O_{robot,object}: the motion level found a way in to the object with them in place.
  /// Requires reachable().
  void clearObstacles(RobotId robot, ObjectId object);

  /// The allocation problem of the targets: O_{r,t} of every robot and task.
  idan::AllocationProblem allocationProblem() const;

  /// The angles the instance was given; nothing: the plane's.
  const std::optional<GivenGraspAngles>& givenAngles() const { return given_; }

 private:
  MultiClutterScene scene_;
  std::optional<GivenGraspAngles> given_;
  mutable std::vector<std::vector<bool>> known_;  // [robot][object]: obstacles_ computed
  mutable std::vector<std::vector<std::optional<std::vector<ObjectId>>>> obstacles_;
};

}  // namespace tamp::domains::multi_clutter
