// Geometric backend benchmarks: collision checks per second (FCL vs Bullet), RRTConnect ms per
// query for the 7-DOF Panda among 16, 30 and 64 objects, IK and FK time.
// Run: build/bench/geometry/bench_geometry [--benchmark_filter=...]
#include <benchmark/benchmark.h>

#include <algorithm>
#include <chrono>

#include "planning_fixture.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/motion_planner.h"
#include "tamp/geometry/robot/kinematic_chain.h"
#include "tamp/geometry/simulation/simulator.h"

namespace tg = tamp::geometry;
using tg::testing::pandaTableOptions;
using tg::testing::randomValidState;
using tg::testing::robotsDir;

namespace {

struct PandaScene {
  PandaScene(int objects, tg::CollisionBackend backend) {
    robot = tg::loadRobot("panda", robotsDir());
    world = tg::CollisionWorld::fromScene(robot, Eigen::Isometry3d::Identity(),
                                          tg::generateTableScene(pandaTableOptions(objects, 42)));
    checker = tg::makeCollisionChecker(world, backend);
  }
  std::shared_ptr<const tg::RobotModel> robot;
  tg::CollisionWorld world;
  std::unique_ptr<tg::CollisionChecker> checker;
};

// Uniform random arm states (about a third in collision): what a sampler asks.
void collisionChecks(benchmark::State& state, tg::CollisionBackend backend, bool valid_only) {
  PandaScene s(static_cast<int>(state.range(0)), backend);
  auto fcl = tg::makeCollisionChecker(s.world);
  std::mt19937_64 rng(1);
  std::vector<Eigen::VectorXd> states;
  while (states.size() < 1000) {
    Eigen::VectorXd q = s.robot->defaultState();
    for (int v = 0; v < 7; ++v)
      q[v] = std::uniform_real_distribution<double>(s.robot->lowerLimit(v),
                                                    s.robot->upperLimit(v))(rng);
    if (!valid_only || fcl->isValid(q)) states.push_back(q);
  }
  std::size_t i = 0;
  std::int64_t invalid = 0;
  for (auto _ : state) {
    const bool ok = s.checker->isValid(states[i]);
    invalid += ok ? 0 : 1;
    benchmark::DoNotOptimize(ok);
    i = (i + 1) % states.size();
  }
  state.SetItemsProcessed(state.iterations());
  state.counters["checks_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
  state.counters["invalid_fraction"] =
      static_cast<double>(invalid) / static_cast<double>(state.iterations());
}

void BM_CollisionCheck_Random(benchmark::State& state, tg::CollisionBackend backend) {
  collisionChecks(state, backend, false);
}
void BM_CollisionCheck_ValidOnly(benchmark::State& state, tg::CollisionBackend backend) {
  collisionChecks(state, backend, true);
}
BENCHMARK_CAPTURE(BM_CollisionCheck_Random, fcl, tg::CollisionBackend::Fcl)
    ->ArgName("objects")
    ->Arg(30)
    ->Arg(64);
BENCHMARK_CAPTURE(BM_CollisionCheck_Random, bullet, tg::CollisionBackend::Bullet)
    ->ArgName("objects")
    ->Arg(30)
    ->Arg(64);
BENCHMARK_CAPTURE(BM_CollisionCheck_ValidOnly, fcl, tg::CollisionBackend::Fcl)
    ->ArgName("objects")
    ->Arg(30);
BENCHMARK_CAPTURE(BM_CollisionCheck_ValidOnly, bullet, tg::CollisionBackend::Bullet)
    ->ArgName("objects")
    ->Arg(30);

// One iteration plans the next of `queries` (start state, goal joints of the arm), in turn;
// the counters give the median and 90th percentile of the time per query, the solved fraction
// and the collision checks per query.
void planQueriesInTurn(benchmark::State& state, tg::MotionPlanner& planner,
                       const std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>>& queries) {
  std::vector<double> ms;
  std::int64_t solved = 0;
  std::uint64_t checks = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    tg::PlanRequest req;
    req.agent = "arm";
    req.start = queries[k].first;
    req.goal_joints = queries[k].second;
    req.seed = k;
    const auto t0 = std::chrono::steady_clock::now();
    const tg::PlanResult r = planner.plan(req);
    ms.push_back(
        std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - t0).count());
    solved += r.solved() ? 1 : 0;
    checks += r.collision_checks;
    k = (k + 1) % queries.size();
  }
  std::sort(ms.begin(), ms.end());
  state.counters["median_ms"] = ms[ms.size() / 2];
  state.counters["p90_ms"] = ms[std::min(ms.size() - 1, ms.size() * 9 / 10)];
  state.counters["solved_fraction"] = static_cast<double>(solved) / static_cast<double>(ms.size());
  state.counters["checks_per_query"] = static_cast<double>(checks) / static_cast<double>(ms.size());
}

