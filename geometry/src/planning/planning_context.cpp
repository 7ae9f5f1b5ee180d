#include "tamp/geometry/planning/planning_context.h"

#include <algorithm>

#include "tamp/geometry/simulation/scene_perception.h"
#include "tamp/geometry/simulation/simulator.h"

namespace tamp::geometry {

PlanningContext PlanningContext::of(std::shared_ptr<const RobotModel> robot,
                                    const Eigen::Isometry3d& base, Scene scene,
                                    Eigen::VectorXd state) {
  PlanningContext c;
  c.robot = std::move(robot);
  c.robot_base = base;
  c.scene = std::move(scene);
  c.state = std::move(state);
  return c;
}

PlanningContext PlanningContext::observe(const Simulator& simulator, CollisionBackend backend,
                                         ScenePerception* perception) {
  PlanningContext c;
  c.robot = simulator.robot();
  c.robot_base = simulator.robotBase();
  c.scene = perception ? perception->observe(simulator) : simulator.scene();
  c.state = simulator.robotState();
  for (const Agent& a : c.robot->agents())
    if (auto held = simulator.held(a.spec.name)) c.held.push_back({a.spec.name, *held});
  c.backend = backend;
  return c;
}

std::optional<std::string> PlanningContext::heldBy(const std::string& agent) const {
  for (const HeldObject& h : held)
    if (h.agent == agent) return h.object;
  return std::nullopt;
}

CollisionWorld PlanningContext::collisionWorld(const WorldOptions& options) const {
  CollisionWorld world = CollisionWorld::fromScene(robot, robot_base, scene);
  for (const auto& [a, b] : allowed.pairs()) world.allowed.allow(a, b);
  if (options.attach_held)
    for (const Agent& a : robot->agents())
      if (auto object = heldBy(a.spec.name)) {
        world.attach(*object, a, state);
        if (options.held_may_touch_fixed)
          for (const Body& f : scene.fixed) world.allowed.allow(*object, f.name);
      }
  if (!options.without.empty())
    world.obstacles.erase(
        std::remove_if(world.obstacles.begin(), world.obstacles.end(),
                       [&](const CollisionObject& o) { return o.name == options.without; }),
        world.obstacles.end());
  if (options.self_contacts_at_state) world.allowSelfCollisionsAt(state);
  return world;
}

std::unique_ptr<CollisionChecker> PlanningContext::checker(const CollisionWorld& world) const {
  return makeCollisionChecker(world, backend);
}

Eigen::Isometry3d PlanningContext::chainBase(const Agent& agent) const {
  return robot_base * robot->linkPose(state, agent.base_link);
}

int PlanningContext::toolLink(const Agent& agent) const {
  return agent.spec.gripper ? *robot->linkIndex(agent.spec.gripper->tool_link) : agent.tip_link;
}

Eigen::Isometry3d PlanningContext::toolPose(const Agent& agent, const Eigen::VectorXd& q) const {
  return robot_base * robot->linkPose(q, toolLink(agent));
}

Eigen::VectorXd jointsOf(const Agent& agent, const Eigen::VectorXd& state) {
  Eigen::VectorXd q(static_cast<Eigen::Index>(agent.variables.size()));
  for (std::size_t i = 0; i < agent.variables.size(); ++i)
    q[static_cast<Eigen::Index>(i)] = state[agent.variables[i]];
  return q;
}

void setJoints(const Agent& agent, const Eigen::VectorXd& joints, Eigen::VectorXd& state) {
  for (std::size_t i = 0; i < agent.variables.size(); ++i)
    state[agent.variables[i]] = joints[static_cast<Eigen::Index>(i)];
}

Eigen::VectorXd withJoints(const Agent& agent, Eigen::VectorXd state,
                           const Eigen::VectorXd& joints) {
  setJoints(agent, joints, state);
  return state;
}

std::function<bool(const Eigen::VectorXd&)> validIn(const Agent& agent, Eigen::VectorXd full,
                                                    CollisionChecker& checker) {
  return [&agent, &checker, full](const Eigen::VectorXd& q) mutable {
    setJoints(agent, q, full);
    return checker.isValid(full);
  };
}

Eigen::VectorXd ikBranchSeed(const Agent& agent, const Eigen::VectorXd& state, int branch) {
  if (branch == 0) return jointsOf(agent, state);
  if (branch == 1)
    return Eigen::VectorXd::Zero(agent.chain->dof())
        .cwiseMax(agent.chain->lower())
        .cwiseMin(agent.chain->upper());
  return {};
}

std::optional<Eigen::VectorXd> solveIkAt(const PlanningContext& context, const Agent& agent,
                                         const Eigen::Isometry3d& world_pose,
                                         const Eigen::VectorXd& seed, std::mt19937_64& rng,
                                         const IkOptions& options) {
  return agent.chain->inverse(context.chainBase(agent).inverse() * world_pose, seed, rng, options)
      .solution;
}

}  // namespace tamp::geometry
