#include "tamp/geometry/skills/pick.h"

#include <algorithm>
#include <cmath>

#include "tamp/geometry/planning/plan_attempts.h"
#include "tamp/geometry/planning/planning_context.h"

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

std::optional<Eigen::VectorXd> straightPreGrasp(const PlanningContext& context, const Agent& agent,
                                                const Grasp& grasp, const Eigen::VectorXd& at,
                                                CollisionChecker& checker, std::mt19937_64& rng) {
  const int tool = context.toolLink(agent);
  IkOptions ik;
  Eigen::VectorXd probe = at;
  ik.filter = [&](const Eigen::VectorXd& q) {
    setJoints(agent, q, probe);
    return checker.isValid(probe) && movesToolStraight(*context.robot, tool, probe, at);
  };
  const auto q = solveIkAt(context, agent, grasp.pre_grasp, jointsOf(agent, at), rng, ik);
  if (!q) return std::nullopt;
  return withJoints(agent, at, *q);
}

std::optional<std::vector<Eigen::VectorXd>> straightToolPath(
    const PlanningContext& context, const Agent& agent, const Eigen::VectorXd& from,
    const Eigen::Vector3d& offset, double step, std::mt19937_64& rng, double tolerance) {
  const int tool = context.toolLink(agent);
  const Eigen::Isometry3d start = context.toolPose(agent, from);
  const int steps = std::max(1, static_cast<int>(std::ceil(offset.norm() / step)));
  std::vector<Eigen::VectorXd> path;
  Eigen::VectorXd at = from;
  for (int i = 1; i <= steps; ++i) {
    Eigen::Isometry3d target = start;
    target.translation() += offset * (static_cast<double>(i) / steps);
    IkOptions ik;
    Eigen::VectorXd probe = at;
    ik.filter = [&](const Eigen::VectorXd& q) {
      setJoints(agent, q, probe);
      return movesToolStraight(*context.robot, tool, at, probe, tolerance);
    };
    const auto q = solveIkAt(context, agent, target, jointsOf(agent, at), rng, ik);
    if (!q) return std::nullopt;
    at = withJoints(agent, at, *q);
    path.push_back(at);
  }
  return path;
}

std::optional<PickMotion> pickGoal(const PlanningContext& context, const Agent& agent,
                                   const Grasp& grasp, const PickOptions& options,
                                   CollisionChecker& checker, std::mt19937_64& rng,
                                   CollisionChecker* lift_checker) {
  const RobotModel& robot = *context.robot;
  Eigen::VectorXd at = withJoints(agent, context.state, grasp.joints);
  robot.setGripperOpening(agent, grasp.opening + 0.01, at);
  std::optional<Eigen::VectorXd> pre;
  std::vector<Eigen::VectorXd> approach;
  if (options.approach_step > 0.0) {
    // From the grasp back out to the pre-grasp, each step on the line, executed reversed; every
    // state clear (the opened fingers pass beside the object until they close, and beside its
    // neighbours).
    const auto out = straightToolPath(context, agent, at,
                                      grasp.pre_grasp.translation() - grasp.tool_pose.translation(),
                                      options.approach_step, rng, options.approach_step / 4);
    if (!out) return std::nullopt;
    if (std::any_of(out->begin(), out->end(),
                    [&](const Eigen::VectorXd& q) { return !checker.isValid(q); }) ||
        !checker.isValid(at))
      return std::nullopt;
    pre = out->back();
    approach.assign(out->rbegin() + 1, out->rend());
    approach.push_back(at);
  } else {
    pre = straightPreGrasp(context, agent, grasp, at, checker, rng);
  }
  if (!pre) return std::nullopt;
  std::vector<Eigen::VectorXd> lift;
  if (options.lift_step > 0.0) {
    Eigen::VectorXd closed = at;
    robot.setGripperOpening(agent, grasp.opening - 0.01, closed);
    auto up = straightToolPath(context, agent, closed, options.lift * Eigen::Vector3d::UnitZ(),
                               options.lift_step, rng);
    if (!up) return std::nullopt;
    if (lift_checker && std::any_of(up->begin(), up->end(), [&](const Eigen::VectorXd& q) {
          return !lift_checker->isValid(q);
        }))
      return std::nullopt;
    lift = std::move(*up);
  }
  return PickMotion{grasp, {*pre}, at, 0.0, std::move(lift), std::move(approach)};
}