// One iteration = one query (random valid start and goal, seeded); counters give the median.
void BM_RRTConnect(benchmark::State& state, tg::CollisionBackend backend) {
  PandaScene s(static_cast<int>(state.range(0)), backend);
  tg::MotionPlanner planner(s.robot, Eigen::Isometry3d::Identity(), *s.checker);
  std::mt19937_64 rng(77);
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> queries;
  for (int k = 0; k < 50; ++k) {
    Eigen::VectorXd a = randomValidState(*s.robot, *s.checker, rng, s.robot->defaultState());
    Eigen::VectorXd b = randomValidState(*s.robot, *s.checker, rng, s.robot->defaultState());
    queries.emplace_back(a, b.head(7));
  }
  planQueriesInTurn(state, planner, queries);
}
BENCHMARK_CAPTURE(BM_RRTConnect, fcl, tg::CollisionBackend::Fcl)
    ->ArgName("objects")
    ->Arg(16)
    ->Arg(30)
    ->Arg(64)
    ->Iterations(200)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RRTConnect, bullet, tg::CollisionBackend::Bullet)
    ->ArgName("objects")
    ->Arg(30)
    ->Iterations(200)
    ->Unit(benchmark::kMillisecond);

// The TAMP case: from the ready pose to the pre-grasp configuration of a side grasp (IK,
// collision free) of each object in turn, the goal deep in the clutter next to other objects.
void BM_RRTConnect_ToPreGrasp(benchmark::State& state, tg::CollisionBackend backend) {
  PandaScene s(static_cast<int>(state.range(0)), backend);
  tg::MotionPlanner planner(s.robot, Eigen::Isometry3d::Identity(), *s.checker);
  const tg::Agent& arm = s.robot->agent("arm");
  const Eigen::VectorXd ready = tg::testing::pandaReady(*s.robot);
  std::mt19937_64 rng(5);
  std::vector<Eigen::VectorXd> goals;
  tg::GraspOptions opt;
  opt.require_ik = false;
  for (const tg::CollisionObject& o : s.world.obstacles) {
    if (o.name == "table") continue;
    tg::Body body{o.name, o.shape, o.pose, "", "", false};
    for (const tg::Grasp& g :
         tg::sideGrasps(tg::PlanningContext::of(s.robot, Eigen::Isometry3d::Identity(), {}, ready),
                        body, arm, rng, opt)) {
      auto q = planner.goalConfigurations(arm, ready, g.pre_grasp, 1, goals.size() + 1);
      if (!q.empty()) {
        goals.push_back(q.front());
        break;
      }
    }
  }
  std::vector<std::pair<Eigen::VectorXd, Eigen::VectorXd>> queries;
  for (const Eigen::VectorXd& goal : goals) queries.emplace_back(ready, goal);
  planQueriesInTurn(state, planner, queries);
  state.counters["goals"] = static_cast<double>(goals.size());
}
BENCHMARK_CAPTURE(BM_RRTConnect_ToPreGrasp, fcl, tg::CollisionBackend::Fcl)
    ->ArgName("objects")
    ->Arg(16)
    ->Arg(30)
    ->Arg(64)
    ->Iterations(100)
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_RRTConnect_ToPreGrasp, bullet, tg::CollisionBackend::Bullet)
    ->ArgName("objects")
    ->Arg(30)
    ->Iterations(100)
    ->Unit(benchmark::kMillisecond);

