#include "tamp/domains/clutter/geometric_clutter_world.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/obstacle_identification.h"
#include "tamp/geometry/scene/table_scene_generator.h"
#include "tamp/geometry/skills/hand_over.h"
#include "tamp/geometry/skills/lift_clear.h"
#include "tamp/geometry/skills/pick.h"
#include "tamp/geometry/skills/place.h"
#include "tamp/geometry/skills/retreat.h"
#include "tamp/geometry/skills/store.h"

namespace tamp::domains::clutter {

namespace tg = tamp::geometry;

namespace {

tg::SimulatorOptions simulatorOptions(const GeometricWorldOptions& world) {
  tg::SimulatorOptions options;
  options.steady_contacts = world.steady_contacts;
  return options;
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
      draws_(failures, seed),
      sim_(std::make_unique<tg::Simulator>(scene.robot, scene.robot_base, scene.scene,
                                           scene.robot_state, simulatorOptions(options))),
      pick_rng_(seed),
      pick_seeds_(seed, {{"pick", {1000003u, 0u}}}),
      exec_seeds_(clutterSeeds(seed)),
      seeds_(clutterSeeds(scene.instance.seed)) {
  checkHandOverWay(options_.hand_over);
  sim_->settle();
}

GeometricClutterWorld::~GeometricClutterWorld() = default;

tg::MotionOptions GeometricClutterWorld::motion(bool allow_start_contacts) const {
  tg::MotionOptions m;
  m.attempts = options_.attempts;
  m.time_limit = options_.time_limit;
  m.deadline = options_.deadline;
  m.allow_start_contacts = allow_start_contacts;
  return m;
}

bool GeometricClutterWorld::pick(Arm arm, ObjectId o, bool fail) {
  tg::PickOptions options;
  options.motion = motion(false);
  options.grasp = executionGrasp(scene_.grasp);
  const std::string& name = scene_.instance.objects[o].name;
  const tg::ActionResult r = tg::pick(
      *sim_, toString(arm), name, options, pick_rng_, [&] { return pick_seeds_.next("pick"); },
      [fail] { return fail; });
  stats_.count(r);
  return r.ok() && sim_->held(toString(arm)) == name;
}

void GeometricClutterWorld::offerPicks(const Primitive& p, std::vector<tg::PickMotion> motions) {
  offered_picks_.offer({p.object, p.arm}, std::move(motions), executions_);
}

void GeometricClutterWorld::offerPushes(const Primitive& p, std::vector<tg::PlannedPush> pushes) {
  offered_pushes_.offer({p.object, p.arm}, std::move(pushes), executions_);
}

std::optional<tg::PlannedPush> GeometricClutterWorld::nextOfferedPush(const Primitive& p) {
  return offered_pushes_.take({p.object, p.arm}, executions_, [&](const tg::PlannedPush& push) {
    return tg::startsAt(*sim_, toString(p.arm), push);
  });
}

std::optional<bool> GeometricClutterWorld::pickAsPlanned(const Primitive& p, bool fail) {
  const std::optional<tg::PickMotion> offered = offered_picks_.take({p.object, p.arm}, executions_);
  if (!offered) return std::nullopt;
  const tg::PickMotion& m = *offered;
  const std::string agent = toString(p.arm);
  tg::PickOptions options;
  options.motion = motion(false);
  options.grasp = executionGrasp(scene_.grasp);
  const tg::ActionResult r = tg::executePick(*sim_, agent, scene_.instance.objects[p.object].name,
                                             m, options, pick_rng_, [fail] { return fail; });
  executed_picks_.push_back(m);
  const bool ok = r.ok() && sim_->held(agent) == scene_.instance.objects[p.object].name;
  if (!ok && r.status == tg::ActionStatus::Failed) {
    // Closed on nothing and backed off to the pre-grasp: back along the path to where the other
    // plans start (the path is free: nothing moved but the arm).
    std::vector<Eigen::VectorXd> back(m.path.rbegin(), m.path.rend());
    sim_->executePath(back);
  } else {
    offered_picks_.drop();
  }
  return ok;
}

void GeometricClutterWorld::retreat(const std::string& agent, bool open_gripper) {
  // Back to the start configuration, planned among the objects (the arm that just placed would
  // otherwise stay around the object, in the way of the other arm's grasp).
  tg::RetreatOptions options;
  options.motion = motion();
  options.open_gripper = open_gripper;
  std::mt19937_64 rng(exec_seeds_.peek("retreat-ik"));
  stats_.count(tg::retreat(
      *sim_, agent, options, rng, [&] { return exec_seeds_.next("retreat"); }, scene_.robot_state));
}

bool GeometricClutterWorld::place(const std::string& agent, const tg::Region& region, bool fail,
                                  double spot_clearance) {
  tg::PlaceOptions options;
  options.motion = motion();
  options.spot_clearance = spot_clearance;
  std::mt19937_64 rng(exec_seeds_.at("place-spots", 0));
  const tg::ActionResult r = tg::place(
      *sim_, agent, region, options, rng, [&] { return exec_seeds_.next("place"); }, fail);
  stats_.count(r);
  if (!r.ok()) return false;
  retreat(agent);
  return true;
}

tg::StoreOptions GeometricClutterWorld::storeOptions() const {
  tg::StoreOptions options;
  options.place.motion = motion();
  return options;
}

void GeometricClutterWorld::offerStores(const Primitive& p, std::vector<tg::StoreMotion> stores) {
  offered_stores_.offer(p.object, std::move(stores), executions_);
}

bool GeometricClutterWorld::store(const Primitive& p, bool fail) {
  const std::string agent = toString(Arm::kRight);
  const tg::StoreOptions options = storeOptions();
  tg::ActionResult r;
  if (const auto offered = offered_stores_.take(p.object, executions_)) {
    r = tg::releaseAlong(*sim_, agent, offered->path, options.place, fail);
    executed_stores_.push_back(*offered);
  } else {
    std::mt19937_64 rng(exec_seeds_.at("place-spots", 0));
    r = tg::storeInSlots(
        *sim_, agent, scene_.storage_slots, scene_.storage.pose.translation().z(), options, rng,
        [&] { return exec_seeds_.next("place"); }, fail);
  }
  stats_.count(r);
  if (!r.ok()) return false;
  retreat(agent);
  return true;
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
  const std::uint64_t n = executions_of_[{p.kind, p.object}]++;
  exec_key_ =
      tg::SeedStream::mix({scene_.instance.seed, static_cast<std::uint64_t>(p.kind), p.object, n});
  pick_rng_.seed(exec_key_);
  pick_seeds_ = tg::SeedStream(exec_key_, {{"pick", {1000003u, 0u}}});
  exec_seeds_ = clutterSeeds(exec_key_);
  // One draw per execution, whatever happens in it (clutter_failures.h).
  const bool fail = draws_.nextFails(p.kind, p.object);
  const std::string& name = scene_.instance.objects[p.object].name;
  bool ok = false;
  switch (p.kind) {
    case PrimitiveKind::kGrasp: {
      const std::size_t configuration = executions_;
      const std::optional<bool> planned = pickAsPlanned(p, fail);
      ok = planned ? *planned : pick(p.arm, p.object, fail);
      // After a failed planned pick the arm backed off to where the plans start.
      if (planned && !*planned) offered_picks_.carryTo(configuration + 1);
      // The lift has no collision check: a neighbour it rubbed against (or one that crept
      // close) would leave the next motion's start in collision.
      if (ok)
        tg::liftClear(*sim_, toString(p.arm), motion(), {},
                      [&] { return exec_seeds_.next("lift-clear"); });
      break;
    }
    case PrimitiveKind::kPush: {
      const std::size_t configuration = executions_;
      ok = push(p, fail);
      // A push whose fingertips slipped past the object moved nothing: the next offered plan
      // still applies once the retreat is back where it starts (nextOfferedPush checks).
      if (!ok && fail)
        offered_pushes_.carryTo(configuration + 1);
      else
        offered_pushes_.drop();
      break;
    }
    case PrimitiveKind::kPlaceInStorage: {
      const std::size_t configuration = executions_;
      ok = store(p, fail);
      // A place that slipped moved nothing: the next offered plan still applies.
      if (!ok && fail) offered_stores_.carryTo(configuration + 1);
      if (ok)
        for (const tg::ObjectState& s : sim_->objectStates())
          if (s.name == name && (s.location != tg::ObjectLocation::OnFixedBody ||
                                 !scene_.storage.contains(s.pose.translation(), 0.2)))
            misplaced_.push_back(name);
      break;
    }
    case PrimitiveKind::kHandOver:
      ok = handOver(p, fail);
      break;
    case PrimitiveKind::kLift:
      ok = true;
      break;
  }
  ++executions_;
  if (!ok) ++failed_;
  if (ok) state_.apply(p);
  // Whatever the primitive, the simulator is the truth about hands: a pick that reported
  // success but left nothing attached, or a give-back that failed, must not be hidden.
  for (Arm arm : {Arm::kLeft, Arm::kRight}) {
    const auto held = sim_->held(toString(arm));
    const auto believed = state_.held(arm);
    if (believed && (!held || *held != scene_.instance.objects[*believed].name))
      throw std::logic_error("geometric world: " + std::string(toString(arm)) +
                             " lost its object " + scene_.instance.objects[*believed].name +
                             " (the simulator and the clutter state disagree)");
  }
  return ok;
}

namespace {

double segmentDistance(const Eigen::Vector2d& p, const Eigen::Vector2d& a,
                       const Eigen::Vector2d& b) {
  const Eigen::Vector2d ab = b - a;
  const double t = std::clamp((p - a).dot(ab) / std::max(ab.squaredNorm(), 1e-12), 0.0, 1.0);
  return (p - (a + t * ab)).norm();
}

}  // namespace

bool GeometricClutterWorld::stillBlocks(ObjectId o, const tg::Scene& scene) const {
  // On the objects o blocked that the retrieval still needs (the target and its blocking set on
  // the table): o is out of t's way when one of t's feasible grasp angles (5.2.1's step 1, IK
  // ignoring obstacles) has an approach strip, from t towards the arm as long as the arm is far
  // and as wide as the end effector, that o's footprint does not meet. The instance's relation
  // (5.2.1's whole triangle) is what chooses which object to move; a push only has to open one
  // way in, which is what the grasp's motion query then plans through. Objects the retrieval
  // never grasps do not count: in clutter there is rarely a spot out of the way of every
  // neighbour.
  const ClutterInstance& inst = scene_.instance;
  std::mt19937_64 rng(seeds_.at("blocking", o));
  // Judged from the start configuration, as the instance's relation was.
  const auto start =
      tg::PlanningContext::of(scene_.robot, scene_.robot_base, scene, scene_.robot_state);
  const tg::Body* pushed = scene.findBody(inst.objects[o].name);
  if (!pushed) return false;
  const Eigen::Vector2d at = pushed->pose.translation().head<2>();
  const double radius = tg::footprintRadius(*pushed);
  std::vector<ObjectId> needed = state_.currentBlockingSet();
  needed.push_back(inst.target);
  for (ObjectId t : needed) {
    const auto& b = inst.blockers[t];
    if (state_.location(t) != Location::kTable || std::find(b.begin(), b.end(), o) == b.end())
      continue;
    const tg::Agent& agent = start.agent(toString(inst.objects[t].closest_arm));
    const tg::ObstacleIdentification id =
        tg::identifyObstacles(start, agent, inst.objects[t].name, rng, scene_.grasp);
    const tg::Body* body = scene.findBody(inst.objects[t].name);
    if (!body || !id.reachable()) return true;
    const Eigen::Vector2d c = body->pose.translation().head<2>();
    const Eigen::Vector2d to_arm = start.chainBase(agent).translation().head<2>() - c;
    const double phi = std::atan2(to_arm.y(), to_arm.x());
    bool way_in = false;
    for (double angle : id.feasible_angles) {
      const Eigen::Vector2d end =
          c + to_arm.norm() * Eigen::Vector2d(std::cos(phi + angle), std::sin(phi + angle));
      if ((way_in = segmentDistance(at, c, end) > radius + id.enlargement)) break;
    }
    if (!way_in) return true;
  }
  return false;
}

bool GeometricClutterWorld::inTriangle(ObjectId o, const tg::Scene& scene) const {
  // The instance's blocking test (5.2.1's triangle and the arm's collisions) on the same
  // objects, without its nearer-the-arm rule.
  const ClutterInstance& inst = scene_.instance;
  std::mt19937_64 rng(seeds_.at("blocking", o));
  const auto start =
      tg::PlanningContext::of(scene_.robot, scene_.robot_base, scene, scene_.robot_state);
  std::vector<ObjectId> needed = state_.currentBlockingSet();
  needed.push_back(inst.target);
  for (ObjectId t : needed) {
    const auto& b = inst.blockers[t];
    if (state_.location(t) != Location::kTable || std::find(b.begin(), b.end(), o) == b.end())
      continue;
    const auto now = geometricBlockers(start, inst.objects[t].name, inst.objects[t].closest_arm,
                                       scene_.grasp, rng, false);
    if (std::find(now.begin(), now.end(), inst.objects[o].name) != now.end()) return true;
  }
  return false;
}

std::vector<tg::PushMotion> GeometricClutterWorld::pushes(Arm arm, ObjectId o,
                                                          std::uint64_t salt) const {
  std::mt19937_64 rng(seeds_.at("push-candidates", salt));
  const tg::PlanningContext now = context();
  tg::PushOptions options;
  options.deadline = motion().deadline;
  auto plan = [&](const tg::StillBlocks& blocks) {
    return tg::planPushes(now, now.agent(toString(arm)), scene_.instance.objects[o].name,
                          {scene_.storage, scene_.handover}, blocks, rng, options);
  };
  // Out of the whole triangle first, where the neighbours leave room (the grasps of what it
  // blocked then have every angle); else out of one feasible angle's strip (stillBlocks).
  std::vector<tg::PushMotion> motions =
      plan([&](const tg::Scene& after) { return inTriangle(o, after); });
  if (motions.empty())
    motions = plan([&](const tg::Scene& after) { return stillBlocks(o, after); });
  return motions;
}

std::vector<std::vector<ObjectId>> GeometricClutterWorld::pushObstructions(Arm arm,
                                                                           ObjectId o) const {
  const tg::PlanningContext now = context();
  tg::PushOptions options;
  options.deadline = motion().deadline;
  std::vector<std::vector<ObjectId>> ways;
  for (const auto& names : tg::pushPathObstructions(
           now, now.agent(toString(arm)), scene_.instance.objects[o].name,
           {scene_.storage, scene_.handover},
           [&](const tg::Scene& after) { return stillBlocks(o, after); }, 6, options))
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

bool GeometricClutterWorld::push(const Primitive& p, bool fail) {
  const std::string agent = toString(p.arm);
  tg::SweepOutcome swept;
  if (const std::optional<tg::PlannedPush> planned = nextOfferedPush(p)) {
    swept = tg::executePush(*sim_, agent, *planned, fail);
    executed_pushes_.push_back(*planned);
  } else {
    const std::vector<tg::PushMotion> motions = pushes(p.arm, p.object, exec_key_);
    if (motions.empty()) return false;
    swept = tg::pushBySweep(
        *sim_, agent, motions, motion(), [&] { return exec_seeds_.next("push"); }, fail);
  }
  stats_.count(swept.result);
  if (!swept.result.ok()) return false;
  retreat(agent, false);
  return pushSucceeded(p.object, swept.before);
}

bool GeometricClutterWorld::pushSucceeded(ObjectId o,
                                          const std::vector<tg::ObjectState>& before) const {
  // Judged from the simulator only: nothing that stood before the push fell or tipped in it (an
  // object lost earlier, e.g. off the storage area, is not this push's doing), the object is on
  // the table (all of its footprint), it moved, and the instance's blocking test no longer finds it
  // in the way.
  const std::vector<tg::ObjectState> after = sim_->objectStates();
  auto upright = [](const tg::ObjectState& s) {
    return (s.pose.linear() * Eigen::Vector3d::UnitZ()).z() > 0.95;
  };
  for (std::size_t i = 0; i < after.size(); ++i)
    if ((before[i].location != tg::ObjectLocation::Fallen &&
         after[i].location == tg::ObjectLocation::Fallen) ||
        (upright(before[i]) && !upright(after[i])))
      return false;
  const tg::ObjectState& s = after[o];
  if (s.location != tg::ObjectLocation::OnFixedBody || s.support != "table") return false;
  // Its whole footprint on the table top, as the push was planned (the simulator's support test
  // only asks for the centre): an object left overhanging the edge is not pushed aside.
  const tg::Scene now = sim_->scene();
  const tg::Region* top = now.findRegion("table_top");
  const tg::Body* body = now.findBody(s.name);
  if (!top || !body ||
      !top->containsFootprint(s.pose.translation().head<2>(), tg::footprintRadius(*body)))
    return false;
  if ((s.pose.translation() - before[o].pose.translation()).head<2>().norm() < 0.02) return false;
  return !stillBlocks(o, now);
}

bool GeometricClutterWorld::isBox(ObjectId o) const {
  const tg::Body* body = sim_->scene().findBody(scene_.instance.objects[o].name);
  return body && body->shape.type == tg::ShapeType::Box;
}

bool GeometricClutterWorld::placeBoxFacing(Arm giver, Arm taker) {
  // A box goes onto the hand-over spot with a face square to the taker's shoulder: its side
  // grasps (a few angles about the line from the shoulder) fit a box only nearly square to one
  // of them, with the clearance they keep (8 objects seed 3: a box put down as the giver held it,
  // 16 deg off, had no grasp for either arm and stayed on the spot). Spots as place() draws
  // them, with room for the taker's hand; at each, the box turned by the least angle that does
  // it (or a quarter turn more, for the giver's reach).
  const tg::PlanningContext now = context();
  const std::string agent = toString(giver);
  const auto held = sim_->held(agent);
  const tg::Body* body = held ? now.scene.findBody(*held) : nullptr;
  if (!body) return false;
  std::vector<tg::Body> others;
  for (const tg::Body& b : now.scene.movable)
    if (b.name != body->name) others.push_back(b);
  const tg::PlaceOptions defaults;
  std::mt19937_64 rng(exec_seeds_.at("place-spots", 0));
  const Eigen::Vector2d shoulder =
      now.chainBase(now.agent(toString(taker))).translation().head<2>();
  const Eigen::Vector3d x = body->pose.linear() * Eigen::Vector3d::UnitX();
  const double yaw = std::atan2(x.y(), x.x());
  std::vector<Eigen::Isometry3d> poses;
  for (const Eigen::Isometry3d& spot :
       tg::placePoses(*body, scene_.handover, others, defaults.poses * defaults.spot_oversampling,
                      rng, kHandOverRoom)) {
    const Eigen::Vector2d to = spot.translation().head<2>() - shoulder;
    const double square = std::remainder(std::atan2(to.y(), to.x()) - yaw, M_PI / 2);
    for (double turn : {square, square - M_PI / 2, square + M_PI / 2}) {
      Eigen::Isometry3d pose = spot;
      pose.linear() = Eigen::AngleAxisd(turn, Eigen::Vector3d::UnitZ()) * body->pose.linear();
      poses.push_back(pose);
    }
  }
  tg::PlaceOptions options;
  options.motion = motion();
  const tg::ActionResult r =
      tg::placeAt(*sim_, agent, poses, options, rng, [&] { return exec_seeds_.next("place"); });
  stats_.count(r);
  if (!r.ok()) return false;
  retreat(agent);
  return true;
}

void checkHandOverWay(const std::string& name) {
  if (name != "in_air" && name != "spot")
    throw std::invalid_argument("hand-over '" + name + "': expected in_air or spot");
}

bool GeometricClutterWorld::handOver(const Primitive& p, bool fail) {
  if (options_.hand_over == "spot") return !fail && handOverViaSpot(p);
  switch (handOverInAir(p, fail)) {
    case tg::ActionStatus::Done:
      return true;
    case tg::ActionStatus::NoGrasp:
    case tg::ActionStatus::NoPlan:
      // No motion for the exchange (it is not its failure draw, which fails at the take): the
      // object goes through the spot, whose place and picks plan other motions.
      return sim_->held(toString(p.arm)) == scene_.instance.objects[p.object].name &&
             handOverViaSpot(p);
    default:
      return false;
  }
}

tg::ActionStatus GeometricClutterWorld::handOverInAir(const Primitive& p, bool fail) {
  const std::string giver = toString(p.arm), taker = toString(otherArm(p.arm));
  const std::string& name = scene_.instance.objects[p.object].name;
  const tg::PlanningContext now = context();
  const tg::Body* body = now.scene.findBody(name);
  if (!body || sim_->held(giver) != name) return tg::ActionStatus::NotHolding;
  // Above the hand-over spot, which both arms reach, with the object's foot 10 cm above the
  // table (held at mid-height).
  const double height = 2.0 * body->shape.halfHeight();
  const Eigen::Vector3d position =
      scene_.handover.pose.translation() + Eigen::Vector3d(0.0, 0.0, 0.5 * height + 0.10);
  tg::HandOverOptions options;
  options.motion = motion();
  options.grasp = executionGrasp(scene_.grasp);
  options.grasp.height = 0.25 * height;  // above the giver's fingers, which hold it at mid-height
  // The giver turns the object on its way so that its hand ends on its own side of it (+y for
  // the left arm): the taker's side grasps come from the other side and the front. As held, the
  // giver's hand is between the object and the taker's grasps on most scenes.
  // A side grasp comes from about the giver's shoulder (grasp_generator.h), so that is the
  // hand's bearing from the object.
  const Eigen::Vector3d to_hand =
      now.chainBase(now.agent(giver)).translation() - body->pose.translation();
  const double side = p.arm == Arm::kLeft ? 1.0 : -1.0;
  options.giver_turn =
      std::remainder(side * M_PI / 2 - std::atan2(to_hand.y(), to_hand.x()), 2.0 * M_PI);
  if (isBox(p.object)) {
    // A box is grasped square to a face only: the giver's hand ends a quarter turn from the
    // taker's shoulder (on the giver's side), so that the taker's straight side grasp closes
    // square to the faces above the giver's fingers. The hand's bearing is its approach's.
    const tg::Agent& agent = now.agent(giver);
    const Eigen::Vector3d approach =
        now.toolPose(agent, now.state).linear() * agent.spec.gripper->approach_axis;
    const double hand = std::atan2(-approach.y(), -approach.x());
    const Eigen::Vector3d to_taker = now.chainBase(now.agent(taker)).translation() - position;
    const double wanted = std::atan2(to_taker.y(), to_taker.x()) - side * M_PI / 2;
    options.giver_turn = std::remainder(wanted - hand, 2.0 * M_PI);
  }
  std::mt19937_64 rng(exec_seeds_.peek("hand-over-ik"));
  const tg::ActionResult r = tg::handOver(
      *sim_, giver, taker, position, options, rng, [&] { return exec_seeds_.next("hand-over"); },
      fail);
  stats_.count(r);
  // Both arms back to the start configuration: the giver only backed off, and a taker whose
  // exchange failed is still at the object.
  if (r.ok() || r.status == tg::ActionStatus::Failed) retreat(taker);
  retreat(giver);
  if (r.ok() && sim_->held(taker) != name) return tg::ActionStatus::Failed;
  return r.status;
}

bool GeometricClutterWorld::handOverViaSpot(const Primitive& p) {
  // Via the hand-over spot: give = place on it, take = pick from it (header). The exchange's
  // own failure was drawn by the caller; each pick in it is a grasp of the object and draws the
  // grasp failure of its n-th grasp.
  const Arm taker = otherArm(p.arm);
  auto take = [&](Arm arm) {
    return pick(arm, p.object, draws_.nextFails(PrimitiveKind::kGrasp, p.object));
  };
  // The spot keeps room around the object for the taker's hand: one 1 cm from an object a
  // failed exchange left there was grasped with that object pressed against it, and no place
  // could start from there. A spot beside it is used instead (the region is wide enough).
  if (!(isBox(p.object) ? placeBoxFacing(p.arm, taker)
                        : place(toString(p.arm), scene_.handover, false, kHandOverRoom)))
    return false;
  // A second try draws other grasps and seeds (the pick's generator moves on).
  if (take(taker) || take(taker)) return true;
  // The object is on the spot: the giver takes it back if it can ...
  for (int attempt = 0; attempt < 2 && !sim_->held(toString(p.arm)); ++attempt) take(p.arm);
  // ... or it stays there: on the table, free (the spot is on the strip no object blocks) and
  // graspable again. A fallen one is put there too; fallen() reports it.
  if (!sim_->held(toString(p.arm))) state_.putOnTable(p.object);
  return false;
}

}  // namespace tamp::domains::clutter
