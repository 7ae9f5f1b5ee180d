#include "tamp/domains/hanoi/hanoi_runs.h"

#include <memory>
#include <stdexcept>

#include "tamp/common/data_dir.h"
#include "tamp/common/stopwatch.h"
#include "tamp/domains/hanoi/geometric_hanoi_motion_planner.h"
#include "tamp/domains/hanoi/geometric_hanoi_world.h"
#include "tamp/domains/hanoi/hanoi_failures.h"
#include "tamp/domains/hanoi/hanoi_idan_interface.h"
#include "tamp/domains/hanoi/hanoi_knowledge_base.h"
#include "tamp/domains/hanoi/hanoi_problem_writer.h"
#include "tamp/domains/hanoi/hanoi_trace.h"
#include "tamp/domains/loop_records.h"
#include "tamp/domains/observed_tmp_interface.h"
#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/tmp_idan_loop.h"
#include "tamp/pddl/pddl_tamp_loop.h"

namespace tamp::domains::hanoi {
namespace {

// The world as both loops execute in it: the knowledge base learns every execution that failed
// for want of a motion (so that TMP-IDAN's next graph and the PDDL loop's next plan choose
// another way; one drawn by the failure model teaches nothing, and the next graph or plan tries
// again), and the run's observers are told after every execution.
class ObservedWorld final : public HanoiWorld {
 public:
  ObservedWorld(HanoiWorld& world, HanoiKnowledgeBase& kb, const HanoiRunConfig& config)
      : world_(world), kb_(kb), observer_(config.after_execution), run_observer_(config.observer) {
    if (run_observer_) scene_ = HanoiScene::named(config.scene);
  }
  bool execute(const Primitive& p) override {
    const HanoiState before = world_.state();
    const bool done = world_.execute(p);
    if (!done) kb_.executionFailed(before, p, world_.lastFailureDrawn());
    if (observer_) observer_(world_, p);
    if (run_observer_) run_observer_->afterExecution(traceStepOf(*scene_, world_.state(), p, done));
    return done;
  }
  bool lastFailureDrawn() const override { return world_.lastFailureDrawn(); }
  const HanoiState& state() const override { return world_.state(); }
  std::size_t executions() const override { return world_.executions(); }
  std::size_t failures() const override { return world_.failures(); }

 private:
  HanoiWorld& world_;
  HanoiKnowledgeBase& kb_;
  HanoiExecutionObserver observer_;
  RunObserver* run_observer_;
  std::optional<HanoiScene> scene_;  // for the trace's poses
};

std::unique_ptr<HanoiWorld> makeWorld(const HanoiRunConfig& c, const HanoiGeometry& geometry) {
  const HanoiState start(c.disks, c.start_rod);
  if (c.fault && (c.failures || c.world != WorldKind::kSymbolic))
    throw std::invalid_argument(
        "hanoi: an execution fault is for the symbolic world without the failure model");
  const clutter::FailureModel failures =
      c.failures ? clutter::FailureModel::experiments() : clutter::FailureModel::none();
  if (c.world == WorldKind::kSymbolic) {
    std::optional<HanoiFailureDraws> draws;
    if (c.failures) draws.emplace(failures, c.seed);
    return std::make_unique<SymbolicHanoiWorld>(geometry, start, c.fault, std::move(draws));
  }
  const std::optional<HanoiScene> scene = HanoiScene::named(c.scene);
  if (!scene) throw std::invalid_argument("hanoi: no scene named '" + c.scene + "'");
  GeometricHanoiOptions options;
  options.time_limit = c.motion_time_limit_s;
  options.deadline = c.deadline;
  options.failures = failures;
  return std::make_unique<GeometricHanoiWorld>(*scene, start, c.seed, options);
}

std::unique_ptr<HanoiMotionPlanner> makeMotionPlanner(const HanoiGeometry& geometry,
                                                      HanoiWorld& world) {
  if (auto* g = dynamic_cast<GeometricHanoiWorld*>(&world))
    return std::make_unique<GeometricHanoiMotionPlanner>(*g);
  return std::make_unique<SymbolicHanoiMotionPlanner>(geometry);
}

struct Backend {
  const HanoiGeometry& geometry;
  std::unique_ptr<HanoiWorld> truth;
  std::unique_ptr<HanoiMotionPlanner> motion_planner;
  HanoiKnowledgeBase kb;
  ObservedWorld world;

