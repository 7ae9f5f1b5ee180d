#include "multi_clutter_command.h"

#include <iostream>
#include <stdexcept>

#include "error_line.h"
#include "exit_codes.h"
#include "output_file.h"
#include "render_command.h"
#include "tamp/domains/multi_clutter/multi_clutter_runs.h"
#include "tamp/domains/multi_clutter/multi_clutter_trace.h"
#include "tamp/domains/run_trace_recorder.h"
#include "tamp/idan/and_or_graph.h"
#include "tamp/pddl/pddl_error.h"

namespace tamp::apps {

namespace mc = domains::multi_clutter;

int runMultiClutterRun(const RunOptions& o) {
  if (o.world == domains::WorldKind::kGeometric) {
    printError(
        "tamp: --domain multi_clutter runs in --world symbolic only so far (the geometric world, "
        "two Pandas in Bullet with OMPL, is not built yet)");
    return kExitUsage;
  }
  std::optional<mc::MultiClutterPddlPlanner> pddl;
  if (o.planner != "idan") {
    pddl = mc::parseMultiClutterPddlPlanner(o.planner);
    if (!pddl) {
      printError("tamp: --planner " + o.planner +
                 ": expected idan or a PDDL planner without @encoding or +rel (astar-ff, "
                 "gbfs-lmcut, lama, ...), optionally with +alloc (allocate by utility, then one "
                 "problem per robot and task)");
      return kExitUsage;
    }
  }
  if (o.targets > o.objects) {
    printError("tamp: --targets " + std::to_string(o.targets) + ": more than --objects " +
               std::to_string(o.objects));
    return kExitUsage;
  }
  mc::MultiClutterRunConfig config;
  config.scene.objects = o.objects;
  config.scene.targets = o.targets;
  config.scene.seed = o.seed;
  config.failures = o.failures;
  config.candidates = o.candidates;
  config.depth_limit = o.depth_limit;
  config.time_limit_s = o.time_limit_s;
  config.deadline = Deadline::in(o.wall_time_limit_s);
  config.memory_bytes = memoryBytes(o);
  std::optional<mc::MultiClutterInstance> instance;
  try {
    instance.emplace(mc::makeMultiClutterInstance(config));
  } catch (const std::invalid_argument& e) {
    // Too few graspable objects for the targets on this seed's table.
    printError(std::string("tamp: ") + e.what());
    return kExitUsage;
  }
  std::optional<domains::RunTraceRecorder> recorder;
  if (!o.trace.empty()) config.observer = &recorder.emplace(mc::traceSceneOf(*instance));
  try {
    OutputFile sink(o.out, OutputFile::Mode::kAppend);
    mc::MultiClutterRun run = pddl ? mc::runMultiClutterPddl(*instance, config, *pddl)
                                   : mc::runMultiClutterIdan(*instance, config);
    recordRunLimits(o, run.record);
    mc::writeJsonLine(sink.stream(), run, *instance);
    sink.close();
    if (recorder) writeTraceFile(o.trace, recorder->finish(run.record));
    if (run.record.status != domains::RunStatus::kSolved)
      std::cerr << "tamp run: " << o.planner << " on multi_clutter, " << o.objects << " objects, "
                << o.targets << " targets, seed " << o.seed << ": " << run.record.status << "\n";
    return exitCodeOf(run.record.status);
  } catch (const idan::GraphError& e) {
    printError(std::string("tamp: error: ") + e.what());
    return kExitBadInput;
  } catch (const pddl::PddlError& e) {
    printError(std::string("tamp: error: ") + e.what());
    return kExitBadInput;
  } catch (const OutputError& e) {
    printError(std::string("tamp run: error: ") + e.what());
    return kExitBadInput;
  }
}

}  // namespace tamp::apps
