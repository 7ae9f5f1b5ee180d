#pragma once
// What a clutter run tells an observer while it runs (run traces, clutter_trace_recorder.h):
// executions, the states a geometric execution commands, TMP-IDAN's transitions and network,
// the PDDL loop's plans. Every call has an empty default, so an observer takes what it needs.
// Observing changes nothing in the run.

#include <vector>

#include "tamp/domains/clutter/clutter_world.h"
#include "tamp/idan/graph_network.h"
#include "tamp/idan/tmp_interface.h"

namespace tamp::geometry {
class Simulator;
}
namespace tamp::pddl {
class GroundTask;
}

namespace tamp::domains::clutter {

class ClutterRunObserver {
 public:
  virtual ~ClutterRunObserver() = default;
  /// After every execution, with the world that executed it.
  virtual void afterExecution(const ClutterWorld& /*world*/, const Primitive& /*p*/,
                              bool /*succeeded*/) {}
  /// Geometric world: the robot reached one state of a commanded path.
  virtual void afterWaypoint(const geometry::Simulator& /*sim*/) {}
  /// TMP-IDAN: the interface answered a transition of the live graph.
  virtual void afterTransition(const idan::AugmentedGraph& /*graph*/, idan::ArcId /*arc*/,
                               const idan::TransitionResult& /*result*/) {}
  /// TMP-IDAN: the network when the loop ended.
  virtual void atNetworkEnd(const idan::GraphNetwork& /*network*/) {}
  /// PDDL: the loop found `plan` (operator indices of `task`) and starts executing it.
  virtual void onPlan(const pddl::GroundTask& /*task*/, const std::vector<int>& /*plan*/) {}
};

}  // namespace tamp::domains::clutter
