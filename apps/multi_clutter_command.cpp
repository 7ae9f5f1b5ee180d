#include "multi_clutter_command.h"

#include <optional>
#include <stdexcept>

#include "error_line.h"
#include "exit_codes.h"
#include "render_command.h"
#include "tamp/domains/multi_clutter/multi_clutter_runs.h"
#include "tamp/domains/multi_clutter/multi_clutter_trace.h"
#include "tamp/domains/run_trace_recorder.h"

namespace tamp::apps {
namespace {

namespace mc = domains::multi_clutter;

mc::MultiClutterRunConfig configOf(const RunOptions& o) {
  mc::MultiClutterRunConfig config;
  config.scene.objects = o.objects;
  config.scene.targets = o.targets;
  config.scene.seed = o.seed;
  config.world = o.world;
  config.failures = o.failures;
  config.candidates = o.candidates;
  config.depth_limit = o.depth_limit;
  config.time_limit_s = o.time_limit_s;
  config.deadline = Deadline::in(o.wall_time_limit_s);
  config.memory_bytes = memoryBytes(o);
  if (!o.contacts.empty()) config.steady_contacts = o.contacts == "steady";
  config.plan_grasp_angles = o.grasp_angles == "planned";
  return config;
}

// The run of the options' planner on `instance`, its record's limits added.
mc::MultiClutterRun runOn(const RunOptions& o, const mc::MultiClutterInstance& instance,
                          const mc::MultiClutterRunConfig& config) {
  mc::MultiClutterRun run =
      o.planner == "idan"
          ? mc::runMultiClutterIdan(instance, config)
          : mc::runMultiClutterPddl(instance, config, *mc::parseMultiClutterPddlPlanner(o.planner));
  recordRunLimits(o, run.record);
  return run;
}

}  // namespace

int validateMultiClutter(const RunOptions& o) {
  if (o.world == domains::WorldKind::kGeometric && o.objects > kMaxGeometricObjects) {
    printError("tamp: --objects " + std::to_string(o.objects) +
               ": the geometric world takes at most " + std::to_string(kMaxGeometricObjects) +
               " objects; --world symbolic takes up to " + std::to_string(kMaxSymbolicObjects));
    return kExitUsage;
  }
  if (o.planner != "idan" && !mc::parseMultiClutterPddlPlanner(o.planner)) {
    printError("tamp: --planner " + o.planner +
               ": expected idan or a PDDL planner without @encoding or +rel (astar-ff, "
               "gbfs-lmcut, lama, ...), optionally with +alloc (allocate by utility, then one "
               "problem per robot and task)");
    return kExitUsage;
  }
  if (o.targets > o.objects) {
    printError("tamp: --targets " + std::to_string(o.targets) + ": more than --objects " +
               std::to_string(o.objects));
    return kExitUsage;
  }
  if (!o.policy.empty()) {
    printError("tamp: --policy: only --domain hanoi has move policies");
    return kExitUsage;
  }
  return kExitOk;
}

domains::RunRecord runMultiClutterRecord(const RunOptions& o) {
  mc::MultiClutterRunConfig config = configOf(o);
  std::optional<mc::MultiClutterInstance> instance;
  try {
    instance.emplace(mc::makeMultiClutterInstance(config));
  } catch (const std::invalid_argument& e) {
    throw UsageError(e.what());  // too few graspable objects for the targets on this table
  }
  std::optional<domains::RunTraceRecorder> recorder;
  if (!o.trace.empty())
    config.observer = &recorder.emplace(
        o.world == domains::WorldKind::kGeometric
            ? mc::traceSceneOf(*instance, mc::makeGeometricMultiClutterScene(instance->scene()))
            : mc::traceSceneOf(*instance));
  const domains::RunRecord r = mc::recordOf(runOn(o, *instance, config), *instance);
  if (recorder) writeTraceFile(o.trace, recorder->finish(r));
  return r;
}

}  // namespace tamp::apps
