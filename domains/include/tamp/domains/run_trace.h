#pragma once
// A run trace: what one run did, in time order, for pictures and the replay page (apps/render).
// The scene it was given (robots by URDF name and base pose, fixed bodies, objects with shapes,
// poses and roles, regions), every executed primitive with its agent, object, outcome and
// sampled joint-space path, the objects after each execution, and the planner's events
// (TMP-IDAN's graphs and transitions, the PDDL loop's plans). Domain independent: a domain's
// recorder fills it (clutter: clutter_trace_recorder.h). The JSON form is versioned and
// documented in docs/run_traces.md.

#include <array>
#include <cstdint>
#include <optional>
#include <stdexcept>
#include <string>
#include <vector>

namespace tamp::domains {

inline constexpr int kRunTraceVersion = 1;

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

/// Where an object is after an execution: its pose and its symbolic location (table, storage,
/// pushed_aside, left_hand, right_hand). The symbolic world has no poses off the table: `pose`
/// is then the last pose on it and `location` says where it went.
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

/// One commanded robot state of an executed path (all variables), with what the grippers hold
/// when the robot reached it.
struct TraceWaypoint {
  std::vector<double> q;
  std::vector<TraceHeld> held;
};

struct TraceStep {
  std::string kind;   ///< the domain's primitive: grasp, place_in_storage, hand_over, push, lift
  std::string agent;  ///< the arm that executes it (for a hand-over, the giving arm)
  std::string object;
  bool succeeded = false;
  std::size_t depth = 0;  ///< TMP-IDAN: the graph (1-based) it ran in; PDDL: the plan number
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
  std::size_t graph = 0;  ///< 1-based graph of the network, or the plan number
  std::int64_t configuration = -1;
  std::string arc;
  std::string result;  ///< transitions: executed, no_motion, all_failed; graphs: the outcome
  std::vector<std::string> actions;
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
  std::string network_dot;  ///< TMP-IDAN: the network (idan/dot_export.h) at the end
};

/// The trace as one JSON document (docs/run_traces.md).
std::string runTraceToJson(const RunTrace& trace);
/// Parses a trace; `source` names it in errors. Throws TraceError for text that is not a trace
/// of a version this build reads.
RunTrace runTraceFromJson(const std::string& text, const std::string& source);

}  // namespace tamp::domains
