#include "tamp/domains/run_trace_recorder.h"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "tamp/domains/run_status.h"
#include "tamp/idan/dot_export.h"
#include "tamp/pddl/ground_task.h"

namespace tamp::domains {
namespace {

const char* resultName(idan::TransitionResult::Kind kind) {
  switch (kind) {
    case idan::TransitionResult::Kind::kExecuted:
      return "executed";
    case idan::TransitionResult::Kind::kNoMotion:
      return "no_motion";
    case idan::TransitionResult::Kind::kAllExecutionsFailed:
      return "all_failed";
  }
  return "unknown";
}

// Whether an object stands where it rested: within a millimetre and about a twentieth of a
// degree. The simulator's settling leaves smaller drifts on objects nothing touched.
bool atRest(const TracePose& a, const TracePose& b) {
  const double d = std::hypot(a.xyz[0] - b.xyz[0], a.xyz[1] - b.xyz[1], a.xyz[2] - b.xyz[2]);
  const double dot = std::abs(a.quat[0] * b.quat[0] + a.quat[1] * b.quat[1] +
                              a.quat[2] * b.quat[2] + a.quat[3] * b.quat[3]);
  return d < 1e-3 && dot > 1.0 - 1e-6;
}

}  // namespace

RunTraceRecorder::RunTraceRecorder(TraceScene scene) {
  trace_.scene = std::move(scene);
  for (const TraceBody& o : trace_.scene.objects) rest_[o.name] = o.pose;
}

void RunTraceRecorder::afterWaypoint(TraceWaypoint waypoint) {
  std::erase_if(waypoint.moved, [&](const TraceMoved& m) {
    const auto it = rest_.find(m.name);
    return it != rest_.end() && atRest(m.pose, it->second);
  });
  pending_.push_back(std::move(waypoint));
}

void RunTraceRecorder::afterExecution(TraceStep step) {
  step.depth = depth_;
  step.path = std::move(pending_);
  pending_.clear();
  for (const TraceObjectState& s : step.after) rest_[s.name] = s.pose;
  trace_.steps.push_back(std::move(step));
}

void RunTraceRecorder::afterTransition(const idan::AugmentedGraph& graph, idan::ArcId arc,
                                       const idan::TransitionResult& result) {
  // The interface executes inside the request: the steps since the last request are this
  // transition's, and the events belong before the first of them.
  const std::size_t number = graph_offset_ + graph.index() + 1;
  while (depth_ < number) {
    ++depth_;
    TraceEvent created;
    created.type = "graph_created";
    created.before_step = transition_start_;
    created.graph = depth_;
    if (depth_ == number) created.configuration = static_cast<std::int64_t>(graph.configuration());
    trace_.events.push_back(std::move(created));
  }
  TraceEvent e;
  e.type = "transition";
  e.before_step = transition_start_;
  e.graph = number;
  e.arc = graph.graph().arc(arc).name;
  for (const idan::Action& a : graph.graph().arc(arc).actions)
    e.actions.push_back(a.name + " [" + a.role + "]");
  e.result = resultName(result.kind);
  e.grounded = result.grounded;
  e.note = result.note;
  trace_.events.push_back(std::move(e));
  for (std::size_t i = transition_start_; i < trace_.steps.size(); ++i)
    trace_.steps[i].depth = number;
  transition_start_ = trace_.steps.size();
}

void RunTraceRecorder::atNetworkEnd(const idan::GraphNetwork& network, const std::string& name) {
  const auto finished = network.finishedGraphs();
  for (std::size_t i = 0; i < finished.size(); ++i) {
    const std::size_t number = graph_offset_ + i + 1;
    TraceEvent e;
    e.type = "graph_finished";
    e.graph = number;
    e.configuration = static_cast<std::int64_t>(finished[i].configuration);
    e.result = std::string(idan::toString(finished[i].outcome));
    // Before the next graph's first event (or at the end).
    const auto at = std::find_if(trace_.events.begin(), trace_.events.end(),
                                 [&](const TraceEvent& x) { return x.graph > number; });
    e.before_step = at == trace_.events.end() ? trace_.steps.size() : at->before_step;
    trace_.events.insert(at, std::move(e));
  }
  std::ostringstream dot;
  idan::writeNetworkDot(dot, network);
  trace_.networks.push_back({name, graph_offset_ + 1, dot.str()});
  // The next network's graphs are numbered on from this one's.
  graph_offset_ += network.depth();
  depth_ = std::max(depth_, graph_offset_);
  transition_start_ = trace_.steps.size();
}

void RunTraceRecorder::onPlan(const pddl::GroundTask& task, const std::vector<int>& plan) {
  ++depth_;
  TraceEvent e;
  e.type = "plan";
  e.graph = depth_;
  e.before_step = trace_.steps.size();
  for (int op : plan) e.actions.push_back(task.op(op).name);
  trace_.events.push_back(std::move(e));
}

RunTrace RunTraceRecorder::finish(const RunRecord& record) const {
  RunTrace t = trace_;
  t.domain = record.domain;
  t.planner = record.planner;
  t.world = std::string(toString(record.world));
  t.objects = record.objects;
  t.seed = record.seed;
  t.status = std::string(toString(record.status));
  t.depth = record.depth;
  return t;
}

}  // namespace tamp::domains
