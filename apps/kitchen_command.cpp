#include "kitchen_command.h"

#include <optional>
#include <stdexcept>

#include "error_line.h"
#include "exit_codes.h"
#include "render_command.h"
#include "tamp/domains/kitchen/kitchen_runs.h"
#include "tamp/domains/kitchen/kitchen_trace.h"
#include "tamp/domains/run_trace_recorder.h"

namespace tamp::apps {
namespace {

namespace kitchen = domains::kitchen;

kitchen::KitchenRun runKitchen(const RunOptions& o) {
  kitchen::KitchenRunConfig config;
  config.diners = static_cast<int>(o.objects);
  config.radishes = o.radishes;
  config.world = o.world;
  config.seed = o.seed;
  config.depth_limit = o.depth_limit;
  config.time_limit_s = o.time_limit_s;
  config.deadline = Deadline::in(o.wall_time_limit_s);
  config.memory_bytes = memoryBytes(o);
  config.graph_spec = o.graph;
  std::optional<domains::RunTraceRecorder> recorder;
  if (!o.trace.empty())
    config.observer = &recorder.emplace(kitchen::traceSceneOf(kitchen::makeKitchenLayout(config)));
  kitchen::KitchenRun run;
  if (o.planner == "idan") {
    run = kitchen::runKitchenIdan(config);
  } else {
    domains::PddlPlannerConfig planner = *domains::parsePddlPlannerName(o.planner);
    planner.time_limit_s = o.time_limit_s;
    planner.max_replans = o.depth_limit;
    run = kitchen::runKitchenPddl(config, planner);
  }
  recordRunLimits(o, run.record);
  if (recorder) writeTraceFile(o.trace, recorder->finish(run.record));
  return run;
}

}  // namespace

int validateKitchen(const RunOptions& o) {
  if (o.world == domains::WorldKind::kGeometric &&
      (o.objects != 2 || (o.radishes >= 0 && o.radishes != 2))) {
    printError(
        "tamp: --domain kitchen --world geometric: the geometric kitchen has the paper's problem "
        "only (--diners 2, 2 radishes); use --world symbolic for other sizes");
    return kExitUsage;
  }
  if (o.objects < 1 || o.objects > kMaxDiners) {
    printError("tamp: --diners " + std::to_string(o.objects) + ": kitchen takes 1 to " +
               std::to_string(kMaxDiners) + " diners");
    return kExitUsage;
  }
  if (o.failures) {
    printError("tamp: --domain kitchen --failures: the kitchen world has no failure model yet");
    return kExitUsage;
  }
  if (!o.policy.empty()) {
    printError("tamp: --policy: only --domain hanoi has move policies");
    return kExitUsage;
  }
  if (o.planner != "idan") {
    const auto planner = domains::parsePddlPlannerName(o.planner);
    if (!planner || !planner->plain()) {
      printError("tamp: --planner " + o.planner +
                 ": expected idan or a PDDL planner without @encoding or +rel (astar-lmcut, "
                 "gbfs-ff, lama, ...): kitchen has one encoding, kitchen.pddl");
      return kExitUsage;
    }
  }
  return kExitOk;
}

domains::RunRecord runKitchenRecord(const RunOptions& o) {
  return kitchen::recordOf(runKitchen(o));
}

}  // namespace tamp::apps
