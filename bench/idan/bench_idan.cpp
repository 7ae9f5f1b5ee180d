// Task level of TMP-IDAN: one graph-net search step against graph size, and growing a clutter
// network to depth 1 .. 100,000 (time and bytes per graph; the claim is a flat time per graph).
#include <benchmark/benchmark.h>
#include <sys/resource.h>

#include <random>

#include "random_and_or_graph.h"
#include "tamp/idan/graph_spec_loader.h"
#include "tamp/idan/task_planner.h"

namespace {

using namespace tamp::idan;

// GFTS + FNOTS on a fresh instance of a random graph with `nodes` nodes.
void BM_SearchStep(benchmark::State& state) {
  std::mt19937_64 rng(7);
  tamp::test::RandomGraphOptions options;
  options.nodes = static_cast<std::size_t>(state.range(0));
  const auto graph = tamp::test::randomAndOrGraph(rng, options);
  AugmentedGraph instance(graph, 0, 0);
  GraphNetSearch search(*graph);
  std::vector<ArcId> feasible, optimal;
  for (auto _ : state) {
    search.feasibleTransitions(instance, feasible);
    search.nextOptimalTransitions(instance, feasible, optimal);
    benchmark::DoNotOptimize(optimal.data());
  }
  state.counters["nodes"] = static_cast<double>(graph->numNodes());
  state.counters["arcs"] = static_cast<double>(graph->numArcs());
  state.counters["time_per_node"] =
      benchmark::Counter(static_cast<double>(state.iterations() * graph->numNodes()),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
}
BENCHMARK(BM_SearchStep)->Arg(5)->Arg(10)->Arg(30)->Arg(100)->Arg(300)->Arg(1000);

// Grows a clutter network to depth d the way the TMP-IDAN loop drives it: per graph, NAG, FNOTS,
// the target grasp marked infeasible, FNOTS again, and a push that ends in the failure node; the
// last graph grasps and lifts the target. Counts only task-planner work.
void BM_GrowClutterNetwork(benchmark::State& state) {
  const auto graph = loadGraphSpec(TAMP_DOMAINS_DIR "/clutter/clutter.graph.yaml");
  const ArcId grasp = *graph->findArc("grasp_target"), lift = *graph->findArc("lift_target");
  const ArcId push = *graph->findArc("push_largest_object");
  const auto depth = static_cast<std::size_t>(state.range(0));
  TaskPlannerOptions options;
  options.depth_limit = depth;
  std::size_t bytes = 0;
  for (auto _ : state) {
    TaskPlanner planner(graph, options);
    planner.newAugmentedGraph(0);
    for (std::size_t i = 1; i < depth; ++i) {
      benchmark::DoNotOptimize(planner.nextOptimalTransitions().data());
      planner.markInfeasible(grasp);
      benchmark::DoNotOptimize(planner.nextOptimalTransitions().data());
      planner.update(push, i);
    }
    benchmark::DoNotOptimize(planner.nextOptimalTransitions().data());
    planner.update(grasp, depth);
    planner.update(lift, depth + 1);
    if (planner.status() != NetworkStatus::kSolved || planner.network().depth() != depth)
      state.SkipWithError("network did not solve at the expected depth");
    bytes = planner.network().memoryBytes();
  }
  state.counters["depth"] = static_cast<double>(depth);
  state.counters["time_per_graph"] =
      benchmark::Counter(static_cast<double>(state.iterations() * depth),
                         benchmark::Counter::kIsRate | benchmark::Counter::kInvert);
  state.counters["bytes_per_graph"] = static_cast<double>(bytes) / static_cast<double>(depth);
  rusage usage{};
  getrusage(RUSAGE_SELF, &usage);
  state.counters["peak_rss_MB"] = static_cast<double>(usage.ru_maxrss) / 1024.0;
}
BENCHMARK(BM_GrowClutterNetwork)
    ->Arg(1)
    ->Arg(10)
    ->Arg(100)
    ->Arg(1000)
    ->Arg(10000)
    ->Arg(100000)
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
