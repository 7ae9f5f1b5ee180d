// Multi-robot task allocation of TMP-IDAN (paper 5.2.2) on multi_clutter scenes: the allocation
// step alone (the utility over given obstacle sets, task_allocator.h), and with the obstacle
// identification of every robot and target before it (5.2.1, the symbolic world's planar
// version), as a run does it. Target: under 1 ms at 64 objects and 4 targets.
#include <benchmark/benchmark.h>

#include "tamp/domains/multi_clutter/multi_clutter_instance.h"
#include "tamp/idan/task_allocator.h"
#include "tamp/idan/task_decomposition.h"

namespace {

using namespace tamp::domains::multi_clutter;

MultiClutterScene scene(benchmark::State& state) {
  MultiClutterSceneOptions options;
  options.objects = static_cast<std::size_t>(state.range(0));
  options.targets = static_cast<std::size_t>(state.range(1));
  options.seed = 1;
  return generateMultiClutterScene(options);
}

void counters(benchmark::State& state, const tamp::idan::Allocation& a) {
  std::size_t o_c = 0;
  for (const auto& s : a.steps) o_c += s.o_c;
  state.counters["objects"] = static_cast<double>(state.range(0));
  state.counters["targets"] = static_cast<double>(state.range(1));
  state.counters["sum_O_c"] = static_cast<double>(o_c);
  state.counters["combined_utility"] = a.combined_utility;
}

void BM_AllocateTasks(benchmark::State& state) {
  const MultiClutterInstance instance(scene(state));
  const tamp::idan::AllocationProblem problem = instance.allocationProblem();
  tamp::idan::Allocation a;
  for (auto _ : state) {
    a = tamp::idan::allocateTasks(problem, 1);
    benchmark::DoNotOptimize(a.combined_utility);
  }
  counters(state, a);
}
BENCHMARK(BM_AllocateTasks)->Args({64, 4})->Args({256, 8})->Args({1024, 16});

// Identification (a fresh instance each time: its sets are cached) + allocation +
// decomposition over the obstacle sets.
void BM_IdentifyAllocateDecompose(benchmark::State& state) {
  const MultiClutterScene s = scene(state);
  tamp::idan::Allocation a;
  for (auto _ : state) {
    const MultiClutterInstance instance(s);
    const tamp::idan::AllocationProblem problem = instance.allocationProblem();
    a = tamp::idan::allocateTasks(problem, 1);
    const auto d = tamp::idan::decomposeTasks(a, problem.obstacles);
    benchmark::DoNotOptimize(d.subtasks);
  }
  counters(state, a);
}
BENCHMARK(BM_IdentifyAllocateDecompose)
    ->Args({64, 4})
    ->Args({256, 8})
    ->Args({1024, 16})
    ->Unit(benchmark::kMicrosecond);

}  // namespace

BENCHMARK_MAIN();
