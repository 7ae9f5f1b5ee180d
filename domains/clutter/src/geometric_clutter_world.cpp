#include "tamp/domains/clutter/geometric_clutter_world.h"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <stdexcept>

#include "tamp/domains/clutter/geometric_push.h"
#include "tamp/geometry/collision/collision_backend.h"
#include "tamp/geometry/planning/arm_obstruction.h"
#include "tamp/geometry/planning/motion_planner.h"
#include "tamp/geometry/robot/kinematic_chain.h"

namespace tamp::domains::clutter {

namespace tg = tamp::geometry;

namespace {

const char* agentOf(Arm arm) {
  return arm == Arm::kLeft ? "left_arm" : "right_arm";
}

// Execution (and its simulation) tries twice as many grasp angles as 5.2.1 discretises: more
// grasps survive the collision-filtered IK among neighbours.
tg::GraspOptions executionGrasp(tg::GraspOptions g) {
  g.angle_count = 2 * g.angle_count - 1;
  return g;
}

}  // namespace

GeometricClutterWorld::GeometricClutterWorld(const GeometricClutterScene& scene,
                                             const FailureModel& failures, std::uint64_t seed,
                                             GeometricMotionStats& stats,
                                             GeometricWorldOptions options)
    : scene_(scene),
      options_(options),
      stats_(stats),
      state_(scene.instance),
      draws_(failures, seed) {
  sim_ = std::make_unique<tg::Simulator>(scene.robot, scene.robot_base, scene.scene,
                                         scene.robot_state);
  sim_->settle();
  tg::ExecutorOptions eo;
  eo.attempts = options.attempts;
  eo.time_limit = options.time_limit;
  eo.grasp = executionGrasp(scene.grasp);
  eo.seed = seed;
  executor_ = std::make_unique<tg::ActionExecutor>(scene.robot, scene.robot_base, *sim_,
                                                   executor_failures_, eo);
}

GeometricClutterWorld::~GeometricClutterWorld() = default;

void GeometricClutterWorld::account(const tg::ActionResult& r) {
  stats_.seconds += r.planning_time;
  stats_.attempts += static_cast<std::size_t>(r.plan_attempts);
  stats_.collision_checks += r.collision_checks;
}

bool GeometricClutterWorld::pick(const std::string& agent, ObjectId o, bool fail) {
  // The executor carries out the failure the world drew (a gripper that closes on nothing).
  executor_failures_.setProbability(tg::ActionKind::Pick, fail ? 1.0 : 0.0);
  const tg::ActionResult r = executor_->pick(agent, scene_.instance.objects[o].name);
  account(r);
  return r.ok() && sim_->held(agent) == scene_.instance.objects[o].name;
}

tg::CollisionWorld GeometricClutterWorld::planningWorld() const {
  tg::CollisionWorld world =
      tg::CollisionWorld::fromScene(scene_.robot, scene_.robot_base, sim_->scene());
  for (const tg::Agent& a : scene_.robot->agents())
    if (auto held = sim_->held(a.spec.name)) {
      world.attach(*held, a, sim_->robotState());
      // A held object just lifted may still touch its support.
      for (const tg::Body& f : scene_.scene.fixed) world.allowed.allow(*held, f.name);
    }
  // The executor's lift and IK steps are not collision checked and can leave the simplified
  // Baxter in a self contact its SRDF does not disable; allowing the self contacts of the
  // current state lets the arm plan its way out instead of every later query failing on an
  // invalid start.
  world.allowSelfCollisionsAt(sim_->robotState());
  return world;
}

void GeometricClutterWorld::retreat(const std::string& agent_name) {
  // Back to the start configuration, planned among the objects (the arm that just placed would
  // otherwise stay around the object, in the way of the other arm's grasp).
  const tg::Agent& agent = scene_.robot->agent(agent_name);
  {
    // Open the gripper and back off 8 cm along the approach and 3 cm up (straight, as the
    // executor does after a place), so the fingers leave the released object before planning.
    Eigen::VectorXd open = sim_->robotState();
    scene_.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, open);
    const int tool = *scene_.robot->linkIndex(agent.spec.gripper->tool_link);
    const Eigen::Isometry3d tool_now = scene_.robot_base * scene_.robot->linkPose(open, tool);
    Eigen::Isometry3d back = tool_now;
    back.translation() -= 0.08 * (tool_now.linear() * agent.spec.gripper->approach_axis);
    back.translation().z() += 0.03;
    const Eigen::Isometry3d chain_base =
        scene_.robot_base * scene_.robot->linkPose(open, agent.base_link);
    Eigen::VectorXd seed(static_cast<Eigen::Index>(agent.variables.size()));
    for (std::size_t i = 0; i < agent.variables.size(); ++i)
      seed[static_cast<Eigen::Index>(i)] = open[agent.variables[i]];
    std::mt19937_64 rng(scene_.instance.seed + retreats_);
    tg::IkOptions ik;
    ik.max_attempts = 10;
    const tg::IkResult res = agent.chain->inverse(chain_base.inverse() * back, seed, rng, ik);
    std::vector<Eigen::VectorXd> path{open};
    if (res.solution) {
      Eigen::VectorXd q = open;
      for (std::size_t i = 0; i < agent.variables.size(); ++i)
        q[agent.variables[i]] = (*res.solution)[static_cast<Eigen::Index>(i)];
      path.push_back(q);
    }
    sim_->executePath(path);
  }
  tg::CollisionWorld world = planningWorld();
  {
    // Still touching something (the back-off found no IK): plan out of those contacts.
    auto touching = tg::makeCollisionChecker(world);
    for (const auto& [a, b] : touching->collidingPairs(sim_->robotState()))
      world.allowed.allow(a, b);
  }
  auto checker = tg::makeCollisionChecker(world);
  tg::MotionPlanner planner(scene_.robot, scene_.robot_base, *checker);
  tg::PlanRequest req;
  req.agent = agent_name;
  req.start = sim_->robotState();
  req.goal_joints.resize(static_cast<Eigen::Index>(agent.variables.size()));
  for (std::size_t i = 0; i < agent.variables.size(); ++i)
    req.goal_joints[static_cast<Eigen::Index>(i)] = scene_.robot_state[agent.variables[i]];
  req.time_limit = options_.time_limit;
  for (int attempt = 0; attempt < options_.attempts; ++attempt) {
    req.seed = scene_.instance.seed * 1000003u + 99991u + retreats_++;
    const tg::PlanResult r = planner.plan(req);
    stats_.count(r);
    if (r.solved()) {
      sim_->executePath(r.path);
      return;
    }
    if (r.status != tg::PlanStatus::Timeout) return;
  }
}

