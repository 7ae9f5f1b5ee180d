#include "tamp/domains/hanoi/geometric_hanoi_motion_planner.h"

#include <random>

#include "tamp/common/stopwatch.h"
#include "tamp/geometry/planning/seed_stream.h"

namespace tamp::domains::hanoi {

namespace tg = tamp::geometry;

bool GeometricHanoiMotionPlanner::hasMotion(const HanoiState& state, const Primitive& p) {
  if (p.kind == PrimitiveKind::kHandOver) return true;
  const HanoiScene& scene = world_.scene();
  const bool pick = p.kind == PrimitiveKind::kPick;
  const int disk = pick ? *state.top(p.rod) : *state.held(p.arm);
  const int level = pick ? state.height(p.rod) - 1 : state.height(p.rod);
  const tg::PlanningContext ctx =
      tg::PlanningContext::of(world_.simulator().robot(), Eigen::Isometry3d::Identity(),
                              scene.sceneWith(state), world_.home());
  auto checker = ctx.checker();  // as the pick's grasps: the disk itself is an obstacle
  const Eigen::Vector3d centre = scene.diskCentre(p.rod, level);
  std::mt19937_64 rng(tg::SeedStream::mix({world_.seed(), 0x6d70u, queries_++}));
  return !rimGrasps(scene, ctx, ctx.agent(armAgent(p.arm)), centre,
                    scene.approachFrom(world_.shoulder(p.arm), centre), disk, *checker, rng)
              .empty();
}

int GeometricHanoiMotionPlanner::simulate(const std::vector<Primitive>& plan,
                                          const HanoiState& state) {
  obstruction_.reset();
  HanoiState scratch = state;  // later primitives see the effects of earlier ones
  for (const Primitive& p : plan) {
    const int arm = static_cast<int>(p.arm);
    const ScopedTimer timer(seconds_[static_cast<std::size_t>(arm)]);
    ++attempts_[static_cast<std::size_t>(arm)];
    if (!scratch.possible(p)) return 0;
    if (!hasMotion(scratch, p)) {
      obstruction_ = HanoiObstruction{p};
      return 0;
    }
    scratch.apply(p);
  }
  return 1;
}

}  // namespace tamp::domains::hanoi
