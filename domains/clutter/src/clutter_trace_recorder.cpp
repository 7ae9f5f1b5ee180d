#include "tamp/domains/clutter/clutter_trace_recorder.h"

#include <algorithm>
#include <sstream>

#include "tamp/domains/clutter/geometric_clutter_instance.h"
#include "tamp/domains/clutter/geometric_clutter_world.h"
#include "tamp/domains/geometry_trace.h"
#include "tamp/domains/run_status.h"
#include "tamp/geometry/simulation/simulator.h"
#include "tamp/idan/dot_export.h"
#include "tamp/pddl/ground_task.h"

namespace tamp::domains::clutter {
namespace {

TracePose poseAt(double x, double y, double z) {
  return {{x, y, z}, {1.0, 0.0, 0.0, 0.0}};
}

std::vector<std::string> roles(const ClutterInstance& instance) {
  std::vector<std::string> role(instance.objects.size(), "other");
  for (ObjectId o = 0; o < instance.objects.size(); ++o)
    if (instance.objects[o].large) role[o] = "large";
  for (ObjectId o : blockingSet(instance, instance.target)) role[o] = "blocking";
  role[instance.target] = "target";
  return role;
}

TracePose symbolicPose(const ClutterObject& o) {
  return poseAt(o.x, o.y, kSymbolicObjectHeight / 2);
}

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

}  // namespace

TraceScene traceSceneOf(const ClutterProblem& problem) {
  TraceScene scene;
  scene.world = std::string(toString(problem.world));
  const ClutterInstance& instance = problem.instance;
  const std::vector<std::string> role = roles(instance);
  if (problem.scene) {
    const GeometricClutterScene& g = *problem.scene;
    TraceRobot robot;
    robot.name = g.robot->name();
    robot.base = tracePose(g.robot_base);
    for (int v = 0; v < g.robot->variableCount(); ++v)
      robot.variables.push_back(g.robot->variableName(v));
    robot.start.assign(g.robot_state.data(), g.robot_state.data() + g.robot_state.size());
    for (const geometry::Agent& a : g.robot->agents()) robot.agents.push_back(a.spec.name);
    scene.robots.push_back(std::move(robot));
    TraceScene bodies = domains::traceSceneOf(g.scene);
    scene.fixed = std::move(bodies.fixed);
    scene.objects = std::move(bodies.objects);
    scene.regions = std::move(bodies.regions);
    for (std::size_t i = 0; i < scene.objects.size() && i < role.size(); ++i)
      scene.objects[i].role = role[i];
    return scene;
  }
  // The symbolic table: x to the robot's right, y away from it, the top at z = 0.
  TraceBody table;
  table.name = "table";
  table.shape.size = {instance.table_width, instance.table_depth, 0.02};
  table.pose = poseAt(0.0, instance.table_depth / 2, -0.01);
  table.role = "fixed";
  scene.fixed.push_back(table);
  for (ObjectId o = 0; o < instance.objects.size(); ++o) {
    const ClutterObject& obj = instance.objects[o];
    TraceBody body;
    body.name = obj.name;
    if (obj.box) {
      body.shape.size = {2 * obj.radius, 2 * obj.radius, kSymbolicObjectHeight};
    } else {
      body.shape.type = "cylinder";
      body.shape.radius = obj.radius;
      body.shape.length = kSymbolicObjectHeight;
    }
    body.pose = symbolicPose(obj);
    body.role = role[o];
    scene.objects.push_back(std::move(body));
  }
  // The arms at the near edge, a quarter of the width from the middle (clutter_instance.cpp).
  scene.arm_bases = {{"left_arm", {-0.25 * instance.table_width, 0.0}},
                     {"right_arm", {0.25 * instance.table_width, 0.0}}};
  return scene;
}

ClutterTraceRecorder::ClutterTraceRecorder(const ClutterProblem& problem) : problem_(problem) {
  trace_.scene = traceSceneOf(problem);
}

void ClutterTraceRecorder::afterWaypoint(const geometry::Simulator& sim) {
  TraceWaypoint w;
  w.q.assign(sim.robotState().data(), sim.robotState().data() + sim.robotState().size());
  for (const geometry::ObjectState& s : sim.objectStates())
    if (s.location == geometry::ObjectLocation::InGripper)
      w.held.push_back({s.name, s.support, tracePose(s.pose)});
  pending_.push_back(std::move(w));
}

void ClutterTraceRecorder::afterExecution(const ClutterWorld& world, const Primitive& p,
                                          bool succeeded) {
  const ClutterInstance& instance = problem_.instance;
  TraceStep step;
  step.kind = toString(p.kind);
  step.agent = toString(p.arm);
  step.object = instance.objects[p.object].name;
  step.succeeded = succeeded;
  step.depth = depth_;
  step.path = std::move(pending_);
  pending_.clear();
  const auto* geometric = dynamic_cast<const GeometricClutterWorld*>(&world);
  std::vector<geometry::ObjectState> simulated;
  if (geometric) simulated = geometric->simulator().objectStates();
  for (ObjectId o = 0; o < instance.objects.size(); ++o) {
    TraceObjectState s{instance.objects[o].name, toString(world.state().location(o)),
                       symbolicPose(instance.objects[o])};
    if (o < simulated.size() && simulated[o].name == s.name) s.pose = tracePose(simulated[o].pose);
    step.after.push_back(std::move(s));
  }
  trace_.steps.push_back(std::move(step));
}

void ClutterTraceRecorder::afterTransition(const idan::AugmentedGraph& graph, idan::ArcId arc,
                                           const idan::TransitionResult& result) {
  // The interface executes inside the request: the steps since the last request are this
  // transition's, and the events belong before the first of them.
  const std::size_t number = graph.index() + 1;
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
  trace_.events.push_back(std::move(e));
  for (std::size_t i = transition_start_; i < trace_.steps.size(); ++i)
    trace_.steps[i].depth = number;
  transition_start_ = trace_.steps.size();
}

void ClutterTraceRecorder::atNetworkEnd(const idan::GraphNetwork& network) {
  const auto finished = network.finishedGraphs();
  for (std::size_t i = 0; i < finished.size(); ++i) {
    TraceEvent e;
    e.type = "graph_finished";
    e.graph = i + 1;
    e.configuration = static_cast<std::int64_t>(finished[i].configuration);
    e.result = std::string(idan::toString(finished[i].outcome));
    // Before the next graph's first event (or at the end).
    const auto at = std::find_if(trace_.events.begin(), trace_.events.end(),
                                 [&](const TraceEvent& x) { return x.graph > i + 1; });
    e.before_step = at == trace_.events.end() ? trace_.steps.size() : at->before_step;
    trace_.events.insert(at, std::move(e));
  }
  std::ostringstream dot;
  idan::writeNetworkDot(dot, network);
  trace_.network_dot = dot.str();
}

void ClutterTraceRecorder::onPlan(const pddl::GroundTask& task, const std::vector<int>& plan) {
  ++depth_;
  TraceEvent e;
  e.type = "plan";
  e.graph = depth_;
  e.before_step = trace_.steps.size();
  for (int op : plan) e.actions.push_back(task.op(op).name);
  trace_.events.push_back(std::move(e));
}

RunTrace ClutterTraceRecorder::finish(const RunRecord& record) {
  trace_.domain = record.domain;
  trace_.planner = record.planner;
  trace_.world = std::string(toString(record.world));
  trace_.objects = record.objects;
  trace_.seed = record.seed;
  trace_.status = std::string(toString(record.status));
  trace_.depth = record.depth;
  return trace_;
}

}  // namespace tamp::domains::clutter
