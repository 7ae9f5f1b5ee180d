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
std::vector<std::string> pathHits(const tg::Body& body, const tg::Scene& others,
                                  const PushPath& path, double clearance) {
  const double radius = tg::footprintRadius(body);
  const Eigen::Vector2d p = body.pose.translation().head<2>();
  std::vector<std::string> hits;
  for (const tg::Body& b : others.movable)
    if (segmentDistance(b.pose.translation().head<2>(), p, path.end) <=
        radius + tg::footprintRadius(b) + clearance)
      hits.push_back(b.name);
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
  const tg::GripperSpec& gripper = *agent.spec.gripper;
  const double radius = tg::footprintRadius(*body);
  const Eigen::Vector2d p = body->pose.translation().head<2>();
  const double top = table->pose.translation().z();
  const Eigen::Isometry3d chain_base = context.chainBase(agent);
  const tg::Scene others = withoutObject(scene, object);
  // The arm may touch the pushed object with its fingers only, checked with the object where
  // the sweep has pushed it by then (it moves with the fingertips once they reach it). Held
  // objects stand in that world where they are, as obstacles.
  std::vector<std::string> fingers;
  for (const std::string& finger : gripper.finger_joints)
    for (const tg::Joint& j : robot.joints())
      if (j.name == finger) fingers.push_back(robot.links()[j.child_link].name);
  WorldOptions as_obstacles;
  as_obstacles.attach_held = false;
  auto checkerWithObjectAt = [&](const Eigen::Vector2d& xy) {
    PlanningContext moved = PlanningContext::of(context.robot, context.robot_base,
                                                withObjectAt(scene, object, xy), context.state);
    moved.allowed = context.allowed;
    moved.backend = context.backend;
    tg::CollisionWorld world = moved.collisionWorld(as_obstacles);
    for (const std::string& f : fingers) world.allowed.allow(object, f);
    return moved.checker(world);
  };
  Eigen::VectorXd closed = context.state;
  robot.setGripperOpening(agent, 0.0, closed);
  const Eigen::VectorXd start_joints = jointsOf(agent, context.state);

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
      const Eigen::Vector2d& u = path.u;
      const double distance = path.distance;
      const Eigen::Vector2d& end = path.end;
      if (!pathHits(*body, others, path, options.clearance).empty()) continue;
      if (still_blocks(withObjectAt(scene, object, end))) continue;

      for (double tilt : options.tilts) {
        // Fingertips from the hover pose down to the contact gap, through the object's place by
        // `distance`, back off, and up again.
        const Eigen::Vector3d start(p.x() - u.x() * (radius + options.contact_gap + 0.005),
                                    p.y() - u.y() * (radius + options.contact_gap + 0.005),
                                    top + options.tip_height);
        std::vector<Eigen::Vector3d> tips;
        const int down = static_cast<int>(std::ceil(options.hover / options.step));
        for (int k = down; k >= 0; --k)
          tips.push_back(start + Eigen::Vector3d(0, 0, options.hover * k / down));
        const double sweep = distance + options.contact_gap;
        const int steps = static_cast<int>(std::ceil(sweep / options.step));
        const Eigen::Vector3d u3(u.x(), u.y(), 0.0);
        for (int k = 1; k <= steps; ++k) tips.push_back(start + u3 * (sweep * k / steps));
        const std::size_t in_contact = tips.size();  // descent and sweep: tips[0, in_contact)
        const Eigen::Vector3d last = tips.back() - 0.02 * u3;
        tips.push_back(last);
        for (int k = 1; k <= down; ++k)
          tips.push_back(last + Eigen::Vector3d(0, 0, options.hover * k / down));

        PushMotion m;
        m.direction = u;
        m.distance = distance;
        m.tilt = tilt;
        m.speed_scale = options.speed_scale;
        Eigen::VectorXd seed = start_joints;
        bool ok = true;
        for (std::size_t k = 0; k < tips.size() && ok; ++k) {
          tg::IkOptions ik;
          ik.max_attempts = k == 0 ? 30 : 5;
          const Eigen::Vector2d object_at =
              k < in_contact
                  ? Eigen::Vector2d(p + std::clamp((tips[k] - start).dot(u3) - options.contact_gap,
                                                   0.0, distance) *
                                            u)
                  : end;
          const auto checker = checkerWithObjectAt(object_at);
          // Valid, and for a Cartesian step a small joint step (a jump is another IK branch).
          ik.filter = [&](const Eigen::VectorXd& joints) {
            return (k == 0 || (joints - seed).cwiseAbs().maxCoeff() < 0.25) &&
                   checker->isValid(withJoints(agent, closed, joints));
          };
          const auto solution =
              solveIkAt(context, agent, toolPose(tips[k], u, tilt, gripper), seed, rng, ik);
          ok = solution.has_value();
          if (!ok) break;
          seed = *solution;
          if (k == 0)
            m.hover = withJoints(agent, closed, seed);
          else
            m.contact.push_back(withJoints(agent, closed, seed));
        }
        if (ok) {
          out.push_back(std::move(m));
          break;  // one tilt per side and distance
        }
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
  if (!body || !table) return {};
  const tg::Scene others = withoutObject(scene, object);
  const Eigen::Vector2d arm = context.chainBase(agent).translation().head<2>();
  // The blocking test costs IK: paths are judged by it in order of fewest hits only.
  std::vector<std::pair<std::vector<std::string>, const PushPath*>> obstructed;
  std::vector<PushPath> paths =
      candidatePaths(*body, others, *table, keep_free, arm, options, options.turns);
  for (PushPath& path :
       candidatePaths(*body, others, *table, keep_free, arm, options, options.fallback_turns))
    paths.push_back(path);
  for (const PushPath& path : paths)
    if (auto hits = pathHits(*body, others, path, options.clearance); !hits.empty())
      obstructed.emplace_back(std::move(hits), &path);
  std::stable_sort(obstructed.begin(), obstructed.end(),
                   [](const auto& a, const auto& b) { return a.first.size() < b.first.size(); });
  std::vector<std::vector<std::string>> out;
  for (const auto& [hits, path] : obstructed) {
    if (out.size() >= ways || options.deadline.expired()) break;
    if (std::find(out.begin(), out.end(), hits) != out.end()) continue;
    if (!still_blocks(withObjectAt(scene, object, path->end))) out.push_back(hits);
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
