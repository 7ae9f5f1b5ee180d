#include "tamp/geometry/skills/place.h"

#include <algorithm>
#include <memory>
#include <optional>

#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/plan_attempts.h"
#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/skills/pick.h"

namespace tamp::geometry {

PlanningContext neighbourClearance(PlanningContext context, double padding) {
  for (Body& b : context.scene.movable) {
    const bool held = std::any_of(context.held.begin(), context.held.end(),
                                  [&](const HeldObject& h) { return h.object == b.name; });
    if (!held) b.shape = b.shape.padded(padding);
  }
  return context;
}

bool fingersOpenClear(const PlanningContext& context, const Agent& agent, CollisionChecker& checker,
                      CollisionChecker& open_checker, const Eigen::Isometry3d& tool_pose,
                      std::mt19937_64& rng) {
  if (!agent.spec.gripper) return true;
  // The fingers' world pose follows from the tool pose and the opening alone, so one valid IK
  // solution of the closed hand decides; without one the motion planner has the last word.
  IkOptions ik;
  ik.max_attempts = 10;
  ik.filter = validIn(agent, context.state, checker);
  const auto joints = solveIkAt(context, agent, tool_pose, jointsOf(agent, context.state), rng, ik);
  if (!joints) return true;
  Eigen::VectorXd open = withJoints(agent, context.state, *joints);
  context.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, open);
  return open_checker.isValid(open);
}

std::vector<Eigen::Isometry3d> releasePoses(const PlanningContext& context, const Agent& agent,
                                            const Eigen::Isometry3d& object_to_tool,
                                            const std::vector<Eigen::Isometry3d>& object_poses,
                                            const PlaceOptions& options, CollisionChecker& checker,
                                            std::mt19937_64& rng) {
  std::vector<Eigen::Isometry3d> tools;
  for (Eigen::Isometry3d object_pose : object_poses) {
    object_pose.translation().z() += options.release_height;
    const Eigen::Isometry3d tool = object_pose * object_to_tool;
    // Onto given poses (a disk onto the one below it) the opened fingers may come near the
    // object underneath: they must not touch it, but need no clearance from it.
    if (options.check_open_fingers &&
        !fingersOpenClear(context, agent, checker, checker, tool, rng))
      continue;
    tools.push_back(tool);
  }
  return tools;
}

std::vector<DescentGoal> descentGoals(const PlanningContext& context, const Agent& agent,
                                      const std::vector<Eigen::Isometry3d>& releases,
                                      const PlaceOptions& options, CollisionChecker& checker,
                                      std::mt19937_64& rng) {
  std::vector<DescentGoal> goals;
  IkOptions ik;
  ik.max_attempts = 8;
  ik.filter = validIn(agent, context.state, checker);
  for (const Eigen::Isometry3d& release : releases)
    for (int branch = 0; branch < options.descent_branches; ++branch) {
      const Eigen::VectorXd seed = ikBranchSeed(agent, context.state, branch);
      const auto q = solveIkAt(context, agent, release, seed, rng, ik);
      if (!q) continue;
      const Eigen::VectorXd at = withJoints(agent, context.state, *q);
      const auto up =
          straightToolPath(context, agent, at, options.descent * Eigen::Vector3d::UnitZ(),
                           options.descent_step, rng);
      if (!up || !checker.isValid(up->back())) continue;
      std::vector<Eigen::VectorXd> down(up->rbegin() + 1, up->rend());
      down.push_back(at);
      goals.push_back({jointsOf(agent, up->back()), std::move(down)});
    }
  return goals;
}

namespace {

// A place whose execution fails (the caller's draw), as options.failure says.
ActionResult failedPlace(Simulator& sim, const std::string& agent_name, const PlaceOptions& options,
                         ActionResult result) {
  if (options.failure == PlaceFailure::Drop) sim.release(agent_name);
  result.status = ActionStatus::Failed;
  return result;
}

// The fingers opened while the object is still attached (header), then the release.
void openAndRelease(Simulator& sim, const std::string& agent_name) {
  const RobotModel& robot = *sim.robot();
  const Agent& agent = robot.agent(agent_name);
  if (agent.spec.gripper) {
    Eigen::VectorXd open = sim.robotState();
    robot.setGripperOpening(agent, agent.spec.gripper->max_opening, open);
    sim.executePath({open});
  }
  sim.release(agent_name);
}

}  // namespace

