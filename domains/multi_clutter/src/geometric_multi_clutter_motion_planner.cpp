#include "tamp/domains/multi_clutter/geometric_multi_clutter_motion_planner.h"

#include <algorithm>
#include <random>

#include "tamp/common/stopwatch.h"
#include "tamp/geometry/planning/arm_obstruction.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/seed_stream.h"
#include "tamp/geometry/skills/pick.h"

namespace tamp::domains::multi_clutter {

namespace tg = tamp::geometry;

GeometricMultiClutterMotionPlanner::GeometricMultiClutterMotionPlanner(
    const GeometricMultiClutterWorld& world, std::vector<RobotMotionStats>& stats, int candidates)
    : world_(world), stats_(stats), candidates_(std::max(1, candidates)) {}

bool GeometricMultiClutterMotionPlanner::wayIn(RobotId r, ObjectId o, std::mt19937_64& rng) const {
  ++scene_queries_;
  const std::string& name = world_.state().instance().scene().objects[o].name;
  tg::PlanningContext now = world_.context();
  const tg::Body* body = now.scene.findBody(name);
  if (!body) return false;
  const tg::Agent& agent = now.agent(world_.state().instance().scene().robots[r].name);
  now.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, now.state);
  auto without_object = now.checker({.without = name});
  auto full = now.checker();
  const tg::PickOptions pick = world_.pickOptions();
  for (const tg::Grasp& g :
       tg::sideGrasps(now, *body, agent, rng, pick.grasp, without_object.get()))
    if (tg::pickGoal(now, agent, g, pick, *full, rng)) return true;
  return false;
}

void GeometricMultiClutterMotionPlanner::forgetIfMoved() {
  if (world_.executions() == answered_at_) return;
  answered_at_ = world_.executions();
  way_in_now_.clear();
  obstacles_now_.clear();
}

bool GeometricMultiClutterMotionPlanner::wayInNow(RobotId r, ObjectId o, std::uint64_t seed) {
  forgetIfMoved();
  const auto [at, asked] = way_in_now_.try_emplace({r, o}, false);
  if (asked) {
    std::mt19937_64 rng(seed);
    at->second = wayIn(r, o, rng);
  }
  return at->second;
}

const std::vector<ObjectId>& GeometricMultiClutterMotionPlanner::obstaclesNow(RobotId r, ObjectId o,
                                                                              std::uint64_t seed) {
  forgetIfMoved();
  const auto [at, asked] = obstacles_now_.try_emplace({r, o});
  if (!asked) return at->second;
  const auto& objects = world_.state().instance().scene().objects;
  const tg::PlanningContext now = world_.context();
  const tg::Agent& agent = now.agent(world_.state().instance().scene().robots[r].name);
  // The Panda model is accurate: a grasp that folds the arm onto itself, or meets the other
  // robot, is not cleared by moving objects, so only angles free of both count.
  tg::ArmObstructionOptions arm;
  arm.robot_contacts_block = true;
  std::mt19937_64 rng(seed);
  ++scene_queries_;
  const tg::ArmObstruction found =
      tg::identifyArmObstruction(now, agent, objects[o].name, rng, world_.scene().grasp, arm);
  for (const std::string& name : found.obstacles)
    for (ObjectId x = 0; x < objects.size(); ++x)
      if (objects[x].name == name) at->second.push_back(x);
  return at->second;
}

GraspObstruction GeometricMultiClutterMotionPlanner::inTheWay(const Primitive& p,
                                                              std::uint64_t query) {
  const auto& objects = world_.state().instance().scene().objects;
  GraspObstruction out{
      p, obstaclesNow(p.robot, p.object, tg::SeedStream::mix({query, 1})), {}, {}, {}};
  for (ObjectId o : out.in_the_way) {
    if (wayInNow(p.robot, o, tg::SeedStream::mix({query, 2, o})))
      out.graspable.push_back(o);
    else
      out.their_way[o] = obstaclesNow(p.robot, o, tg::SeedStream::mix({query, 3, o}));
  }
  const MultiClutterState& state = world_.state();
  for (ObjectId o = 0; o < objects.size(); ++o) {
    if (o == p.object || !state.onTable(o) || !state.instance().reachable(p.robot, o) ||
        std::find(out.in_the_way.begin(), out.in_the_way.end(), o) != out.in_the_way.end())
      continue;
    if (wayInNow(p.robot, o, tg::SeedStream::mix({query, 4, o}))) out.graspable_now.push_back(o);
  }
  return out;
}

int GeometricMultiClutterMotionPlanner::simulate(const std::vector<Primitive>& plan,
                                                 const MultiClutterState& state) {
  obstruction_.reset();
  MultiClutterState scratch = state;
  bool first_grasp = true;
  for (const Primitive& p : plan) {
    const Stopwatch watch;
    bool ok = scratch.applicable(p);
    // Only the first grasp is asked of the geometry: the scene after it is not simulated.
    if (ok && p.kind == Primitive::Kind::kGrasp && first_grasp) {
      first_grasp = false;
      // Seeded by (run seed, object, robot, n-th query on them): the same question at the same
      // point gets the same answer whichever planner asks.
      const std::uint64_t n = queries_[{p.object, p.robot}]++;
      const std::uint64_t query =
          tg::SeedStream::mix({world_.state().instance().scene().seed, p.object, p.robot, n});
      std::mt19937_64 rng(query);
      ok = wayIn(p.robot, p.object, rng);
      forgetIfMoved();
      way_in_now_[{p.robot, p.object}] = ok;
      if (!ok) {
        ++no_way_in_;
        obstruction_ = inTheWay(p, query);
      }
    }
    stats_[p.robot].attempts += ok ? static_cast<std::size_t>(candidates_) : 1;
    stats_[p.robot].seconds += watch.seconds();
    if (!ok) return 0;
    scratch.apply(p);
  }
  return candidates_;
}

}  // namespace tamp::domains::multi_clutter
