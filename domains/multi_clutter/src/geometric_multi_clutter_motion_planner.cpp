#include "tamp/domains/multi_clutter/geometric_multi_clutter_motion_planner.h"

#include <algorithm>
#include <random>

#include "tamp/common/stopwatch.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/seed_stream.h"
#include "tamp/geometry/skills/pick.h"

namespace tamp::domains::multi_clutter {

namespace tg = tamp::geometry;

GeometricMultiClutterMotionPlanner::GeometricMultiClutterMotionPlanner(
    const GeometricMultiClutterWorld& world, std::vector<RobotMotionStats>& stats, int candidates)
    : world_(world), stats_(stats), candidates_(std::max(1, candidates)) {}

bool GeometricMultiClutterMotionPlanner::hasWayIn(const Primitive& p) {
  const auto& scene = world_.scene();
  const std::string& name = world_.state().instance().scene().objects[p.object].name;
  tg::PlanningContext now = world_.context();
  const tg::Body* body = now.scene.findBody(name);
  if (!body) return false;
  const tg::Agent& agent = now.agent(world_.state().instance().scene().robots[p.robot].name);
  // Seeded by (run seed, object, robot, n-th query on them): the same question at the same
  // point gets the same answer whichever planner asks.
  const std::uint64_t n = queries_[{p.object, p.robot}]++;
  std::mt19937_64 rng(
      tg::SeedStream::mix({world_.state().instance().scene().seed, p.object, p.robot, n}));
  now.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, now.state);
  auto without_object = now.checker({.without = name});
  auto full = now.checker();
  for (const tg::Grasp& g :
       tg::sideGrasps(now, *body, agent, rng, scene.grasp, without_object.get())) {
    Eigen::VectorXd at = tg::withJoints(agent, now.state, g.joints);
    now.robot->setGripperOpening(agent, g.opening + 0.01, at);
    if (tg::straightPreGrasp(now, agent, g, at, *full, rng)) return true;
  }
  return false;
}

int GeometricMultiClutterMotionPlanner::simulate(const std::vector<Primitive>& plan,
                                                 const MultiClutterState& state) {
  MultiClutterState scratch = state;
  bool first_grasp = true;
  for (const Primitive& p : plan) {
    const Stopwatch watch;
    bool ok = scratch.applicable(p);
    // Only the first grasp is asked of the geometry: the scene after it is not simulated.
    if (ok && p.kind == Primitive::Kind::kGrasp && first_grasp) {
      first_grasp = false;
      ok = hasWayIn(p);
      if (!ok) ++no_way_in_;
    }
    stats_[p.robot].attempts += ok ? static_cast<std::size_t>(candidates_) : 1;
    stats_[p.robot].seconds += watch.seconds();
    if (!ok) return 0;
    scratch.apply(p);
  }
  return candidates_;
}

}  // namespace tamp::domains::multi_clutter
