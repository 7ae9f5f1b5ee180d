#include "tamp/domains/clutter/clutter_runs.h"

#include <map>
#include <memory>

#include "tamp/common/data_dir.h"
#include "tamp/common/stopwatch.h"
#include "tamp/domains/clutter/clutter_idan_interface.h"
#include "tamp/domains/clutter/clutter_knowledge_base.h"
#include "tamp/domains/clutter/clutter_trace.h"
#include "tamp/domains/geometry_trace.h"
#include "tamp/domains/loop_records.h"
#include "tamp/domains/observed_tmp_interface.h"
#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/tmp_idan_loop.h"

namespace tamp::domains::clutter {

namespace {
// A sweep makes thousands of runs on one spec: parse it once per process (graphs are immutable).
std::shared_ptr<const idan::AndOrGraph> loadGraphOnce(const std::string& path) {
  static std::map<std::string, std::shared_ptr<const idan::AndOrGraph>> loaded;
  auto& graph = loaded[path];
  if (!graph) graph = idan::loadGraphSpec(path);
  return graph;
}
}  // namespace

void recordGeometricOptions(const ClutterProblem& problem, const ClutterRunConfig& config,
                            RunRecord& record) {
  if (problem.world != WorldKind::kGeometric) return;
  record.planner_options["motion_planner"] = config.motion_planner;
  record.planner_options["hand_over"] = config.hand_over;
  record.planner_options["contacts"] = config.steady_contacts ? "steady" : "bullet";
  record.planner_options["target_grasp"] = config.target_by_motion ? "motion" : "relation";
}

ClutterBackendOptions backendOptions(const ClutterRunConfig& config) {
  ClutterBackendOptions o{config.failures,
                          config.failure_model,
                          config.candidates,
                          config.motion_planner,
                          config.after_execution,
                          config.deadline,
                          {},
                          config.hand_over,
                          config.steady_contacts};
  if (RunObserver* observer = config.observer) {
    o.after_execution = [observer, also = config.after_execution](const ClutterWorld& w,
                                                                  const Primitive& p, bool ok) {
      if (also) also(w, p, ok);
      observer->afterExecution(traceStepOf(w, p, ok));
    };
    o.on_waypoint = [observer](const geometry::Simulator& sim) {
      observer->afterWaypoint(traceWaypointOf(sim));
    };
  }
  return o;
}

void recordKnowledge(const ClutterKnowledgeBase& kb, RunRecord& r) {
  r.blocking_set_size = kb.initialBlockingSetSize();
  r.learned_blockers = kb.learnedBlockers();
  r.no_motion_noted = kb.noMotionNoted();
  r.dropped_blockers = kb.droppedBlockers();
  r.blocking_set_known = blockingSet(kb.instance(), kb.instance().target).size();
}

std::string defaultClutterGraphSpec() {
  return common::domainsDir() + "/clutter/clutter.graph.yaml";
}

RunRecord runClutterIdan(const ClutterRunConfig& config, std::vector<Location>* final_locations) {
  return runClutterIdan(makeClutterProblem(WorldKind::kSymbolic, config.instance), config,
                        final_locations);
}

RunRecord runClutterIdan(const ClutterProblem& problem, const ClutterRunConfig& config,
                         std::vector<Location>* final_locations) {
  const Stopwatch wall;
  const ClutterInstance& instance = problem.instance;
  const auto graph =
      loadGraphOnce(config.graph_spec.empty() ? defaultClutterGraphSpec() : config.graph_spec);
  ClutterBackend backend = makeClutterBackend(problem, backendOptions(config));
  ClutterWorld& world = *backend.world;
  ClutterKnowledgeBase kb(instance);
  TargetGraspQuery target_query(kb, *backend.motion_planner, config.target_by_motion);
  ClutterIdanInterface tmp(world, kb, *backend.motion_planner, &target_query);

  ObservedTmpInterface observed(tmp, config.observer);
  idan::TaskPlanner planner(graph, {config.depth_limit});
  const idan::TmpIdanResult result = idan::runTmpIdan(planner, observed, config.time_limit_s,
                                                      config.deadline, config.memory_bytes);
  if (config.observer) config.observer->atNetworkEnd(planner.network(), "");

  RunRecord r;
  r.domain = "clutter";
  r.planner = "idan";
  r.planner_options = {{"depth_limit", std::to_string(config.depth_limit)},
                       {"time_limit_s", std::to_string(config.time_limit_s)},
                       {"candidates", std::to_string(config.candidates)},
                       {"graph", graph->name()}};
  recordGeometricOptions(problem, config, r);
  r.world = problem.world;
  r.objects = instance.objects.size();
  r.seed = instance.seed;
  r.failures = config.failures;
  recordIdanLoop(result, tmp.knowledgeBaseSeconds(), r);
  r.mp_time_s = backend.motion_planner->seconds();
  r.mp_attempts = backend.motion_planner->attempts();
  r.mp_failures = backend.motion_planner->failureCounts();
  r.executions = world.executions();
  r.execution_failures = world.failures();
  r.objects_rearranged = world.state().objectsRearranged();
  recordKnowledge(kb, r);
  r.hyperarcs_evaluated = result.transitions_requested;
  r.peak_memory_mb = peakMemoryMb();
  r.wall_time_s = wall.seconds();
  if (final_locations) *final_locations = world.state().locations();
  return r;
}

}  // namespace tamp::domains::clutter
