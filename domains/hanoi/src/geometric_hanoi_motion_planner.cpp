#include "tamp/domains/hanoi/geometric_hanoi_motion_planner.h"

#include <algorithm>
#include <limits>
#include <random>

#include "tamp/common/stopwatch.h"
#include "tamp/domains/execution_failures.h"
#include "tamp/domains/hanoi/hanoi_grasps.h"
#include "tamp/geometry/planning/seed_stream.h"
#include "tamp/geometry/skills/pick.h"
#include "tamp/geometry/skills/place.h"

namespace tamp::domains::hanoi {

namespace tg = tamp::geometry;

bool GeometricHanoiMotionPlanner::pickMotion(const HanoiState& state, const Primitive& p) {
  const HanoiScene& scene = world_.scene();
  const int level = state.height(p.rod) - 1;
  tg::PlanningContext ctx =
      tg::PlanningContext::of(world_.simulator().robot(), Eigen::Isometry3d::Identity(),
                              scene.sceneWith(state), world_.home());
  return !pickGoals(ctx, p, *state.top(p.rod), level, scene.diskCentre(p.rod, level), 1).empty();
}

std::vector<tg::PickMotion> GeometricHanoiMotionPlanner::pickGoals(tg::PlanningContext& ctx,
                                                                   const Primitive& p, int disk,
                                                                   int level,
                                                                   const Eigen::Vector3d& centre,
                                                                   std::size_t most) {
  const HanoiScene& scene = world_.scene();
  const tg::Agent& agent = ctx.agent(armAgent(p.arm));
  auto checker = ctx.checker();  // as the pick's grasps: the disk itself is an obstacle
  std::mt19937_64 rng = queryRng(0x6d70u);
  const std::vector<tg::Grasp> grasps =
      rimGrasps(scene, ctx, agent, centre, scene.approachFrom(world_.shoulder(p.arm), centre), disk,
                *checker, rng);
  // As the pick: the gripper open, a pre-grasp in the grasp's IK branch, the straight lift.
  if (agent.spec.gripper)
    ctx.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, ctx.state);
  const tg::PickOptions options = world_.pickOptions(level);
  std::vector<tg::PickMotion> motions;
  for (std::size_t g = 0; g < grasps.size() && motions.size() < most; ++g)
    if (auto motion = tg::pickGoal(ctx, agent, grasps[g], options, *checker, rng))
      motions.push_back(std::move(*motion));
  return motions;
}

bool GeometricHanoiMotionPlanner::placeMotion(const HanoiState& state, const Primitive& p) {
  const HanoiScene& scene = world_.scene();
  const int disk = *state.held(p.arm);
  const int level = state.height(p.rod);
  const tg::PlaceOptions options = world_.placeOptions(level);
  std::mt19937_64 rng = queryRng(0x706cu);
  // The robot at home among the disks of `state`, the held disk not in the scene; the release
  // at a rim grasp of any of the scene's pitches and rolls (the pick's, or the taker's after a
  // hand-over, are chosen at execution).
  const tg::PlanningContext ctx =
      tg::PlanningContext::of(world_.simulator().robot(), Eigen::Isometry3d::Identity(),
                              scene.sceneWith(state), world_.home());
  const tg::Agent& agent = ctx.agent(armAgent(p.arm));
  auto checker = ctx.checker();
  const Eigen::Vector3d centre = scene.diskCentre(p.rod, level);
  const Eigen::Vector3d from = scene.approachFrom(world_.shoulder(p.arm), centre);
  for (const double pitch : scene.approach_pitches)
    for (const bool flipped : {false, true}) {
      Eigen::Isometry3d release = scene.graspPose(centre, from, disk, pitch, flipped);
      release.translation().z() += options.release_height;
      if (!tg::descentGoals(ctx, agent, {release}, options, *checker, rng).empty()) return true;
    }
  return false;
}

GeometricHanoiMotionPlanner::Answer GeometricHanoiMotionPlanner::livePick(const Primitive& p) {
  const HanoiState& state = world_.state();
  const int disk = *state.top(p.rod);
  tg::PlanningContext ctx = tg::PlanningContext::observe(world_.simulator());
  // Where the disk lies: on its rod it can sit up to the hole's play off the rod's axis.
  const Eigen::Vector3d centre = ctx.scene.findBody(diskName(disk))->pose.translation();
  // Every grasp with a motion: the place after the pick is asked with each (the one whose hold
  // gives it a descent is offered first), and the execution tries the next when OMPL finds no
  // path. With the first two only, a place some other grasp allows was learned impossible.
  Answer answer;
  answer.picks = pickGoals(ctx, p, disk, state.height(p.rod) - 1, centre,
                           std::numeric_limits<std::size_t>::max());
  answer.motion = !answer.picks.empty();
  return answer;
}

GeometricHanoiMotionPlanner::Answer GeometricHanoiMotionPlanner::livePlace(const Primitive& p) {
  const int level = world_.state().height(p.rod);
  const tg::PlanningContext ctx = tg::PlanningContext::observe(world_.simulator());
  std::mt19937_64 rng = queryRng(0x706cu);
  Answer answer;
  answer.places = tg::placeAtGoals(ctx, armAgent(p.arm), world_.placePoses(p, level, ctx),
                                   world_.placeOptions(level), rng);
  answer.motion = !answer.places.empty();
  return answer;
}

