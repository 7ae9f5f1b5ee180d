#include "tamp/geometry/collision/collision_world.h"

#include <algorithm>

#include "tamp/geometry/collision/collision_checker.h"
#include "tamp/geometry/collision/fcl/fcl_collision_checker.h"
#include "tamp/geometry/geometry_error.h"

namespace tamp::geometry {

void AllowedCollisions::allow(const std::string& a, const std::string& b) {
  pairs_.insert(a < b ? std::make_pair(a, b) : std::make_pair(b, a));
}

bool AllowedCollisions::allowed(const std::string& a, const std::string& b) const {
  return pairs_.count(a < b ? std::make_pair(a, b) : std::make_pair(b, a)) > 0;
}

std::optional<double> CollisionChecker::distance(const Eigen::VectorXd&) {
  return std::nullopt;
}

CollisionWorld CollisionWorld::fromScene(std::shared_ptr<const RobotModel> robot,
                                         const Eigen::Isometry3d& robot_base, const Scene& scene) {
  CollisionWorld world;
  world.robot = std::move(robot);
  world.robot_base = robot_base;
  for (const std::vector<Body>* list : {&scene.fixed, &scene.movable})
    for (const Body& b : *list) world.obstacles.push_back({b.name, b.shape, b.pose});
  world.allowSelfCollisionsAt(world.robot->defaultState());
  return world;
}

void CollisionWorld::allowSelfCollisionsAt(const Eigen::VectorXd& state) {
  // Self pairs only: a world without obstacles or held bodies, checked by the default backend.
  CollisionWorld self;
  self.robot = robot;
  self.allowed = allowed;
  // 2 mm more than the checker's padding: pairs that merely touch (fingers closed face to face)
  // flip between touching and free with rounding, so they count as colliding here.
  self.padding = padding + 0.002;
  FclCollisionChecker checker(self);
  for (const auto& [a, b] : checker.collidingPairs(state)) allowed.allow(a, b);
}

void CollisionWorld::attach(const std::string& name, const Agent& agent,
                            const Eigen::VectorXd& state) {
  auto it = std::find_if(obstacles.begin(), obstacles.end(),
                         [&](const CollisionObject& o) { return o.name == name; });
  if (it == obstacles.end())
    throw GeometryError("CollisionWorld::attach: no obstacle named '" + name + "'");
  const RobotModel& m = *robot;
  const int tool =
      agent.spec.gripper ? *m.linkIndex(agent.spec.gripper->tool_link) : agent.tip_link;
  std::vector<Eigen::Isometry3d> poses;
  m.forwardKinematics(state, poses);
  AttachedBody held;
  held.name = it->name;
  held.shape = it->shape;
  held.link = tool;
  held.link_to_body = (robot_base * poses[tool]).inverse() * it->pose;
  // The wrist: child link of the chain's last movable joint; it and everything below it may touch.
  int wrist = agent.tip_link;
  if (!agent.variables.empty()) {
    for (const Joint& j : m.joints())
      if (j.variable == agent.variables.back()) wrist = j.child_link;
  }
  for (std::size_t l = 0; l < m.links().size(); ++l) {
    for (int a = static_cast<int>(l); a >= 0;) {
      if (a == wrist) {
        held.touch_links.push_back(static_cast<int>(l));
        break;
      }
      const int pj = m.links()[a].parent_joint;
      a = pj < 0 ? -1 : m.joints()[pj].parent_link;
    }
  }
  obstacles.erase(it);
  attached.push_back(std::move(held));
}

void CollisionWorld::detach(const std::string& name, const Eigen::VectorXd& state) {
  auto it = std::find_if(attached.begin(), attached.end(),
                         [&](const AttachedBody& a) { return a.name == name; });
  if (it == attached.end())
    throw GeometryError("CollisionWorld::detach: no held body named '" + name + "'");
  const Eigen::Isometry3d pose = robot_base * robot->linkPose(state, it->link) * it->link_to_body;
  obstacles.push_back({it->name, it->shape, pose});
  attached.erase(it);
}

void CollisionWorld::addRobotObstacles(const RobotModel& other, const Eigen::Isometry3d& other_base,
                                       const Eigen::VectorXd& state, const std::string& prefix) {
  std::vector<Eigen::Isometry3d> poses;
  other.forwardKinematics(state, poses);
  for (std::size_t l = 0; l < other.links().size(); ++l)
    for (const LinkCollision& c : other.links()[l].collisions)
      obstacles.push_back(
          {prefix + other.links()[l].name, c.shape, other_base * poses[l] * c.origin});
}

}  // namespace tamp::geometry