// IK to poses reached by random configurations (so a solution exists), restarts included.
void BM_Ik(benchmark::State& state, const std::string& robot_name, const std::string& agent_name) {
  auto robot = tg::loadRobot(robot_name, robotsDir());
  const tg::Agent& agent = robot->agent(agent_name);
  std::mt19937_64 rng(3);
  std::vector<Eigen::Isometry3d> targets;
  for (int k = 0; k < 100; ++k) {
    Eigen::VectorXd q(agent.chain->dof());
    for (int i = 0; i < q.size(); ++i)
      q[i] = std::uniform_real_distribution<double>(agent.chain->lower()[i],
                                                    agent.chain->upper()[i])(rng);
    targets.push_back(agent.chain->forward(q));
  }
  std::int64_t solved = 0;
  std::int64_t attempts = 0;
  std::size_t k = 0;
  for (auto _ : state) {
    const tg::IkResult r = agent.chain->inverse(targets[k], Eigen::VectorXd(), rng);
    solved += r.solution ? 1 : 0;
    attempts += r.attempts;
    k = (k + 1) % targets.size();
  }
  state.counters["success_rate"] =
      static_cast<double>(solved) / static_cast<double>(state.iterations());
  state.counters["restarts_per_call"] =
      static_cast<double>(attempts) / static_cast<double>(state.iterations());
}
BENCHMARK_CAPTURE(BM_Ik, panda_arm, std::string("panda"), std::string("arm"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Ik, baxter_left_arm, std::string("baxter"), std::string("left_arm"))
    ->Unit(benchmark::kMillisecond);
BENCHMARK_CAPTURE(BM_Ik, pr2_right_arm, std::string("pr2"), std::string("right_arm"))
    ->Unit(benchmark::kMillisecond);

// Bullet dynamics steps per second: Panda + table + N objects. range(1) = 1 drops every object
// from 2 cm above the table so that all are awake (a fresh world every 240 steps, not timed);
// 0 lets them rest and fall asleep, the usual case between actions.
void BM_SimulatorStep(benchmark::State& state) {
  auto robot = tg::loadRobot("panda", robotsDir());
  tg::Scene scene = tg::generateTableScene(pandaTableOptions(static_cast<int>(state.range(0)), 42));
  const bool awake = state.range(1) == 1;
  if (awake)
    for (tg::Body& b : scene.movable) b.pose.translation().z() += 0.02;
  const Eigen::VectorXd ready = tg::testing::pandaReady(*robot);
  auto sim = std::make_unique<tg::Simulator>(robot, Eigen::Isometry3d::Identity(), scene, ready);
  int n = 0;
  for (auto _ : state) {
    if (awake && ++n % 240 == 0) {
      state.PauseTiming();
      sim = std::make_unique<tg::Simulator>(robot, Eigen::Isometry3d::Identity(), scene, ready);
      state.ResumeTiming();
    }
    sim->step(1);
  }
  state.counters["steps_per_s"] =
      benchmark::Counter(static_cast<double>(state.iterations()), benchmark::Counter::kIsRate);
}
BENCHMARK(BM_SimulatorStep)
    ->ArgNames({"objects", "awake"})
    ->Args({30, 1})
    ->Args({30, 0})
    ->Args({64, 1});

void BM_ForwardKinematicsAllLinks(benchmark::State& state) {
  auto robot = tg::loadRobot("panda", robotsDir());
  Eigen::VectorXd q = tg::testing::pandaReady(*robot);
  std::vector<Eigen::Isometry3d> poses;
  for (auto _ : state) {
    robot->forwardKinematics(q, poses);
    benchmark::DoNotOptimize(poses.data());
  }
}
BENCHMARK(BM_ForwardKinematicsAllLinks);

}  // namespace

BENCHMARK_MAIN();
