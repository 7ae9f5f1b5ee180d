#pragma once
// What a run tells an observer while it runs, in any domain (run traces: run_trace_recorder.h).
// The domain's part is its executed primitives, each as the trace step it is (kind, agent,
// object, outcome, every object after it) and, in a geometric world, the robot states its
// executions command; the planners' part is TMP-IDAN's transitions and networks and the PDDL
// loop's plans, the same for every domain (observed_tmp_interface.h, planObserver). Every call has
// an empty default, so an observer takes what it needs. Observing changes nothing in the run.

#include <functional>
#include <string>
#include <vector>

#include "tamp/domains/run_trace.h"
#include "tamp/idan/graph_network.h"
#include "tamp/idan/tmp_interface.h"

namespace tamp::pddl {
class GroundTask;
}

namespace tamp::domains {

class RunObserver {
 public:
  virtual ~RunObserver() = default;
  /// After every execution: the primitive, its outcome and every object after it (`path` and
  /// `depth` are the observer's to fill).
  virtual void afterExecution(TraceStep /*step*/) {}
  /// Geometric world: the robot reached one state of a commanded path. `moved` holds every
  /// object not held (the observer keeps those that moved).
  virtual void afterWaypoint(TraceWaypoint /*waypoint*/) {}
  /// TMP-IDAN: the interface answered a transition of the live graph.
  virtual void afterTransition(const idan::AugmentedGraph& /*graph*/, idan::ArcId /*arc*/,
                               const idan::TransitionResult& /*result*/) {}
  /// TMP-IDAN: a network when its loop ended; `name` says what it solved when a run grows
  /// several (multi-robot: one per robot and task), empty otherwise.
  virtual void atNetworkEnd(const idan::GraphNetwork& /*network*/, const std::string& /*name*/) {}
  /// PDDL: the loop found `plan` (operator indices of `task`) and starts executing it.
  virtual void onPlan(const pddl::GroundTask& /*task*/, const std::vector<int>& /*plan*/) {}
};

/// The PDDL loop's plan hook (pddl::PddlTampConfig::on_plan) telling `observer`; empty for null.
inline std::function<void(const pddl::GroundTask&, const std::vector<int>&)> planObserver(
    RunObserver* observer) {
  if (!observer) return {};
  return
      [observer](const pddl::GroundTask& t, const std::vector<int>& p) { observer->onPlan(t, p); };
}

}  // namespace tamp::domains
