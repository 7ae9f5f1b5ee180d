#include "tamp/domains/hanoi/geometric_hanoi_world.h"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "tamp/domains/hanoi/hanoi_grasps.h"
#include "tamp/geometry/planning/seed_stream.h"
#include "tamp/geometry/skills/hand_over.h"
#include "tamp/geometry/skills/retreat.h"

namespace tamp::domains::hanoi {

namespace tg = tamp::geometry;

namespace {

constexpr double kMaxStep = 0.02;         // rad between checked states: a disk is 3 cm thick
constexpr double kLevelTolerance = 0.01;  // m, of a resting disk's centre from its level
constexpr double kAxisTolerance = 0.015;  // m, of a resting disk's centre from its rod's axis
constexpr double kUpright = 0.98;         // cos of the largest tilt of a resting disk

tg::SimulatorOptions simulatorOptions(const HanoiScene& scene) {
  tg::SimulatorOptions o;
  o.ring_holes = {{"disk", scene.disk_hole_radius}};
  return o;
}

std::optional<Arm> armOfAgent(const std::string& agent) {
  if (agent == armAgent(Arm::kLeft)) return Arm::kLeft;
  if (agent == armAgent(Arm::kRight)) return Arm::kRight;
  return std::nullopt;
}

}  // namespace

GeometricHanoiWorld::GeometricHanoiWorld(const HanoiScene& scene, const HanoiState& start,
                                         std::uint64_t seed, GeometricHanoiOptions options)
    : scene_(scene), options_(options), seed_(seed), state_(start), draws_(options.failures, seed) {
  const auto robot = scene_.robot();
  home_ = scene_.robotState(*robot);
  for (Arm arm : {Arm::kLeft, Arm::kRight})
    shoulders_[static_cast<int>(arm)] =
        robot->linkPose(home_, *robot->linkIndex(shoulderLink(arm))).translation();
  sim_ = std::make_unique<tg::Simulator>(robot, Eigen::Isometry3d::Identity(),
                                         scene_.sceneWith(start), home_, simulatorOptions(scene_));
  sim_->settle();
  state_ = readState();
}

GeometricHanoiWorld::~GeometricHanoiWorld() = default;

tg::MotionOptions GeometricHanoiWorld::motion() const {
  tg::MotionOptions m;
  m.attempts = options_.attempts;
  m.time_limit = options_.time_limit;
  m.deadline = options_.deadline;
  m.planner.max_step = kMaxStep;
  // A disk just lifted off its rod, or released onto one, still touches it.
  m.allow_start_contacts = true;
  return m;
}

tg::PickOptions GeometricHanoiWorld::pickOptions(int level) const {
  tg::PickOptions options;
  options.motion = motion();
  options.motion.allow_start_contacts = false;
  options.lift = scene_.liftOverRod(level);
  options.lift_step = 0.01;
  return options;
}

tg::PlaceOptions GeometricHanoiWorld::placeOptions(int level) const {
  tg::PlaceOptions options;
  options.motion = motion();
  options.descent = scene_.liftOverRod(level);
  return options;
}

std::vector<Eigen::Isometry3d> GeometricHanoiWorld::placePoses(
    Arm arm, int rod, int level, const Eigen::Vector3d& tool_in_disk) const {
  // The disk is symmetric about its axis: turned so that the tool, where it holds the disk,
  // faces the arm's shoulder, then by a few offsets either way.
  const Eigen::Vector3d centre = scene_.diskCentre(rod, level);
  const Eigen::Vector3d from = scene_.approachFrom(shoulder(arm), centre) - centre;
  const double yaw =
      std::atan2(from.y(), from.x()) - std::atan2(tool_in_disk.y(), tool_in_disk.x());
  std::vector<Eigen::Isometry3d> poses;
  for (const double offset : {0.0, -0.3, 0.3, -0.6, 0.6}) {
    Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
    pose.linear() = Eigen::AngleAxisd(yaw + offset, Eigen::Vector3d::UnitZ()).toRotationMatrix();
    pose.translation() = centre;
    poses.push_back(pose);
  }
  return poses;
}

std::vector<Eigen::Isometry3d> GeometricHanoiWorld::placePoses(
    const Primitive& p, int level, const tg::PlanningContext& ctx) const {
  const std::string disk = *ctx.heldBy(armAgent(p.arm));
  const tg::Agent& agent = ctx.agent(armAgent(p.arm));
  const Eigen::Isometry3d disk_pose = ctx.scene.findBody(disk)->pose;
  return placePoses(p.arm, p.rod, level,
                    disk_pose.inverse() * ctx.toolPose(agent, ctx.state).translation());
}

Eigen::Vector3d GeometricHanoiWorld::handOverPoint() const {
  // Between the arms, nearer the robot than the middle rod, above every rod's top.
  return {0.55, 0.0, scene_.table_height + scene_.rod_height + 0.12};
}

HanoiState GeometricHanoiWorld::readState() const {
  const int n = state_.disks();
  std::array<std::map<int, int>, kRods> levels;  // rod -> level -> disk
  std::optional<int> hand[2];
  for (const tg::ObjectState& s : sim_->objectStates()) {
    const int disk = std::stoi(s.name.substr(4)) - 1;
    if (s.location == tg::ObjectLocation::InGripper) {
      const auto arm = armOfAgent(s.support);
      if (!arm) throw HanoiWorldViolation("hanoi world: " + s.name + " held by " + s.support);
      hand[static_cast<int>(*arm)] = disk;
      continue;
    }
    const Eigen::Vector3d c = s.pose.translation();
    const double tilt = (s.pose.linear() * Eigen::Vector3d::UnitZ()).z();
    int on = -1;
    for (int r = 0; r < kRods; ++r)
      if ((c.head<2>() - scene_.rods[static_cast<std::size_t>(r)]).norm() < kAxisTolerance) on = r;
    const int level =
        static_cast<int>(std::lround((c.z() - scene_.levelHeight(0)) / scene_.disk_thickness));
    char where[96];
    std::snprintf(where, sizeof where, " at (%.3f, %.3f, %.3f), tilt %.2f rad", c.x(), c.y(), c.z(),
                  std::acos(std::clamp(tilt, -1.0, 1.0)));
    if (on < 0 || tilt < kUpright || level < 0 ||
        std::abs(c.z() - scene_.levelHeight(level)) > kLevelTolerance)
      throw HanoiWorldViolation("hanoi world: " + s.name + " is on no rod and in no hand" + where +
                                (s.location == tg::ObjectLocation::Fallen ? " (fallen)" : ""));
    if (!levels[static_cast<std::size_t>(on)].emplace(level, disk).second)
      throw HanoiWorldViolation("hanoi world: two disks at level " + std::to_string(level) +
                                " of rod " + std::to_string(on + 1));
  }
  std::array<std::vector<int>, kRods> rods;
  for (int r = 0; r < kRods; ++r)
    for (const auto& [level, disk] : levels[static_cast<std::size_t>(r)]) {
      auto& stack = rods[static_cast<std::size_t>(r)];
      if (level != static_cast<int>(stack.size()))
        throw HanoiWorldViolation("hanoi world: " + diskName(disk) + " floats at level " +
                                  std::to_string(level) + " of rod " + std::to_string(r + 1));
      if (!stack.empty() && stack.back() < disk)
        throw HanoiWorldViolation("hanoi world: " + diskName(disk) + " lies on the smaller " +
                                  diskName(stack.back()) + " on rod " + std::to_string(r + 1));
      stack.push_back(disk);
    }
  HanoiState read(n, std::move(rods), hand[0], hand[1]);
  if (!read.consistent())
    throw HanoiWorldViolation("hanoi world: the simulator shows " + read.key() +
                              ", not every disk once on a rod or in a hand");
  return read;
}

tg::ActionStatus GeometricHanoiWorld::pick(const Primitive& p, std::mt19937_64& rng, bool fail) {
  const int disk = *state_.top(p.rod);
  const int level = state_.height(p.rod) - 1;
  tg::PickOptions options = pickOptions(level);
  const auto next_seed = [&] { return tg::SeedStream::mix({seed_, ompl_seeds_++}); };
  const auto fails = [fail] { return fail; };  // asked when the gripper closes
  tg::ActionResult r;
  std::vector<tg::PickMotion> offered = offered_picks_.takeAll(p, executions_);
  if (!offered.empty()) {
    r = tg::pickThrough(*sim_, armAgent(p.arm), diskName(disk), offered, options, rng, next_seed,
                        fails);
    executed_picks_.push_back(std::move(offered));
  } else {
    const tg::PlanningContext ctx = tg::PlanningContext::observe(*sim_);
    const tg::Agent& agent = ctx.agent(armAgent(p.arm));
    // The open fingers around the rim touch neither the disk nor the larger one below it.
    auto checker = ctx.checker();
    const Eigen::Vector3d centre = scene_.diskCentre(p.rod, level);
    options.grasps = rimGrasps(scene_, ctx, agent, centre,
                               scene_.approachFrom(shoulder(p.arm), centre), disk, *checker, rng);
    r = tg::pick(*sim_, armAgent(p.arm), diskName(disk), options, rng, next_seed, fails);
  }
  // A pick that failed after its approach left the arm at the rod: back home, where the next
  // primitive (of either arm) is planned from.
  if (r.status == tg::ActionStatus::Failed) goHome(p.arm, rng, r);
  figures(p.arm).count(r);
  return r.status;
}

void GeometricHanoiWorld::goHome(Arm arm, std::mt19937_64& rng, tg::ActionResult& result) {
  tg::RetreatOptions options;
  options.motion = motion();
  result.add(tg::retreat(
      *sim_, armAgent(arm), options, rng,
      [&] {
        return tg::SeedStream::mix({seed_, ompl_seeds_++});
      },
      home_));
  sim_->observeWaypoints({});
}

tg::ActionStatus GeometricHanoiWorld::place(const Primitive& p, std::mt19937_64& rng, bool fail) {
  const int level = state_.height(p.rod);
  const tg::PlaceOptions options = placeOptions(level);
  const auto next_seed = [&] { return tg::SeedStream::mix({seed_, ompl_seeds_++}); };
  tg::ActionResult r;
  std::vector<tg::DescentGoal> offered = offered_places_.takeAll(p, executions_);
  if (!offered.empty()) {
    executed_places_.push_back(offered);
    r = tg::placeThrough(*sim_, armAgent(p.arm), std::move(offered), options, next_seed, fail);
  } else {
    r = tg::placeAt(*sim_, armAgent(p.arm),
                    placePoses(p, level, tg::PlanningContext::observe(*sim_)), options, rng,
                    next_seed, fail);
  }
  if (r.ok()) goHome(p.arm, rng, r);
  figures(p.arm).count(r);
  return r.status;
}

tg::ActionStatus GeometricHanoiWorld::handOver(const Primitive& p, std::mt19937_64& rng,
                                               bool fail) {
  const Arm taker = otherArm(p.arm);
  const int disk = *state_.held(p.arm);
  // The giver turns the disk so that its hand is on its own side of the disk (the left hand on
  // +y); the taker grasps the rim on its side, approaching from its shoulder or from the side.
  const double side = p.arm == Arm::kLeft ? 1.0 : -1.0;
  const tg::PlanningContext ctx = tg::PlanningContext::observe(*sim_);
  const Eigen::Vector3d tool = ctx.toolPose(ctx.agent(armAgent(p.arm)), ctx.state).translation() -
                               ctx.scene.findBody(diskName(disk))->pose.translation();
  tg::HandOverOptions options;
  options.motion = motion();
  options.retreat.motion = motion();
  options.giver_turn = side * M_PI / 2 - std::atan2(tool.y(), tool.x());
  options.taker_grasps = [&](const tg::PlanningContext& now, const tg::Body& body,
                             const tg::Agent& agent, std::mt19937_64& g, tg::CollisionChecker* c) {
    const Eigen::Vector3d centre = body.pose.translation();
    std::vector<tg::Grasp> grasps = rimGrasps(
        scene_, now, agent, centre, scene_.approachFrom(shoulder(taker), centre), disk, *c, g);
    const std::vector<tg::Grasp> sideways = rimGrasps(
        scene_, now, agent, centre, centre - side * Eigen::Vector3d::UnitY(), disk, *c, g);
    grasps.insert(grasps.end(), sideways.begin(), sideways.end());
    // Level grasps first: a pitched hand cannot put the disk down on a stack (its finger tips
    // would reach into the disk below).
    std::stable_sort(grasps.begin(), grasps.end(),
                     [](const tg::Grasp& a, const tg::Grasp& b) { return a.angle < b.angle; });
    return grasps;
  };
  tg::ActionResult r = tg::handOver(
      *sim_, armAgent(p.arm), armAgent(taker), handOverPoint(), options, rng,
      [&] {
        return tg::SeedStream::mix({seed_, ompl_seeds_++});
      },
      fail);
  if (r.ok()) goHome(p.arm, rng, r);
  // An exchange that failed at the grasp left the taker at the disk: back home, out of the way
  // of the giver, which still holds it.
  if (r.status == tg::ActionStatus::Failed) goHome(taker, rng, r);
  figures(p.arm).count(r);
  return r.status;
}

bool GeometricHanoiWorld::execute(const Primitive& p) {
  if (!state_.possible(p))
    throw std::logic_error("hanoi world: " + toString(p) + " is not possible in " + state_.key());
  std::mt19937_64 rng(tg::SeedStream::mix({seed_, 0x6a6e6f69u, executions_}));
  HanoiState expected = state_;
  expected.apply(p);
  // One draw per execution, whatever happens in it (hanoi_failures.h).
  const bool fail = draws_.nextFails(state_, p);
  last_failure_drawn_ = false;
  tg::ActionStatus status = tg::ActionStatus::Failed;
  switch (p.kind) {
    case PrimitiveKind::kPick:
      status = pick(p, rng, fail);
      break;
    case PrimitiveKind::kPlace:
      status = place(p, rng, fail);
      break;
    case PrimitiveKind::kHandOver:
      status = handOver(p, rng, fail);
      break;
  }
  ++executions_;
  ++figures(p.arm).executions;
  state_ = readState();  // throws when the simulator shows an illegal configuration
  if (status == tg::ActionStatus::Done && state_ == expected) return true;
  ++failed_;
  last_failure_drawn_ = fail;
  const std::string cause = fail ? std::string("drawn")
                            : status == tg::ActionStatus::Done
                                ? std::string("unexpected_configuration")
                                : std::string(tg::actionStatusName(status));
  ++failure_causes_["executed_" + std::string(toString(p.kind)) + "_" + cause];
  return false;
}

}  // namespace tamp::domains::hanoi