ActionResult releaseAlong(Simulator& sim, const std::string& agent_name,
                          const std::vector<Eigen::VectorXd>& path, const PlaceOptions& options,
                          bool fail) {
  ActionResult result;
  if (!sim.held(agent_name)) {
    result.status = ActionStatus::NotHolding;
    return result;
  }
  if (fail) return failedPlace(sim, agent_name, options, result);
  sim.executePath(path);
  openAndRelease(sim, agent_name);
  result.status = ActionStatus::Done;
  return result;
}

namespace {

// The common end of every place: OMPL to one of req's goals, the descent of the goal reached
// (descents[i] for goal state i; none without), the fingers opened with the object still
// attached (header), the release.
ActionResult planAndRelease(Simulator& sim, const PlanningContext& ctx,
                            const std::string& agent_name, CollisionChecker& checker,
                            const PlanRequest& req,
                            const std::vector<std::vector<Eigen::VectorXd>>& descents,
                            const PlaceOptions& options,
                            const std::function<std::uint64_t()>& next_seed, bool fail) {
  ActionResult result;
  if (req.goal_poses.empty() && req.goal_states.empty()) {
    result.status = ActionStatus::NoPlacePose;
    return result;
  }
  MotionPlanner planner(ctx.robot, ctx.robot_base, checker, options.motion.planner);
  AttemptOptions attempts;
  attempts.attempts = options.motion.attempts;
  attempts.after = [&](const PlanResult& r) { result.count(r); };
  const AttemptsOutcome planned = planWithAttempts(planner, req, next_seed, attempts);
  if (!planned.ok()) {
    result.status = ActionStatus::NoPlan;
    return result;
  }
  if (fail) return failedPlace(sim, agent_name, options, result);
  sim.executePath(planned.result.path);
  if (!descents.empty() && planned.result.goal_state >= 0)
    sim.executePath(descents[static_cast<std::size_t>(planned.result.goal_state)]);
  openAndRelease(sim, agent_name);
  result.status = ActionStatus::Done;
  return result;
}

// The request's goals with a descent (options.descent > 0): `goals`' tops, their ways down in
// `descents`; the request's pose goals cleared.
void descendTo(std::vector<DescentGoal> goals, PlanRequest& req,
               std::vector<std::vector<Eigen::VectorXd>>& descents) {
  for (DescentGoal& goal : goals) {
    req.goal_states.push_back(std::move(goal.top));
    descents.push_back(std::move(goal.down));
  }
  req.goal_poses.clear();
}

// place and placeAt: with a descent, goal configurations above release configurations (IK in a
// few branches) from which the tool rises straight, and each goal's way down.
ActionResult planAndRelease(Simulator& sim, const PlanningContext& ctx,
                            const std::string& agent_name, CollisionChecker& checker,
                            PlanRequest req, const PlaceOptions& options, std::mt19937_64& rng,
                            const std::function<std::uint64_t()>& next_seed, bool fail) {
  std::vector<std::vector<Eigen::VectorXd>> descents;
  if (options.descent > 0.0 && !req.goal_poses.empty())
    descendTo(descentGoals(ctx, ctx.agent(agent_name), req.goal_poses, options, checker, rng), req,
              descents);
  return planAndRelease(sim, ctx, agent_name, checker, req, descents, options, next_seed, fail);
}

// What place and placeAt start from: the robot and the scene as observed, the held object and
// how the tool holds it, a request from the robot's state, and the place's collision checker.
struct PlaceStart {
  PlanningContext ctx;
  const Agent* agent = nullptr;
  Body body;
  Eigen::Isometry3d object_to_tool;
  PlanRequest req;
  std::unique_ptr<CollisionChecker> checker;
};

std::optional<PlaceStart> placeStart(const Simulator& sim, const std::string& agent_name,
                                     const PlaceOptions& options) {
  const auto held = sim.held(agent_name);
  if (!held) return std::nullopt;
  PlanningContext ctx = PlanningContext::observe(sim, options.motion.backend);
  const Agent& agent = ctx.agent(agent_name);
  Body body = *ctx.scene.findBody(*held);
  const Eigen::Isometry3d object_to_tool = body.pose.inverse() * ctx.toolPose(agent, ctx.state);
  std::unique_ptr<CollisionChecker> checker = ctx.checker(options.motion.world());
  PlaceStart s{std::move(ctx), &agent, std::move(body), object_to_tool, {}, std::move(checker)};
  s.req.agent = agent_name;
  s.req.start = s.ctx.state;
  s.req.time_limit = options.motion.time_limit;
  s.req.deadline = options.motion.deadline;
  return s;
}

ActionResult notHolding() {
  ActionResult result;
  result.status = ActionStatus::NotHolding;
  return result;
}

}  // namespace

