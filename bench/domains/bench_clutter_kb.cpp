// TMP-IDAN's work per graph on the symbolic clutter world when the table grows but the target's
// blocking structure does not: a seeded 64-object instance padded with objects that block
// nothing and that nothing blocks, up to 65,536 objects. Everything the planner's loop pays for
// counts: the AND/OR graph module, the graph-net search and every knowledge-base query
// (`per_graph_s` = (graph + search + KB) / d). With the blocking set fixed, that figure should not
// grow with the number of objects. The problem is made once, outside the timed loop: what a run
// sets up per object (world, knowledge base) is in the run's wall time, not in the figure.
#include <benchmark/benchmark.h>

#include "tamp/domains/clutter/clutter_runs.h"

namespace {

using namespace tamp::domains::clutter;

ClutterInstance paddedInstance(std::size_t objects) {
  ClutterInstanceOptions options;
  options.objects = 64;
  options.seed = 1;
  ClutterInstance instance = generateClutterInstance(options);
  // Padding: far beyond the table's back edge, out of every grasp corridor; each object is only
  // ever on the table.
  ClutterObject far = instance.objects[instance.target];
  far.large = false;
  for (std::size_t k = instance.objects.size(); k < objects; ++k) {
    far.name = "pad" + std::to_string(k);
    far.y = instance.table_depth + 1.0 + 0.1 * static_cast<double>(k);
    instance.objects.push_back(far);
    instance.blockers.emplace_back();
  }
  return instance;
}

// TMP-IDAN on `problem`, repeated: the per-graph counters summed over the iterations.
void perGraph(benchmark::State& state, const ClutterProblem& problem) {
  ClutterRunConfig config;
  tamp::domains::RunRecord r;
  double core = 0.0, kb = 0.0, graphs = 0.0;  // summed over the iterations: one run is noisy
  for (auto _ : state) {
    r = runClutterIdan(problem, config);
    core += r.tp_graph_s + r.tp_search_s;
    kb += r.kb_time_s;
    graphs += static_cast<double>(r.depth);
  }
  state.counters["depth"] = static_cast<double>(r.depth);
  state.counters["blocking_set"] = static_cast<double>(r.blocking_set_size);
  state.counters["per_graph_s"] = (core + kb) / graphs;
  state.counters["kb_per_graph_s"] = kb / graphs;
  state.counters["core_per_graph_s"] = core / graphs;
  state.counters["run_wall_s"] = r.wall_time_s;
}

void BM_ClutterIdanPerGraph(benchmark::State& state) {
  perGraph(state, ClutterProblem(paddedInstance(static_cast<std::size_t>(state.range(0)))));
}
BENCHMARK(BM_ClutterIdanPerGraph)
    ->RangeMultiplier(4)
    ->Range(64, 65536)
    ->Unit(benchmark::kMillisecond);

// The main job's instances (seed 1), whose blocking set grows with the table: the knowledge
// base's work per graph should grow with the blocking set no faster than its logarithm.
void BM_ClutterIdanPerGraphGrowingBlockingSet(benchmark::State& state) {
  ClutterInstanceOptions options;
  options.objects = static_cast<std::size_t>(state.range(0));
  options.seed = 1;
  perGraph(state, ClutterProblem(generateClutterInstance(options)));
}
BENCHMARK(BM_ClutterIdanPerGraphGrowingBlockingSet)
    ->RangeMultiplier(4)
    ->Range(64, 4096)
    ->Unit(benchmark::kMillisecond);

}  // namespace
