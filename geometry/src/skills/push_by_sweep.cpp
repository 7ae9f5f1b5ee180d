#include "tamp/geometry/skills/push_by_sweep.h"

#include <algorithm>
#include <cmath>
#include <limits>

#include "tamp/geometry/planning/plan_attempts.h"
#include "tamp/geometry/robot/kinematic_chain.h"
#include "tamp/geometry/scene/table_scene_generator.h"

namespace tamp::geometry {

namespace tg = tamp::geometry;

namespace {

bool touchesRegion(const tg::Region& region, const Eigen::Vector2d& xy, double radius) {
  const Eigen::Vector3d local = region.pose.inverse() * Eigen::Vector3d(xy.x(), xy.y(), 0.0);
  return std::abs(local.x()) < 0.5 * region.size.x() + radius &&
         std::abs(local.y()) < 0.5 * region.size.y() + radius;
}

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

// Tool pose with the fingertips at `tip`, the approach axis tilted by `tilt` from straight down
// towards `u` (the hand behind and above the tips), the closing axis horizontal across `u`, so
// the two closed fingers form a face across the push.
Eigen::Isometry3d toolPose(const Eigen::Vector3d& tip, const Eigen::Vector2d& u2, double tilt,
                           const tg::GripperSpec& gripper) {
  const Eigen::Vector3d u(u2.x(), u2.y(), 0.0);
  const Eigen::Vector3d approach = std::sin(tilt) * u - std::cos(tilt) * Eigen::Vector3d::UnitZ();
  const Eigen::Vector3d closing = Eigen::Vector3d::UnitZ().cross(u).normalized();
  // World rotation that takes the gripper's approach and closing axes to the wanted ones.
  Eigen::Matrix3d tool_axes, world_axes;
  tool_axes << gripper.approach_axis, gripper.closing_axis,
      gripper.approach_axis.cross(gripper.closing_axis);
  world_axes << approach, closing, approach.cross(closing);
  Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
  pose.linear() = world_axes * tool_axes.transpose();
  pose.translation() = tip;
  return pose;
}

// One straight push of the object, in the plane: direction, distance, end of its centre.
struct PushPath {
  Eigen::Vector2d u;
  double distance;
  Eigen::Vector2d end;
};

// The pushes planPushes tries, in its order (distance, then direction): sideways first, then
// turned away from the arm by `turns` (past the objects behind it), each pair with the side that
// has more room (clearance of the longest path from the nearest other footprint) first. Those
// whose end leaves the table or touches a `keep_free` region are left out.
std::vector<PushPath> candidatePaths(const tg::Body& body, const tg::Scene& others,
                                     const tg::Region& table,
                                     const std::vector<tg::Region>& keep_free,
                                     const Eigen::Vector2d& arm, const PushOptions& options,
                                     const std::vector<double>& turns) {
  const double radius = tg::footprintRadius(body);
  const Eigen::Vector2d p = body.pose.translation().head<2>();
  const Eigen::Vector2d d = (p - arm).normalized();
  const Eigen::Vector2d side(-d.y(), d.x());
  std::vector<Eigen::Vector2d> directions;
  for (double turn : turns) {
    std::vector<std::pair<double, Eigen::Vector2d>> pair;
    for (double sign : {1.0, -1.0}) {
      const Eigen::Vector2d u = std::cos(turn) * sign * side + std::sin(turn) * d;
      double room = std::numeric_limits<double>::infinity();
      const Eigen::Vector2d end = p + options.distances.back() * u;
      for (const tg::Body& b : others.movable)
        room = std::min(
            room, segmentDistance(b.pose.translation().head<2>(), p, end) - tg::footprintRadius(b));
      pair.emplace_back(room, u);
    }
    if (pair[1].first > pair[0].first) std::swap(pair[0], pair[1]);
    for (const auto& [room, u] : pair) directions.push_back(u);
  }
  std::vector<PushPath> out;
  for (double distance : options.distances)
    for (const Eigen::Vector2d& u : directions) {
      const Eigen::Vector2d end = p + distance * u;
      if (!table.containsFootprint(end, radius, options.table_margin)) continue;
      bool clear = true;
      for (const tg::Region& r : keep_free) clear = clear && !touchesRegion(r, end, radius);
      if (clear) out.push_back({u, distance, end});
    }
  return out;
}

// The other objects whose footprints the object's path meets (within `clearance`), scene order.
// Only what lies ahead counts: a neighbour behind the object, however close, is only left
// further behind (whether the hand fits between them is the arm's check).
std::vector<std::string> pathHits(const tg::Body& body, const tg::Scene& others,
                                  const PushPath& path, double clearance) {
  const double radius = tg::footprintRadius(body);
  const Eigen::Vector2d p = body.pose.translation().head<2>();
  std::vector<std::string> hits;
  for (const tg::Body& b : others.movable) {
    const Eigen::Vector2d at = b.pose.translation().head<2>();
    if ((at - p).dot(path.u) > 0.0 &&
        segmentDistance(at, p, path.end) <= radius + tg::footprintRadius(b) + clearance)
      hits.push_back(b.name);
  }
  return hits;
}

// The scene without `object`.
tg::Scene withoutObject(const tg::Scene& scene, const std::string& object) {
  tg::Scene others = scene;
  others.movable.erase(std::remove_if(others.movable.begin(), others.movable.end(),
                                      [&](const tg::Body& b) { return b.name == object; }),
                       others.movable.end());
  return others;
}

// The scene with `object` moved to `xy`.
tg::Scene withObjectAt(const tg::Scene& scene, const std::string& object,
                       const Eigen::Vector2d& xy) {
  tg::Scene moved = scene;
  for (tg::Body& b : moved.movable)
    if (b.name == object) b.pose.translation().head<2>() = xy;
  return moved;
}

// The fingertips' way for one push: from the hover pose down to the contact gap, through the
// object's place by the distance, 2 cm back and up again; tips[0, in_contact) are the descent
// and the sweep.
struct SweepTips {
  std::vector<Eigen::Vector3d> tips;
  std::size_t in_contact = 0;
  Eigen::Vector3d start;  // where the descent ends and the sweep begins
};

SweepTips sweepTips(const tg::Body& body, const PushPath& path, double table_top,
                    const PushOptions& options) {
  const double radius = tg::footprintRadius(body);
  const Eigen::Vector2d p = body.pose.translation().head<2>();
  const Eigen::Vector2d& u = path.u;
  SweepTips out;
  out.start = Eigen::Vector3d(p.x() - u.x() * (radius + options.contact_gap + 0.005),
                              p.y() - u.y() * (radius + options.contact_gap + 0.005),
                              table_top + options.tip_height);
  std::vector<Eigen::Vector3d>& tips = out.tips;
  const int down = static_cast<int>(std::ceil(options.hover / options.step));
  for (int k = down; k >= 0; --k)
    tips.push_back(out.start + Eigen::Vector3d(0, 0, options.hover * k / down));
  const double sweep = path.distance + options.contact_gap;
  const int steps = static_cast<int>(std::ceil(sweep / options.step));
  const Eigen::Vector3d u3(u.x(), u.y(), 0.0);
  for (int k = 1; k <= steps; ++k) tips.push_back(out.start + u3 * (sweep * k / steps));
  out.in_contact = tips.size();
  const Eigen::Vector3d last = tips.back() - 0.02 * u3;
  tips.push_back(last);
  for (int k = 1; k <= down; ++k)
    tips.push_back(last + Eigen::Vector3d(0, 0, options.hover * k / down));
  return out;
}

// Where the object stands when the tips are at sweep.tips[k]: it moves with them once they
// reach it, and stays at the path's end after the sweep.
Eigen::Vector2d objectAt(const tg::Body& body, const PushPath& path, const SweepTips& sweep,
                         std::size_t k, const PushOptions& options) {
  if (k >= sweep.in_contact) return path.end;
  const Eigen::Vector3d u3(path.u.x(), path.u.y(), 0.0);
  const double moved =
      std::clamp((sweep.tips[k] - sweep.start).dot(u3) - options.contact_gap, 0.0, path.distance);
  return body.pose.translation().head<2>() + moved * path.u;
}

// The collision world of a sweep step: the pushed object where the sweep has pushed it by then,
// touched by the fingers only; held objects stand in it where they are, as obstacles.
class SweepWorld {
 public:
  SweepWorld(const PlanningContext& context, const tg::Agent& agent, std::string object)
      : context_(context), object_(std::move(object)) {
    const tg::RobotModel& robot = *context.robot;
    for (const std::string& finger : agent.spec.gripper->finger_joints)
      for (const tg::Joint& j : robot.joints())
        if (j.name == finger) fingers_.push_back(robot.links()[j.child_link].name);
  }
  std::unique_ptr<CollisionChecker> checkerWithObjectAt(const Eigen::Vector2d& xy) const {
    PlanningContext moved =
        PlanningContext::of(context_.robot, context_.robot_base,
                            withObjectAt(context_.scene, object_, xy), context_.state);
    moved.allowed = context_.allowed;
    moved.backend = context_.backend;
    WorldOptions as_obstacles;
    as_obstacles.attach_held = false;
    tg::CollisionWorld world = moved.collisionWorld(as_obstacles);
    for (const std::string& f : fingers_) world.allowed.allow(object_, f);
    return moved.checker(world);
  }

