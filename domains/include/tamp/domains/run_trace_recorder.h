#pragma once
// Records any domain's run as a RunTrace (run_trace.h). The domain supplies its scene (at
// construction) and its executed primitives (RunObserver::afterExecution, with the robot states
// of a geometric execution before it); the recorder adds the path and the graph or plan each step
// ran in, and the planners' events. Give it to the run configuration's observer, run, then
// finish() with the run's record.

#include <cstddef>
#include <map>
#include <vector>

#include "tamp/domains/run_observer.h"
#include "tamp/domains/run_record.h"
#include "tamp/domains/run_trace.h"

namespace tamp::domains {

class RunTraceRecorder final : public RunObserver {
 public:
  explicit RunTraceRecorder(TraceScene scene);

  void afterExecution(TraceStep step) override;
  void afterWaypoint(TraceWaypoint waypoint) override;
  void afterTransition(const idan::AugmentedGraph& graph, idan::ArcId arc,
                       const idan::TransitionResult& result) override;
  void atNetworkEnd(const idan::GraphNetwork& network, const std::string& name) override;
  void onPlan(const pddl::GroundTask& task, const std::vector<int>& plan) override;

  /// The trace, with the run's identity and outcome from `record`.
  RunTrace finish(const RunRecord& record) const;

 private:
  RunTrace trace_;
  std::vector<TraceWaypoint> pending_;     // states commanded since the last execution ended
  std::map<std::string, TracePose> rest_;  // every object's pose after the last execution
  std::size_t depth_ = 0;                  // graph (1-based, over the networks) or plan now
  std::size_t graph_offset_ = 0;           // graphs of the networks that ended
  std::size_t transition_start_ = 0;       // steps before the transition being answered
};

}  // namespace tamp::domains