bool GeometricClutterWorld::place(const std::string& agent_name, const tg::Region& region,
                                  bool fail) {
  // Planned here rather than by ActionExecutor::place, whose IK filter rejects every
  // configuration once the arm is in a self contact left by the lift (planningWorld()).
  const auto held = sim_->held(agent_name);
  if (!held) return false;
  const tg::Agent& agent = scene_.robot->agent(agent_name);
  const tg::Scene scene = sim_->scene();
  const tg::Body& body = *scene.findBody(*held);
  const int tool = *scene_.robot->linkIndex(agent.spec.gripper->tool_link);
  const Eigen::Isometry3d tool_now =
      scene_.robot_base * scene_.robot->linkPose(sim_->robotState(), tool);
  const Eigen::Isometry3d object_to_tool = body.pose.inverse() * tool_now;
  std::vector<tg::Body> others;
  for (const tg::Body& b : scene.movable)
    if (b.name != body.name) others.push_back(b);
  std::mt19937_64 rng(scene_.instance.seed * 31u + executions_);
  tg::PlanRequest req;
  req.agent = agent_name;
  req.start = sim_->robotState();
  req.time_limit = options_.time_limit;
  for (const Eigen::Isometry3d& p : tg::placePoses(body, region, others, 3, rng)) {
    // The object stands upright whatever its yaw, so the gripper may come from several sides:
    // the grasp's approach direction is turned about the vertical to suit the arm.
    for (double yaw : {0.0, -0.5, 0.5, -1.0, 1.0, -1.5, 1.5}) {
      Eigen::Isometry3d object_pose = p;
      object_pose.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * body.pose.linear();
      object_pose.translation().z() += 0.003;  // released just above the surface
      req.goal_poses.push_back(object_pose * object_to_tool);
    }
  }
  if (req.goal_poses.empty()) return false;
  auto checker = tg::makeCollisionChecker(planningWorld());
  tg::MotionPlanner planner(scene_.robot, scene_.robot_base, *checker);
  for (int attempt = 0; attempt < options_.attempts; ++attempt) {
    req.seed = scene_.instance.seed * 1000003u + 55711u + retreats_++;
    const tg::PlanResult r = planner.plan(req);
    stats_.count(r);
    if (r.solved()) {
      // The place failure of the model: the gripper slips before reaching the pose, so the
      // object stays in hand (the state stays true; the planner tries again).
      if (fail) return false;
      sim_->executePath(r.path);
      {
        // Open the fingers while the object is still attached, so that releasing it does not
        // leave it pressed between them (Bullet pushes it out, and tall objects tip over).
        Eigen::VectorXd open = sim_->robotState();
        scene_.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, open);
        sim_->executePath({open});
      }
      sim_->release(agent_name);
      retreat(agent_name);
      return true;
    }
    if (r.status != tg::PlanStatus::Timeout) return false;
  }
  return false;
}

