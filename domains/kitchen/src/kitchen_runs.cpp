#include "tamp/domains/kitchen/kitchen_runs.h"

#include <memory>
#include <nlohmann/json.hpp>
#include <stdexcept>

#include "tamp/common/data_dir.h"
#include "tamp/common/stopwatch.h"
#include "tamp/domains/kitchen/geometric_kitchen_world.h"
#include "tamp/domains/kitchen/kitchen_idan_interface.h"
#include "tamp/domains/kitchen/kitchen_knowledge_base.h"
#include "tamp/domains/kitchen/kitchen_problem_writer.h"
#include "tamp/domains/kitchen/kitchen_trace.h"
#include "tamp/domains/kitchen/learning_kitchen_world.h"
#include "tamp/domains/loop_records.h"
#include "tamp/domains/observed_tmp_interface.h"
#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/tmp_idan_loop.h"
#include "tamp/pddl/pddl_tamp_loop.h"

namespace tamp::domains::kitchen {
namespace {

// The run's observers, told after every execution in `truth`.
LearningKitchenWorld::AfterExecution observersOf(const KitchenRunConfig& c,
                                                 const KitchenWorld& truth,
                                                 const KitchenLayout& layout) {
  if (!c.after_execution && !c.observer) return {};
  return [observer = c.after_execution, run_observer = c.observer, &truth, &layout](
             const Primitive& p, bool done) {
    if (observer) observer(truth, p);
    if (run_observer) run_observer->afterExecution(traceStepOf(layout, truth.state(), p, done));
  };
}

// The run's world and motion level: the symbolic ones, or the geometric ones on the paper's
// scene (geometric_kitchen_world.h), which share the motion figures. Both loops execute in
// `world`: the knowledge base learns its failed executions, the run's observers see them.
struct Backend {
  KitchenLayout layout;
  std::unique_ptr<GeometricKitchenScene> scene;
  KitchenMotionFigures figures{};
  std::unique_ptr<KitchenWorld> truth;
  std::unique_ptr<KitchenMotionPlanner> motion_planner;
  KitchenKnowledgeBase kb;
  LearningKitchenWorld world;

  explicit Backend(const KitchenRunConfig& c)
      : layout(makeKitchenLayout(c)),
        scene(makeScene(c)),
        truth(makeWorld(c)),
        motion_planner(makeMotionPlanner(c)),
        kb(layout, truth->state()),
        world(*truth, kb, observersOf(c, *truth, layout)) {}

  const GeometricKitchenWorld* geometric() const {
    return dynamic_cast<const GeometricKitchenWorld*>(truth.get());
  }

