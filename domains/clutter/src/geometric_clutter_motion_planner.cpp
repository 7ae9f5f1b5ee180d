#include "tamp/domains/clutter/geometric_clutter_motion_planner.h"

#include <algorithm>
#include <cmath>

#include "tamp/common/stopwatch.h"
#include "tamp/domains/clutter/geometric_clutter_instance.h"
#include "tamp/geometry/planning/arm_obstruction.h"
#include "tamp/geometry/planning/plan_attempts.h"
#include "tamp/geometry/skills/pick.h"
#include "tamp/geometry/skills/store.h"

namespace tamp::domains::clutter {

namespace tg = tamp::geometry;

namespace {

// The pick's straight approach from `pre` to `at` is executed without a collision check: the
// simulation checks it (everything but the object grasped), so that a plan it offers does not
// sweep the hand through a neighbour. Ten steps of a move of a few centimetres.
bool approachIsFree(const Eigen::VectorXd& pre, const Eigen::VectorXd& at,
                    tg::CollisionChecker& without_object) {
  constexpr int kSteps = 10;
  for (int i = 0; i <= kSteps; ++i) {
    const double t = static_cast<double>(i) / kSteps;
    if (!without_object.isValid(pre + t * (at - pre))) return false;
  }
  return true;
}

}  // namespace

GeometricClutterMotionPlanner::GeometricClutterMotionPlanner(GeometricClutterWorld& world,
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
  const tg::PlanningContext sim_now = world_.context();  // nothing moves while they are tested
  auto full_checker = sim_now.checker();
  for (const auto& way : ways)
    for (ObjectId b : way) {
      if (std::find(tested.begin(), tested.end(), b) != tested.end()) continue;
      tested.push_back(b);
      if (g.instance.objects[b].large) continue;
      const tg::Agent& agent = g.robot->agent(toString(g.instance.objects[b].closest_arm));
      const tg::PlanningContext now = opened(sim_now, agent);
      std::mt19937_64 rng(seeds_.at("grasp-ik", b));
      if (!pickGoals(now, b, freeGrasps(now, b, agent, rng), agent, *full_checker, rng).empty())
        out.push_back(b);
    }
  return out;
}

std::vector<GeometricClutterMotionPlanner::PickGoal> GeometricClutterMotionPlanner::pickGoals(
    const tg::PlanningContext& now, ObjectId o, const std::vector<tg::Grasp>& grasps,
    const tg::Agent& agent, tg::CollisionChecker& full_checker, std::mt19937_64& rng) const {
  // The pick skill's goals: a pre-grasp in each grasp's IK branch, from which the approach moves
  // straight in (pick.h), so that a planned motion is one the pick can execute.
  const GeometricClutterScene& g = world_.scene();
  std::vector<PickGoal> out;
  if (grasps.empty()) return out;
  const std::string& name = g.instance.objects[o].name;
  auto approach_checker = world_.context().checker({.without = name});
  for (const tg::Grasp& gr : grasps) {
    if (gr.joints.size() == 0) continue;
    Eigen::VectorXd at = tg::withJoints(agent, now.state, gr.joints);
    g.robot->setGripperOpening(agent, gr.opening + 0.01, at);
    const auto pre = tg::straightPreGrasp(now, agent, gr, at, full_checker, rng);
    if (!pre || !approachIsFree(*pre, at, *approach_checker)) continue;
    out.push_back({{gr, {}, at, 0.0}, tg::jointsOf(agent, *pre)});
  }
  return out;
}

MotionObstruction GeometricClutterMotionPlanner::armObstruction(const tg::PlanningContext& now,
                                                                const Primitive& p,
                                                                std::mt19937_64& rng) {
  const GeometricClutterScene& g = world_.scene();
  const tg::ArmObstruction in_the_way =
      tg::identifyArmObstruction(now, now.agent(toString(p.arm)), g.instance.objects[p.object].name,
                                 rng, executionGrasp(g.grasp));
  MotionObstruction out{p, {}, {}};
  if (!in_the_way.obstacles.empty()) out.ways.push_back(world_.objectIds(in_the_way.obstacles));
  out.graspable = graspableNow(out.ways);
  return out;
}

tg::PlanRequest GeometricClutterMotionPlanner::queryRequest(const std::string& agent,
                                                            const Eigen::VectorXd& start) const {
  tg::PlanRequest req;
  req.agent = agent;
  req.start = start;
  req.planner = world_.options().planner;
  req.time_limit = world_.options().time_limit;
  req.deadline = world_.options().deadline;
  return req;
}

void GeometricClutterMotionPlanner::beginQuery(const Primitive& p) {
  // The seeds of a query are a function of (run seed, kind, object, arm, n-th query on them), so
  // any planner that asks for the same motion at the same point gets the same answer.
  const auto key = std::make_tuple(p.kind, p.object, p.arm);
  const std::uint64_t n = queries_[key]++;
  query_key_ =
      tg::SeedStream::mix({world_.scene().instance.seed, static_cast<std::uint64_t>(p.kind),
                           p.object, static_cast<std::uint64_t>(p.arm), n});
  seeds_ = clutterSeeds(query_key_);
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
  const std::vector<PickGoal> pick_goals =
      pickGoals(now, p.object, grasps, agent, *full_checker, rng);
  std::vector<tg::PickMotion> goals;
  std::vector<Eigen::VectorXd> goal_states;
  for (const PickGoal& goal : pick_goals) {
    goals.push_back(goal.motion);
    goal_states.push_back(goal.pre_grasp);
  }
  if (goals.empty()) {
    ++stats_.attempts;  // one query without a valid pre-grasp to plan to
    ++stats_.failures.invalid_pre_grasp;
    obstruction_ = armObstruction(now, p, rng);
    return 0;
  }
  tg::MotionPlanner planner(g.robot, g.robot_base, *full_checker);
  tg::PlanRequest req = queryRequest(agent_name, now.state);
  std::vector<tg::PickMotion> motions;
  tg::AttemptsOutcome planned;
  // As the pick skill orders its grasps: the straightest first (they keep the wrist away from
  // the neighbours), the next angle only when no attempt reached one of these.
  for (std::size_t first = 0; first < goals.size() && motions.empty();) {
    std::size_t end = first;
    while (end < goals.size() &&
           std::abs(std::abs(goals[end].grasp.angle) - std::abs(goals[first].grasp.angle)) < 1e-9)
      ++end;
    req.goal_states.assign(goal_states.begin() + static_cast<std::ptrdiff_t>(first),
                           goal_states.begin() + static_cast<std::ptrdiff_t>(end));
    tg::AttemptOptions attempts;
    attempts.attempts = candidates_;
    attempts.stop_when_solved = false;  // every solution is a candidate motion
    attempts.after = [&](const tg::PlanResult& r) {
      stats_.count(r);
      if (!r.solved() || r.goal_state < 0) return;
      tg::PickMotion m = goals[first + static_cast<std::size_t>(r.goal_state)];
      m.path = r.path;
      m.cost = r.path_length;
      motions.push_back(std::move(m));
    };
    planned = tg::planWithAttempts(
        planner, req, [&] { return seeds_.next("grasp-query"); }, attempts);
    first = end;
    if (planned.last == tg::PlanStatus::InvalidStart) break;  // no goal will help
  }
  if (motions.empty()) {
    countFailure(planned.last);
    // No valid pre-grasp: what the arm meets there (and on the approach) may be movable. Out
    // of time: nothing to learn but the failure.
    const bool invalid_goal =
        planned.last == tg::PlanStatus::InvalidGoal || planned.last == tg::PlanStatus::NoIkSolution;
    obstruction_ = invalid_goal ? armObstruction(now, p, rng) : MotionObstruction{p, {}, {}};
    return 0;
  }
  // FBT: the least costly plan executes first (cost: the path's joint-space length).
  std::stable_sort(
      motions.begin(), motions.end(),
      [](const tg::PickMotion& a, const tg::PickMotion& b) { return a.cost < b.cost; });
  const int solved = static_cast<int>(motions.size());
  world_.offerPicks(p, std::move(motions));
  return solved;
}

bool GeometricClutterMotionPlanner::placeCanStart(const Primitive& p) {
  // The place skill plans out of the start's contacts with fixed bodies and the robot itself,
  // never out of one with a movable object (it would drag it along): from such a start every
  // place fails before planning, and nothing in the way is learnable (the object is held).
  tg::MotionOptions place;
  place.allow_start_contacts = true;
  const tg::PlanningContext now = world_.context();
  if (now.checker(now.collisionWorld(place.world()))->isValid(now.state)) return true;
  ++stats_.attempts;
  ++stats_.failures.invalid_start;
  obstruction_ = MotionObstruction{p, {}, {}};
  return false;
}

std::map<std::string, std::size_t> GeometricClutterMotionPlanner::failureCounts() const {
  const GeometricMotionFailures& f = stats_.failures;
  return {{"no_grasp_ik", f.no_grasp_ik},
          {"invalid_start", f.invalid_start},
          {"invalid_pre_grasp", f.invalid_pre_grasp},
          {"no_path", f.no_path},
          {"push_rejected", f.push_rejected},
          {"no_place_pose", f.no_place_pose}};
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
  const std::vector<tg::PushMotion> motions = world_.pushes(p.arm, p.object, query_key_);
  if (motions.empty()) {
    ++stats_.attempts;  // one query that found nothing to plan to
    ++stats_.failures.push_rejected;
    obstruction_ = MotionObstruction{p, world_.pushObstructions(p.arm, p.object), {}};
    obstruction_->graspable = graspableNow(obstruction_->ways);
    return 0;
  }
  const std::string agent_name = toString(p.arm);
  const tg::Agent& agent = g.robot->agent(agent_name);
  const tg::PlanningContext now = world_.context();
  tg::WorldOptions contacts;
  contacts.self_contacts_at_state = true;
  auto checker = now.checker(contacts);
  tg::MotionPlanner planner(g.robot, g.robot_base, *checker);
  tg::PlanRequest req = queryRequest(agent_name, now.state);
  g.robot->setGripperOpening(agent, 0.0, req.start);
  tg::AttemptOptions attempts;
  attempts.attempts = candidates_;
  attempts.stop_when_solved = false;
  attempts.stop_when_invalid = false;  // the next candidate has another goal
  std::vector<tg::PlannedPush> solved;
  std::size_t candidate = 0;
  attempts.before = [&](int c, tg::PlanRequest& r) {
    candidate = static_cast<std::size_t>(c) % motions.size();
    r.goal_joints = tg::jointsOf(agent, motions[candidate].hover);
  };
  attempts.after = [&](const tg::PlanResult& r) {
    stats_.count(r);
    if (r.solved()) solved.push_back({motions[candidate], r.path, r.path_length});
  };
  const tg::AttemptsOutcome planned = tg::planWithAttempts(
      planner, req, [&] { return seeds_.next("push-query"); }, attempts);
  if (solved.empty()) {
    countFailure(planned.last_invalid);  // says more than a timeout
    obstruction_ = MotionObstruction{p, {}, {}};
    return 0;
  }
  // FBT, as for a grasp: the least costly free motion executes first.
  std::stable_sort(
      solved.begin(), solved.end(),
      [](const tg::PlannedPush& a, const tg::PlannedPush& b) { return a.cost < b.cost; });
  const int count = static_cast<int>(solved.size());
  world_.offerPushes(p, std::move(solved));
  return count;
}

int GeometricClutterMotionPlanner::planStore(const Primitive& p) {
  // Real OMPL queries to the release poses of the store the world would make now.
  const GeometricClutterScene& g = world_.scene();
  const std::string agent_name = toString(p.arm);
  const tg::PlanningContext now = world_.context();
  const std::optional<std::string> held = now.heldBy(agent_name);
  if (!held) return 0;
  const tg::Agent& agent = now.agent(agent_name);
  const tg::StoreOptions options = world_.storeOptions();
  auto checker = now.checker(options.place.motion.world());
  std::mt19937_64 rng(seeds_.peek("store-ik"));
  tg::PlanRequest req = queryRequest(agent_name, now.state);
  const Eigen::Isometry3d object_to_tool =
      now.scene.findBody(*held)->pose.inverse() * now.toolPose(agent, now.state);
  req.goal_poses = tg::releasePoses(
      now, agent, object_to_tool,
      tg::storePoses(now, agent_name, g.storage_slots, g.storage.pose.translation().z(), options),
      options.place, *checker, rng);
  obstruction_ = MotionObstruction{p, {}, {}};  // nothing movable to learn: the object is held
  if (req.goal_poses.empty()) {
    ++stats_.attempts;  // one query that found nothing to plan to
    ++stats_.failures.no_place_pose;
    return 0;
  }
  tg::MotionPlanner planner(g.robot, g.robot_base, *checker);
  tg::AttemptOptions attempts;
  attempts.attempts = candidates_;
  attempts.stop_when_solved = false;
  std::vector<tg::StoreMotion> solved;
  attempts.after = [&](const tg::PlanResult& r) {
    stats_.count(r);
    if (r.solved()) solved.push_back({r.path, r.path_length});
  };
  const tg::AttemptsOutcome planned = tg::planWithAttempts(
      planner, req, [&] { return seeds_.next("store-query"); }, attempts);
  if (solved.empty()) {
    if (planned.last == tg::PlanStatus::InvalidGoal || planned.last == tg::PlanStatus::NoIkSolution)
      ++stats_.failures.no_place_pose;
    else
      countFailure(planned.last);
    return 0;
  }
  // FBT, as for a grasp: the least costly free motion executes first.
  std::stable_sort(
      solved.begin(), solved.end(),
      [](const tg::StoreMotion& a, const tg::StoreMotion& b) { return a.cost < b.cost; });
  obstruction_.reset();
  const int count = static_cast<int>(solved.size());
  world_.offerStores(p, std::move(solved));
  return count;
}

int GeometricClutterMotionPlanner::simulate(const std::vector<Primitive>& plan,
                                            const ClutterState& state) {
  // The clock runs over the whole simulation, not only its OMPL queries: the grasp and push
  // candidates' IK and checks and the obstruction reasoning cost more than OMPL in clutter. The
  // OMPL times the queries added meanwhile are inside the elapsed time.
  const double before = stats_.seconds;
  const Stopwatch clock;
  const int candidates = simulatePlan(plan, state);
  stats_.seconds = before + clock.seconds();
  return candidates;
}

int GeometricClutterMotionPlanner::simulatePlan(const std::vector<Primitive>& plan,
                                                const ClutterState& state) {
  obstruction_.reset();
  // Past the run's deadline no query is planned: the grasp and IK checks before OMPL would
  // otherwise still cost seconds at 16 objects, and the loop ends the run on its next check.
  if (world_.options().deadline.expired()) return 0;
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
    // A grasp whose plans the world still holds from a query in this configuration (the
    // target's, target_grasp_query.h) is answered from them: planned and counted once.
    const std::size_t held =
        first_motion && p.kind == PrimitiveKind::kGrasp ? world_.picksOfferedFor(p) : 0;
    if (held > 0) {
      candidates = static_cast<int>(held);
    } else if (first_motion &&
               (p.kind == PrimitiveKind::kGrasp || p.kind == PrimitiveKind::kPush)) {
      beginQuery(p);
      candidates = p.kind == PrimitiveKind::kGrasp ? planGrasp(p) : planPush(p);
      if (candidates == 0) return 0;
    } else if (first_motion && p.kind == PrimitiveKind::kPlaceInStorage) {
      if (!placeCanStart(p)) return 0;
      beginQuery(p);
      candidates = planStore(p);
      if (candidates == 0) return 0;
    }
    if (first_motion && p.kind == PrimitiveKind::kHandOver && !placeCanStart(p)) return 0;
    first_motion = false;
    scratch.apply(p);
  }
  return candidates;
}

}  // namespace tamp::domains::clutter
