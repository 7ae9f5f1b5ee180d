// Expansions per second and bytes per packed state of the PDDL baseline: A* with blind, h_FF and
// LM-cut on Tower of Hanoi (IPC encoding, 6..10 discs) and on the clutter encodings (8..64
// objects, seed 1), and `lama` (planner_configuration.h) on the reference problems of Fast
// Downward's lama-first (clutter, Hanoi classic and with two arms). Each search is capped at
// kCapSeconds, so a run that does not finish still reports its rate; `solved` says whether it
// finished. Run: build/bench/pddl/bench_pddl
#include <benchmark/benchmark.h>

#include <algorithm>
#include <string>
#include <tuple>

#include "tamp/domains/pddl_problem.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/grounder.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/parser.h"
#include "tamp/pddl/search/eager_search.h"
#include "tamp/pddl/search/planner_configuration.h"

namespace {

using namespace tamp::pddl;
constexpr double kCapSeconds = 2.0;

void runPlanner(benchmark::State& state, const std::string& domain, const std::string& encoding,
                int size, const PlannerSpec& spec) {
  const Domain d = parseDomainFile(std::string(TAMP_DOMAINS_DIR) + "/" +
                                   tamp::domains::pddl_writers::domainFile(domain, encoding));
  const Problem p =
      parseProblem(tamp::domains::writePddlProblem({domain, encoding, size, 1}), d, "generated");
  const GroundTask task = ground(d, p);
  SearchLimits limits;
  limits.time_seconds = kCapSeconds;
  SearchResult last;
  for (auto _ : state) {
    PlannerConfiguration planner(task, spec);  // the heuristics' set-up is timed too
    last = planner.search(limits);
    benchmark::DoNotOptimize(last.stats.expanded);
  }
  state.counters["expanded"] = static_cast<double>(last.stats.expanded);
  // Wall-clock rate of the search alone, and the rate per CPU second of the whole iteration
  // (less sensitive to other processes on a shared machine).
  state.counters["expansions_per_s"] = last.stats.expanded / std::max(last.stats.seconds, 1e-9);
  state.counters["expansions_per_cpu_s"] =
      benchmark::Counter(static_cast<double>(last.stats.expanded), benchmark::Counter::kIsRate);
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
