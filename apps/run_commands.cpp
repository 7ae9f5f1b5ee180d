#include "run_commands.h"

#include <fstream>
#include <iomanip>
#include <iostream>
#include <memory>

#include "exit_codes.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/idan/and_or_graph.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/search/search_factory.h"

namespace tamp::apps {
namespace {

using domains::RunRecord;
namespace clutter = domains::clutter;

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
int validate(const RunOptions& o) {
  if (o.domain != "clutter") {
    std::cerr << "tamp: --domain " << o.domain
              << ": only clutter runs end to end so far (hanoi, kitchen and multi_clutter have "
                 "graph specs and PDDL encodings, not yet a world)\n";
    return kExitUsage;
  }
  if (o.planner != "idan" && !clutter::parsePddlPlannerName(o.planner)) {
    std::cerr << "tamp: --planner " << o.planner << ": " << plannerChoices() << "\n";
    return kExitUsage;
  }
  return kExitOk;
}

RunRecord runOne(const RunOptions& o) {
  clutter::ClutterRunConfig config;
  config.instance.objects = o.objects;
  config.instance.seed = o.seed;
  config.failures = o.failures;
  config.candidates = o.candidates;
  config.depth_limit = o.depth_limit;
  config.time_limit_s = o.time_limit_s;
  config.count_states_limit = o.count_states ? o.count_states_limit : 0;
  const clutter::ClutterProblem problem = clutter::makeClutterProblem(o.world, config.instance);
  if (o.planner == "idan") return clutter::runClutterIdan(problem, config);
  clutter::PddlPlannerConfig planner = *clutter::parsePddlPlannerName(o.planner);
  planner.time_limit_s = o.time_limit_s;
  planner.max_replans = o.depth_limit;
  return clutter::runClutterPddl(problem, config, planner);
}

// Where records go: stdout, or a file opened for appending (shards and reruns concatenate).
class RecordSink {
 public:
  explicit RecordSink(const std::string& path) {
    if (path != "-") {
      file_ = std::make_unique<std::ofstream>(path, std::ios::app);
      if (!*file_) throw std::runtime_error(path + ": cannot open for appending");
    }
  }
  std::ostream& stream() { return file_ ? *file_ : std::cout; }

 private:
  std::unique_ptr<std::ofstream> file_;
};

bool parseShard(const std::string& text, std::size_t& k, std::size_t& n) {
  const auto slash = text.find('/');
  if (slash == std::string::npos) return false;
  try {
    k = std::stoul(text.substr(0, slash));
    n = std::stoul(text.substr(slash + 1));
  } catch (const std::exception&) {
    return false;
  }
  return n >= 1 && k >= 1 && k <= n;
}

}  // namespace

int runRun(const RunOptions& options) {
  if (const int code = validate(options); code != kExitOk) return code;
  try {
    RecordSink sink(options.out);
    const RunRecord r = runOne(options);
    domains::writeJsonLine(sink.stream(), r);
    if (r.status != domains::RunStatus::kSolved)
      std::cerr << "tamp run: " << options.planner << " on " << options.objects << " objects, seed "
                << options.seed << ": " << r.status << "\n";
    return exitCodeOf(r.status);
  } catch (const idan::GraphError& e) {
    std::cerr << "tamp: error: " << e.what() << "\n";
    return kExitBadInput;
  } catch (const pddl::PddlError& e) {
    std::cerr << "tamp: error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

int runCompare(const CompareOptions& options) {
  std::size_t shard_k = 1, shard_n = 1;
  if (!parseShard(options.shard, shard_k, shard_n)) {
    std::cerr << "tamp compare: --shard " << options.shard << ": expected k/n with 1 <= k <= n\n";
    return kExitUsage;
  }
  for (const std::string& planner : options.planners) {
    RunOptions probe = options.base;
    probe.planner = planner;
    if (const int code = validate(probe); code != kExitOk) return code;
  }
  try {
    RecordSink sink(options.base.out);
    // One discarded warm-up run per planner: the first run of a process pays for page faults
    // and lazy initialisation, which would otherwise land in the smallest size's timings.
    for (const std::string& planner : options.planners) {
      RunOptions warm_up = options.base;
      warm_up.planner = planner;
      warm_up.objects = 4;
      warm_up.seed = 0;
      runOne(warm_up);
    }
    const std::size_t total = options.objects.size() * options.seeds * options.planners.size();
    std::size_t index = 0, done = 0, failed_runs = 0;
    for (std::size_t objects : options.objects)
      for (std::uint64_t seed = 1; seed <= options.seeds; ++seed)
        for (const std::string& planner : options.planners) {
          if (index++ % shard_n != shard_k - 1) continue;
          RunOptions o = options.base;
          o.objects = objects;
          o.seed = seed;
          o.planner = planner;
          RunRecord r;
          try {
            r = runOne(o);
          } catch (const std::exception& e) {
            // One broken run must not cost the sweep the runs after it, nor vanish from it: its
            // record says what it was and what went wrong.
            ++failed_runs;
            r = RunRecord{};
            r.domain = o.domain;
            r.planner = planner;
            r.world = o.world;
            r.objects = objects;
            r.seed = seed;
            r.failures = o.failures;
            r.status = domains::RunStatus::kInternalError;
            r.error = e.what();
            std::cerr << "tamp compare: " << planner << " on " << objects << " objects, seed "
                      << seed << ": internal error: " << e.what() << "\n";
          }
          domains::writeJsonLine(sink.stream(), r);
          sink.stream().flush();
          std::cerr << "[" << ++done << "/" << (total + shard_n - shard_k) / shard_n << "] "
                    << std::left << std::setw(14) << planner << " objects " << std::setw(5)
                    << objects << " seed " << seed << "  " << std::setw(16) << r.status
                    << (r.planner == "idan" ? " d " : " plans ") << std::setw(5)
                    << (r.planner == "idan" ? r.depth : r.plans) << " TP " << std::setprecision(4)
                    << r.tp_time_s << " s, re-arranged " << r.objects_rearranged << "/"
                    << r.blocking_set_size << "\n";
        }
    if (failed_runs > 0) {
      std::cerr << "tamp compare: " << failed_runs << " runs ended in an internal error\n";
      return kExitInternalError;
    }
    return kExitOk;
  } catch (const std::exception& e) {
    std::cerr << "tamp compare: error: " << e.what() << "\n";
    return kExitBadInput;
  }
}

}  // namespace tamp::apps