ActionResult place(Simulator& sim, const std::string& agent_name, const Region& region,
                   const PlaceOptions& options, std::mt19937_64& rng,
                   const std::function<std::uint64_t()>& next_seed, bool fail) {
  std::optional<PlaceStart> start = placeStart(sim, agent_name, options);
  if (!start) return notHolding();
  const PlanningContext& ctx = start->ctx;
  const Agent& agent = *start->agent;
  const Body& body = start->body;
  const Eigen::Isometry3d& object_to_tool = start->object_to_tool;
  PlanRequest& req = start->req;
  CollisionChecker& checker = *start->checker;
  std::vector<Body> others;
  for (const Body& b : ctx.scene.movable)
    if (b.name != body.name) others.push_back(b);
  // Spots are drawn first in the same order whatever the check keeps, so a region with room
  // gets the spots it got without it; the check has its own generator for the same reason.
  const std::vector<Eigen::Isometry3d> spots = placePoses(
      body, region, others, options.poses * options.spot_oversampling, rng, options.spot_clearance);
  std::mt19937_64 finger_rng = rng;
  auto open_checker =
      neighbourClearance(ctx, options.finger_clearance).checker(options.motion.world());
  int kept = 0;
  for (const Eigen::Isometry3d& p : spots) {
    if (kept == options.poses) break;
    // The object stands upright whatever its yaw, so the gripper may come from several sides:
    // the grasp's approach direction is turned about the vertical to suit the arm. A release
    // pose whose opened fingers would touch a neighbour is dropped (it would knock it over).
    bool any = false;
    for (double yaw : options.yaws) {
      Eigen::Isometry3d object_pose = p;
      object_pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * body.pose.linear();
      object_pose.translation().z() += options.release_height;
      const Eigen::Isometry3d tool = object_pose * object_to_tool;
      if (options.check_open_fingers &&
          !fingersOpenClear(ctx, agent, checker, *open_checker, tool, finger_rng))
        continue;
      req.goal_poses.push_back(tool);
      any = true;
    }
    kept += any ? 1 : 0;
  }
  return planAndRelease(sim, ctx, agent_name, checker, req, options, rng, next_seed, fail);
}

ActionResult placeAt(Simulator& sim, const std::string& agent_name,
                     const std::vector<Eigen::Isometry3d>& object_poses,
                     const PlaceOptions& options, std::mt19937_64& rng,
                     const std::function<std::uint64_t()>& next_seed, bool fail) {
  std::optional<PlaceStart> start = placeStart(sim, agent_name, options);
  if (!start) return notHolding();
  start->req.goal_poses = releasePoses(start->ctx, *start->agent, start->object_to_tool,
                                       object_poses, options, *start->checker, rng);
  return planAndRelease(sim, start->ctx, agent_name, *start->checker, start->req, options, rng,
                        next_seed, fail);
}

std::vector<DescentGoal> placeAtGoals(const PlanningContext& context, const std::string& agent_name,
                                      const std::vector<Eigen::Isometry3d>& object_poses,
                                      const PlaceOptions& options, std::mt19937_64& rng) {
  const std::optional<std::string> held = context.heldBy(agent_name);
  if (!held) return {};
  const Agent& agent = context.agent(agent_name);
  const Eigen::Isometry3d object_to_tool =
      context.scene.findBody(*held)->pose.inverse() * context.toolPose(agent, context.state);
  const std::unique_ptr<CollisionChecker> checker = context.checker(options.motion.world());
  const std::vector<Eigen::Isometry3d> releases =
      releasePoses(context, agent, object_to_tool, object_poses, options, *checker, rng);
  return descentGoals(context, agent, releases, options, *checker, rng);
}

ActionResult placeThrough(Simulator& sim, const std::string& agent_name,
                          std::vector<DescentGoal> goals, const PlaceOptions& options,
                          const std::function<std::uint64_t()>& next_seed, bool fail) {
  std::optional<PlaceStart> start = placeStart(sim, agent_name, options);
  if (!start) return notHolding();
  std::vector<std::vector<Eigen::VectorXd>> descents;
  descendTo(std::move(goals), start->req, descents);
  return planAndRelease(sim, start->ctx, agent_name, *start->checker, start->req, descents, options,
                        next_seed, fail);
}

}  // namespace tamp::geometry