std::optional<std::size_t> GeometricHanoiMotionPlanner::placeAfter(const Answer& pick,
                                                                   const Primitive& pick_primitive,
                                                                   const Primitive& p, int level) {
  const int disk = *world_.state().top(pick_primitive.rod);
  const std::string name = diskName(disk);
  const std::string agent_name = armAgent(p.arm);
  const tg::PlaceOptions options = world_.placeOptions(level);
  std::mt19937_64 rng = queryRng(0x706cu);
  for (std::size_t i = 0; i < pick.picks.size(); ++i) {
    const tg::PickMotion& m = pick.picks[i];
    // The world now, the arm at the end of this motion's lift holding the disk as it grasped it.
    tg::PlanningContext ctx = tg::PlanningContext::observe(world_.simulator());
    const tg::Agent& agent = ctx.agent(agent_name);
    tg::Body& body = *ctx.scene.findMovable(name);
    const Eigen::Isometry3d disk_to_tool = body.pose.inverse() * ctx.toolPose(agent, m.at);
    ctx.state = m.lift.empty() ? m.at : m.lift.back();
    body.pose = ctx.toolPose(agent, ctx.state) * disk_to_tool.inverse();
    ctx.held.push_back({agent_name, name});
    if (!tg::placeAtGoals(ctx, agent_name, world_.placePoses(p, level, ctx), options, rng).empty())
      return i;
  }
  return std::nullopt;
}

void GeometricHanoiMotionPlanner::offerPicks(const Primitive& p, const Answer& answer) {
  std::vector<tg::PickMotion> motions = answer.picks;
  std::rotate(motions.begin(), motions.begin() + static_cast<std::ptrdiff_t>(answer.preferred),
              motions.begin() + static_cast<std::ptrdiff_t>(answer.preferred) + 1);
  world_.offerPicks(p, std::move(motions));
}

int GeometricHanoiMotionPlanner::simulate(const std::vector<Primitive>& plan,
                                          const HanoiState& state) {
  obstruction_.reset();
  HanoiState scratch = state;  // later primitives see the effects of earlier ones
  // The plan's first primitive in the world's configuration is asked of the world as it is.
  const bool live = state == world_.state();
  Answer* live_pick = nullptr;  // the live pick just simulated, if any
  std::string live_pick_key;
  std::optional<Grip> grip;  // decided by the plan's pick or hand-over
  for (std::size_t i = 0; i < plan.size(); ++i) {
    const Primitive& p = plan[i];
    if (!scratch.possible(p)) return 0;
    if (p.kind == PrimitiveKind::kHandOver) {  // in the air: always
      scratch.apply(p);
      grip = gripAfter(grip, p);
      live_pick = nullptr;
      continue;
    }
    const bool now = live && i == 0;
    const bool after_live_pick = live_pick && p.kind == PrimitiveKind::kPlace;
    // Asked once per configuration and primitive: TMP-IDAN asks for a move's primitives when it
    // selects the move, and again for each when its arc comes.
    const std::string key = now ? '@' + std::to_string(world_.executions()) + '|' + toString(p)
                            : after_live_pick ? live_pick_key + '|' + toString(p)
                                              : scratch.key() + '|' + toString(p);
    auto known = answers_.find(key);
    if (known == answers_.end()) {
      const int arm = static_cast<int>(p.arm);
      const ScopedTimer timer(seconds_[static_cast<std::size_t>(arm)]);
      Answer answer;
      // Of the world as it is, a query without motion is asked again with other samples (once
      // may be chance, as for a failed execution): its answer is learned as the configuration's.
      const int tries = now ? ExecutionFailures::kTries : 1;
      for (int t = 0; t < tries && !answer.motion; ++t) {
        ++attempts_[static_cast<std::size_t>(arm)];
        if (now) {
          answer = p.kind == PrimitiveKind::kPick ? livePick(p) : livePlace(p);
        } else if (after_live_pick) {
          // The place as it will be asked once the pick is done: with the disk in the hand, as
          // each of the pick's motions holds it (header).
          const std::optional<std::size_t> after =
              placeAfter(*live_pick, plan[i - 1], p, scratch.height(p.rod));
          answer.motion = after.has_value();
          answer.preferred = after.value_or(0);
        } else {
          answer.motion =
              p.kind == PrimitiveKind::kPick ? pickMotion(scratch, p) : placeMotion(scratch, p);
        }
      }
      known = answers_.emplace(key, std::move(answer)).first;
      if (!known->second.motion) ++failures_[std::string(toString(p.kind)) + "_no_motion"];
    }
    const Answer& answer = known->second;
    if (!answer.motion) {
      obstruction_ = HanoiObstruction{p, scratch, grip};
      return 0;
    }
    if (now && p.kind == PrimitiveKind::kPick) {
      live_pick = &known->second;
      live_pick_key = key;
      offerPicks(p, answer);
    } else if (now) {
      world_.offerPlaces(p, answer.places);
    } else if (after_live_pick) {
      // The pick motion after which this place has a descent goes first.
      live_pick->preferred = answer.preferred;
      offerPicks(plan[i - 1], *live_pick);
      live_pick = nullptr;
    }
    scratch.apply(p);
    grip = gripAfter(grip, p);
  }
  return 1;
}

}  // namespace tamp::domains::hanoi
