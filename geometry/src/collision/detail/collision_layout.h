#pragma once
// The backend-neutral part of a collision checker: which robot bodies exist, which pairs are
// checked. Both backends build their objects from this, so they answer the same question.

#include <Eigen/Geometry>
#include <string>
#include <utility>
#include <vector>

#include "tamp/geometry/collision/collision_world.h"

namespace tamp::geometry::detail {

struct RobotBody {
  std::string name;  ///< link name, or the held body's name
  int link = -1;
  Shape shape;                                               ///< padded
  Eigen::Isometry3d origin = Eigen::Isometry3d::Identity();  ///< in the link frame
  bool is_static = false;
};

struct CollisionLayout {
  explicit CollisionLayout(const CollisionWorld& world);

  std::vector<RobotBody> bodies;
  std::vector<int> moving;                      ///< bodies checked against obstacles
  std::vector<std::pair<int, int>> self_pairs;  ///< body pairs checked against each other
  std::vector<std::vector<char>> env_allowed;   ///< [body][obstacle]: 1 when allowed

  /// World pose of body `b` given the robot's link poses.
  Eigen::Isometry3d bodyPose(const Eigen::Isometry3d& base,
                             const std::vector<Eigen::Isometry3d>& link_poses, int b) const {
    return base * link_poses[bodies[b].link] * bodies[b].origin;
  }
};

}  // namespace tamp::geometry::detail
