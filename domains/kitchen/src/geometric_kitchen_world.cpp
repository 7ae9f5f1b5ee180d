#include "tamp/domains/kitchen/geometric_kitchen_world.h"

#include <cmath>
#include <iterator>
#include <limits>
#include <stdexcept>
#include <utility>
#include <vector>

#include "tamp/common/stopwatch.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/plan_attempts.h"
#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/planning/seed_stream.h"
#include "tamp/geometry/skills/pick.h"
#include "tamp/geometry/skills/place.h"
#include "tamp/geometry/skills/retreat.h"
#include "tamp/geometry/skills/right_box.h"

namespace tamp::domains::kitchen {

namespace tg = tamp::geometry;

namespace {

Agent agentOfArm(Arm arm) {
  return arm == Arm::kLeft ? Agent::kLeftArm : Agent::kRightArm;
}

// Half the side of the square region a place puts an item into, beyond the item's footprint
// circle: where the place skill may set it down.
constexpr double kPlaceSlack = 0.015;

// The most an item may lean (rad from upright) and still stand on a place: a toppled or leaning
// block is on none.
constexpr double kMaxTilt = 0.17;  // about 10 degrees

// How far (rad, any joint) an arm may be from its home posture and be home.
constexpr double kHomeTolerance = 1e-3;

// IK draws of the in-the-loop query for a pick.
constexpr int kQueryDraws = 3;

// The pick as executed and as the in-the-loop query asks it. The approach and the lift go in 1 cm
// Cartesian steps: as one joint-space segment the approach strayed up to 2 cm off its line where
// the arm reaches far to its side (a radish on its aside pose), and a finger, 1.5 cm beside the
// block, toppled it; the lift's one IK solution turned the right arm's joints by up to 0.57 rad
// for 10 cm, lowering the forearm onto radish 1 as the hand rose with cabbage 2 (no way home).
// The lift's states are checked against everything but the item (lift_clear): lifting cabbage 1
// off the microwave in steps, the right forearm still swept radish 2 off the table.
tg::PickOptions pickOptions(const GeometricKitchenScene& scene, const tg::MotionOptions& motion) {
  tg::PickOptions o;
  o.motion = motion;
  o.grasp = scene.grasp;
  o.approach_step = 0.01;
  o.lift_step = 0.01;
  o.lift_clear = true;
  return o;
}

// The turns about the vertical (rad) a place tries, from the one that brings the hand in along
// the torso's bearing to the place, as the straight-on grasps come.
constexpr double kPlaceYaws[] = {0.0, -0.35, 0.35, -0.7, 0.7};

// The place skill's yaws turn the held item (and the hand) from how the arm carries it now, at
// home turned out to its side: relative to that, the hand would come in from any side, the right
// arm reaching across the table from the left and its retreat sweeping the hand back through
// what stands there (a radish put back toppled the staged cabbage). These bring the hand in
// along the torso's bearing to `point`, within kPlaceYaws of it, so that it backs off toward the
// robot.
std::vector<double> yawsFromTheTorso(const tg::Simulator& sim, const std::string& agent_name,
                                     const Eigen::Vector3d& point) {
  const tg::PlanningContext ctx = tg::PlanningContext::observe(sim);
  const tg::Agent& agent = ctx.agent(agent_name);
  const Eigen::Vector3d approach =
      ctx.toolPose(agent, ctx.state).linear() * agent.spec.gripper->approach_axis;
  const Eigen::Vector3d torso = ctx.chainBase(agent).translation();
  const double turn = std::remainder(std::atan2(point.y() - torso.y(), point.x() - torso.x()) -
                                         std::atan2(approach.y(), approach.x()),
                                     2 * M_PI);
  std::vector<double> yaws;
  for (double y : kPlaceYaws) yaws.push_back(turn + y);
  return yaws;
}

}  // namespace

GeometricKitchenWorld::GeometricKitchenWorld(const GeometricKitchenScene& scene, KitchenState start,
                                             std::uint64_t seed, KitchenMotionFigures& figures,
                                             GeometricKitchenOptions options)
    : scene_(scene),
      state_(std::move(start)),
      figures_(figures),
      options_(options),
      sim_(std::make_unique<tg::Simulator>(scene.robot, Eigen::Isometry3d::Identity(), scene.scene,
                                           scene.robot_state)),
      seed_(seed) {
  motion_.attempts = options.attempts;
  motion_.time_limit = options.time_limit;
  motion_.deadline = options.deadline;
  sim_->settle();
  perceive();
  rightToppled();
}

GeometricKitchenWorld::~GeometricKitchenWorld() = default;

tg::MotionOptions GeometricKitchenWorld::motion(bool allow_start_contacts) const {
  tg::MotionOptions m = motion_;
  m.allow_start_contacts = allow_start_contacts;
  return m;
}

void GeometricKitchenWorld::count(Arm arm, const tg::ActionResult& r) {
  AgentFigures& f = figures_[static_cast<std::size_t>(agentOfArm(arm))];
  f.attempts += static_cast<std::size_t>(r.plan_attempts);
  f.seconds += r.planning_time;
}

bool GeometricKitchenWorld::navigate(Area area) {
  const tg::Agent& base = scene_.robot->agent("base");
  const Eigen::Vector3d goal = scene_.base_poses[static_cast<std::size_t>(area)];
  AgentFigures& f = figures_[static_cast<std::size_t>(Agent::kBase)];
  for (int attempt = 0; attempt < options_.attempts && !options_.deadline.expired(); ++attempt) {
    tg::BaseNavigationOptions o;
    o.seed = nextSeed();
    o.time_limit = options_.deadline.cap(options_.time_limit);
    const tg::BasePath path =
        tg::planBaseMotion(scene_.floor, tg::basePose(base, sim_->robotState()), goal, o);
    ++f.attempts;
    f.seconds += path.planning_time;
    if (path.solved()) {
      sim_->executePath(tg::baseStates(base, sim_->robotState(), path));
      return true;
    }
    if (path.status != tg::PlanStatus::Timeout) return false;  // another seed cannot help
  }
  return false;
}

bool GeometricKitchenWorld::goHome(Arm arm) {
  // Out of the contacts the lift or the back-off left (a held item just off its support, a
  // forearm grazing the table's edge).
  const tg::ActionResult r = tg::planHome(
      *sim_, agentName(arm), motion(true), [this] { return nextSeed(); },
      scene_.homeArms(sim_->robotState()));
  count(arm, r);
  return r.ok();
}

GeometricKitchenWorld::PickOutcome GeometricKitchenWorld::pick(Arm arm, const Item& item) {
  const tg::PickOptions o = pickOptions(scene_, motion());
  const std::string body = GeometricKitchenScene::bodyName(item);
  const tg::ActionResult r =
      tg::pick(*sim_, agentName(arm), body, o, rng_, [this] { return nextSeed(); });
  count(arm, r);
  const auto held = [&] { return sim_->held(agentName(arm)) == body; };
  // Home whatever happened: a failed pick left the arm at its pre-grasp, over the table.
  if (goHome(arm)) return {.in_hand = held(), .ok = held()};
  // An arm that cannot carry the item home would stay out over the table, in the way of the
  // other arm and of the drive (the base's path is planned on the floor plan alone): the pick
  // failed, and the item goes back down (then the arm home), so that the state says where it is.
  // When nothing lets it go, it stays in the hand: the pick's effect is what the simulator shows,
  // and the next primitive brings the arm home first (bringArmsHome).
  if (!held()) return {};
  return {.in_hand = !putDown(arm, item), .ok = false};
}

bool GeometricKitchenWorld::putDown(Arm arm, const Item& item) {
  // Its own spot first, then a free spot that holds an item only for a while (aside, staging, the
  // dishwasher: neither the microwave, which cooks, nor a plate or cup, which are final).
  // Perception then has the item on the place it stands on.
  std::vector<Place> spots{*state_.placeOf(item)};
  for (PlaceKind kind : {PlaceKind::kAside, PlaceKind::kStaging, PlaceKind::kDishwasher})
    for (int i = 0; i < state_.places(kind); ++i) {
      const Place q{kind, i};
      if (areaOf(kind) == state_.base() && !state_.occupant(q) && state_.accepts(q, item))
        spots.push_back(q);
    }
  for (const Place& spot : spots)
    if (place(arm, spot).released) return true;
  return false;
}

GeometricKitchenWorld::PlaceOutcome GeometricKitchenWorld::place(Arm arm, const Place& target) {
  tg::Region region;
  region.name = toString(target);
  region.pose = Eigen::Isometry3d::Identity();
  region.pose.translation() = scene_.placePoint(target);
  const double side = 2 * (0.5 * std::hypot(scene_.block_size, scene_.block_size) + kPlaceSlack);
  region.size = {side, side};
  tg::PlaceOptions o;
  o.motion = motion();
  // The kitchen's places are fixed spots with their neighbours close by (a radish back beside the
  // staged cabbage): the clearance a cluttered table asks of the opened fingers would refuse
  // them. Contact is still refused, and the check after every execution sees a knocked block.
  o.finger_clearance = 0.0;
  o.yaws = yawsFromTheTorso(*sim_, agentName(arm), region.pose.translation());
  const tg::ActionResult r =
      tg::place(*sim_, agentName(arm), region, o, rng_, [this] { return nextSeed(); });
  count(arm, r);
  if (!r.ok()) return {};
  tg::RetreatOptions back;
  back.motion = motion();
  const tg::ActionResult retreated = tg::retreat(
      *sim_, agentName(arm), back, rng_, [this] { return nextSeed(); },
      scene_.homeArms(sim_->robotState()));
  count(arm, retreated);
  // The item is down either way; the place is done only with the arm home (failing that, the
  // next primitive starts by bringing it home: bringArmsHome).
  return {.released = true, .home = retreated.ok() || goHome(arm)};
}

bool GeometricKitchenWorld::atHome(Arm arm) const {
  const Eigen::VectorXd& now = sim_->robotState();
  const tg::Agent& agent = scene_.robot->agent(agentName(arm));
  return (tg::jointsOf(agent, now) - tg::jointsOf(agent, scene_.homeArms(now)))
             .cwiseAbs()
             .maxCoeff() <= kHomeTolerance;
}

bool GeometricKitchenWorld::bringArmsHome() {
  for (Arm arm : {Arm::kLeft, Arm::kRight})
    if (!atHome(arm) && !goHome(arm)) return false;
  return true;
}

bool GeometricKitchenWorld::execute(const Primitive& p) {
  if (!state_.possible(p))
    throw std::logic_error("geometric kitchen world: " + toString(p) + " is not possible");
  // The seeds of an execution are a function of (run seed, execution number).
  const std::uint64_t key = tg::SeedStream::mix({seed_, executions_});
  rng_.seed(key);
  seeds_.seed(tg::SeedStream::mix({key, 1}));
  const KitchenState before = state_;
  // A motion starts with both arms home: the drive is planned on the floor plan alone, and an arm
  // out over the furniture is in the other's way. An arm a place left out comes home first; when
  // it cannot, the primitive fails with nothing else moved.
  bool ok = !agentOf(p) || bringArmsHome();
  // Whether the primitive's effect is what the world now shows: a place whose arm did not get
  // home has still put the item down.
  bool happened = ok;
  if (ok) switch (p.kind) {
      case PrimitiveKind::kNavigate:
        ok = happened = navigate(p.area);
        break;
      case PrimitiveKind::kPick: {
        const PickOutcome picked = pick(p.arm, p.item);
        happened = picked.in_hand;
        ok = picked.ok;
        break;
      }
      case PrimitiveKind::kPlace: {
        const PlaceOutcome placed = place(p.arm, p.place);
        happened = placed.released;
        ok = placed.released && placed.home;
        break;
      }
      default:  // wash, cook, wait: nothing moves
        break;
    }
  ++executions_;
  if (ok)
    counts_.count(before, p);
  else
    ++failures_;
  if (happened) state_.apply(p);
  perceive();
  if (!misplaced().empty()) ++misplaced_after_;
  rightToppled();
  return ok;
}

void GeometricKitchenWorld::rightToppled() {
  for (const tg::ObjectState& o : sim_->objectStates()) {
    const auto item = itemNamed(o.name);
    if (!item || !state_.lost(*item) || state_.holder(*item)) continue;
    const auto at = state_.placeOf(*item);
    tg::Body body;
    body.shape = tg::Shape::box(scene_.block_size, scene_.block_size, scene_.block_height);
    body.pose = o.pose;
    if (!at || areaOf(at->kind) != state_.base() || o.location != tg::ObjectLocation::OnFixedBody ||
        !tg::liesOnALongSide(body))
      continue;
    ++rightings_tried_;
    // The arm on the item's side first: the nearer shoulder.
    const tg::PlanningContext ctx = tg::PlanningContext::observe(*sim_);
    const Eigen::Vector3d seen = o.pose.translation();
    const auto distance = [&](Arm arm) {
      return (ctx.chainBase(ctx.agent(agentName(arm))).translation() - seen).head<2>().norm();
    };
    std::vector<Arm> arms;
    for (Arm arm : {Arm::kRight, Arm::kLeft})
      if (!state_.held(arm)) arms.push_back(arm);
    if (arms.size() == 2 && distance(Arm::kLeft) < distance(Arm::kRight))
      std::swap(arms[0], arms[1]);
    for (Arm arm : arms)
      if (bringArmsHome() && right(arm, *item)) {
        ++rightings_;
        break;
      }
  }
  perceive();
}

bool GeometricKitchenWorld::right(Arm arm, const Item& item) {
  const Place target = *state_.placeOf(item);
  tg::RightingOptions o;
  o.pick = pickOptions(scene_, motion());
  o.pick.approach_step = 0.01;
  o.place.motion = motion();
  o.place.finger_clearance = 0.0;  // as place(): the kitchen's spots have close neighbours
  o.place.yaws = {kPlaceYaws, kPlaceYaws + std::size(kPlaceYaws)};
  const std::string body = GeometricKitchenScene::bodyName(item);
  const tg::ActionResult r = tg::rightBox(*sim_, agentName(arm), body, {scene_.placePoint(target)},
                                          o, rng_, [this] { return nextSeed(); });
  count(arm, r);
  if (r.ok()) {
    tg::RetreatOptions back;
    back.motion = motion();
    const tg::ActionResult retreated = tg::retreat(
        *sim_, agentName(arm), back, rng_, [this] { return nextSeed(); },
        scene_.homeArms(sim_->robotState()));
    count(arm, retreated);
    return retreated.ok() || goHome(arm);
  }
  // Picked but not placed: down where it came from (as it lies), then home.
  if (sim_->held(agentName(arm)) == body) {
    tg::Region region;
    region.name = toString(target);
    region.pose = Eigen::Isometry3d::Identity();
    region.pose.translation() = scene_.placePoint(target);
    region.size = {0.2, 0.2};
    tg::PlaceOptions down;
    down.motion = motion();
    down.finger_clearance = 0.0;
    count(arm, tg::place(*sim_, agentName(arm), region, down, rng_, [this] { return nextSeed(); }));
  }
  goHome(arm);
  return false;
}

double GeometricKitchenWorld::distanceFrom(const Item& item, const Place& target) const {
  const std::string name = GeometricKitchenScene::bodyName(item);
  for (const tg::ObjectState& o : sim_->objectStates())
    if (o.name == name)
      return (o.pose.translation().head<2>() - scene_.placePoint(target).head<2>()).norm();
  return std::numeric_limits<double>::infinity();
}

std::optional<Item> GeometricKitchenWorld::itemNamed(const std::string& name) const {
  for (ItemKind kind : {ItemKind::kCabbage, ItemKind::kRadish, ItemKind::kGlass})
    for (int i = 0; i < state_.count(kind); ++i)
      if (GeometricKitchenScene::bodyName({kind, i}) == name) return Item{kind, i};
  return std::nullopt;
}

bool GeometricKitchenWorld::standsOn(const tg::ObjectState& o, const Place& place) const {
  const Eigen::Vector3d bottom =
      o.pose.translation() - Eigen::Vector3d(0, 0, scene_.block_height / 2);
  return o.location == tg::ObjectLocation::OnFixedBody && upright(o) &&
         (bottom - scene_.placePoint(place)).norm() <= options_.tolerance;
}

bool GeometricKitchenWorld::upright(const tg::ObjectState& o) {
  return o.pose.linear()(2, 2) >= std::cos(kMaxTilt);
}

void GeometricKitchenWorld::perceive() {
  const auto served = [](const Place& p) {
    return p.kind == PlaceKind::kPlate || p.kind == PlaceKind::kCup;
  };
  // The free place, other than a plate or cup (served is final), that takes `item` and that the
  // simulator has it standing on.
  const auto seenOn = [&](const tg::ObjectState& o, const Item& item) -> std::optional<Place> {
    for (int k = 0; k < kPlaceKinds; ++k)
      for (int i = 0; i < state_.places(static_cast<PlaceKind>(k)); ++i) {
        const Place place{static_cast<PlaceKind>(k), i};
        if (!served(place) && !state_.occupant(place) && state_.accepts(place, item) &&
            standsOn(o, place))
          return place;
      }
    return std::nullopt;
  };
  for (const tg::ObjectState& o : sim_->objectStates()) {
    const auto item = itemNamed(o.name);
    const auto at = item ? state_.placeOf(*item) : std::nullopt;
    if (!at || served(*at) || standsOn(o, *at)) continue;
    if (const auto place = seenOn(o, *item)) state_.relocate(*item, *place);
  }
  for (const tg::ObjectState& o : sim_->objectStates())
    if (const auto item = itemNamed(o.name))
      state_.setLost(*item, whyMisplaced(o, *item).has_value());
}

std::optional<std::string> GeometricKitchenWorld::whyMisplaced(const tg::ObjectState& o,
                                                               const Item& item) const {
  if (const auto arm = state_.holder(item)) {
    if (o.location == tg::ObjectLocation::InGripper && o.support == agentName(*arm))
      return std::nullopt;
    return "not in the " + std::string(toString(*arm)) + " hand";
  }
  const Place on = *state_.placeOf(item);
  if (standsOn(o, on)) return std::nullopt;
  if (o.location == tg::ObjectLocation::Fallen) return "fallen";
  if (o.location == tg::ObjectLocation::InGripper) return "in the " + o.support + " gripper";
  const double off = distanceFrom(item, on);
  std::string why = upright(o) ? "" : "toppled, ";
  return why + std::to_string(static_cast<int>(std::lround(100 * off))) + " cm from " +
         toString(on);
}

std::vector<std::string> GeometricKitchenWorld::misplaced() const {
  std::vector<std::string> out;
  for (const tg::ObjectState& o : sim_->objectStates()) {
    const auto item = itemNamed(o.name);
    if (!item) continue;
    if (const auto why = whyMisplaced(o, *item)) out.push_back(toString(*item) + ": " + *why);
  }
  return out;
}

std::vector<std::string> GeometricKitchenWorld::goalUnmet() const {
  std::vector<std::string> unmet = state_.unmetGoal();
  for (std::string& why : misplaced()) unmet.push_back(std::move(why));
  return unmet;
}

GeometricKitchenMotionPlanner::GeometricKitchenMotionPlanner(const KitchenLayout& layout,
                                                             const GeometricKitchenWorld& world,
                                                             KitchenMotionFigures& figures,
                                                             std::uint64_t seed)
    : layout_(layout), world_(world), figures_(figures), seed_(seed) {}

bool GeometricKitchenMotionPlanner::query(const Primitive& p) {
  const GeometricKitchenScene& g = world_.scene();
  const tg::Simulator& sim = world_.simulator();
  const std::uint64_t key = tg::SeedStream::mix({seed_, 7, queries_++});
  const auto agent = *agentOf(p);
  AgentFigures& f = figures_[static_cast<std::size_t>(agent)];
  if (p.kind == PrimitiveKind::kNavigate) {
    tg::BaseNavigationOptions o;
    o.seed = key;
    const tg::BasePath path =
        tg::planBaseMotion(g.floor, tg::basePose(g.robot->agent("base"), sim.robotState()),
                           g.base_poses[static_cast<std::size_t>(p.area)], o);
    ++f.attempts;
    f.seconds += path.planning_time;
    return path.solved();
  }
  if (p.kind != PrimitiveKind::kPick) return true;  // a place is planned when executed
  const ScopedTimer timer(f.seconds);
  tg::PlanningContext ctx = tg::PlanningContext::observe(sim);
  const tg::Agent& arm = ctx.agent(agentName(p.arm));
  const std::string name = GeometricKitchenScene::bodyName(p.item);
  const tg::Body* body = ctx.scene.findBody(name);
  if (!body || !arm.spec.gripper) return false;
  ctx.robot->setGripperOpening(arm, arm.spec.gripper->max_opening, ctx.state);
  auto free_checker = ctx.checker({.without = name});
  auto full_checker = ctx.checker();
  const tg::PickOptions options = pickOptions(g, {});
  // IK draws its restarts at random: as a motion gets several OMPL attempts, the query gets
  // several draws (one attempt each) before it calls the pick impossible.
  for (int draw = 0; draw < kQueryDraws; ++draw) {
    ++f.attempts;
    std::mt19937_64 rng(tg::SeedStream::mix({key, static_cast<std::uint64_t>(draw)}));
    for (const tg::Grasp& grasp : tg::sideGrasps(ctx, *body, arm, rng, g.grasp, free_checker.get()))
      if (tg::pickGoal(ctx, arm, grasp, options, *full_checker, rng, free_checker.get()))
        return true;
  }
  return false;
}

int GeometricKitchenMotionPlanner::simulate(const std::vector<Primitive>& plan,
                                            const KitchenState& state) {
  obstruction_.reset();
  KitchenState s = state;
  // Only a plan that starts where the robot stands now can be queried in the simulator.
  bool queried = s.base() != world_.state().base();
  for (const Primitive& p : plan) {
    if (!s.possible(p)) return 0;
    if (agentOf(p)) {
      if (!geometricallyFeasible(layout_, s, p)) {
        obstruction_ = KitchenObstruction{p, std::nullopt};
        return 0;
      }
      if (!queried && !query(p)) {
        obstruction_ = KitchenObstruction{p, s};
        return 0;
      }
      queried = true;
    }
    s.apply(p);
  }
  return 1;
}

}  // namespace tamp::domains::kitchen
