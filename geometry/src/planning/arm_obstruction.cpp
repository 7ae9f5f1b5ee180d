#include "tamp/geometry/planning/arm_obstruction.h"

#include <algorithm>
#include <cmath>
#include <set>

#include "tamp/geometry/collision/collision_backend.h"
#include "tamp/geometry/geometry_error.h"

namespace tamp::geometry {

ArmObstruction identifyArmObstruction(const Scene& scene, const std::string& target,
                                      std::shared_ptr<const RobotModel> robot, const Agent& agent,
                                      const Eigen::Isometry3d& robot_base,
                                      const Eigen::VectorXd& state, std::mt19937_64& rng,
                                      const GraspOptions& options, int approach_steps) {
  const Body* body = scene.findBody(target);
  if (!body)
    throw GeometryError("identifyArmObstruction: no object named '" + target + "' in the scene");
  Scene others = scene;
  others.movable.erase(std::remove_if(others.movable.begin(), others.movable.end(),
                                      [&](const Body& b) { return b.name == target; }),
                       others.movable.end());
  std::set<std::string> movable, fixed;
  for (const Body& b : others.movable) movable.insert(b.name);
  for (const Body& b : others.fixed) fixed.insert(b.name);
  auto checker = makeCollisionChecker(CollisionWorld::fromScene(robot, robot_base, others));

  Eigen::VectorXd open = state;
  if (agent.spec.gripper) robot->setGripperOpening(agent, agent.spec.gripper->max_opening, open);
  GraspOptions ik_only = options;
  ik_only.require_ik = true;
  const std::vector<Grasp> grasps =
      sideGrasps(*body, *robot, agent, robot_base, open, rng, ik_only, nullptr);
  const Eigen::Isometry3d chain_base = robot_base * robot->linkPose(open, agent.base_link);
  auto withJoints = [&](Eigen::VectorXd q, const Eigen::VectorXd& joints) {
    for (std::size_t i = 0; i < agent.variables.size(); ++i)
      q[agent.variables[i]] = joints[static_cast<Eigen::Index>(i)];
    return q;
  };

  ArmObstruction best;
  for (const Grasp& g : grasps) {
    Eigen::VectorXd at = open;
    if (agent.spec.gripper) robot->setGripperOpening(agent, g.opening + 0.01, at);
    const IkResult pre = agent.chain->inverse(chain_base.inverse() * g.pre_grasp, g.joints, rng);
    if (!pre.solution) continue;
    bool feasible = true;
    std::set<std::string> touched;
    for (int k = 0; k <= approach_steps + 1 && feasible; ++k) {
      const double s = static_cast<double>(k) / (approach_steps + 1);
      const Eigen::VectorXd joints = (1.0 - s) * *pre.solution + s * g.joints;
      for (const auto& [a, b] : checker->collidingPairs(withJoints(at, joints))) {
        // A fixed body in the way makes the angle infeasible; a movable one is an obstacle.
        // Robot-robot contacts are left to the planners: the simplified models touch
        // themselves (Baxter's wrist and forearm) in many poses that planning then avoids.
        if (movable.count(a)) touched.insert(a);
        if (movable.count(b)) touched.insert(b);
        if (fixed.count(a) || fixed.count(b)) feasible = false;
      }
    }
    if (!feasible) continue;
    const bool better =
        !best.feasible || touched.size() < best.obstacles.size() ||
        (touched.size() == best.obstacles.size() && std::abs(g.angle) < std::abs(best.angle));
    if (!better) continue;
    best.feasible = true;
    best.angle = g.angle;
    best.obstacles.clear();
    for (const Body& b : others.movable)  // scene order
      if (touched.count(b.name)) best.obstacles.push_back(b.name);
  }
  return best;
}

}  // namespace tamp::geometry
