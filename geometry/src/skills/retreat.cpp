#include "tamp/geometry/skills/retreat.h"

#include "tamp/geometry/planning/plan_attempts.h"
#include "tamp/geometry/planning/planning_context.h"

namespace tamp::geometry {

ActionResult retreat(Simulator& sim, const std::string& agent_name, const RetreatOptions& options,
                     std::mt19937_64& rng, const std::function<std::uint64_t()>& next_seed,
                     const std::optional<Eigen::VectorXd>& home) {
  ActionResult result;
  {
    PlanningContext ctx = PlanningContext::observe(sim, options.motion.backend);
    const Agent& agent = ctx.agent(agent_name);
    Eigen::VectorXd open = ctx.state;
    if (agent.spec.gripper)
      ctx.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, open);
    const Eigen::Isometry3d tool_now = ctx.toolPose(agent, open);
    Eigen::Isometry3d back = tool_now;
    if (agent.spec.gripper)
      back.translation() -=
          options.back_off * (tool_now.linear() * agent.spec.gripper->approach_axis);
    back.translation().z() += options.rise;
    std::vector<Eigen::VectorXd> path{open};
    if (const auto q = solveIkAt(ctx, agent, back, jointsOf(agent, open), rng, options.ik))
      path.push_back(withJoints(agent, open, *q));
    sim.executePath(path);
  }
  result.status = ActionStatus::Done;
  if (!home) return result;
  const PlanningContext ctx = PlanningContext::observe(sim, options.motion.backend);
  const Agent& agent = ctx.agent(agent_name);
  CollisionWorld world = ctx.collisionWorld(options.motion.world());
  {
    // Still touching something (the back-off found no IK): plan out of those contacts.
    auto touching = ctx.checker(world);
    for (const auto& [a, b] : touching->collidingPairs(ctx.state)) world.allowed.allow(a, b);
  }
  auto checker = ctx.checker(world);
  MotionPlanner planner(ctx.robot, ctx.robot_base, *checker);
  PlanRequest req;
  req.agent = agent_name;
  req.start = ctx.state;
  req.goal_joints = jointsOf(agent, *home);
  req.time_limit = options.motion.time_limit;
  AttemptOptions attempts;
  attempts.attempts = options.motion.attempts;
  attempts.after = [&](const PlanResult& r) { result.count(r); };
  const AttemptsOutcome planned = planWithAttempts(planner, req, next_seed, attempts);
  if (planned.ok())
    sim.executePath(planned.result.path);
  else
    result.status = ActionStatus::NoPlan;
  return result;
}

}  // namespace tamp::geometry