std::vector<std::string> GeometricClutterWorld::fallen() const {
  std::vector<std::string> out;
  for (const tg::ObjectState& s : sim_->objectStates())
    if (s.location == tg::ObjectLocation::Fallen) out.push_back(s.name);
  return out;
}

bool GeometricClutterWorld::execute(const Primitive& p) {
  // Possible is enough: whether the object can be reached is for the geometry to say (the
  // knowledge base may have found that an object the instance calls blocked is graspable).
  if (!state_.possible(p))
    throw std::logic_error(std::string("geometric world: ") + toString(p.kind) + " of object " +
                           std::to_string(p.object) + " is not possible");
  ++executions_;
  // One draw per execution, whatever happens in it (clutter_failures.h).
  const bool fail = draws_.nextFails(p.kind, p.object);
  const std::string& name = scene_.instance.objects[p.object].name;
  bool ok = false;
  switch (p.kind) {
    case PrimitiveKind::kGrasp:
      ok = pick(agentOf(p.arm), p.object, fail);
      break;
    case PrimitiveKind::kPush:
      ok = push(p.arm, p.object, fail);
      break;
    case PrimitiveKind::kPlaceInStorage:
      ok = place("right_arm", scene_.storage, fail);
      if (ok)
        for (const tg::ObjectState& s : sim_->objectStates())
          if (s.name == name && (s.location != tg::ObjectLocation::OnFixedBody ||
                                 !scene_.storage.contains(s.pose.translation(), 0.2)))
            misplaced_.push_back(name);
      break;
    case PrimitiveKind::kHandOver:
      ok = !fail && handOver(p);
      break;
    case PrimitiveKind::kLift:
      ok = true;
      break;
  }
  if (!ok) ++failed_;
  if (ok) state_.apply(p);
  // Whatever the primitive, the simulator is the truth about hands: a pick that reported
  // success but left nothing attached, or a give-back that failed, must not be hidden.
  for (Arm arm : {Arm::kLeft, Arm::kRight}) {
    const auto held = sim_->held(agentOf(arm));
    const auto believed = state_.held(arm);
    if (believed && (!held || *held != scene_.instance.objects[*believed].name))
      throw std::logic_error("geometric world: " + std::string(agentOf(arm)) + " lost its object " +
                             scene_.instance.objects[*believed].name +
                             " (the simulator and the clutter state disagree)");
  }
  return ok;
}

