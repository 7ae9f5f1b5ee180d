#include "tamp/geometry/skills/hand_over.h"

#include <algorithm>
#include <cmath>
#include <optional>

#include "tamp/geometry/planning/plan_attempts.h"
#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/skills/pick.h"

namespace tamp::geometry {

namespace {

// Plans `agent` from the simulator's state to `request`'s goals and executes the path; the
// status of the last attempt when none solved.
std::optional<PlanStatus> planAndMove(Simulator& sim, const std::string& agent, PlanRequest req,
                                      const MotionOptions& options,
                                      const std::function<std::uint64_t()>& next_seed,
                                      ActionResult& result) {
  const PlanningContext ctx = PlanningContext::observe(sim, options.backend);
  auto checker = ctx.checker(options.world());
  MotionPlanner planner(ctx.robot, ctx.robot_base, *checker, options.planner);
  req.agent = agent;
  req.start = ctx.state;
  req.time_limit = options.time_limit;
  req.deadline = options.deadline;
  AttemptOptions attempts;
  attempts.attempts = options.attempts;
  attempts.after = [&](const PlanResult& r) { result.count(r); };
  const AttemptsOutcome planned = planWithAttempts(planner, req, next_seed, attempts);
  if (!planned.ok()) return planned.last;
  sim.executePath(planned.result.path);
  return std::nullopt;
}

bool unreachable(PlanStatus status) {
  return status == PlanStatus::NoIkSolution || status == PlanStatus::InvalidGoal;
}

}  // namespace

ActionResult handOver(Simulator& sim, const std::string& giver, const std::string& taker,
                      const Eigen::Vector3d& position, const HandOverOptions& options,
                      std::mt19937_64& rng, const std::function<std::uint64_t()>& next_seed,
                      bool fail) {
  ActionResult result;
  const auto held = sim.held(giver);
  if (!held || sim.held(taker)) {
    result.status = ActionStatus::NotHolding;
    return result;
  }
  // The taker's grasps where the giver holds the object now: the object left out (it will touch
  // the taker's fingers), the giver's arm in place.
  auto takerGrasps = [&](PlanningContext ctx) {
    const Agent& agent = ctx.agent(taker);
    const Body& body = *ctx.scene.findBody(*held);
    if (agent.spec.gripper)
      ctx.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, ctx.state);
    WorldOptions without;
    without.without = *held;
    without.attach_held = false;
    auto free_checker = ctx.checker(without);
    if (options.taker_grasps)
      return options.taker_grasps(ctx, body, agent, rng, free_checker.get());
    std::vector<Grasp> grasps =
        sideGrasps(ctx, body, agent, rng, options.grasp, free_checker.get());
    std::stable_sort(grasps.begin(), grasps.end(), [](const Grasp& a, const Grasp& b) {
      return std::abs(a.angle) < std::abs(b.angle);
    });
    return grasps;
  };
  // Each grasp's straight pre-grasp (the object held by the giver, an obstacle), checked in
  // order until one has one: the taker's way in, which the giver's fingers or arm can close.
  std::vector<Grasp> grasps;
  std::vector<std::optional<Eigen::VectorXd>> pre_grasps;
  auto preGrasp = [&](const PlanningContext& ctx, CollisionChecker& checker, std::size_t i) {
    while (pre_grasps.size() <= i) {
      const Agent& agent = ctx.agent(taker);
      const Grasp& g = grasps[pre_grasps.size()];
      Eigen::VectorXd at = withJoints(agent, ctx.state, g.joints);
      ctx.robot->setGripperOpening(agent, g.opening + 0.01, at);
      pre_grasps.push_back(straightPreGrasp(ctx, agent, g, at, checker, rng));
    }
    return pre_grasps[i];
  };
  auto takerContext = [&] {
    PlanningContext ctx = PlanningContext::observe(sim, options.motion.backend);
    const Agent& agent = ctx.agent(taker);
    if (agent.spec.gripper)
      ctx.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, ctx.state);
    return ctx;
  };
  {
    // The giver brings the object to the hand-over position, turned by giver_turn; where the
    // arm has no pose for that turn, or the taker no grasp with a straight pre-grasp of the
    // object as it is held there, by the next of turn_steps away from it.
    const PlanningContext start = PlanningContext::observe(sim, options.motion.backend);
    const Agent& agent = start.agent(giver);
    const Body& body = *start.scene.findBody(*held);
    const Eigen::Isometry3d tool = start.toolPose(agent, start.state);
    bool reached = false, way_in = false;
    for (std::size_t i = 0; i < options.turn_steps.size() && !way_in; ++i) {
      const Eigen::Isometry3d turn =
          Eigen::Translation3d(position) *
          Eigen::AngleAxisd(options.giver_turn + options.turn_steps[i], Eigen::Vector3d::UnitZ()) *
          Eigen::Translation3d(-body.pose.translation());
      PlanRequest req;
      req.goal_poses.push_back(turn * tool);
      const std::optional<PlanStatus> failed =
          planAndMove(sim, giver, req, options.motion, next_seed, result);
      if (failed && !unreachable(*failed)) break;  // out of time: no further turn helps
      if (failed) continue;
      reached = true;
      const PlanningContext ctx = takerContext();
      grasps = takerGrasps(ctx);
      pre_grasps.clear();
      auto full_checker = ctx.checker();
      for (std::size_t k = 0; k < grasps.size() && !way_in; ++k)
        way_in = preGrasp(ctx, *full_checker, k).has_value();
    }
    if (!reached) {
      result.status = ActionStatus::NoPlan;
      return result;
    }
  }
  const PlanningContext ctx = takerContext();
  const RobotModel& robot = *ctx.robot;
  const Agent& agent = ctx.agent(taker);
  auto full_checker = ctx.checker();
  result.status = grasps.empty() ? ActionStatus::NoGrasp : ActionStatus::NoPlan;
  for (std::size_t k = 0; k < grasps.size(); ++k) {
    const Grasp& g = grasps[k];
    const auto pre = preGrasp(ctx, *full_checker, k);
    if (!pre) continue;
    Eigen::VectorXd at = withJoints(agent, ctx.state, g.joints);
    robot.setGripperOpening(agent, g.opening + 0.01, at);
    Eigen::VectorXd open = sim.robotState();
    robot.setGripperOpening(agent, g.opening + 0.01, open);
    sim.executePath({open});
    PlanRequest req;
    req.goal_joints = jointsOf(agent, *pre);
    if (planAndMove(sim, taker, req, options.motion, next_seed, result)) continue;
    sim.executePath({at});  // the straight approach
    if (fail || !sim.handOver(giver, taker, g.axis_distance)) {
      sim.executePath({*pre});  // back off, the giver keeps it
      result.status = ActionStatus::Failed;
      return result;
    }
    Eigen::VectorXd closed = sim.robotState();
    robot.setGripperOpening(agent, g.opening - 0.01, closed);
    sim.executePath({closed});
    result.add(retreat(sim, giver, options.retreat, rng, next_seed));
    result.status = ActionStatus::Done;
    return result;
  }
  return result;
}

}  // namespace tamp::geometry