 private:
  // The geometric world's scene, built from the layout's offsets (the layout has the
  // obstruction and the approach relation the scene's geometry shows: makeKitchenLayout).
  std::unique_ptr<GeometricKitchenScene> makeScene(const KitchenRunConfig& c) {
    if (c.world != WorldKind::kGeometric) return nullptr;
    return std::make_unique<GeometricKitchenScene>(GeometricKitchenScene::paper(layout));
  }
  std::unique_ptr<KitchenWorld> makeWorld(const KitchenRunConfig& c) {
    if (!scene)
      return std::make_unique<SymbolicKitchenWorld>(layout, layout.initialState(c.durations));
    GeometricKitchenOptions o;
    o.attempts = c.motion_attempts;
    o.time_limit = c.motion_time_limit_s;
    o.deadline = c.deadline;
    return std::make_unique<GeometricKitchenWorld>(*scene, layout.initialState(c.durations), c.seed,
                                                   figures, o);
  }
  std::unique_ptr<KitchenMotionPlanner> makeMotionPlanner(const KitchenRunConfig& c) {
    if (const GeometricKitchenWorld* g = geometric())
      return std::make_unique<GeometricKitchenMotionPlanner>(layout, *g, figures, c.seed);
    return std::make_unique<SymbolicKitchenMotionPlanner>(layout);
  }
};

void recordCommon(const KitchenRunConfig& c, const Backend& b, KitchenRun& run) {
  RunRecord& r = run.record;
  r.domain = "kitchen";
  r.world = c.world;
  r.objects = static_cast<std::size_t>(c.diners);
  r.seed = c.seed;
  r.failures = false;
  r.mp_time_s = b.motion_planner->seconds();
  r.mp_attempts = b.motion_planner->attempts();
  r.executions = b.world.executions();
  r.execution_failures = b.world.failures();
  r.objects_rearranged = b.truth->counts().radish_moves;
  r.learned_blockers = b.kb.obstructionsLearned();
  r.peak_memory_mb = peakMemoryMb();
  run.diners = b.layout.diners();
  run.radishes = b.layout.radishes();
  // Compare's records carry RunRecord columns only: the radish count rides with the options.
  r.planner_options["radishes"] = std::to_string(run.radishes);
  for (int i = 0; i < run.diners; ++i)
    run.cabbages_behind_radish += b.layout.radishInFront(i) ? 1 : 0;
  r.blocking_set_size = static_cast<std::size_t>(run.cabbages_behind_radish);
  const KitchenState& s = b.truth->state();
  run.simulated_time_s = s.clock();
  run.plates_set = s.platesSet();
  run.agents = b.motion_planner->agents();
  for (int a = 0; a < kAgents; ++a)
    run.agents[static_cast<std::size_t>(a)].executions =
        b.truth->counts().by_agent[static_cast<std::size_t>(a)];
  run.non_geometric_executions = b.truth->counts().non_geometric;
  run.goal_unmet = b.truth->goalUnmet();
  if (const GeometricKitchenWorld* g = b.geometric()) {
    run.executions_with_misplaced_items = g->executionsWithMisplacedItems();
    run.rightings = g->rightings();
    run.rightings_tried = g->rightingsTried();
    r.planner_options["motion_attempts"] = std::to_string(c.motion_attempts);
    r.planner_options["motion_time_limit_s"] = std::to_string(c.motion_time_limit_s);
    // The skills' arm queries and the base's (geometry's defaults; --motion-planner is not read).
    r.planner_options["motion_planner"] = "RRTConnect";
  }
}

// Solved means the world shows the goal. The loops read it through perception (a lost item
// leaves the table unset), so a loop that ends solved with the goal unmet is a bug.
void checkSolvedInTheWorld(const KitchenRun& run) {
  if (run.record.status == RunStatus::kSolved && !run.goal_unmet.empty())
    throw std::logic_error("kitchen: the loop ended solved, but " + run.goal_unmet.front());
}

}  // namespace

std::string defaultKitchenGraphSpec() {
  return common::domainsDir() + "/kitchen/kitchen.graph.yaml";
}

std::string foldedKitchenGraphSpec() {
  return common::domainsDir() + "/kitchen/kitchen_folded.graph.yaml";
}

KitchenLayout makeKitchenLayout(const KitchenRunConfig& c) {
  const int radishes = c.radishes < 0 ? KitchenLayout::defaultRadishes(c.diners) : c.radishes;
  const KitchenLayout layout = KitchenLayout::generate(c.diners, radishes, c.seed);
  // Where the symbolic world's instance is the geometric scene's (the paper's problem), both
  // worlds take the relations from the scene's geometry: the same semantics in both.
  if (c.diners == 2 && radishes == 2)
    return geometricLayout(GeometricKitchenScene::paper(layout), layout);
  return layout;
}

KitchenRun runKitchenIdan(const KitchenRunConfig& config, KitchenState* final_state) {
  const Stopwatch wall;
  Backend b(config);
  // Parsed per run (milliseconds, outside task planning), as the hanoi runs do.
  const std::shared_ptr<const idan::AndOrGraph> graph = idan::loadGraphSpec(
      config.graph_spec.empty() ? defaultKitchenGraphSpec() : config.graph_spec);
  KitchenIdanInterface tmp(b.world, b.kb, *b.motion_planner);
  ObservedTmpInterface observed(tmp, config.observer);
  idan::TaskPlanner planner(graph, {config.depth_limit});
  const idan::TmpIdanResult result = idan::runTmpIdan(planner, observed, config.time_limit_s,
                                                      config.deadline, config.memory_bytes);
  if (config.observer) config.observer->atNetworkEnd(planner.network(), "");

  KitchenRun run;
  RunRecord& r = run.record;
  r.planner = "idan";
  r.planner_options = {{"depth_limit", std::to_string(config.depth_limit)},
                       {"time_limit_s", std::to_string(config.time_limit_s)},
                       {"graph", graph->name()}};
  recordCommon(config, b, run);
  recordIdanLoop(result, tmp.knowledgeBaseSeconds(), r);
  checkSolvedInTheWorld(run);
  r.hyperarcs_evaluated = result.transitions_requested;
  r.wall_time_s = wall.seconds();
  if (final_state) *final_state = b.truth->state();
  return run;
}

KitchenRun runKitchenPddl(const KitchenRunConfig& config, const PddlPlannerConfig& planner,
                          KitchenState* final_state) {
  if (!planner.plain())
    throw std::invalid_argument(
        "kitchen: the PDDL planner takes no @encoding or +rel suffix (one encoding, "
        "kitchen.pddl)");
  const Stopwatch wall;
  Backend b(config);
  KitchenProblemWriter writer(b.kb);
  KitchenActionBinding binding(b.truth->state());
  const pddl::PddlTampConfig loop =
      planner.loopConfig(config.deadline, config.memory_bytes, config.observer);
  const pddl::PddlTampResult result =
      pddl::runPddlTamp<Primitive>(b.world, *b.motion_planner, b.kb, writer, binding, loop);

  KitchenRun run;
  RunRecord& r = run.record;
  r.planner = planner.name();
  r.planner_options = {{"search", planner.search},
                       {"heuristic", planner.heuristic},
                       {"encoding", "kitchen"},
                       {"time_limit_s", std::to_string(planner.time_limit_s)}};
  recordCommon(config, b, run);
  recordPddlLoop(result, writer.knowledgeBaseSeconds(), r);
  checkSolvedInTheWorld(run);
  r.wall_time_s = wall.seconds();
  if (final_state) *final_state = b.truth->state();
  return run;
}

namespace {

nlohmann::ordered_json kitchenFields(const KitchenRun& run) {
  nlohmann::ordered_json j;
  j["diners"] = run.diners;
  j["radishes"] = run.radishes;
  j["cabbages_behind_radish"] = run.cabbages_behind_radish;
  j["simulated_time_s"] = run.simulated_time_s;
  j["plates_set"] = run.plates_set;
  j["non_geometric_executions"] = run.non_geometric_executions;
  j["executions_with_misplaced_items"] = run.executions_with_misplaced_items;
  j["rightings"] = run.rightings;
  j["rightings_tried"] = run.rightings_tried;
  j["goal_unmet"] = run.goal_unmet;
  return j;
}

}  // namespace

RunRecord recordOf(const KitchenRun& run) {
  RunRecord r = run.record;
  r.domain_fields = kitchenFields(run);
  r.agents.clear();
  for (int a = 0; a < kAgents; ++a) {
    const AgentFigures& f = run.agents[static_cast<std::size_t>(a)];
    r.agents.push_back({toString(static_cast<Agent>(a)), f.seconds, f.attempts, f.executions});
  }
  return r;
}

void writeJsonLine(std::ostream& out, const KitchenRun& run) {
  domains::writeJsonLine(out, recordOf(run));
}

}  // namespace tamp::domains::kitchen