bool GeometricClutterWorld::stillBlocks(ObjectId o, const tg::Scene& scene) const {
  // The instance's blocking test on the objects o blocked that the retrieval still needs (the
  // target and its blocking set on the table), without its nearer-the-arm rule: a push must not
  // park the object beside or behind what it blocked, where the rule would drop it but the
  // gripper would still meet it. Objects the retrieval never grasps do not count: in clutter
  // there is rarely a spot out of the way of every neighbour.
  const ClutterInstance& inst = scene_.instance;
  std::mt19937_64 rng(inst.seed * 131u + o);
  std::vector<ObjectId> needed = state_.currentBlockingSet();
  needed.push_back(inst.target);
  for (ObjectId t : needed) {
    const auto& b = inst.blockers[t];
    if (state_.location(t) != Location::kTable || std::find(b.begin(), b.end(), o) == b.end())
      continue;
    const auto now =
        geometricBlockers(scene, inst.objects[t].name, inst.objects[t].closest_arm, scene_.robot,
                          scene_.robot_base, scene_.robot_state, scene_.grasp, rng, false);
    if (std::find(now.begin(), now.end(), inst.objects[o].name) != now.end()) return true;
  }
  return false;
}

std::vector<PushMotion> GeometricClutterWorld::pushes(Arm arm, ObjectId o,
                                                      std::uint64_t salt) const {
  const tg::Agent& agent = scene_.robot->agent(agentOf(arm));
  std::mt19937_64 rng(scene_.instance.seed * 7933u + salt);
  return planPushes(
      sim_->scene(), scene_.instance.objects[o].name, scene_.robot, agent, scene_.robot_base,
      sim_->robotState(), {scene_.storage, scene_.handover},
      [&](const tg::Scene& after) { return stillBlocks(o, after); }, rng);
}

std::vector<std::vector<ObjectId>> GeometricClutterWorld::pushObstructions(Arm arm,
                                                                           ObjectId o) const {
  const tg::Agent& agent = scene_.robot->agent(agentOf(arm));
  std::vector<std::vector<ObjectId>> ways;
  for (const auto& names : pushPathObstructions(
           sim_->scene(), scene_.instance.objects[o].name, *scene_.robot, agent, scene_.robot_base,
           sim_->robotState(), {scene_.storage, scene_.handover},
           [&](const tg::Scene& after) { return stillBlocks(o, after); }))
    ways.push_back(objectIds(names));
  return ways;
}

std::vector<ObjectId> GeometricClutterWorld::objectIds(
    const std::vector<std::string>& names) const {
  std::vector<ObjectId> ids;
  const auto& objects = scene_.instance.objects;
  for (const std::string& name : names)
    for (ObjectId o = 0; o < objects.size(); ++o)
      if (objects[o].name == name) ids.push_back(o);
  return ids;
}

bool GeometricClutterWorld::push(Arm arm, ObjectId o, bool fail) {
  const std::string agent_name = agentOf(arm);
  const tg::Agent& agent = scene_.robot->agent(agent_name);
  const std::vector<PushMotion> motions = pushes(arm, o, executions_);
  if (motions.empty()) return false;
  {
    // Fingers closed where the arm is: the push is made with the fingertips.
    Eigen::VectorXd closed = sim_->robotState();
    scene_.robot->setGripperOpening(agent, 0.0, closed);
    sim_->executePath({closed});
  }
  auto checker = tg::makeCollisionChecker(planningWorld());
  tg::MotionPlanner planner(scene_.robot, scene_.robot_base, *checker);
  tg::PlanRequest req;
  req.agent = agent_name;
  req.start = sim_->robotState();
  req.time_limit = options_.time_limit;
  req.goal_joints.resize(static_cast<Eigen::Index>(agent.variables.size()));
  const std::vector<tg::ObjectState> before = sim_->objectStates();
  for (const PushMotion& m : motions) {
    for (std::size_t i = 0; i < agent.variables.size(); ++i)
      req.goal_joints[static_cast<Eigen::Index>(i)] = m.hover[agent.variables[i]];
    for (int attempt = 0; attempt < options_.attempts; ++attempt) {
      req.seed = scene_.instance.seed * 1000003u + 33331u + retreats_++;
      const tg::PlanResult r = planner.plan(req);
      stats_.count(r);
      if (!r.solved()) {
        if (r.status != tg::PlanStatus::Timeout) break;
        continue;
      }
      sim_->executePath(r.path);
      // The model's push failure: the fingertips slip past the object, which stays put.
      if (!fail) sim_->executePath(m.contact, m.speed_scale);
      sim_->settle();
      retreat(agent_name);
      return pushSucceeded(o, before);
    }
  }
  return false;
}

