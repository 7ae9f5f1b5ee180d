#include "tamp/domains/clutter/geometric_clutter_motion_planner.h"

#include <algorithm>
#include <cmath>

#include "tamp/common/stopwatch.h"
#include "tamp/domains/clutter/geometric_clutter_instance.h"
#include "tamp/geometry/planning/arm_obstruction.h"
#include "tamp/geometry/planning/plan_attempts.h"

namespace tamp::domains::clutter {

namespace tg = tamp::geometry;

GeometricClutterMotionPlanner::GeometricClutterMotionPlanner(const GeometricClutterWorld& world,
                                                             GeometricMotionStats& stats,
                                                             int candidates)
    : world_(world),
      stats_(stats),
      candidates_(std::max(1, candidates)),
      seeds_(clutterSeeds(world.scene().instance.seed)) {}

tg::PlanningContext GeometricClutterMotionPlanner::opened(tg::PlanningContext now,
                                                          const tg::Agent& agent) {
  now.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, now.state);
  return now;
}

std::vector<tg::Grasp> GeometricClutterMotionPlanner::freeGrasps(const tg::PlanningContext& now,
                                                                 ObjectId o, const tg::Agent& agent,
                                                                 std::mt19937_64& rng) const {
  const std::string& name = world_.scene().instance.objects[o].name;
  const tg::Body* body = now.scene.findBody(name);
  if (!body) return {};
  auto free_checker = world_.context().checker({.without = name});
  return tg::sideGrasps(now, *body, agent, rng, executionGrasp(world_.scene().grasp),
                        free_checker.get());
}

std::vector<ObjectId> GeometricClutterMotionPlanner::graspableNow(
    const std::vector<std::vector<ObjectId>>& ways) const {
  const GeometricClutterScene& g = world_.scene();
  std::vector<ObjectId> out, tested;
  for (const auto& way : ways)
    for (ObjectId b : way) {
      if (std::find(tested.begin(), tested.end(), b) != tested.end()) continue;
      tested.push_back(b);
      if (g.instance.objects[b].large) continue;
      const tg::Agent& agent = g.robot->agent(toString(g.instance.objects[b].closest_arm));
      const tg::PlanningContext now = opened(world_.context(), agent);
      std::mt19937_64 rng(seeds_.at("grasp-ik", b));
      if (hasValidPreGrasp(now, freeGrasps(now, b, agent, rng), agent, rng)) out.push_back(b);
    }
  return out;
}

bool GeometricClutterMotionPlanner::hasValidPreGrasp(const tg::PlanningContext& now,
                                                     const std::vector<tg::Grasp>& grasps,
                                                     const tg::Agent& agent,
                                                     std::mt19937_64& rng) const {
  // The first stages of a grasp query: a collision-free grasp, and a pre-grasp configuration
  // in the full scene that OMPL could plan to (planGrasp's goals).
  if (grasps.empty()) return false;
  auto checker = world_.context().checker();
  tg::IkOptions ik;
  ik.max_attempts = 10;
  ik.filter = tg::validIn(agent, now.state, *checker);
  for (const tg::Grasp& gr : grasps) {
    if (gr.joints.size() == 0) continue;
    if (tg::solveIkAt(now, agent, gr.pre_grasp, gr.joints, rng, ik)) return true;
  }
  return false;
}

MotionObstruction GeometricClutterMotionPlanner::armObstruction(const tg::PlanningContext& now,
                                                                const Primitive& p,
                                                                std::mt19937_64& rng) {
  const GeometricClutterScene& g = world_.scene();
  const tg::ArmObstruction in_the_way = timed(stats_.seconds, [&] {
    return tg::identifyArmObstruction(now, now.agent(toString(p.arm)),
                                      g.instance.objects[p.object].name, rng,
                                      executionGrasp(g.grasp));
  });
  MotionObstruction out{p, {}, {}};
  if (!in_the_way.obstacles.empty()) out.ways.push_back(world_.objectIds(in_the_way.obstacles));
  return out;
}

int GeometricClutterMotionPlanner::planGrasp(const Primitive& p) {
  const GeometricClutterScene& g = world_.scene();
  const tg::PlanningContext sim_now = world_.context();
  if (!sim_now.scene.findBody(g.instance.objects[p.object].name)) return 0;
  const std::string agent_name = toString(p.arm);
  const tg::Agent& agent = g.robot->agent(agent_name);
  const tg::PlanningContext now = opened(sim_now, agent);
  std::mt19937_64 rng(seeds_.peek("grasp-ik"));
  std::vector<tg::Grasp> grasps = freeGrasps(now, p.object, agent, rng);
  if (grasps.empty()) {
    ++stats_.attempts;  // one query that found nothing to plan to
    ++stats_.failures.no_grasp_ik;
    obstruction_ = armObstruction(now, p, rng);
    return 0;
  }
  std::stable_sort(grasps.begin(), grasps.end(), [](const tg::Grasp& a, const tg::Grasp& b) {
    return std::abs(a.angle) < std::abs(b.angle);
  });
  auto full_checker = sim_now.checker();
  tg::MotionPlanner planner(g.robot, g.robot_base, *full_checker);
  tg::PlanRequest req;
  req.agent = agent_name;
  req.start = now.state;
  for (const tg::Grasp& gr : grasps) req.goal_poses.push_back(gr.pre_grasp);
  req.planner = "RRTConnect";
  req.time_limit = world_.options().time_limit;
  tg::AttemptOptions attempts;
  attempts.attempts = candidates_;
  attempts.stop_when_solved = false;  // every solution is a candidate motion
  attempts.after = [&](const tg::PlanResult& r) { stats_.count(r); };
  const tg::AttemptsOutcome planned = tg::planWithAttempts(
      planner, req, [&] { return seeds_.next("grasp-query"); }, attempts);
  if (planned.solved == 0) {
    countFailure(planned.last);
    // No valid pre-grasp: what the arm meets there (and on the approach) may be movable. Out
    // of time: nothing to learn but the failure.
    const bool invalid_goal =
        planned.last == tg::PlanStatus::InvalidGoal || planned.last == tg::PlanStatus::NoIkSolution;
    obstruction_ = invalid_goal ? armObstruction(now, p, rng) : MotionObstruction{p, {}, {}};
  }
  return planned.solved;
}

