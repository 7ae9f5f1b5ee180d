#include "run_commands.h"

#include <unistd.h>

#include <algorithm>
#include <condition_variable>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <filesystem>
#include <iomanip>
#include <iostream>
#include <mutex>
#include <nlohmann/json.hpp>
#include <set>
#include <sstream>
#include <stdexcept>
#include <stop_token>
#include <thread>

#include "error_line.h"
#include "exit_codes.h"
#include "kitchen_command.h"
#include "multi_clutter_command.h"
#include "option_values.h"
#include "output_file.h"
#include "render_command.h"
#include "tamp/common/process.h"
#include "tamp/common/stopwatch.h"
#include "tamp/common/text_file.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/clutter/clutter_trace.h"
#include "tamp/domains/clutter/geometric_clutter_instance.h"
#include "tamp/domains/hanoi/hanoi_runs.h"
#include "tamp/domains/hanoi/hanoi_scene.h"
#include "tamp/domains/hanoi/hanoi_trace.h"
#include "tamp/domains/run_trace_recorder.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/idan/and_or_graph.h"
#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/replaying_reset.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/search/search_factory.h"

namespace tamp::apps {
namespace {

using domains::RunRecord;
namespace clutter = domains::clutter;
namespace hanoi = domains::hanoi;

// "idan, astar-<h>, gbfs-<h> or ucs, h one of blind, ...": the planner names, from the tables.
std::string plannerChoices() {
  std::vector<std::string> planners{"idan"};
  for (const pddl::SearchEntry& s : pddl::searchTable())
    planners.push_back(std::string(s.name) + (s.fixed_heuristic.empty() ? "-<h>" : ""));
  std::string text = "expected ";
  for (std::size_t i = 0; i < planners.size(); ++i)
    text += (i == 0 ? "" : i + 1 == planners.size() ? " or " : ", ") + planners[i];
  text += ", h one of ";
  const auto& heuristics = pddl::heuristicNames();
  for (std::size_t i = 0; i < heuristics.size(); ++i) text += (i == 0 ? "" : ", ") + heuristics[i];
  return text + " (optionally @conditional, @counts or @chain)";
}

// Checks what only a run can check; one clear line and the exit code on failure.
int validateHanoi(const RunOptions& o) {
  if (o.objects < 1 || o.objects > static_cast<std::size_t>(domains::hanoi::kMaxDisks)) {
    printError("tamp: --disks " + std::to_string(o.objects) + ": hanoi takes 1 to " +
               std::to_string(domains::hanoi::kMaxDisks) + " disks (the scene is derived for " +
               std::to_string(domains::hanoi::kMaxDisks) + ")");
    return kExitUsage;
  }
  if (!o.scene.empty() && !hanoi::HanoiScene::named(o.scene)) {
    printError("tamp: --scene " + o.scene + ": hanoi's scenes are standard, tight and blocking");
    return kExitUsage;
  }
  if (!o.policy.empty() && !hanoi::parseMovePolicy(o.policy)) {
    printError("tamp: --policy " + o.policy + ": expected " + hanoi::movePolicyChoices());
    return kExitUsage;
  }
  if (o.planner != "idan") {
    const auto planner = clutter::parsePddlPlannerName(o.planner);
    if (!planner) {
      printError("tamp: --planner " + o.planner + ": " + plannerChoices());
      return kExitUsage;
    }
    if (planner->encoding != clutter::PddlPlannerConfig{}.encoding || planner->relevant_only) {
      printError("tamp: --planner " + o.planner +
                 ": hanoi has one PDDL encoding (hanoi-arms): no @encoding or +rel suffix");
      return kExitUsage;
    }
  }
  return kExitOk;
}

// --network-reset reproduces the earlier software's reset for the measurement of docs/hanoi.md.
int validateNetworkReset(const RunOptions& o) {
  if (o.network_reset.empty()) return kExitOk;
  idan::NetworkReset reset{};
  if (!idan::parseNetworkReset(o.network_reset.c_str(), reset)) {
    printError("tamp: --network-reset " + o.network_reset + ": expected in-place or replay-all");
    return kExitUsage;
  }
  if (o.domain != "hanoi") {
    printError("tamp: --network-reset: only --domain hanoi takes it (docs/hanoi.md)");
    return kExitUsage;
  }
  return kExitOk;
}

int validate(const RunOptions& o) {
  if (const int code = validateNetworkReset(o); code != kExitOk) return code;
  if (o.radishes >= 0 && o.domain != "kitchen") {
    printError("tamp: --radishes: only --domain kitchen has radishes");
    return kExitUsage;
  }
  if (!o.graph.empty() && (o.domain != "kitchen" || o.planner != "idan")) {
    printError("tamp: --graph: only --domain kitchen --planner idan reads a graph spec file");
    return kExitUsage;
  }
  if (!o.scene.empty() && o.domain != "clutter" && o.domain != "hanoi") {
    printError(
        "tamp: --scene: only --domain clutter takes a scene file (docs/geometric_world.md)"
        " and --domain hanoi a scene name (docs/hanoi.md)");
    return kExitUsage;
  }
  if (o.domain == "hanoi") return validateHanoi(o);
  if (o.domain == "kitchen") return validateKitchen(o);
  if (o.domain == "multi_clutter") return validateMultiClutter(o);
  if (o.domain != "clutter") {
    printError("tamp: --domain " + o.domain +
               ": expected clutter, hanoi, kitchen or multi_clutter");
    return kExitUsage;
  }
  if (!o.policy.empty()) {
    printError("tamp: --policy: only --domain hanoi has move policies");
    return kExitUsage;
  }
  if (o.planner != "idan" && !clutter::parsePddlPlannerName(o.planner)) {
    printError("tamp: --planner " + o.planner + ": " + plannerChoices());
    return kExitUsage;
  }
  if (!o.scene.empty() && o.world != domains::WorldKind::kGeometric) {
    printError("tamp: --scene " + o.scene +
               ": a scene file is a geometric problem (--world "
               "geometric)");
    return kExitUsage;
  }
  if (o.world == domains::WorldKind::kGeometric && o.objects > kMaxGeometricObjects) {
    printError("tamp: --objects " + std::to_string(o.objects) +
               ": the geometric world takes at most " + std::to_string(kMaxGeometricObjects) +
               " objects (its table holds no more); --world symbolic takes up to " +
               std::to_string(kMaxSymbolicObjects));
    return kExitUsage;
  }
  return kExitOk;
}

// The scene file's problem (--scene), read before the run starts so that a bad file is one
// error line; null without a scene file.
std::shared_ptr<const clutter::GeometricClutterScene> sceneOf(const RunOptions& o) {
  if (o.scene.empty() || o.domain != "clutter") return nullptr;
  return std::make_shared<const clutter::GeometricClutterScene>(
      clutter::loadGeometricClutterScene(o.scene, o.seed));
}

// A number as the command line would give it, exactly (17 digits).
std::string numberText(double value) {
  std::ostringstream text;
  text << std::setprecision(17) << value;
  return text.str();
}

RunRecord runDomain(const RunOptions& o, const Deadline& deadline,
                    std::shared_ptr<const clutter::GeometricClutterScene> scene);

// One run of the options' domain and planner, held to --wall-time-limit from its first step.
RunRecord failedRun(const RunOptions& o, domains::RunStatus status, const std::string& error);

RunRecord runOne(const RunOptions& o,
                 std::shared_ptr<const clutter::GeometricClutterScene> scene = nullptr) {
  RunRecord r = runDomain(o, Deadline::in(o.wall_time_limit_s), std::move(scene));
  recordRunLimits(o, r);
  return r;
}

RunRecord runDomain(const RunOptions& o, const Deadline& deadline,
                    std::shared_ptr<const clutter::GeometricClutterScene> scene) {
  // Fault injection for the tests of the internal_error record: a run that throws the way a bug
  // would, on the seed the variable names.
  if (const char* seed = std::getenv("TAMP_TEST_THROW_SEED");
      seed != nullptr && std::to_string(o.seed) == seed)
    throw std::logic_error("injected fault (TAMP_TEST_THROW_SEED=" + std::string(seed) + ")");
  if (o.domain == "hanoi") {
    hanoi::HanoiRunConfig config;
    config.disks = static_cast<int>(o.objects);
    config.seed = o.seed;
    config.world = o.world;
    config.failures = o.failures;
    if (!o.scene.empty()) config.scene = o.scene;
    if (!o.policy.empty()) config.policy = *hanoi::parseMovePolicy(o.policy);
    if (!o.network_reset.empty())
      idan::parseNetworkReset(o.network_reset.c_str(), config.network_reset);
    config.depth_limit = o.depth_limit;
    config.time_limit_s = o.time_limit_s;
    config.deadline = deadline;
    config.memory_bytes = memoryBytes(o);
    std::optional<domains::RunTraceRecorder> recorder;
    if (!o.trace.empty()) config.observer = &recorder.emplace(hanoi::traceSceneOf(config));
    RunRecord r;
    if (o.planner == "idan") {
      r = hanoi::runHanoiIdan(config);
    } else {
      clutter::PddlPlannerConfig planner = *clutter::parsePddlPlannerName(o.planner);
      planner.time_limit_s = o.time_limit_s;
      planner.max_replans = o.depth_limit;
      r = hanoi::runHanoiPddl(config, planner);
    }
    if (recorder) writeTraceFile(o.trace, recorder->finish(r));
    return r;
  }
  if (o.domain == "kitchen") return runKitchenRecord(o);
  if (o.domain == "multi_clutter") return runMultiClutterRecord(o);
  const Stopwatch whole;  // the instance's generation is part of the run
  clutter::ClutterRunConfig config;
  config.instance.objects = o.objects;
  config.instance.seed = o.seed;
  config.failures = o.failures;
  config.candidates = o.candidates;
  config.motion_planner = o.motion_planner == "rrtconnect" ? "RRTConnect" : "RRT";
  config.hand_over = o.hand_over;
  config.steady_contacts = o.contacts == "steady";  // clutter's default: bullet
  config.target_by_motion = o.target_grasp == "motion";
  config.instance.geometric_area_per_object = o.clutter_area;
  config.depth_limit = o.depth_limit;
  config.time_limit_s = o.time_limit_s;
  config.deadline = deadline;
  config.memory_bytes = memoryBytes(o);
  config.count_states_limit = o.count_states ? o.count_states_limit : 0;
  config.instance.deadline = deadline;
  if (!scene) scene = sceneOf(o);
  std::optional<clutter::ClutterProblem> generated;
  try {
    generated.emplace(scene ? clutter::ClutterProblem(std::move(scene))
                            : clutter::makeClutterProblem(o.world, config.instance));
  } catch (const DeadlinePassed& e) {
    RunRecord r = failedRun(o, domains::RunStatus::kTimeLimit, e.what());
    r.wall_time_s = whole.seconds();
    return r;
  }
  const clutter::ClutterProblem& problem = *generated;
  // The scene of a trace lists every object: built only when a trace is asked for.
  std::optional<domains::RunTraceRecorder> recorder;
  if (!o.trace.empty()) config.observer = &recorder.emplace(clutter::traceSceneOf(problem));
  RunRecord r;
  if (o.planner == "idan") {
    r = clutter::runClutterIdan(problem, config);
  } else {
    clutter::PddlPlannerConfig planner = *clutter::parsePddlPlannerName(o.planner);
    planner.time_limit_s = o.time_limit_s;
    planner.max_replans = o.depth_limit;
    r = clutter::runClutterPddl(problem, config, planner);
  }
  if (!o.scene.empty())
    r.planner_options["scene"] = o.scene;
  else if (o.world == domains::WorldKind::kGeometric)
    r.planner_options["clutter_area"] = numberText(o.clutter_area);
  r.wall_time_s = whole.seconds();
  if (recorder) writeTraceFile(o.trace, recorder->finish(r));
  return r;
}

// The record of a run that produced none itself (an exception, a crashed or killed child):
// what it was and what ended it, so the sweep keeps every run it started.
RunRecord failedRun(const RunOptions& o, domains::RunStatus status, const std::string& error) {
  RunRecord r;
  r.domain = o.domain;
  r.planner = o.planner;
  r.world = o.world;
  r.objects = o.objects;
  r.seed = o.seed;
  r.failures = o.failures;
  r.status = status;
  r.error = error;
  return r;
}

std::string jsonLine(const RunRecord& r) {
  std::ostringstream line;
  domains::writeJsonLine(line, r);
  return line.str();
}

// One run's record line as `tamp run` writes it (a domain's own columns included).
std::string recordLine(const RunOptions& o) {
  return jsonLine(runOne(o));
}

// What identifies a run in a sweep: the fields compare varies and the failure switch. Records
// written by another build or with other limits still count as the same run (resume them with
// the same options).
// multi_clutter's targets too (0 for the other domains).
std::string runKey(const std::string& domain, const std::string& planner, const std::string& world,
                   std::uint64_t objects, std::uint64_t seed, bool failures,
                   std::uint64_t targets) {
  return domain + '\t' + planner + '\t' + world + '\t' + std::to_string(objects) + '\t' +
         std::to_string(seed) + '\t' + (failures ? "1" : "0") + '\t' + std::to_string(targets);
}

std::string runKey(const RunOptions& o) {
  return runKey(o.domain, o.planner, std::string(domains::toString(o.world)), o.objects, o.seed,
                o.failures, o.domain == "multi_clutter" ? o.targets : 0);
}

// The runs already recorded in `path` (none when it does not exist yet). Every line must be a
// record: a file that is not one is refused rather than appended to.
std::set<std::string> recordedRuns(const std::string& path) {
  std::set<std::string> done;
  if (!std::filesystem::exists(path)) return done;
  const std::string text = common::readTextFile(path, std::uintmax_t{1} << 34);
  std::istringstream in(text);
  std::size_t number = 0;
  for (std::string line; std::getline(in, line);) {
    ++number;
    if (line.empty()) continue;
    try {
      const auto j = nlohmann::json::parse(line);
      done.insert(runKey(j.at("domain").get<std::string>(), j.at("planner").get<std::string>(),
                         j.at("world").get<std::string>(), j.at("objects").get<std::uint64_t>(),
                         j.at("seed").get<std::uint64_t>(), j.at("failures").get<bool>(),
                         j.value("targets", std::uint64_t{0})));
    } catch (const nlohmann::json::exception&) {
      throw common::FileReadError(path + ":" + std::to_string(number),
                                  "expected a run record (one JSON object with domain, planner, "
                                  "world, objects, seed and failures) per line");
    }
  }
  return done;
}

std::string selfPath() {
  std::error_code ec;
  const auto exe = std::filesystem::read_symlink("/proc/self/exe", ec);
  return ec ? std::string("tamp") : exe.string();
}

// Names the sweep's process id in the environment of its isolated runs, which end with it.
constexpr const char* kIsolatingParent = "TAMP_ISOLATING_PARENT";

// One run as a child `tamp run` writing its record to a scratch file: a crash (a signal), an
// exit 1, a missing record or a hang past `timeout_s` (killed) becomes this run's record.
std::string runIsolated(const RunOptions& o, double timeout_s) {
  const std::string scratch = (std::filesystem::temp_directory_path() /
                               ("tamp-isolated-" + std::to_string(getpid()) + ".jsonl"))
                                  .string();
  std::vector<std::string> argv{selfPath(),      "run",
                                "--domain",      o.domain,
                                "--world",       std::string(domains::toString(o.world)),
                                "--planner",     o.planner,
                                "--objects",     std::to_string(o.objects),
                                "--seed",        std::to_string(o.seed),
                                "--candidates",  std::to_string(o.candidates),
                                "--depth-limit", std::to_string(o.depth_limit),
                                "--time-limit",  numberText(o.time_limit_s),
                                "--out",         "-"};
  if (o.wall_time_limit_s > 0)
    argv.insert(argv.end(), {"--wall-time-limit", numberText(o.wall_time_limit_s)});
  if (!o.memory_limit.empty()) argv.insert(argv.end(), {"--memory-limit", o.memory_limit});
  if (o.failures) argv.push_back("--failures");
  if (!o.policy.empty()) argv.insert(argv.end(), {"--policy", o.policy});
  if (!o.graph.empty()) argv.insert(argv.end(), {"--graph", o.graph});
  if (o.radishes >= 0) argv.insert(argv.end(), {"--radishes", std::to_string(o.radishes)});
  if (!o.network_reset.empty()) argv.insert(argv.end(), {"--network-reset", o.network_reset});
  if (o.domain == "multi_clutter")
    argv.insert(argv.end(), {"--targets", std::to_string(o.targets)});
  argv.insert(argv.end(), {"--motion-planner", o.motion_planner});
  argv.insert(argv.end(), {"--hand-over", o.hand_over});
  if (!o.contacts.empty()) argv.insert(argv.end(), {"--contacts", o.contacts});
  argv.insert(argv.end(), {"--grasp-angles", o.grasp_angles});
  argv.insert(argv.end(), {"--target-grasp", o.target_grasp});
  if (o.domain == "clutter")
    argv.insert(argv.end(), {"--clutter-area", numberText(o.clutter_area)});
  if (o.count_states) {
    argv.push_back("--count-states");
    argv.insert(argv.end(), {"--count-states-limit", std::to_string(o.count_states_limit)});
  }
  const Stopwatch wall;
  const common::ProcessResult child = common::runProcess(argv, scratch, "", timeout_s);
  std::string record;
  try {
    record = common::readTextFile(scratch);
  } catch (const common::FileReadError&) {
  }
  std::filesystem::remove(scratch);
  while (!record.empty() && record.back() == '\n') record.pop_back();
  const bool one_record =
      !record.empty() && record.find('\n') == std::string::npos && nlohmann::json::accept(record);
  const bool run_ended = child.started && !child.timed_out && child.term_signal == 0 &&
                         (child.exit_code == kExitOk || child.exit_code == kExitUnsolved ||
                          child.exit_code == kExitLimit);
  if (run_ended && one_record) return record + "\n";
  RunRecord r;
  if (child.timed_out) {
    r = failedRun(o, domains::RunStatus::kTimeLimit,
                  "killed after " + numberText(timeout_s) + " s (--isolate-timeout)");
  } else {
    std::string why = !child.started ? "could not start " + argv[0]
                      : child.term_signal != 0
                          ? std::string("ended by signal ") + std::to_string(child.term_signal) +
                                " (" + strsignal(child.term_signal) + ")"
                      : !one_record
                          ? "exit code " + std::to_string(child.exit_code) + " without a run record"
                          : "exit code " + std::to_string(child.exit_code);
    r = failedRun(o, domains::RunStatus::kInternalError, "isolated run " + why);
  }
  r.wall_time_s = wall.seconds();
  return jsonLine(r);
}

// Prints how long a run has been going every `period`, on stderr: a geometric run at 32
// objects plans motions for minutes, and a command that says nothing that long looks hung.
class Heartbeat {
 public:
  Heartbeat(std::string what, std::chrono::seconds period)
      : thread_([what = std::move(what), period, this](std::stop_token stop) {
          const Stopwatch watch;
          std::unique_lock lock(mutex_);
          while (!stop.stop_requested()) {
            wake_.wait_for(lock, stop, period, [] { return false; });
            if (!stop.stop_requested())
              std::cerr << what << ": running, " << static_cast<long>(watch.seconds()) << " s"
                        << std::endl;
          }
        }) {}