bool GeometricClutterWorld::pushSucceeded(ObjectId o,
                                          const std::vector<tg::ObjectState>& before) const {
  // Judged from the simulator only: everything still stands, the object is on the table, it
  // moved, and the instance's blocking test no longer finds it in the way.
  const std::vector<tg::ObjectState> after = sim_->objectStates();
  auto upright = [](const tg::ObjectState& s) {
    return (s.pose.linear() * Eigen::Vector3d::UnitZ()).z() > 0.95;
  };
  for (std::size_t i = 0; i < after.size(); ++i)
    if (after[i].location == tg::ObjectLocation::Fallen ||
        (upright(before[i]) && !upright(after[i])))
      return false;
  const tg::ObjectState& s = after[o];
  if (s.location != tg::ObjectLocation::OnFixedBody || s.support != "table") return false;
  if ((s.pose.translation() - before[o].pose.translation()).head<2>().norm() < 0.02) return false;
  return !stillBlocks(o, sim_->scene());
}

bool GeometricClutterWorld::handOver(const Primitive& p) {
  // Via the hand-over spot: give = place on it, take = pick from it (header). The exchange's
  // own failure was drawn by the caller; each pick in it is a grasp of the object and draws the
  // grasp failure of its n-th grasp.
  const std::string giver = agentOf(p.arm);
  const std::string taker = agentOf(p.arm == Arm::kLeft ? Arm::kRight : Arm::kLeft);
  auto take = [&](const std::string& agent) {
    return pick(agent, p.object, draws_.nextFails(PrimitiveKind::kGrasp, p.object));
  };
  if (!place(giver, scene_.handover, false)) return false;
  // A second try draws other grasps and seeds (the executor's generator moves on).
  if (take(taker) || take(taker)) return true;
  // The object is on the spot: the giver takes it back if it can ...
  for (int attempt = 0; attempt < 2 && !sim_->held(giver); ++attempt) take(giver);
  // ... or it stays there: on the table, free (the spot is on the strip no object blocks) and
  // graspable again. A fallen one is put there too; fallen() reports it.
  if (!sim_->held(giver)) state_.putOnTable(p.object);
  return false;
}

GeometricClutterMotionPlanner::GeometricClutterMotionPlanner(const GeometricClutterWorld& world,
                                                             GeometricMotionStats& stats,
                                                             int candidates)
    : world_(world), stats_(stats), candidates_(std::max(1, candidates)) {}

tg::CollisionWorld GeometricClutterMotionPlanner::currentWorld() const {
  const GeometricClutterScene& g = world_.scene();
  const tg::Simulator& sim = world_.simulator();
  tg::CollisionWorld world = tg::CollisionWorld::fromScene(g.robot, g.robot_base, sim.scene());
  for (const tg::Agent& a : g.robot->agents())
    if (auto held = sim.held(a.spec.name)) world.attach(*held, a, sim.robotState());
  return world;
}

