#include "tamp/geometry/skills/place.h"

#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/plan_attempts.h"
#include "tamp/geometry/planning/planning_context.h"

namespace tamp::geometry {

ActionResult place(Simulator& sim, const std::string& agent_name, const Region& region,
                   const PlaceOptions& options, std::mt19937_64& rng,
                   const std::function<std::uint64_t()>& next_seed, bool fail) {
  ActionResult result;
  const auto held = sim.held(agent_name);
  if (!held) {
    result.status = ActionStatus::NotHolding;
    return result;
  }
  const PlanningContext ctx = PlanningContext::observe(sim, options.motion.backend);
  const Agent& agent = ctx.agent(agent_name);
  const Body& body = *ctx.scene.findBody(*held);
  const Eigen::Isometry3d object_to_tool = body.pose.inverse() * ctx.toolPose(agent, ctx.state);
  std::vector<Body> others;
  for (const Body& b : ctx.scene.movable)
    if (b.name != body.name) others.push_back(b);
  PlanRequest req;
  req.agent = agent_name;
  req.start = ctx.state;
  req.time_limit = options.motion.time_limit;
  for (const Eigen::Isometry3d& p : placePoses(body, region, others, options.poses, rng)) {
    // The object stands upright whatever its yaw, so the gripper may come from several sides:
    // the grasp's approach direction is turned about the vertical to suit the arm.
    for (double yaw : options.yaws) {
      Eigen::Isometry3d object_pose = p;
      object_pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * body.pose.linear();
      object_pose.translation().z() += options.release_height;
      req.goal_poses.push_back(object_pose * object_to_tool);
    }
  }
  if (req.goal_poses.empty()) {
    result.status = ActionStatus::NoPlacePose;
    return result;
  }
  auto checker = ctx.checker(options.motion.world());
  MotionPlanner planner(ctx.robot, ctx.robot_base, *checker);
  AttemptOptions attempts;
  attempts.attempts = options.motion.attempts;
  attempts.after = [&](const PlanResult& r) { result.count(r); };
  const AttemptsOutcome planned = planWithAttempts(planner, req, next_seed, attempts);
  if (!planned.ok()) {
    result.status = ActionStatus::NoPlan;
    return result;
  }
  if (fail) {
    if (options.failure == PlaceFailure::Drop) sim.release(agent_name);
    result.status = ActionStatus::Failed;
    return result;
  }
  sim.executePath(planned.result.path);
  if (agent.spec.gripper) {
    // Open the fingers while the object is still attached (header).
    Eigen::VectorXd open = sim.robotState();
    ctx.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, open);
    sim.executePath({open});
  }
  sim.release(agent_name);
  result.status = ActionStatus::Done;
  return result;
}

}  // namespace tamp::geometry
