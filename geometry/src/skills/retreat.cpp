#include "tamp/geometry/skills/retreat.h"

#include <algorithm>
#include <vector>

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
    if (agent.spec.gripper && options.open_gripper)
      ctx.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, open);
    const Eigen::Isometry3d tool_now = ctx.toolPose(agent, open);
    auto checker = ctx.checker(options.motion.world());
    // The full back-off first, then shorter ones, then straight up (what is beside the wrist
    // can stand in the way back along the approach, rarely above it): the first that touches no
    // object on its way (it is executed as one joint-space line, checked here as the planner
    // checks its edges: the opened fingers pass beside the object just released and its
    // neighbours), else the first whose end touches none, else the first IK reaches (the home
    // plan below gets out of what it still touches).
    struct Move {
      double back, up;  ///< fractions of back_off and of rise
    };
    std::vector<Eigen::VectorXd> path{open};
    std::optional<Eigen::VectorXd> fallback, end_clear;
    for (const Move move :
         {Move{1.0, 1.0}, Move{0.6, 0.6}, Move{0.3, 0.3}, Move{0.0, 1.0}, Move{0.0, 2.0}}) {
      Eigen::Isometry3d back = tool_now;
      if (agent.spec.gripper)
        back.translation() -=
            move.back * options.back_off * (tool_now.linear() * agent.spec.gripper->approach_axis);
      back.translation().z() += move.up * options.rise;
      // In the branch the arm is in: executed as a joint-space line, a jump to another IK
      // branch would swing the arm through the object it just released.
      IkOptions ik = options.ik;
      const Eigen::VectorXd now = jointsOf(agent, open);
      ik.filter = [&](const Eigen::VectorXd& q) {
        return (q - now).cwiseAbs().maxCoeff() < options.max_joint_step &&
               (!options.ik.filter || options.ik.filter(q));
      };
      const auto q = solveIkAt(ctx, agent, back, now, rng, ik);
      if (!q) continue;
      const Eigen::VectorXd at = withJoints(agent, open, *q);
      if (!fallback) fallback = at;
      if (!checker->isValid(at)) continue;
      if (!end_clear) end_clear = at;
      if (segmentValid(*ctx.robot, agent, *checker, open, at,
                       options.motion.planner.max_displacement,
                       options.motion.planner.reach_margin)) {
        end_clear = at;
        break;
      }
    }
    if (end_clear) fallback = end_clear;
    if (fallback) path.push_back(*fallback);
    sim.executePath(path);
  }
  result.status = ActionStatus::Done;
  if (!home) return result;
  const ActionResult back = planHome(sim, agent_name, options.motion, next_seed, *home);
  result.add(back);
  result.status = back.status;
  return result;
}

ActionResult planHome(Simulator& sim, const std::string& agent_name, const MotionOptions& motion,
                      const std::function<std::uint64_t()>& next_seed,
                      const Eigen::VectorXd& home) {
  ActionResult result;
  const PlanningContext ctx = PlanningContext::observe(sim, motion.backend);
  const Agent& agent = ctx.agent(agent_name);
  CollisionWorld world = ctx.collisionWorld(motion.world());
  {
    // Still touching something (no back-off got clear): plan out of those contacts, but never
    // through a movable object: allowed, the arm would sweep it away on its way home.
    auto touching = ctx.checker(world);
    auto movable = [&](const std::string& name) {
      return std::any_of(ctx.scene.movable.begin(), ctx.scene.movable.end(),
                         [&](const Body& b) { return b.name == name; });
    };
    for (const auto& [a, b] : touching->collidingPairs(ctx.state))
      if (!movable(a) && !movable(b)) world.allowed.allow(a, b);
  }
  auto checker = ctx.checker(world);
  MotionPlanner planner(ctx.robot, ctx.robot_base, *checker, motion.planner);
  PlanRequest req;
  req.agent = agent_name;
  req.start = ctx.state;
  req.goal_joints = jointsOf(agent, home);
  req.time_limit = motion.time_limit;
  req.deadline = motion.deadline;
  AttemptOptions attempts;
  attempts.attempts = motion.attempts;
  attempts.after = [&](const PlanResult& r) { result.count(r); };
  const AttemptsOutcome planned = planWithAttempts(planner, req, next_seed, attempts);
  if (planned.ok()) {
    sim.executePath(planned.result.path);
    result.status = ActionStatus::Done;
  } else {
    result.status = ActionStatus::NoPlan;
  }
  return result;
}

}  // namespace tamp::geometry
