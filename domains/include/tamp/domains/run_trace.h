#pragma once
// A run trace: what one run did, in time order, for pictures and the replay page (apps/render).
// The scene it was given (robots by URDF name and base pose, fixed bodies, objects with shapes,
// poses and roles, regions), every executed primitive with its agent, object, outcome and
// sampled joint-space path, the objects after each execution, and the planner's events
// (TMP-IDAN's graphs and transitions, the PDDL loop's plans). Domain independent: a run fills it
// through a RunTraceRecorder (run_trace_recorder.h), each domain supplying its scene and its
// executed primitives. The JSON form is versioned and documented in docs/run_traces.md.

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tamp::domains {

inline constexpr int kRunTraceVersion = 2;

/// A file that is not a run trace this build reads; the message names the file and the field.
class TraceError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// A rigid pose: position and unit quaternion (w, x, y, z), world frame.
struct TracePose {
  std::array<double, 3> xyz{0.0, 0.0, 0.0};
  std::array<double, 4> quat{1.0, 0.0, 0.0, 0.0};
};

/// A primitive shape centred on its pose (cylinders along local z), as scene files give it.
struct TraceShape {
  std::string type = "box";                   ///< box, cylinder, sphere or capsule
  std::array<double, 3> size{0.0, 0.0, 0.0};  ///< box: full extents
  double radius = 0.0, length = 0.0;          ///< cylinder, capsule, sphere
};

struct TraceBody {
  std::string name;
  TraceShape shape;
  TracePose pose;
  /// Objects: target, blocking (the target's blocking set at the start), large (push only) or
  /// other; fixed bodies: fixed.
  std::string role = "other";
};

/// A horizontal rectangle (storage, hand-over spot) centred on `pose`, extents along its x, y.
struct TraceRegion {
  std::string name;
  TracePose pose;
  std::array<double, 2> size{0.0, 0.0};
};

/// One collision shape of a robot link, in the link frame.
struct TraceLinkShape {
  TraceShape shape;
  TracePose origin;
};

struct TraceRobot {
  std::string name;  ///< the URDF's robot name (robots/<name>.urdf)
  TracePose base;
  std::vector<std::string> variables;  ///< joint names, in the order of every path state
  std::vector<double> start;           ///< the start configuration
  std::vector<std::string> agents;     ///< the arms (agents) of the robot, e.g. left_arm
};

struct TraceScene {
  std::string world;  ///< geometric or symbolic
  std::vector<TraceRobot> robots;
  std::vector<TraceBody> fixed;
  std::vector<TraceBody> objects;
  std::vector<TraceRegion> regions;
  /// Symbolic world: the arm bases in the table plane (no robot model); empty otherwise.
  std::vector<std::pair<std::string, std::array<double, 2>>> arm_bases;
};

/// Where an object is after an execution: its pose and its location in the domain's words
/// (clutter: table, storage, pushed_aside, left_hand, right_hand). Where a symbolic world has no
/// pose (off the table), `pose` is where the domain's pictures draw the object (a shelf beside
/// the table, above the arm that holds it).
struct TraceObjectState {
  std::string name;
  std::string location;
  TracePose pose;
};

/// A held object's pose at one state of a path.
struct TraceHeld {
  std::string name;
  std::string agent;
  TracePose pose;
};

/// An object not held, at its pose at one state of a path.
struct TraceMoved {
  std::string name;
  TracePose pose;
};

/// One commanded robot state of an executed path (all variables), with what the grippers hold
/// when the robot reached it, and the objects not held that are off their poses after the
/// previous execution (pushed or knocked by contact).
struct TraceWaypoint {
  std::vector<double> q;
  std::vector<TraceHeld> held;
  std::vector<TraceMoved> moved;
};

struct TraceStep {
  std::string kind;   ///< the domain's primitive (clutter: grasp, place_in_storage, push, ...)
  std::string agent;  ///< the arm or robot that executes it (for a hand-over, the giving arm)
  std::string object;
  bool succeeded = false;
  /// TMP-IDAN: the graph (1-based, counted on over the run's networks) it ran in; PDDL: the
  /// plan number.
  std::size_t depth = 0;
  std::vector<TraceWaypoint> path;      ///< geometric world only
  std::vector<TraceObjectState> after;  ///< every object after the execution
};

/// A planner event, before the step with index `before_step` (= steps executed so far).
/// TMP-IDAN: graph_created (graph, configuration), transition (graph, arc, actions, result:
/// executed, no_motion or all_failed), graph_finished (graph, outcome). PDDL: plan (number,
/// actions: the ground plan in order).
struct TraceEvent {
  std::string type;
  std::size_t before_step = 0;
  std::size_t graph = 0;  ///< 1-based graph (counted on over the networks), or the plan number
  std::int64_t configuration = -1;
  std::string arc;
  std::string result;  ///< transitions: executed, no_motion, all_failed; graphs: the outcome
  std::vector<std::string> actions;
  /// transitions: the primitives the TMP interface grounded the actions to, and its note (why
  /// there was no motion), when it says
  std::vector<std::string> grounded;
  std::string note;
};

/// One TMP-IDAN network at the end of the run (several in a multi-robot run: one per robot and
/// task, in the order they ran).
struct TraceNetwork {
  std::string name;  ///< what it solved (multi-robot: "robot1: o3"); empty for a single network
  std::size_t first_graph = 1;  ///< the run-wide number of its first graph
  std::string dot;              ///< Graphviz DOT (idan/dot_export.h)
};

struct RunTrace {
  int version = kRunTraceVersion;
  std::string domain, planner, world;
  std::size_t objects = 0;
  std::uint64_t seed = 0;
  std::string status;  ///< the run record's status (run_status.h)
  std::size_t depth = 0;
  TraceScene scene;
  std::vector<TraceStep> steps;
  std::vector<TraceEvent> events;
  std::vector<TraceNetwork> networks;  ///< TMP-IDAN's networks at the end; none for PDDL
};

/// The trace as one JSON document (docs/run_traces.md).
std::string runTraceToJson(const RunTrace& trace);
/// Parses a trace; `source` names it in errors. Throws TraceError for text that is not a trace
/// of a version this build reads.
RunTrace runTraceFromJson(const std::string& text, const std::string& source);

}  // namespace tamp::domains