namespace {

// The free motion to the pre-grasp of `goal` (OMPL, options.motion.attempts), the gripper opened
// around the object first, then the rest of the pick (executePick); nothing when no path was
// found (the arm has not moved).
std::optional<ActionResult> pickThroughGoal(Simulator& sim, const std::string& agent_name,
                                            const std::string& object, MotionPlanner& planner,
                                            const PickMotion& goal, const PickOptions& options,
                                            std::mt19937_64& rng,
                                            const std::function<std::uint64_t()>& next_seed,
                                            const std::function<bool()>& fails,
                                            ActionResult& result) {
  const RobotModel& robot = *sim.robot();
  const Agent& agent = robot.agent(agent_name);
  Eigen::VectorXd start = sim.robotState();
  robot.setGripperOpening(agent, goal.grasp.opening + 0.01, start);
  sim.executePath({start});  // open the gripper where the arm is
  PlanRequest req;
  req.agent = agent_name;
  req.start = sim.robotState();
  req.goal_joints = jointsOf(agent, goal.path.back());
  req.time_limit = options.motion.time_limit;
  req.deadline = options.motion.deadline;
  AttemptOptions attempts;
  attempts.attempts = options.motion.attempts;
  attempts.after = [&](const PlanResult& r) { result.count(r); };
  const AttemptsOutcome planned = planWithAttempts(planner, req, next_seed, attempts);
  if (!planned.ok()) return std::nullopt;
  return executePick(sim, agent_name, object,
                     {goal.grasp, planned.result.path, goal.at, 0.0, goal.lift, goal.approach},
                     options, rng, fails);
}

}  // namespace

ActionResult pick(Simulator& sim, const std::string& agent_name, const std::string& object,
                  const PickOptions& options, std::mt19937_64& rng,
                  const std::function<std::uint64_t()>& next_seed,
                  const std::function<bool()>& fails) {
  ActionResult result;
  PlanningContext ctx = PlanningContext::observe(sim, options.motion.backend);
  const RobotModel& robot = *ctx.robot;
  const Agent& agent = ctx.agent(agent_name);
  const Body* body = ctx.scene.findBody(object);
  if (!body || sim.held(agent_name)) {
    result.status = ActionStatus::NoGrasp;
    return result;
  }
  const CollisionWorld full = ctx.collisionWorld();
  auto free_checker = ctx.checker({.without = object});
  auto full_checker = ctx.checker(full);
  const double max_opening = agent.spec.gripper ? agent.spec.gripper->max_opening : 0.0;
  robot.setGripperOpening(agent, max_opening, ctx.state);
  std::vector<Grasp> grasps = options.grasps.value_or(std::vector<Grasp>{});
  if (!options.grasps) {
    grasps = sideGrasps(ctx, *body, agent, rng, options.grasp, free_checker.get());
    // Straight-on grasps first: they keep the wrist away from the neighbours.
    std::stable_sort(grasps.begin(), grasps.end(), [](const Grasp& a, const Grasp& b) {
      return std::abs(a.angle) < std::abs(b.angle);
    });
  }
  auto checker = ctx.checker(full);
  MotionPlanner planner(ctx.robot, ctx.robot_base, *checker, options.motion.planner);
  result.status = grasps.empty() ? ActionStatus::NoGrasp : ActionStatus::NoPlan;
  for (const Grasp& g : grasps) {
    const std::optional<PickMotion> goal =
        pickGoal(ctx, agent, g, options, *full_checker, rng,
                 options.lift_clear ? free_checker.get() : nullptr);
    if (!goal) continue;
    if (const auto done = pickThroughGoal(sim, agent_name, object, planner, *goal, options, rng,
                                          next_seed, fails, result)) {
      result.status = done->status;
      return result;
    }
  }
  return result;
}

