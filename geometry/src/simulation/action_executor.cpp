#include "tamp/geometry/simulation/action_executor.h"

#include <algorithm>
#include <cmath>

#include "tamp/geometry/robot/kinematic_chain.h"

namespace tamp::geometry {

bool movesToolStraight(const RobotModel& robot, int tool, const Eigen::VectorXd& from,
                       const Eigen::VectorXd& to, double position_tolerance,
                       double orientation_tolerance) {
  // The default tolerances: a push of 2 cm leaves the object inside the simulator's 3 cm grasp
  // tolerance, and 0.1 rad turns 11 cm fingers by about 1 cm. A swing through another IK branch
  // is off by decimetres (0.7 m for the Baxter wrist flip that knocked objects away); ten
  // samples see it.
  constexpr int kSamples = 10;
  const Eigen::Isometry3d a = robot.linkPose(from, tool);
  const Eigen::Isometry3d b = robot.linkPose(to, tool);
  const Eigen::Quaterniond qa(a.linear()), qb(b.linear());
  for (int i = 1; i < kSamples; ++i) {
    const double t = static_cast<double>(i) / kSamples;
    const Eigen::Isometry3d p = robot.linkPose(from + t * (to - from), tool);
    const Eigen::Vector3d on_line = (1 - t) * a.translation() + t * b.translation();
    if ((p.translation() - on_line).norm() > position_tolerance) return false;
    const Eigen::Quaterniond off = qa.slerp(t, qb).inverse() * Eigen::Quaterniond(p.linear());
    if (Eigen::AngleAxisd(off).angle() > orientation_tolerance) return false;
  }
  return true;
}

std::string_view actionStatusName(ActionStatus status) {
  switch (status) {
    case ActionStatus::Done:
      return "done";
    case ActionStatus::NoGrasp:
      return "no_grasp";
    case ActionStatus::NoPlan:
      return "no_plan";
    case ActionStatus::NoPlacePose:
      return "no_place_pose";
    case ActionStatus::NotHolding:
      return "not_holding";
    case ActionStatus::Failed:
      return "failed";
  }
  return "?";
}

ActionExecutor::ActionExecutor(std::shared_ptr<const RobotModel> robot,
                               const Eigen::Isometry3d& robot_base, Simulator& simulator,
                               FailureModel& failures, ExecutorOptions options)
    : robot_(std::move(robot)),
      robot_base_(robot_base),
      sim_(simulator),
      failures_(failures),
      options_(options),
      rng_(options.seed) {}

CollisionWorld ActionExecutor::worldNow(const std::string& without) const {
  Scene scene = sim_.scene();
  CollisionWorld world = CollisionWorld::fromScene(robot_, robot_base_, scene);
  for (const Agent& a : robot_->agents())
    if (auto held = sim_.held(a.spec.name)) world.attach(*held, a, sim_.robotState());
  if (!without.empty())
    world.obstacles.erase(
        std::remove_if(world.obstacles.begin(), world.obstacles.end(),
                       [&](const CollisionObject& o) { return o.name == without; }),
        world.obstacles.end());
  return world;
}

std::optional<Eigen::VectorXd> ActionExecutor::solveIk(
    const Agent& agent, const Eigen::VectorXd& state, const Eigen::Isometry3d& tool,
    CollisionChecker* checker, const std::function<bool(const Eigen::VectorXd&)>& accept) {
  const Eigen::Isometry3d base = robot_base_ * robot_->linkPose(state, agent.base_link);
  Eigen::VectorXd full = state;
  IkOptions ik;
  if (checker || accept)
    ik.filter = [&](const Eigen::VectorXd& q) {
      for (std::size_t i = 0; i < agent.variables.size(); ++i) full[agent.variables[i]] = q[i];
      return (!checker || checker->isValid(full)) && (!accept || accept(full));
    };
  Eigen::VectorXd seed(agent.variables.size());
  for (std::size_t i = 0; i < agent.variables.size(); ++i) seed[i] = state[agent.variables[i]];
  IkResult r = agent.chain->inverse(base.inverse() * tool, seed, rng_, ik);
  if (!r.solution) return std::nullopt;
  Eigen::VectorXd out = state;
  for (std::size_t i = 0; i < agent.variables.size(); ++i)
    out[agent.variables[i]] = (*r.solution)[i];
  return out;
}

bool ActionExecutor::planAndRun(const std::string& agent, const CollisionWorld& world,
                                const Eigen::VectorXd& goal, ActionResult& result) {
  auto checker = makeCollisionChecker(world, options_.backend);
  MotionPlanner planner(robot_, robot_base_, *checker);
  const Agent& a = robot_->agent(agent);
  PlanRequest req;
  req.agent = agent;
  req.start = sim_.robotState();
  req.goal_joints.resize(static_cast<Eigen::Index>(a.variables.size()));
  for (std::size_t i = 0; i < a.variables.size(); ++i) req.goal_joints[i] = goal[a.variables[i]];
  req.time_limit = options_.time_limit;
  for (int attempt = 0; attempt < options_.attempts; ++attempt) {
    req.seed = options_.seed * 1000003u + query_++;
    const PlanResult r = planner.plan(req);
    ++result.plan_attempts;
    result.planning_time += r.planning_time;
    result.collision_checks += r.collision_checks;
    if (r.solved()) {
      // The planner keeps the other variables (fingers) at the start values; so does execution.
      sim_.executePath(r.path);
      return true;
    }
    if (r.status != PlanStatus::Timeout) return false;  // invalid start/goal: retrying is useless
  }
  return false;
}

ActionResult ActionExecutor::pick(const std::string& agent_name, const std::string& object) {
  ActionResult result;
  const Agent& agent = robot_->agent(agent_name);
  const Scene scene = sim_.scene();
  const Body* body = scene.findBody(object);
  if (!body || sim_.held(agent_name)) {
    result.status = ActionStatus::NoGrasp;
    return result;
  }
  const CollisionWorld full = worldNow();
  const CollisionWorld without = worldNow(object);
  auto free_checker = makeCollisionChecker(without, options_.backend);
  auto full_checker = makeCollisionChecker(full, options_.backend);
  Eigen::VectorXd state = sim_.robotState();
  robot_->setGripperOpening(agent, agent.spec.gripper ? agent.spec.gripper->max_opening : 0.0,
                            state);
  const int tool =
      agent.spec.gripper ? *robot_->linkIndex(agent.spec.gripper->tool_link) : agent.tip_link;
  std::vector<Grasp> grasps = sideGrasps(*body, *robot_, agent, robot_base_, state, rng_,
                                         options_.grasp, free_checker.get());
  // Straight-on grasps first: they keep the wrist away from the neighbours.
  std::stable_sort(grasps.begin(), grasps.end(), [](const Grasp& a, const Grasp& b) {
    return std::abs(a.angle) < std::abs(b.angle);
  });
  result.status = grasps.empty() ? ActionStatus::NoGrasp : ActionStatus::NoPlan;
  for (const Grasp& g : grasps) {
    Eigen::VectorXd at = state;
    for (std::size_t i = 0; i < agent.variables.size(); ++i) at[agent.variables[i]] = g.joints[i];
    robot_->setGripperOpening(agent, g.opening + 0.01, at);
    Eigen::VectorXd start = sim_.robotState();
    robot_->setGripperOpening(agent, g.opening + 0.01, start);
    // The approach below is one joint-space segment that is not collision checked: it goes
    // straight in only from a pre-grasp in the grasp's IK branch. From another branch (an IK
    // restart after the nearest pre-grasp collided) it swings the hand through the object.
    auto pre = solveIk(agent, at, g.pre_grasp, full_checker.get(), [&](const Eigen::VectorXd& q) {
      return movesToolStraight(*robot_, tool, q, at);
    });
    if (!pre) continue;
    sim_.executePath({start});  // open the gripper where the arm is
    if (!planAndRun(agent_name, full, *pre, result)) continue;
    sim_.executePath({at});  // the straight approach
    if (failures_.shouldFail(ActionKind::Pick) || !sim_.grasp(agent_name, object)) {
      sim_.executePath({*pre});  // the gripper closed on nothing: back off
      result.status = ActionStatus::Failed;
      return result;
    }
    Eigen::VectorXd closed = at;
    robot_->setGripperOpening(agent, g.opening - 0.01, closed);
    Eigen::Isometry3d lift = g.tool_pose;
    lift.translation().z() += options_.lift;
    auto up = solveIk(agent, closed, lift, nullptr);
    sim_.executePath(up ? std::vector<Eigen::VectorXd>{closed, *up}
                        : std::vector<Eigen::VectorXd>{closed});
    result.status = ActionStatus::Done;
    return result;
  }
  return result;
}

ActionResult ActionExecutor::place(const std::string& agent_name, const Region& region) {
  ActionResult result;
  const Agent& agent = robot_->agent(agent_name);
  const auto held = sim_.held(agent_name);
  if (!held) {
    result.status = ActionStatus::NotHolding;
    return result;
  }
  const Scene scene = sim_.scene();
  const Body& body = *scene.findBody(*held);
  const int tool = *robot_->linkIndex(agent.spec.gripper ? agent.spec.gripper->tool_link
                                                         : robot_->links()[agent.tip_link].name);
  const Eigen::Isometry3d tool_now = robot_base_ * robot_->linkPose(sim_.robotState(), tool);
  const Eigen::Isometry3d object_to_tool = body.pose.inverse() * tool_now;
  std::vector<Body> others;
  for (const Body& b : scene.movable)
    if (b.name != body.name) others.push_back(b);
  const CollisionWorld world = worldNow();
  auto checker = makeCollisionChecker(world, options_.backend);
  result.status = ActionStatus::NoPlacePose;
  for (const Eigen::Isometry3d& p : placePoses(body, region, others, options_.place_poses, rng_)) {
    Eigen::Isometry3d object_pose = p;
    object_pose.linear() = body.pose.linear();  // keep the object's orientation as held
    object_pose.translation().z() += 0.002;     // release just above the surface
    const Eigen::Isometry3d tool_at = object_pose * object_to_tool;
    Eigen::Isometry3d tool_above = tool_at;
    tool_above.translation().z() += options_.lift;
    auto above = solveIk(agent, sim_.robotState(), tool_above, checker.get());
    if (!above) continue;
    auto down = solveIk(agent, *above, tool_at, nullptr);
    if (!down) continue;
    result.status = ActionStatus::NoPlan;
    if (!planAndRun(agent_name, world, *above, result)) continue;
    if (failures_.shouldFail(ActionKind::Place)) {
      sim_.release(agent_name);  // dropped from above the place pose
      result.status = ActionStatus::Failed;
      return result;
    }
    sim_.executePath({*down});
    sim_.release(agent_name);
    Eigen::VectorXd open = *down;
    robot_->setGripperOpening(agent, agent.spec.gripper ? agent.spec.gripper->max_opening : 0.0,
                              open);
    Eigen::Isometry3d back = tool_at;
    back.translation() -= 0.08 * (tool_at.linear() * agent.spec.gripper->approach_axis);
    back.translation().z() += 0.03;
    auto retreat = solveIk(agent, open, back, nullptr);
    sim_.executePath(retreat ? std::vector<Eigen::VectorXd>{open, *retreat}
                             : std::vector<Eigen::VectorXd>{open});
    result.status = ActionStatus::Done;
    return result;
  }
  return result;
}

}  // namespace tamp::geometry
