#include "tamp/idan/tmp_idan_loop.h"

#include <optional>
#include <vector>

#include "tamp/common/memory_usage.h"
#include "tamp/common/stopwatch.h"

namespace tamp::idan {

TmpIdanResult runTmpIdan(std::shared_ptr<const AndOrGraph> graph, TmpInterface& tmp,
                         const TmpIdanOptions& options) {
  TaskPlannerOptions planner_options;
  planner_options.depth_limit = options.depth_limit;
  planner_options.reset = options.reset;
  TaskPlanner planner(std::move(graph), planner_options);
  return runTmpIdan(planner, tmp, options.time_limit_s, options.deadline, options.memory_bytes);
}

TmpIdanResult runTmpIdan(TaskPlanner& planner, TmpInterface& tmp, double time_limit_s,
                         const Deadline& deadline, std::size_t memory_bytes) {
  TmpIdanResult result;
  std::size_t iterations = 0;
  // Reading /proc costs microseconds, a graph-net step at 65,536 objects about as much.
  const auto overMemory = [&] {
    return memory_bytes > 0 && (iterations++ & 63) == 0 && currentResidentBytes() > memory_bytes;
  };
  const auto overLimit = [&] {
    const double task_planning =
        result.graph_seconds + result.search_seconds + tmp.knowledgeBaseSeconds();
    return (time_limit_s > 0 && task_planning > time_limit_s) || deadline.expired();
  };
  const ConfigurationId start = tmp.currentConfiguration();
  timed(result.graph_seconds, [&] { planner.newAugmentedGraph(start); });

  std::vector<ArcId> ots;
  std::optional<std::size_t> costs_grounded;  // the live graph's index when costs were set
  while (planner.status() == NetworkStatus::kRunning) {
    if (overLimit()) break;
    if (overMemory()) {
      result.memory_limit_reached = true;
      break;
    }
    if (costs_grounded != planner.currentGraph().index()) {
      costs_grounded = planner.currentGraph().index();
      const auto costs = tmp.groundCosts(planner.currentGraph());
      timed(result.graph_seconds, [&] {
        for (const auto& [arc, cost] : costs) planner.setArcCost(arc, cost);
      });
    }
    timed(result.search_seconds, [&] {
      const auto next = planner.nextOptimalTransitions();
      ots.assign(next.begin(), next.end());
    });
    if (overLimit()) break;
    if (ots.empty()) {
      timed(result.graph_seconds, [&] { planner.reportNoTransition(); });
      break;
    }
    bool executed = false, any_null = false;
    for (ArcId arc : ots) {
      if (deadline.expired()) break;
      ++result.transitions_requested;
      const TransitionResult r = tmp.execute(planner.currentGraph(), arc);
      if (r.kind == TransitionResult::Kind::kNoMotion) {
        ++result.no_motion;
        timed(result.graph_seconds, [&] { planner.markInfeasible(arc); });
        continue;
      }
      if (r.kind == TransitionResult::Kind::kAllExecutionsFailed) {
        ++result.null_results;
        any_null = true;
        continue;
      }
      ++result.executed;
      const UpdateEffect effect =
          timed(result.graph_seconds, [&] { return planner.update(arc, r.new_configuration); });
      if (effect == UpdateEffect::kGrewGraph || effect == UpdateEffect::kNetworkEnded)
        ++result.failure_graphs;
      executed = true;
      break;  // the graph changed: the next optimal transitions are recomputed
    }
    if (!executed && any_null && !deadline.expired()) {
      ++result.retry_graphs;
      timed(result.graph_seconds, [&] { planner.retry(); });
    }
  }
  result.status = planner.status();
  result.time_limit_reached =
      result.status == NetworkStatus::kRunning && !result.memory_limit_reached;
  result.depth = planner.network().depth();
  return result;
}

}  // namespace tamp::idan
