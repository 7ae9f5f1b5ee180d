#include "tamp/domains/multi_clutter/geometric_multi_clutter_world.h"

#include <algorithm>
#include <cmath>
#include <optional>
#include <stdexcept>
#include <string_view>

#include "tamp/domains/multi_clutter/symbolic_multi_clutter_world.h"
#include "tamp/geometry/planning/agent_contacts.h"
#include "tamp/geometry/planning/motion_planner.h"
#include "tamp/geometry/planning/plan_attempts.h"
#include "tamp/geometry/planning/seed_stream.h"
#include "tamp/geometry/scene/table_scene_generator.h"
#include "tamp/geometry/skills/lift_clear.h"
#include "tamp/geometry/skills/pick.h"
#include "tamp/geometry/skills/place.h"
#include "tamp/geometry/skills/retreat.h"
#include "tamp/geometry/skills/store.h"

namespace tamp::domains::multi_clutter {

namespace tg = tamp::geometry;

namespace {

// Where a robot carries what it picked, in its base frame: in front of it, above everything on
// the table, clear of the other robot's side.
const Eigen::Vector3d kCarryPoint(0.30, 0.0, 0.40);

// A place into a safe space that fills up: the free spots left are at its ends, behind the base
// or far ahead, where the hand holding the cylinder as it was grasped has no IK unless turned
// about the vertical by more than the skill's default +-1.5 rad; so every side, and more spots
// (with the defaults, 3 spots and +-1.5 rad, a robot's place found no IK solution once 8 or 9
// objects stood there).
constexpr int kPlaceSpots = 8;
const std::vector<double> kPlaceYaws{0.0, -0.5, 0.5, -1.0, 1.0, -1.5,
                                     1.5, -2.0, 2.0, -2.5, 2.5, M_PI};

// FNV-1a: a seed stream's name as a key that is the same on every standard library.
std::uint64_t nameKey(std::string_view name) {
  std::uint64_t h = 1469598103934665603ull;
  for (const char c : name) h = (h ^ static_cast<unsigned char>(c)) * 1099511628211ull;
  return h;
}

}  // namespace

tg::SimulatorOptions simulatorOptions(const GeometricMultiClutterWorldOptions& world) {
  tg::SimulatorOptions options;
  options.steady_contacts = world.steady_contacts;
  return options;
}

GeometricMultiClutterWorld::GeometricMultiClutterWorld(const MultiClutterInstance& instance,
                                                       const GeometricMultiClutterScene& scene,
                                                       const clutter::FailureModel& failures,
                                                       std::uint64_t seed,
                                                       std::vector<RobotMotionStats>& stats,
                                                       GeometricMultiClutterWorldOptions options)
    : MultiClutterWorld(instance.numRobots()),
      instance_(instance),
      scene_(scene),
      options_(options),
      stats_(stats),
      state_(instance),
      draws_(failures, seed),
      sim_(std::make_unique<tg::Simulator>(scene.robot, Eigen::Isometry3d::Identity(), scene.scene,
                                           scene.home, simulatorOptions(options))) {
  stats_.resize(instance.numRobots());
  sim_->settle();
  sim_->observeWaypoints([this](const tg::Simulator& sim) {
    checkRobotContacts(sim);
    if (waypoint_observer_) waypoint_observer_(sim);
  });
}

GeometricMultiClutterWorld::~GeometricMultiClutterWorld() = default;

tg::PlanningContext GeometricMultiClutterWorld::context() const {
  return tg::PlanningContext::observe(*sim_);
}

tg::PickOptions GeometricMultiClutterWorld::pickOptions() const {
  tg::PickOptions options;
  options.motion = motion(false);
  options.grasp = scene_.grasp;
  options.approach_step = 0.01;
  return options;
}

tg::MotionOptions GeometricMultiClutterWorld::motion(bool allow_start_contacts) const {
  tg::MotionOptions m;
  m.attempts = options_.attempts;
  m.time_limit = options_.time_limit;
  m.deadline = options_.deadline;
  m.allow_start_contacts = allow_start_contacts;
  return m;
}

std::uint64_t GeometricMultiClutterWorld::nextSeed(const char* name) {
  // A function of (run seed, kind, object, n-th execution of them) and the draw's place in the
  // execution: two planners executing the same primitive at the same point meet the same motions.
  return tg::SeedStream::mix({exec_key_, nameKey(name), exec_draws_++});
}

void GeometricMultiClutterWorld::checkRobotContacts(const tg::Simulator& sim) {
  const tg::PlanningContext now = tg::PlanningContext::observe(sim);
  const auto& robots = instance_.scene().robots;
  for (std::size_t a = 0; a < robots.size(); ++a)
    for (std::size_t b = a + 1; b < robots.size(); ++b) {
      const auto pairs =
          tg::agentContacts(now, now.agent(robots[a].name), now.agent(robots[b].name));
      if (pairs.empty()) continue;
      if (robot_contacts_++ == 0)
        first_contact_ = pairs.front().first + " touches " + pairs.front().second;
    }
}

void GeometricMultiClutterWorld::checkAccounting() {
  const std::vector<tg::ObjectState> objects = sim_->objectStates();
  const auto& robots = instance_.scene().robots;
  for (ObjectId o = 0; o < objects.size(); ++o) {
    const tg::ObjectState& s = objects[o];
    const Location l = state_.location(o);
    bool where = false;
    switch (l.kind) {
      case Location::Kind::kTable:
        where = s.location == tg::ObjectLocation::OnFixedBody && s.support == "table";
        break;
      case Location::Kind::kHand:
        where = s.location == tg::ObjectLocation::InGripper && s.support == robots[l.robot].name;
        break;
      case Location::Kind::kSafeSpace:
        where = s.location == tg::ObjectLocation::OnFixedBody &&
                s.support == scene_.safe_space[l.robot].name;
        break;
      case Location::Kind::kRetrieved:
        where = s.location == tg::ObjectLocation::OnFixedBody &&
                s.support == scene_.retrieval[l.robot].name;
        break;
    }
    if (!where && std::find(lost_.begin(), lost_.end(), s.name) == lost_.end())
      lost_.push_back(s.name);
  }
}

void GeometricMultiClutterWorld::liftClear(RobotId r) {
  const tg::LiftClearOutcome lifted =
      tg::liftClear(*sim_, instance_.scene().robots[r].name, motion(true), {},
                    [&] { return nextSeed("lift-clear"); });
  if (lifted == tg::LiftClearOutcome::NotNeeded) return;
  ++failure_causes_["lift_left_contact"];
  if (lifted == tg::LiftClearOutcome::NoRise) ++failure_causes_["lift_clear_no_rise"];
}

bool GeometricMultiClutterWorld::goHome(RobotId r) {
  const std::string& agent = instance_.scene().robots[r].name;
  liftClear(r);
  const tg::PlanningContext now = context();
  const tg::Agent& a = now.agent(agent);
  tg::PlanRequest req;
  req.agent = agent;
  req.start = now.state;
  if (now.heldBy(agent)) {
    // With an object: the home configuration's hand points down and would turn a side-grasped
    // cylinder on its side. The tool goes, turned about the vertical only (the object stays
    // upright), to the carry point above the robot's side of the table.
    const Eigen::Isometry3d tool = now.toolPose(a, now.state);
    const Eigen::Isometry3d base = now.chainBase(a);
    for (const double yaw : {0.0, -0.5, 0.5, -1.0, 1.0}) {
      Eigen::Isometry3d goal = tool;
      goal.linear() = Eigen::AngleAxisd(yaw, Eigen::Vector3d::UnitZ()) * tool.linear();
      goal.translation() = base * kCarryPoint;
      req.goal_poses.push_back(goal);
    }
  } else {
    req.goal_joints = tg::jointsOf(a, scene_.home);
    if ((tg::jointsOf(a, now.state) - req.goal_joints).norm() < 1e-6) return true;
  }
  auto checker = now.checker(motion(true).world());
  tg::MotionPlanner planner(now.robot, now.robot_base, *checker);
  req.time_limit = options_.time_limit;
  req.deadline = options_.deadline;
  tg::ActionResult counted;
  tg::AttemptOptions attempts;
  attempts.attempts = options_.attempts;
  attempts.after = [&](const tg::PlanResult& res) { counted.count(res); };
  const tg::AttemptsOutcome planned = tg::planWithAttempts(
      planner, req, [&] { return nextSeed("home"); }, attempts);
  stats_[r].count(counted);
  if (!planned.ok()) {
    const tg::PlanStatus why =
        planned.last_invalid != tg::PlanStatus::Timeout ? planned.last_invalid : planned.last;
    ++failure_causes_[std::string(now.heldBy(agent) ? "carry" : "home") + "_no_motion_" +
                      std::string(tg::planStatusName(why))];
    return false;
  }
  sim_->executePath(planned.result.path);
  return true;
}

void GeometricMultiClutterWorld::carryIfNotThere(RobotId r) {
  const std::string& agent = instance_.scene().robots[r].name;
  const tg::PlanningContext now = context();
  if (!now.heldBy(agent)) return;
  const tg::Agent& a = now.agent(agent);
  constexpr double kThere = 0.01;  // m
  if ((now.toolPose(a, now.state).translation() - now.chainBase(a) * kCarryPoint).norm() < kThere)
    return;
  ++failure_causes_["carry_planned_again"];
  goHome(r);
}

tg::ActionStatus GeometricMultiClutterWorld::pick(RobotId r, ObjectId o, bool fail) {
  const std::string& agent = instance_.scene().robots[r].name;
  const std::string& name = instance_.scene().objects[o].name;
  std::mt19937_64 rng(nextSeed("pick-grasps"));
  const tg::ActionResult res = tg::pick(
      *sim_, agent, name, pickOptions(), rng, [&] { return nextSeed("pick"); },
      [fail] { return fail; });
  stats_[r].count(res);
  // Holding it or not, the arm leaves the table for the other robot (when it finds no motion
  // there, mp_failures says so and the next motions start where the pick ended).
  goHome(r);
  if (!res.ok()) return res.status;
  if (sim_->held(agent) != name) return tg::ActionStatus::NotHolding;
  return tg::ActionStatus::Done;
}

tg::PlaceOptions GeometricMultiClutterWorld::placeOptions() const {
  tg::PlaceOptions options;
  options.motion = motion(true);
  options.poses = kPlaceSpots;
  options.yaws = kPlaceYaws;
  return options;
}

tg::ActionStatus GeometricMultiClutterWorld::place(RobotId r, const tg::Region& region, bool fail) {
  const std::string& agent = instance_.scene().robots[r].name;
  carryIfNotThere(r);
  std::mt19937_64 rng(nextSeed("place-spots"));
  return retreatAfter(
      r, tg::place(
             *sim_, agent, region, placeOptions(), rng, [&] { return nextSeed("place"); }, fail));
}

tg::ActionStatus GeometricMultiClutterWorld::store(RobotId r, bool fail) {
  // The store skill's defaults: the first 3 free slots (taken when a footprint comes within
  // 1 cm of the held one's there), the hand coming to each straight from the base or turned by
  // 0.4 rad about the vertical.
  carryIfNotThere(r);
  tg::StoreOptions options;
  options.place = placeOptions();
  std::mt19937_64 rng(nextSeed("store-release"));
  return retreatAfter(r, tg::storeInSlots(
                             *sim_, instance_.scene().robots[r].name, scene_.safe_slots[r], 0.0,
                             options, rng, [&] { return nextSeed("place"); }, fail));
}

tg::ActionStatus GeometricMultiClutterWorld::retreatAfter(RobotId r, const tg::ActionResult& res) {
  stats_[r].count(res);
  if (!res.ok()) return res.status;
  tg::RetreatOptions retreat;
  retreat.motion = motion(true);
  std::mt19937_64 retreat_rng(nextSeed("retreat-ik"));
  stats_[r].count(tg::retreat(
      *sim_, instance_.scene().robots[r].name, retreat, retreat_rng,
      [&] { return nextSeed("retreat"); }, scene_.home));
  return tg::ActionStatus::Done;
}

bool GeometricMultiClutterWorld::execute(const Primitive& p) {
  // Whether the way to an object is clear is the simulator's to say, not the plane's blocking
  // relation (the knowledge base revises it with what the motion level finds): only the hands'
  // and the objects' places are preconditions here.
  if (!state_.possible(p))
    throw std::logic_error(std::string("geometric multi_clutter world: ") + toString(p.kind) +
                           " of " + instance_.scene().objects.at(p.object).name + " by " +
                           instance_.scene().robots.at(p.robot).name + " is not possible");
  const std::uint64_t n = executions_of_[{p.kind, p.object}]++;
  exec_key_ = tg::SeedStream::mix(
      {instance_.scene().seed, static_cast<std::uint64_t>(p.kind), p.object, n});
  exec_draws_ = 0;
  // One draw per execution, whatever happens in it (clutter_failures.h).
  const bool fail = draws_.nextFails(failureKind(p.kind), p.object);
  tg::ActionStatus status = tg::ActionStatus::Failed;
  switch (p.kind) {
    case Primitive::Kind::kGrasp:
      status = pick(p.robot, p.object, fail);
      break;
    case Primitive::Kind::kStore:
      status = store(p.robot, fail);
      break;
    case Primitive::Kind::kRetrieve:
      status = place(p.robot, scene_.retrieval[p.robot], fail);
      break;
  }
  const bool ok = status == tg::ActionStatus::Done;
  if (ok)
    state_.apply(p);
  else
    ++failure_causes_[std::string("executed_") + toString(p.kind) + "_" +
                      (fail ? "drawn" : std::string(tg::actionStatusName(status)))];
  checkAccounting();
  executed(p, ok, fail);
  return ok;
}

}  // namespace tamp::domains::multi_clutter