ActionResult pickThrough(Simulator& sim, const std::string& agent_name, const std::string& object,
                         const std::vector<PickMotion>& goals, const PickOptions& options,
                         std::mt19937_64& rng, const std::function<std::uint64_t()>& next_seed,
                         const std::function<bool()>& fails) {
  ActionResult result;
  const PlanningContext ctx = PlanningContext::observe(sim, options.motion.backend);
  if (!ctx.scene.findBody(object) || sim.held(agent_name)) {
    result.status = ActionStatus::NoGrasp;
    return result;
  }
  auto checker = ctx.checker();
  MotionPlanner planner(ctx.robot, ctx.robot_base, *checker, options.motion.planner);
  result.status = goals.empty() ? ActionStatus::NoGrasp : ActionStatus::NoPlan;
  for (const PickMotion& goal : goals)
    if (const auto done = pickThroughGoal(sim, agent_name, object, planner, goal, options, rng,
                                          next_seed, fails, result)) {
      result.status = done->status;
      return result;
    }
  return result;
}

ActionResult executePick(Simulator& sim, const std::string& agent_name, const std::string& object,
                         const PickMotion& motion, const PickOptions& options, std::mt19937_64& rng,
                         const std::function<bool()>& fails) {
  ActionResult result;
  const PlanningContext ctx = PlanningContext::observe(sim, options.motion.backend);
  const RobotModel& robot = *ctx.robot;
  const Agent& agent = ctx.agent(agent_name);
  if (motion.path.empty() || sim.held(agent_name)) {
    result.status = ActionStatus::NoPlan;
    return result;
  }
  // The planner keeps the other variables (fingers) at the start values; so does execution.
  sim.executePath(motion.path);
  // The straight approach, and the way back out along it to the pre-grasp.
  std::vector<Eigen::VectorXd> in = motion.approach, out;
  if (in.empty()) in.push_back(motion.at);
  out.assign(in.rbegin() + 1, in.rend());
  out.push_back(motion.path.back());
  sim.executePath(in);
  if ((fails && fails()) || !sim.grasp(agent_name, object, motion.grasp.axis_distance)) {
    sim.executePath(out);  // the gripper closed on nothing: back off
    result.status = ActionStatus::Failed;
    return result;
  }
  Eigen::VectorXd closed = motion.at;
  robot.setGripperOpening(agent, motion.grasp.opening - 0.01, closed);
  if (options.lift_step > 0.0) {
    const auto up = !motion.lift.empty() ? std::optional<std::vector<Eigen::VectorXd>>(motion.lift)
                                         : straightToolPath(ctx, agent, closed,
                                                            options.lift * Eigen::Vector3d::UnitZ(),
                                                            options.lift_step, rng);
    sim.executePath({closed});
    if (!up) {
      // No straight way up: the object goes back where it was, the arm backs off.
      sim.release(agent_name);
      out.insert(out.begin(), motion.at);
      sim.executePath(out);
      result.status = ActionStatus::Failed;
      return result;
    }
    sim.executePath(*up);
    result.status = ActionStatus::Done;
    return result;
  }
  Eigen::Isometry3d lift = motion.grasp.tool_pose;
  lift.translation().z() += options.lift;
  // The lift is one joint-space segment without a collision check, as the approach: in another
  // IK branch it would swing the arm, object in hand, across the table (it knocked a large box
  // off the table). Without a straight lift the arm stays where it grasped.
  IkOptions ik;
  Eigen::VectorXd probe = closed;
  ik.filter = [&](const Eigen::VectorXd& q) {
    setJoints(agent, q, probe);
    return movesToolStraight(robot, ctx.toolLink(agent), closed, probe);
  };
  const auto up = solveIkAt(ctx, agent, lift, jointsOf(agent, closed), rng, ik);
  sim.executePath(up ? std::vector<Eigen::VectorXd>{closed, withJoints(agent, closed, *up)}
                     : std::vector<Eigen::VectorXd>{closed});
  result.status = ActionStatus::Done;
  return result;
}

}  // namespace tamp::geometry
