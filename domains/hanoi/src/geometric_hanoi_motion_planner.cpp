#include "tamp/domains/hanoi/geometric_hanoi_motion_planner.h"

#include <random>

#include "tamp/common/stopwatch.h"
#include "tamp/geometry/planning/seed_stream.h"
#include "tamp/geometry/skills/pick.h"
#include "tamp/geometry/skills/place.h"

namespace tamp::domains::hanoi {

namespace tg = tamp::geometry;

bool GeometricHanoiMotionPlanner::pickMotion(const HanoiState& state, const Primitive& p) {
  const HanoiScene& scene = world_.scene();
  const int disk = *state.top(p.rod);
  const int level = state.height(p.rod) - 1;
  tg::PlanningContext ctx =
      tg::PlanningContext::of(world_.simulator().robot(), Eigen::Isometry3d::Identity(),
                              scene.sceneWith(state), world_.home());
  const tg::Agent& agent = ctx.agent(armAgent(p.arm));
  auto checker = ctx.checker();  // as the pick's grasps: the disk itself is an obstacle
  const Eigen::Vector3d centre = scene.diskCentre(p.rod, level);
  std::mt19937_64 rng(tg::SeedStream::mix({world_.seed(), 0x6d70u, queries_++}));
  const std::vector<tg::Grasp> grasps =
      rimGrasps(scene, ctx, agent, centre, scene.approachFrom(world_.shoulder(p.arm), centre), disk,
                *checker, rng);
  // As the pick: the gripper open, a pre-grasp in the grasp's IK branch, the straight lift.
  if (agent.spec.gripper)
    ctx.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, ctx.state);
  const tg::PickOptions options = world_.pickOptions(level);
  for (const tg::Grasp& g : grasps)
    if (tg::pickGoal(ctx, agent, g, options, *checker, rng)) return true;
  return false;
}

bool GeometricHanoiMotionPlanner::placeMotion(const HanoiState& state, const Primitive& p) {
  const HanoiScene& scene = world_.scene();
  const int disk = *state.held(p.arm);
  const int level = state.height(p.rod);
  const tg::PlaceOptions options = world_.placeOptions(level);
  std::mt19937_64 rng(tg::SeedStream::mix({world_.seed(), 0x706cu, queries_++}));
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

int GeometricHanoiMotionPlanner::simulate(const std::vector<Primitive>& plan,
                                          const HanoiState& state) {
  obstruction_.reset();
  HanoiState scratch = state;  // later primitives see the effects of earlier ones
  for (const Primitive& p : plan) {
    if (!scratch.possible(p)) return 0;
    if (p.kind == PrimitiveKind::kHandOver) {  // in the air: always
      scratch.apply(p);
      continue;
    }
    // Asked once per configuration and primitive: TMP-IDAN asks for a move's primitives when it
    // selects the move, and again for each when its arc comes.
    const std::string key = scratch.key() + '|' + toString(p);
    auto known = answers_.find(key);
    if (known == answers_.end()) {
      const int arm = static_cast<int>(p.arm);
      const ScopedTimer timer(seconds_[static_cast<std::size_t>(arm)]);
      ++attempts_[static_cast<std::size_t>(arm)];
      const bool motion =
          p.kind == PrimitiveKind::kPick ? pickMotion(scratch, p) : placeMotion(scratch, p);
      known = answers_.emplace(key, motion).first;
      if (!motion) ++failures_[std::string(toString(p.kind)) + "_no_motion"];
    }
    if (!known->second) {
      obstruction_ = HanoiObstruction{p, scratch};
      return 0;
    }
    scratch.apply(p);
  }
  return 1;
}

}  // namespace tamp::domains::hanoi