  explicit Backend(const HanoiRunConfig& c)
      : geometry(derivedHanoiGeometry(c.scene, c.disks)),
        truth(makeWorld(c, geometry)),
        motion_planner(makeMotionPlanner(geometry, *truth)),
        kb(geometry, truth->state(), c.start_rod, c.goal_rod, c.policy),
        world(*truth, kb, c) {}
};

void checkConfig(const HanoiRunConfig& c) {
  if (c.disks < 1 || c.disks > kMaxDisks)
    throw std::invalid_argument("hanoi: " + std::to_string(c.disks) + " disks; expected 1 to " +
                                std::to_string(kMaxDisks));
}

void recordCommon(const HanoiRunConfig& c, const Backend& b, RunRecord& r) {
  r.domain = "hanoi";
  r.world = c.world;
  r.objects = static_cast<std::size_t>(c.disks);
  r.seed = c.seed;
  r.failures = c.failures;
  // Geometric: the in-the-loop queries and the skills' OMPL attempts at execution.
  r.mp_time_s = b.motion_planner->seconds();
  r.mp_attempts = b.motion_planner->attempts();
  const auto* g = dynamic_cast<const GeometricHanoiWorld*>(b.truth.get());
  const auto* in_loop = dynamic_cast<const GeometricHanoiMotionPlanner*>(b.motion_planner.get());
  if (g && in_loop) {
    r.mp_failures = in_loop->failureCounts();
    r.mp_failures.insert(g->failureCauses().begin(), g->failureCauses().end());
  }
  // The skills' OMPL planner (geometry's default); --motion-planner is not read.
  if (g) r.planner_options["motion_planner"] = "RRTConnect";
  if (g && in_loop)
    for (Arm arm : {Arm::kLeft, Arm::kRight}) {
      const ArmMotionFigures& f = g->figures(arm);
      r.mp_time_s += f.seconds;
      r.mp_attempts += f.attempts;
      r.agents.push_back({armAgent(arm), f.seconds + in_loop->seconds(arm),
                          f.attempts + in_loop->attempts(arm), f.executions});
    }
  r.executions = b.world.executions();
  r.execution_failures = b.world.failures();
  r.objects_rearranged = b.kb.movesMade();
  r.learned_blockers = b.kb.obstructionsLearned();
  r.peak_memory_mb = peakMemoryMb();
}

}  // namespace

std::string defaultHanoiGraphSpec() {
  return common::domainsDir() + "/hanoi/hanoi.graph.yaml";
}

RunRecord runHanoiIdan(const HanoiRunConfig& config, HanoiState* final_state) {
  const Stopwatch wall;
  checkConfig(config);
  Backend b(config);
  // Parsed per run (a few milliseconds, outside task planning); clutter_runs.cpp keeps a
  // per-process cache of its spec that both domains could share.
  const std::shared_ptr<const idan::AndOrGraph> graph =
      idan::loadGraphSpec(config.graph_spec.empty() ? defaultHanoiGraphSpec() : config.graph_spec);
  HanoiIdanInterface tmp(b.world, b.kb, *b.motion_planner);
  ObservedTmpInterface observed(tmp, config.observer);
  idan::TaskPlanner planner(graph, {config.depth_limit, config.network_reset});
  const idan::TmpIdanResult result = idan::runTmpIdan(planner, observed, config.time_limit_s,
                                                      config.deadline, config.memory_bytes);
  if (config.observer) config.observer->atNetworkEnd(planner.network(), "");

  RunRecord r;
  r.planner = "idan";
  r.planner_options = {{"depth_limit", std::to_string(config.depth_limit)},
                       {"time_limit_s", std::to_string(config.time_limit_s)},
                       {"policy", toString(config.policy)},
                       {"network_reset", idan::toString(config.network_reset)},
                       {"scene", config.scene},
                       {"graph", graph->name()}};
  recordCommon(config, b, r);
  recordIdanLoop(result, tmp.knowledgeBaseSeconds(), r);
  r.hyperarcs_evaluated = result.transitions_requested;
  r.wall_time_s = wall.seconds();
  if (final_state) *final_state = b.world.state();
  return r;
}

RunRecord runHanoiPddl(const HanoiRunConfig& config, const clutter::PddlPlannerConfig& planner,
                       HanoiState* final_state) {
  if (planner.encoding != clutter::PddlPlannerConfig{}.encoding || planner.relevant_only)
    throw std::invalid_argument(
        "hanoi: the PDDL planner takes no @encoding or +rel suffix (one "
        "two-arm encoding, hanoi-arms)");
  const Stopwatch wall;
  checkConfig(config);
  Backend b(config);
  HanoiProblemWriter writer(b.kb);
  HanoiActionBinding binding;
  const pddl::PddlTampConfig loop =
      planner.loopConfig(config.deadline, config.memory_bytes, config.observer);
  const pddl::PddlTampResult result =
      pddl::runPddlTamp<Primitive>(b.world, *b.motion_planner, b.kb, writer, binding, loop);

  RunRecord r;
  r.planner = planner.name();
  r.planner_options = {{"search", planner.search},
                       {"heuristic", planner.heuristic},
                       {"encoding", "arms"},
                       {"scene", config.scene},
                       {"time_limit_s", std::to_string(planner.time_limit_s)}};
  recordCommon(config, b, r);
  recordPddlLoop(result, writer.knowledgeBaseSeconds(), r);
  r.wall_time_s = wall.seconds();
  if (final_state) *final_state = b.world.state();
  return r;
}

}  // namespace tamp::domains::hanoi