std::vector<tg::Grasp> GeometricClutterMotionPlanner::freeGrasps(ObjectId o, Arm arm,
                                                                 const Eigen::VectorXd& start,
                                                                 std::mt19937_64& rng) const {
  const GeometricClutterScene& g = world_.scene();
  const tg::Scene scene = world_.simulator().scene();
  const std::string& name = g.instance.objects[o].name;
  const tg::Body* body = scene.findBody(name);
  if (!body) return {};
  tg::CollisionWorld without = currentWorld();
  without.obstacles.erase(
      std::remove_if(without.obstacles.begin(), without.obstacles.end(),
                     [&](const tg::CollisionObject& c) { return c.name == name; }),
      without.obstacles.end());
  auto free_checker = tg::makeCollisionChecker(without);
  return tg::sideGrasps(*body, *g.robot, g.robot->agent(agentOf(arm)), g.robot_base, start, rng,
                        executionGrasp(g.grasp), free_checker.get());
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
      const Arm arm = g.instance.objects[b].closest_arm;
      const tg::Agent& agent = g.robot->agent(agentOf(arm));
      Eigen::VectorXd start = world_.simulator().robotState();
      g.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, start);
      std::mt19937_64 rng(g.instance.seed * 7919u + b);
      if (hasValidPreGrasp(freeGrasps(b, arm, start, rng), agent, start, rng)) out.push_back(b);
    }
  return out;
}

bool GeometricClutterMotionPlanner::hasValidPreGrasp(const std::vector<tg::Grasp>& grasps,
                                                     const tg::Agent& agent,
                                                     const Eigen::VectorXd& start,
                                                     std::mt19937_64& rng) const {
  // The first stages of a grasp query: a collision-free grasp, and a pre-grasp configuration
  // in the full scene that OMPL could plan to (planGrasp's goals).
  if (grasps.empty()) return false;
  const GeometricClutterScene& g = world_.scene();
  auto checker = tg::makeCollisionChecker(currentWorld());
  const Eigen::Isometry3d chain_base = g.robot_base * g.robot->linkPose(start, agent.base_link);
  Eigen::VectorXd full = start;
  tg::IkOptions ik;
  ik.max_attempts = 10;
  ik.filter = [&](const Eigen::VectorXd& q) {
    for (std::size_t i = 0; i < agent.variables.size(); ++i)
      full[agent.variables[i]] = q[static_cast<Eigen::Index>(i)];
    return checker->isValid(full);
  };
  for (const tg::Grasp& gr : grasps) {
    if (gr.joints.size() == 0) continue;
    if (agent.chain->inverse(chain_base.inverse() * gr.pre_grasp, gr.joints, rng, ik).solution)
      return true;
  }
  return false;
}

MotionObstruction GeometricClutterMotionPlanner::armObstruction(const Primitive& p,
                                                                const Eigen::VectorXd& start,
                                                                std::mt19937_64& rng) {
  const GeometricClutterScene& g = world_.scene();
  const auto start_time = std::chrono::steady_clock::now();
  const tg::ArmObstruction in_the_way = tg::identifyArmObstruction(
      world_.simulator().scene(), g.instance.objects[p.object].name, g.robot,
      g.robot->agent(agentOf(p.arm)), g.robot_base, start, rng, executionGrasp(g.grasp));
  stats_.seconds +=
      std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
  MotionObstruction out{p, {}, {}};
  if (!in_the_way.obstacles.empty()) out.ways.push_back(world_.objectIds(in_the_way.obstacles));
  return out;
}