std::map<std::string, std::size_t> GeometricClutterMotionPlanner::failureCounts() const {
  const GeometricMotionFailures& f = stats_.failures;
  return {{"no_grasp_ik", f.no_grasp_ik},
          {"invalid_start", f.invalid_start},
          {"invalid_pre_grasp", f.invalid_pre_grasp},
          {"no_path", f.no_path},
          {"push_rejected", f.push_rejected}};
}

void GeometricClutterMotionPlanner::countFailure(tg::PlanStatus status) {
  GeometricMotionFailures& f = stats_.failures;
  switch (status) {
    case tg::PlanStatus::Solved:
      break;
    case tg::PlanStatus::Timeout:
      ++f.no_path;
      break;
    case tg::PlanStatus::InvalidStart:
      ++f.invalid_start;
      break;
    case tg::PlanStatus::InvalidGoal:
    case tg::PlanStatus::NoIkSolution:
      ++f.invalid_pre_grasp;
      break;
  }
}

int GeometricClutterMotionPlanner::planPush(const Primitive& p) {
  // Real OMPL queries to the hover poses of the pushes the world would try.
  const GeometricClutterScene& g = world_.scene();
  const std::vector<tg::PushMotion> motions =
      world_.pushes(p.arm, p.object, 1000000u + seeds_.count());
  if (motions.empty()) {
    ++stats_.attempts;  // one query that found nothing to plan to
    ++stats_.failures.push_rejected;
    obstruction_ = timed(stats_.seconds, [&] {
      MotionObstruction o{p, world_.pushObstructions(p.arm, p.object), {}};
      o.graspable = graspableNow(o.ways);
      return o;
    });
    return 0;
  }
  const std::string agent_name = toString(p.arm);
  const tg::Agent& agent = g.robot->agent(agent_name);
  const tg::PlanningContext now = world_.context();
  tg::WorldOptions contacts;
  contacts.self_contacts_at_state = true;
  auto checker = now.checker(contacts);
  tg::MotionPlanner planner(g.robot, g.robot_base, *checker);
  tg::PlanRequest req;
  req.agent = agent_name;
  req.start = now.state;
  g.robot->setGripperOpening(agent, 0.0, req.start);
  req.time_limit = world_.options().time_limit;
  tg::AttemptOptions attempts;
  attempts.attempts = candidates_;
  attempts.stop_when_solved = false;
  attempts.stop_when_invalid = false;  // the next candidate has another goal
  attempts.before = [&](int c, tg::PlanRequest& r) {
    r.goal_joints =
        tg::jointsOf(agent, motions[static_cast<std::size_t>(c) % motions.size()].hover);
  };
  attempts.after = [&](const tg::PlanResult& r) { stats_.count(r); };
  const tg::AttemptsOutcome planned = tg::planWithAttempts(
      planner, req, [&] { return seeds_.next("push-query"); }, attempts);
  if (planned.solved == 0) {
    countFailure(planned.last_invalid);  // says more than a timeout
    obstruction_ = MotionObstruction{p, {}, {}};
  }
  return planned.solved;
}

int GeometricClutterMotionPlanner::simulate(const std::vector<Primitive>& plan,
                                            const ClutterState& state) {
  obstruction_.reset();
  ClutterState scratch = state;
  int candidates = candidates_;
  bool first_motion = true;
  for (const Primitive& p : plan) {
    if (!scratch.applicable(p)) {
      ++stats_.attempts;  // one query that found nothing
      return 0;
    }
    // Only a grasp or push from the world's current configuration can be planned against the
    // real scene; later primitives of the transition are planned when they are executed.
    if (first_motion && (p.kind == PrimitiveKind::kGrasp || p.kind == PrimitiveKind::kPush)) {
      candidates = p.kind == PrimitiveKind::kGrasp ? planGrasp(p) : planPush(p);
      if (candidates == 0) return 0;
    }
    first_motion = false;
    scratch.apply(p);
  }
  return candidates;
}

}  // namespace tamp::domains::clutter