 private:
  const PlanningContext& context_;
  std::string object_;
  std::vector<std::string> fingers_;
};

// The arm's joints along `sweep` with the tool at `tilt`, each step's IK seeded by the last and
// refused when it jumps (another IK branch) or fails `valid` (given the step); nothing when a
// step has no such solution. The first pose gets more restarts: it has no seed near it.
std::optional<std::vector<Eigen::VectorXd>> sweepJoints(
    const PlanningContext& context, const tg::Agent& agent, const SweepTips& sweep,
    const Eigen::Vector2d& u, double tilt, std::mt19937_64& rng,
    const std::function<bool(std::size_t, const Eigen::VectorXd&)>& valid) {
  Eigen::VectorXd seed = jointsOf(agent, context.state);
  std::vector<Eigen::VectorXd> out;
  for (std::size_t k = 0; k < sweep.tips.size(); ++k) {
    tg::IkOptions ik;
    ik.max_attempts = k == 0 ? 30 : 5;
    ik.filter = [&](const Eigen::VectorXd& joints) {
      return (k == 0 || (joints - seed).cwiseAbs().maxCoeff() < 0.25) && valid(k, joints);
    };
    const auto solution = solveIkAt(
        context, agent, toolPose(sweep.tips[k], u, tilt, *agent.spec.gripper), seed, rng, ik);
    if (!solution) return std::nullopt;
    seed = *solution;
    out.push_back(seed);
  }
  return out;
}

}  // namespace

std::vector<PushMotion> planPushes(const PlanningContext& context, const tg::Agent& agent,
                                   const std::string& object,
                                   const std::vector<tg::Region>& keep_free,
                                   const StillBlocks& still_blocks, std::mt19937_64& rng,
                                   const PushOptions& options) {
  std::vector<PushMotion> out;
  const tg::Scene& scene = context.scene;
  const tg::RobotModel& robot = *context.robot;
  const tg::Body* body = scene.findBody(object);
  const tg::Region* table = scene.findRegion("table_top");
  if (!body || !table || !agent.spec.gripper) return out;
  const double top = table->pose.translation().z();
  const Eigen::Isometry3d chain_base = context.chainBase(agent);
  const tg::Scene others = withoutObject(scene, object);
  // The arm may touch the pushed object with its fingers only, checked with the object where
  // the sweep has pushed it by then.
  const SweepWorld world(context, agent, object);
  Eigen::VectorXd closed = context.state;
  robot.setGripperOpening(agent, 0.0, closed);

  // The fallback directions only when the main ones give no push at any distance, so that a
  // push the main directions find is the one they find alone.
  std::vector<PushPath> paths;
  for (const std::vector<double>* turns : {&options.turns, &options.fallback_turns}) {
    if (!out.empty()) break;
    paths = candidatePaths(*body, others, *table, keep_free, chain_base.translation().head<2>(),
                           options, *turns);
    for (const PushPath& path : paths) {
      if (options.deadline.expired()) return out;
      // The smallest distance that works: paths are in order of distance.
      if (!out.empty() && path.distance > out.front().distance) break;
      if (!pathHits(*body, others, path, options.clearance).empty()) continue;
      if (still_blocks(withObjectAt(scene, object, path.end))) continue;
      const SweepTips sweep = sweepTips(*body, path, top, options);
      for (double tilt : options.tilts) {
        std::unique_ptr<CollisionChecker> checker;
        std::size_t checker_step = 0;
        const auto joints = sweepJoints(
            context, agent, sweep, path.u, tilt, rng, [&](std::size_t k, const Eigen::VectorXd& q) {
              if (!checker || checker_step != k) {
                checker = world.checkerWithObjectAt(objectAt(*body, path, sweep, k, options));
                checker_step = k;
              }
              return checker->isValid(withJoints(agent, closed, q));
            });
        if (!joints) continue;
        PushMotion m;
        m.direction = path.u;
        m.distance = path.distance;
        m.tilt = tilt;
        m.speed_scale = options.speed_scale;
        m.hover = withJoints(agent, closed, joints->front());
        for (std::size_t k = 1; k < joints->size(); ++k)
          m.contact.push_back(withJoints(agent, closed, (*joints)[k]));
        out.push_back(std::move(m));
        break;  // one tilt per side and distance
      }
    }
  }
  return out;
}

std::vector<std::vector<std::string>> pushPathObstructions(
    const PlanningContext& context, const tg::Agent& agent, const std::string& object,
    const std::vector<tg::Region>& keep_free, const StillBlocks& still_blocks, std::size_t ways,
    const PushOptions& options) {
  const tg::Scene& scene = context.scene;
  const tg::Body* body = scene.findBody(object);
  const tg::Region* table = scene.findRegion("table_top");
  if (!body || !table || !agent.spec.gripper) return {};
  const tg::Scene others = withoutObject(scene, object);
  const Eigen::Vector2d arm = context.chainBase(agent).translation().head<2>();
  std::vector<PushPath> paths =
      candidatePaths(*body, others, *table, keep_free, arm, options, options.turns);
  for (PushPath& path :
       candidatePaths(*body, others, *table, keep_free, arm, options, options.fallback_turns))
    paths.push_back(path);
  // What stands on each path, fewest first; then, for paths with nothing on them, what the hand
  // meets on its way along them (the blocking test costs IK: it judges these in that order).
  std::vector<std::pair<std::vector<std::string>, const PushPath*>> obstructed;
  std::vector<const PushPath*> free_paths;
  for (const PushPath& path : paths) {
    if (auto hits = pathHits(*body, others, path, options.clearance); !hits.empty())
      obstructed.emplace_back(std::move(hits), &path);
    else
      free_paths.push_back(&path);
  }
  std::stable_sort(obstructed.begin(), obstructed.end(),
                   [](const auto& a, const auto& b) { return a.first.size() < b.first.size(); });
  std::vector<std::vector<std::string>> out;
  for (const auto& [hits, path] : obstructed) {
    if (out.size() >= ways || options.deadline.expired()) return out;
    if (std::find(out.begin(), out.end(), hits) != out.end()) continue;
    if (!still_blocks(withObjectAt(scene, object, path->end))) out.push_back(hits);
  }
  const SweepWorld world(context, agent, object);
  const double top = table->pose.translation().z();
  Eigen::VectorXd closed = context.state;
  context.robot->setGripperOpening(agent, 0.0, closed);
  std::mt19937_64 rng(0);  // a pure function of the scene
  for (const PushPath* path : free_paths) {
    if (out.size() >= ways || options.deadline.expired()) break;
    if (still_blocks(withObjectAt(scene, object, path->end))) continue;
    // The arm's way with the other objects left out: what it touches there is in the way.
    const SweepTips sweep = sweepTips(*body, *path, top, options);
    const auto joints = sweepJoints(context, agent, sweep, path->u, options.tilts.front(), rng,
                                    [](std::size_t, const Eigen::VectorXd&) { return true; });
    if (!joints) continue;
    std::vector<bool> touched(others.movable.size(), false);
    for (std::size_t k = 0; k < joints->size(); ++k) {
      auto checker = world.checkerWithObjectAt(objectAt(*body, *path, sweep, k, options));
      for (const auto& [a, b] : checker->collidingPairs(withJoints(agent, closed, (*joints)[k])))
        for (std::size_t m = 0; m < others.movable.size(); ++m)
          touched[m] = touched[m] || others.movable[m].name == a || others.movable[m].name == b;
    }
    std::vector<std::string> names;  // scene order
    for (std::size_t m = 0; m < others.movable.size(); ++m)
      if (touched[m]) names.push_back(others.movable[m].name);
    // None: the arm meets only itself or a fixed body there, nothing to clear.
    if (!names.empty() && std::find(out.begin(), out.end(), names) == out.end())
      out.push_back(std::move(names));
  }
  return out;
}

namespace {

// The push is made with the fingertips: the fingers close where the arm is.
Eigen::VectorXd closedFingers(const Simulator& sim, const Agent& agent) {
  Eigen::VectorXd closed = sim.robotState();
  sim.robot()->setGripperOpening(agent, 0.0, closed);
  return closed;
}

// After the free motion to the hover configuration: the sweep, unless the fingertips slip past
// the object (the push failure), which then stays put.
void sweep(Simulator& sim, const PushMotion& m, bool fail, SweepOutcome& out) {
  if (!fail) sim.executePath(m.contact, m.speed_scale);
  sim.settle();
  out.result.status = ActionStatus::Done;
}

}  // namespace

SweepOutcome pushBySweep(Simulator& sim, const std::string& agent_name,
                         const std::vector<PushMotion>& motions, const MotionOptions& options,
                         const std::function<std::uint64_t()>& next_seed, bool fail) {
  SweepOutcome out;
  out.result.status = ActionStatus::NoPlan;
  if (motions.empty()) return out;
  const Agent& agent = sim.robot()->agent(agent_name);
  sim.executePath({closedFingers(sim, agent)});
  const PlanningContext ctx = PlanningContext::observe(sim, options.backend);
  auto checker = ctx.checker(options.world());
  MotionPlanner planner(ctx.robot, ctx.robot_base, *checker, options.planner);
  PlanRequest req;
  req.agent = agent_name;
  req.start = ctx.state;
  req.time_limit = options.time_limit;
  req.deadline = options.deadline;
  out.before = sim.objectStates();
  AttemptOptions attempts;
  attempts.attempts = options.attempts;
  attempts.after = [&](const PlanResult& r) { out.result.count(r); };
  for (const PushMotion& m : motions) {
    req.goal_joints = jointsOf(agent, m.hover);
    const AttemptsOutcome planned = planWithAttempts(planner, req, next_seed, attempts);
    if (!planned.ok()) continue;
    sim.executePath(planned.result.path);
    sweep(sim, m, fail, out);
    return out;
  }
  return out;
}

bool startsAt(const Simulator& sim, const std::string& agent, const PlannedPush& push,
              double tolerance) {
  if (push.path.empty()) return false;
  const Eigen::VectorXd closed = closedFingers(sim, sim.robot()->agent(agent));
  return closed.size() == push.path.front().size() &&
         (closed - push.path.front()).cwiseAbs().maxCoeff() <= tolerance;
}

SweepOutcome executePush(Simulator& sim, const std::string& agent_name, const PlannedPush& push,
                         bool fail) {
  SweepOutcome out;
  out.result.status = ActionStatus::NoPlan;
  if (push.path.empty()) return out;
  sim.executePath({closedFingers(sim, sim.robot()->agent(agent_name))});
  out.before = sim.objectStates();
  sim.executePath(push.path);
  sweep(sim, push.motion, fail, out);
  return out;
}

}  // namespace tamp::geometry