int GeometricClutterMotionPlanner::planGrasp(const Primitive& p) {
  const GeometricClutterScene& g = world_.scene();
  const tg::Simulator& sim = world_.simulator();
  const tg::Scene scene = sim.scene();
  const std::string& name = g.instance.objects[p.object].name;
  const tg::Body* body = scene.findBody(name);
  if (!body) return 0;
  const std::string agent_name = agentOf(p.arm);
  const tg::Agent& agent = g.robot->agent(agent_name);

  Eigen::VectorXd start = sim.robotState();
  g.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, start);
  std::mt19937_64 rng(g.instance.seed * 7919u + query_);
  std::vector<tg::Grasp> grasps = freeGrasps(p.object, p.arm, start, rng);
  if (grasps.empty()) {
    ++stats_.attempts;  // one query that found nothing to plan to
    ++stats_.failures.no_grasp_ik;
    obstruction_ = armObstruction(p, start, rng);
    return 0;
  }
  std::stable_sort(grasps.begin(), grasps.end(), [](const tg::Grasp& a, const tg::Grasp& b) {
    return std::abs(a.angle) < std::abs(b.angle);
  });
  auto full_checker = tg::makeCollisionChecker(currentWorld());
  tg::MotionPlanner planner(g.robot, g.robot_base, *full_checker);
  tg::PlanRequest req;
  req.agent = agent_name;
  req.start = start;
  for (const tg::Grasp& gr : grasps) req.goal_poses.push_back(gr.pre_grasp);
  req.planner = "RRTConnect";
  req.time_limit = world_.options().time_limit;
  int solved = 0;
  tg::PlanStatus last = tg::PlanStatus::Timeout;
  for (int c = 0; c < candidates_; ++c) {
    req.seed = g.instance.seed * 1000003u + 7777u + query_++;
    const tg::PlanResult r = planner.plan(req);
    stats_.count(r);
    last = r.status;
    if (r.solved())
      ++solved;
    else if (r.status != tg::PlanStatus::Timeout)
      break;  // invalid start/goal: no retry helps
  }
  if (solved == 0) {
    countFailure(last);
    // No valid pre-grasp: what the arm meets there (and on the approach) may be movable. Out
    // of time: nothing to learn but the failure.
    const bool invalid_goal =
        last == tg::PlanStatus::InvalidGoal || last == tg::PlanStatus::NoIkSolution;
    obstruction_ = invalid_goal ? armObstruction(p, start, rng) : MotionObstruction{p, {}, {}};
  }
  return solved;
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
  const std::vector<PushMotion> motions = world_.pushes(p.arm, p.object, 1000000u + query_);
  if (motions.empty()) {
    ++stats_.attempts;  // one query that found nothing to plan to
    ++stats_.failures.push_rejected;
    const auto start_time = std::chrono::steady_clock::now();
    obstruction_ = MotionObstruction{p, world_.pushObstructions(p.arm, p.object), {}};
    obstruction_->graspable = graspableNow(obstruction_->ways);
    stats_.seconds +=
        std::chrono::duration<double>(std::chrono::steady_clock::now() - start_time).count();
    return 0;
  }
  const tg::Simulator& sim = world_.simulator();
  const std::string agent_name = agentOf(p.arm);
  const tg::Agent& agent = g.robot->agent(agent_name);
  tg::CollisionWorld world = tg::CollisionWorld::fromScene(g.robot, g.robot_base, sim.scene());
  for (const tg::Agent& a : g.robot->agents())
    if (auto held = sim.held(a.spec.name)) world.attach(*held, a, sim.robotState());
  world.allowSelfCollisionsAt(sim.robotState());
  auto checker = tg::makeCollisionChecker(world);
  tg::MotionPlanner planner(g.robot, g.robot_base, *checker);
  tg::PlanRequest req;
  req.agent = agent_name;
  req.start = sim.robotState();
  g.robot->setGripperOpening(agent, 0.0, req.start);
  req.time_limit = world_.options().time_limit;
  req.goal_joints.resize(static_cast<Eigen::Index>(agent.variables.size()));
  int solved = 0;
  tg::PlanStatus last = tg::PlanStatus::Timeout;
  for (int c = 0; c < candidates_; ++c) {
    const PushMotion& m = motions[static_cast<std::size_t>(c) % motions.size()];
    for (std::size_t i = 0; i < agent.variables.size(); ++i)
      req.goal_joints[static_cast<Eigen::Index>(i)] = m.hover[agent.variables[i]];
    req.seed = g.instance.seed * 1000003u + 8888u + query_++;
    const tg::PlanResult r = planner.plan(req);
    stats_.count(r);
    if (r.solved())
      ++solved;
    else if (r.status != tg::PlanStatus::Timeout)
      last = r.status;  // says more than a timeout
  }
  if (solved == 0) {
    countFailure(last);
    obstruction_ = MotionObstruction{p, {}, {}};
  }
  return solved;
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
