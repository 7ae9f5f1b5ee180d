#pragma once
// CollisionWorld: the backend-neutral description of what a collision checker checks. One robot
// at a base pose, obstacles (the scene's fixed and movable bodies, other robots' links), bodies
// held by the robot (they move with a link), and allowed collision pairs by name.
//
// Rules every backend applies (so FCL and Bullet answer the same question):
// - robot links that can never move (no movable joint above them) are not checked against
//   obstacles: they cannot change during planning, and a base resting on a table must not make
//   every state invalid;
// - self-collision is checked between bodies of different links except adjacent links (a link
//   and its nearest ancestor with geometry), pairs in `allowed`, and a held body against its
//   touch links (the gripper);
// - robot bodies (links and held objects) are grown by `padding` (obstacles are not).

#include <Eigen/Geometry>
#include <memory>
#include <set>
#include <string>
#include <utility>
#include <vector>

#include "tamp/geometry/robot/robot_model.h"
#include "tamp/geometry/scene/scene.h"
#include "tamp/geometry/shape.h"

namespace tamp::geometry {

struct CollisionObject {
  std::string name;
  Shape shape;
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
};

/// A body rigidly attached to a robot link (an object in the gripper).
struct AttachedBody {
  std::string name;
  Shape shape;
  int link = -1;
  Eigen::Isometry3d link_to_body = Eigen::Isometry3d::Identity();
  std::vector<int> touch_links;  ///< links it may touch (the gripper)
};

/// Unordered pairs of names (links, obstacles, held bodies) that may collide.
class AllowedCollisions {
 public:
  void allow(const std::string& a, const std::string& b);
  bool allowed(const std::string& a, const std::string& b) const;
  std::size_t size() const { return pairs_.size(); }
  const std::set<std::pair<std::string, std::string>>& pairs() const { return pairs_; }

 private:
  std::set<std::pair<std::string, std::string>> pairs_;
};

struct CollisionWorld {
  std::shared_ptr<const RobotModel> robot;
  Eigen::Isometry3d robot_base = Eigen::Isometry3d::Identity();  ///< robot root in the world
  std::vector<CollisionObject> obstacles;
  std::vector<AttachedBody> attached;
  AllowedCollisions allowed;
  double padding = 0.0;

  /// Every fixed and movable body of `scene` as an obstacle, and the robot's self-collision pairs
  /// that already collide at its default state allowed (as MoveIt's "default" pairs).
  static CollisionWorld fromScene(std::shared_ptr<const RobotModel> robot,
                                  const Eigen::Isometry3d& robot_base, const Scene& scene);

  /// Moves obstacle `name` into the gripper of `agent` at its current pose relative to the tool
  /// link at `state`; it may touch the links from the agent's wrist on. Throws GeometryError
  /// when there is no such obstacle.
  void attach(const std::string& name, const Agent& agent, const Eigen::VectorXd& state);
  /// Turns a held body back into an obstacle at its pose for `state`.
  void detach(const std::string& name, const Eigen::VectorXd& state);
  /// Adds another robot's links at `state` as obstacles named `prefix` + link name.
  void addRobotObstacles(const RobotModel& other, const Eigen::Isometry3d& other_base,
                         const Eigen::VectorXd& state, const std::string& prefix);
  /// Allows the robot self-collision pairs that collide at `state` (done by fromScene).
  void allowSelfCollisionsAt(const Eigen::VectorXd& state);
};

}  // namespace tamp::geometry
