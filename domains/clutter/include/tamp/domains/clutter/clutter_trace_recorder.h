#pragma once
// Records a clutter run as a RunTrace (run_trace.h): the problem's scene (the geometric scene
// with its Baxter, or the symbolic table with nominal object heights), each execution with the
// states its paths commanded and every object after it, and the planner's events. Give it to
// ClutterRunConfig::observer, run, then finish() with the run's record.

#include <cstddef>
#include <vector>

#include "tamp/domains/clutter/clutter_problem.h"
#include "tamp/domains/clutter/clutter_run_observer.h"
#include "tamp/domains/run_record.h"
#include "tamp/domains/run_trace.h"

namespace tamp::domains::clutter {

/// Height given to the symbolic world's objects, which have none (pictures and replay only).
inline constexpr double kSymbolicObjectHeight = 0.12;

class ClutterTraceRecorder final : public ClutterRunObserver {
 public:
  /// `problem` must outlive the recorder.
  explicit ClutterTraceRecorder(const ClutterProblem& problem);

  void afterExecution(const ClutterWorld& world, const Primitive& p, bool succeeded) override;
  void afterWaypoint(const geometry::Simulator& sim) override;
  void afterTransition(const idan::AugmentedGraph& graph, idan::ArcId arc,
                       const idan::TransitionResult& result) override;
  void atNetworkEnd(const idan::GraphNetwork& network) override;
  void onPlan(const pddl::GroundTask& task, const std::vector<int>& plan) override;

  /// The trace, with the run's identity and outcome from `record`.
  RunTrace finish(const RunRecord& record);

 private:
  const ClutterProblem& problem_;
  RunTrace trace_;
  std::vector<TraceWaypoint> pending_;  // states commanded since the last execution ended
  std::size_t depth_ = 0;               // graph (1-based) or plan number now
  std::size_t transition_start_ = 0;    // steps before the transition being answered
};

/// The scene of `problem` as a trace has it, with object roles (target, blocking, large, other).
TraceScene traceSceneOf(const ClutterProblem& problem);

}  // namespace tamp::domains::clutter
