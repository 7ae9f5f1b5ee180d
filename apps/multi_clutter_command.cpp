#include "multi_clutter_command.h"

#include <iostream>
#include <optional>
#include <sstream>
#include <stdexcept>

#include "error_line.h"
#include "exit_codes.h"
#include "output_file.h"
#include "render_command.h"
#include "tamp/domains/multi_clutter/multi_clutter_runs.h"
#include "tamp/domains/multi_clutter/multi_clutter_trace.h"
#include "tamp/domains/run_trace_recorder.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/idan/and_or_graph.h"
#include "tamp/pddl/pddl_error.h"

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
  if (o.world == domains::WorldKind::kGeometric && !o.trace.empty()) {
    printError(
        "tamp: --domain multi_clutter --world geometric --trace: geometric multi_clutter runs do "
        "not write traces yet; use --world symbolic");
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

std::string multiClutterRecordLine(const RunOptions& o) {
  const mc::MultiClutterRunConfig config = configOf(o);
  const mc::MultiClutterInstance instance = mc::makeMultiClutterInstance(config);
  std::ostringstream line;
  mc::writeJsonLine(line, runOn(o, instance, config), instance);
  return line.str();
}

int runMultiClutterRun(const RunOptions& o) {
  if (const int code = validateMultiClutter(o); code != kExitOk) return code;
  mc::MultiClutterRunConfig config = configOf(o);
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
    const mc::MultiClutterRun run = runOn(o, *instance, config);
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
  } catch (const geometry::GeometryError& e) {
    // A robot model that cannot be read.
    printError(std::string("tamp: error: ") + e.what());
    return kExitBadInput;
  }
}

}  // namespace tamp::apps
