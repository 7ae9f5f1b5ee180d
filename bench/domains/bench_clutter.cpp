// Task-planning time of both planners on the symbolic clutter world, 8 to 1,024 objects, the same
// instances (seed 1) for each. The timed quantity is the run record's TP (what the paper's tables
// call TP), reported as a counter beside the whole run's time; `solved` says whether the PDDL
// run finished within its 2 s of task planning (a run that hit the limit measures the limit).
#include <benchmark/benchmark.h>

#include "tamp/domains/clutter/clutter_runs.h"

namespace {

using namespace tamp::domains::clutter;

ClutterInstance instanceOf(benchmark::State& state) {
  ClutterInstanceOptions options;
  options.objects = static_cast<std::size_t>(state.range(0));
  options.seed = 1;
  return generateClutterInstance(options);
}

void report(benchmark::State& state, double tp, double depth, double solved, double expanded) {
  state.counters["tp_s"] = tp;
  state.counters["depth"] = depth;
  state.counters["solved"] = solved;
  state.counters["expanded"] = expanded;
}

void BM_ClutterIdan(benchmark::State& state) {
  const ClutterProblem instance(instanceOf(state));
  ClutterRunConfig config;
  tamp::domains::RunRecord r;
  for (auto _ : state) r = runClutterIdan(instance, config);
  report(state, r.tp_time_s, static_cast<double>(r.depth),
         r.status == tamp::domains::RunStatus::kSolved, static_cast<double>(r.states_expanded));
}
BENCHMARK(BM_ClutterIdan)->RangeMultiplier(2)->Range(8, 1024)->Unit(benchmark::kMicrosecond);

void BM_ClutterPddl(benchmark::State& state, const char* planner_name) {
  const ClutterProblem instance(instanceOf(state));
  ClutterRunConfig config;
  PddlPlannerConfig planner = *parsePddlPlannerName(planner_name);
  planner.time_limit_s = 2.0;
  tamp::domains::RunRecord r;
  for (auto _ : state) r = runClutterPddl(instance, config, planner);
  report(state, r.tp_time_s, static_cast<double>(r.depth),
         r.status == tamp::domains::RunStatus::kSolved, static_cast<double>(r.states_expanded));
}
BENCHMARK_CAPTURE(BM_ClutterPddl, astar_ff_counts, "astar-ff")
    ->RangeMultiplier(2)
    ->Range(8, 64)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);
BENCHMARK_CAPTURE(BM_ClutterPddl, astar_ff_chain_relevant, "astar-ff@chain+rel")
    ->RangeMultiplier(2)
    ->Range(8, 1024)
    ->Unit(benchmark::kMillisecond)
    ->Iterations(1);

}  // namespace

BENCHMARK_MAIN();
