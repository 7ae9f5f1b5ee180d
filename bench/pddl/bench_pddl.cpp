// Expansions per second and bytes per packed state of the PDDL baseline: A* with blind, h_FF and
// LM-cut on Tower of Hanoi (IPC encoding, 6..10 discs) and on the clutter encodings (8..64
// objects, seed 1), and `lama` (planner_configuration.h) on the reference problems of Fast
// Downward's lama-first (clutter, Hanoi classic and with two arms). Each search is capped at
// kCapSeconds, so a run that does not finish still reports its rate; `solved` says whether it
// finished. `Reference/` runs the same-algorithm rows of the Fast Downward reference table to the
// end.
// Run: build/bench/pddl/bench_pddl
#include <benchmark/benchmark.h>
#include <time.h>

#include <algorithm>
#include <string>
#include <tuple>
#include <utility>

#include "tamp/domains/pddl_problem.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/relevance_analysis.h"
#include "tamp/pddl/search/eager_search.h"
#include "tamp/pddl/search/planner_configuration.h"

namespace {

using namespace tamp::pddl;
constexpr double kCapSeconds = 2.0;

/// CPU seconds of this thread: on the shared machine, other processes inflate wall time but
/// hardly this.
double threadCpuSeconds() {
  timespec t{};
  clock_gettime(CLOCK_THREAD_CPUTIME_ID, &t);
  return static_cast<double>(t.tv_sec) + 1e-9 * static_cast<double>(t.tv_nsec);
}

void runPlanner(benchmark::State& state, const std::string& domain, const std::string& encoding,
                int size, const PlannerSpec& spec, double cap_seconds = kCapSeconds) {
  const Domain d = parseDomainFile(std::string(TAMP_DOMAINS_DIR) + "/" +
                                   tamp::domains::pddl_writers::domainFile(domain, encoding));
  const Problem p =
      parseProblem(tamp::domains::writePddlProblem({domain, encoding, size, 1}), d, "generated");
  const GroundTask task = removeIrrelevant(ground(d, p));  // as solve() does
  SearchLimits limits;
  limits.time_seconds = cap_seconds;
  SearchResult last;
  double search_cpu = 0.0;
  for (auto _ : state) {
    PlannerConfiguration planner(task, spec);  // the heuristics' set-up is timed too
    const double before = threadCpuSeconds();
    last = planner.search(limits);
    search_cpu = threadCpuSeconds() - before;
    benchmark::DoNotOptimize(last.stats.expanded);
  }
  state.counters["expanded"] = static_cast<double>(last.stats.expanded);
  // Wall-clock rate of the search alone, and the rate per CPU second of the whole iteration
  // (less sensitive to other processes on a shared machine).
  state.counters["expansions_per_s"] = last.stats.expanded / std::max(last.stats.seconds, 1e-9);
  state.counters["expansions_per_cpu_s"] =
      benchmark::Counter(static_cast<double>(last.stats.expanded), benchmark::Counter::kIsRate);
  // Per CPU second of the search alone (the state registry's set-up included, the heuristics'
  // not): the figure to hold against Fast Downward's search time.
  state.counters["expansions_per_search_cpu_s"] = last.stats.expanded / std::max(search_cpu, 1e-9);
  state.counters["bytes_per_state"] = static_cast<double>(last.stats.bytes_per_state);
  state.counters["solved"] = last.status == SearchStatus::kSolved ? 1 : 0;
  state.counters["cost"] =
      last.status == SearchStatus::kSolved ? static_cast<double>(last.cost) : -1;
  state.counters["initial_h"] = last.stats.initial_h;
  state.counters["atoms"] = task.numAtoms();
  state.counters["operators"] = task.numOperators();
}

void runAStar(benchmark::State& state, const std::string& domain, const std::string& encoding,
              int size, const std::string& heuristic_name) {
  runPlanner(state, domain, encoding, size, {"astar", heuristic_name, 1, false});
}

void registerAll() {
  for (const auto& [domain, encoding, size] :
       {std::tuple{"clutter", "counts", 32}, std::tuple{"clutter", "counts", 64},
        std::tuple{"clutter", "chain", 32}, std::tuple{"clutter", "chain", 64},
        std::tuple{"clutter", "conditional", 32}, std::tuple{"clutter", "conditional", 64},
        std::tuple{"hanoi", "arms", 7}, std::tuple{"hanoi", "classic", 10}})
    benchmark::RegisterBenchmark(
        ("Lama/" + std::string(domain) + "_" + encoding + "/" + std::to_string(size)).c_str(),
        [=](benchmark::State& s) {
          runPlanner(s, domain, encoding, size, {"lama", "ff", 1, false});
        })
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  // The rows of the Fast Downward reference table (../shared/anchors) with the same algorithm and
  // heuristic in both planners, run to the end (60 s cap).
  struct Row {
    const char* search;
    const char* heuristic;
    const char* domain;
    const char* encoding;
    int size;
  };
  for (const Row& r :
       {Row{"astar", "blind", "hanoi", "arms", 6}, Row{"astar", "blind", "hanoi", "arms", 7},
        Row{"astar", "blind", "hanoi", "classic", 10},
        Row{"astar", "blind", "clutter", "conditional", 32},
        Row{"astar", "lmcut", "hanoi", "arms", 6}, Row{"astar", "lmcut", "hanoi", "arms", 7},
        Row{"astar", "lmcut", "hanoi", "classic", 10}, Row{"astar", "ff", "hanoi", "classic", 10},
        Row{"astar", "ff", "clutter", "conditional", 32},
        Row{"astar", "ff", "clutter", "chain", 32}, Row{"gbfs", "ff", "hanoi", "classic", 10},
        Row{"gbfs", "ff", "clutter", "chain", 32}})
    benchmark::RegisterBenchmark(
        (std::string("Reference/") + r.search + "_" + r.heuristic + "/" + r.domain + "_" +
         r.encoding + "/" + std::to_string(r.size))
            .c_str(),
        [=](benchmark::State& s) {
          runPlanner(s, r.domain, r.encoding, r.size, {r.search, r.heuristic, 1, false}, 60.0);
        })
        ->Iterations(1)
        ->Unit(benchmark::kMillisecond);
  for (const char* h : {"blind", "ff", "lmcut"}) {
    for (int n = 6; n <= 10; ++n)
      benchmark::RegisterBenchmark(
          ("AStar/" + std::string(h) + "/hanoi_classic/" + std::to_string(n)).c_str(),
          [=](benchmark::State& s) { runAStar(s, "hanoi", "classic", n, h); })
          ->Iterations(1)
          ->Unit(benchmark::kMillisecond);
    for (const char* e : {"conditional", "counts", "chain"})
      for (int n : {8, 16, 32, 64})
        benchmark::RegisterBenchmark(
            ("AStar/" + std::string(h) + "/clutter_" + e + "/" + std::to_string(n)).c_str(),
            [=](benchmark::State& s) { runAStar(s, "clutter", e, n, h); })
            ->Iterations(1)
            ->Unit(benchmark::kMillisecond);
  }
}

}  // namespace

int main(int argc, char** argv) {
  registerAll();
  benchmark::Initialize(&argc, argv);
  benchmark::RunSpecifiedBenchmarks();
  benchmark::Shutdown();
  return 0;
}