 private:
  std::mutex mutex_;
  std::condition_variable_any wake_;
  std::jthread thread_;  // last: stopped and joined before the members it uses go
};

void printProgress(std::size_t done, std::size_t total, const nlohmann::json& r) {
  const bool idan = r.value("planner", "") == "idan";
  std::cerr << "[" << done << "/" << total << "] " << std::left << std::setw(14)
            << r.value("planner", "") << " objects " << std::setw(5) << r.value("objects", 0)
            << " seed " << r.value("seed", std::uint64_t{0}) << "  " << std::setw(16)
            << r.value("status", "") << (idan ? " d " : " plans ") << std::setw(5)
            << r.value(idan ? "depth" : "plans", 0) << " TP " << std::setprecision(4)
            << r.value("tp_time_s", 0.0) << " s, re-arranged " << r.value("objects_rearranged", 0)
            << "/" << r.value("blocking_set_size", 0) << std::endl;
}

}  // namespace

void recordRunLimits(const RunOptions& o, RunRecord& r) {
  if (!o.memory_limit.empty()) r.planner_options["memory_limit"] = o.memory_limit;
  if (o.wall_time_limit_s > 0)
    r.planner_options["wall_time_limit_s"] = numberText(o.wall_time_limit_s);
}

std::size_t memoryBytes(const RunOptions& o) {
  if (o.memory_limit.empty()) return 0;
  std::string error;  // the option's validator has checked the text
  return static_cast<std::size_t>(parseMemorySize(o.memory_limit, error).value_or(0));
}

int runRun(const RunOptions& options) {
  if (const char* parent = std::getenv(kIsolatingParent); parent != nullptr) {
    const long parent_pid = std::strtol(parent, nullptr, 10);
    unsetenv(kIsolatingParent);
    if (!common::endWithParent(parent_pid)) {
      printError("tamp run: the sweep that started this isolated run has ended");
      return kExitInternalError;
    }
  }
  if (const int code = validate(options); code != kExitOk) return code;
  // Fault injection for the tests of `compare --isolate`: a run that crashes the way a bug
  // would (SIGABRT), on the seed the variable names; children inherit it from the sweep.
  if (const char* seed = std::getenv("TAMP_TEST_ABORT_SEED");
      seed != nullptr && std::to_string(options.seed) == seed)
    std::abort();
  try {
    auto scene = sceneOf(options);
    OutputFile sink(options.out, OutputFile::Mode::kAppend);
    const std::string what =
        "tamp run: " + options.planner + " on " +
        (options.domain == "clutter" ? "" : options.domain + ", ") +
        (options.scene.empty() ? std::to_string(options.objects) + " objects"
                               : "scene " + options.scene) +
        (options.domain == "multi_clutter" ? ", " + std::to_string(options.targets) + " targets"
                                           : "") +
        ", seed " + std::to_string(options.seed) + ", " +
        std::string(domains::toString(options.world)) + " world";
    if (options.world == domains::WorldKind::kGeometric)
      std::cerr << what << ": started (motion planning takes minutes at 32 objects)" << std::endl;
    RunRecord r;
    {
      const Heartbeat heartbeat(what, std::chrono::seconds(30));
      r = runOne(options, std::move(scene));
    }
    domains::writeJsonLine(sink.stream(), r);
    sink.close();
    if (r.status != domains::RunStatus::kSolved) std::cerr << what << ": " << r.status << "\n";
    return exitCodeOf(r.status);
  } catch (const idan::GraphError& e) {
    printError(std::string("tamp: error: ") + e.what());
    return kExitBadInput;
  } catch (const pddl::PddlError& e) {
    printError(std::string("tamp: error: ") + e.what());
    return kExitBadInput;
  } catch (const geometry::GeometryError& e) {
    // A robot model that cannot be read, or a scene the generator cannot build.
    printError(std::string("tamp: error: ") + e.what());
    return kExitBadInput;
  } catch (const OutputError& e) {
    printError(std::string("tamp run: error: ") + e.what());
    return kExitBadInput;
  } catch (const UsageError& e) {
    printError(std::string("tamp: ") + e.what());
    return kExitUsage;
  }
}

int runCompare(const CompareOptions& options) {
  std::string shard_error;
  const auto shard = parseShard(options.shard, 1'000'000, shard_error);
  if (!shard) {
    printError("tamp compare: --shard " + shard_error);
    return kExitUsage;
  }
  if (options.resume && options.base.out == "-") {
    printError("tamp compare: --resume needs --out FILE: the records of the runs already done");
    return kExitUsage;
  }
  // The graph spec is TMP-IDAN's: its runs take it, the PDDL planners' runs do not.
  const auto optionsOf = [&](const std::string& planner) {
    RunOptions o = options.base;
    o.planner = planner;
    if (planner != "idan") o.graph.clear();
    return o;
  };
  if (!options.base.graph.empty() && (options.base.domain != "kitchen" ||
                                      std::find(options.planners.begin(), options.planners.end(),
                                                "idan") == options.planners.end())) {
    printError(
        "tamp compare: --graph: only --domain kitchen with idan among --planners reads a "
        "graph spec file");
    return kExitUsage;
  }
  for (const std::string& planner : options.planners)
    for (std::size_t objects : options.objects) {
      RunOptions probe = optionsOf(planner);
      probe.objects = objects;
      if (const int code = validate(probe); code != kExitOk) return code;
    }
  if (!options.base.graph.empty()) {
    // A spec that does not load is the sweep's bad input, not each idan run's internal error.
    try {
      idan::loadGraphSpec(options.base.graph);
    } catch (const idan::GraphError& e) {
      printError(std::string("tamp: error: ") + e.what());
      return kExitBadInput;
    }
  }
  const double timeout_s = options.isolate_timeout_s > 0 ? options.isolate_timeout_s
                                                         : 10 * options.base.time_limit_s + 60;
  if (options.isolate) setenv(kIsolatingParent, std::to_string(getpid()).c_str(), 1);
  try {
    const std::set<std::string> recorded =
        options.resume ? recordedRuns(options.base.out) : std::set<std::string>{};
    OutputFile sink(options.base.out, OutputFile::Mode::kAppend);
    // One discarded warm-up run per planner: the first run of a process pays for page faults
    // and lazy initialisation, which would otherwise land in the smallest size's timings.
    // (An isolated run is a process of its own and pays them itself.)
    if (!options.isolate)
      for (const std::string& planner : options.planners) {
        RunOptions warm_up = optionsOf(planner);
        // 4 objects, or fewer when the sweep's sizes are smaller (the geometric kitchen has 2).
        warm_up.objects = options.objects.empty()
                              ? 4
                              : std::min<std::size_t>(4, *std::min_element(options.objects.begin(),
                                                                           options.objects.end()));
        warm_up.targets = 1;
        warm_up.seed = 0;
        recordLine(warm_up);
      }
    const std::size_t total = options.objects.size() * options.seeds * options.planners.size();
    const std::size_t in_shard = (total + shard->n - shard->k) / shard->n;
    std::size_t index = 0, done = 0, failed_runs = 0, skipped = 0;
    for (std::size_t objects : options.objects)
      for (std::uint64_t seed = 1; seed <= options.seeds; ++seed)
        for (const std::string& planner : options.planners) {
          if (index++ % shard->n != shard->k - 1) continue;
          RunOptions o = optionsOf(planner);
          o.objects = objects;
          o.seed = seed;
          ++done;
          if (recorded.count(runKey(o))) {
            ++skipped;
            continue;
          }
          std::string line;
          if (options.isolate) {
            line = runIsolated(o, timeout_s);
          } else {
            try {
              line = recordLine(o);
            } catch (const std::exception& e) {
              // One broken run must not cost the sweep the runs after it, nor vanish from it.
              line = jsonLine(failedRun(o, domains::RunStatus::kInternalError, e.what()));
            }
          }
          const auto record = nlohmann::json::parse(line);
          if (record.value("status", "") == "internal_error") {
            ++failed_runs;
            printError("tamp compare: " + planner + " on " + std::to_string(objects) +
                       " objects, seed " + std::to_string(seed) +
                       ": internal error: " + record.value("error", ""));
          }
          sink.stream() << line;
          sink.flush();
          printProgress(done, in_shard, record);
        }
    sink.close();
    if (skipped > 0)
      std::cerr << "tamp compare: " << skipped << " runs already in " << options.base.out
                << " skipped (--resume)\n";
    if (failed_runs > 0) {
      std::cerr << "tamp compare: " << failed_runs << " runs ended in an internal error\n";
      return kExitInternalError;
    }
    return kExitOk;
  } catch (const std::exception& e) {
    printError(std::string("tamp compare: error: ") + e.what());
    return kExitBadInput;
  }
}

}  // namespace tamp::apps
