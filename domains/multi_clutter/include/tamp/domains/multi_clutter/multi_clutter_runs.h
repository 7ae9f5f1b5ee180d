#pragma once
// One run of a planner on a multi_clutter instance, in the symbolic world or the geometric one
// (geometric_multi_clutter_world.h: two Pandas in Bullet, OMPL), with its allocation and
// per-robot figures beside the usual RunRecord (docs/run_records.md, "multi_clutter").
//
// TMP-IDAN (paper 5.2): the targets are allotted by the utility of task_allocator.h over the
// obstacle sets O_{r,t}, decomposed into pick-and-place sub-tasks (task_decomposition.h), and
// each robot runs idan's runTmpIdan with its own graph network on one task at a time, taking its
// next task only after finishing the current one. Execution is sequential, in allocation order
// (the order the inter-robot double counting assumes), one robot moving at a time; in the
// geometric world each robot plans around the other as it stands.
//
// PDDL: baseline_pddl's runPddlTamp, either on the joint two-robot problem (allocation emerges
// from the search; the record's allocation says who retrieved what), or, `+alloc`, allotting with
// the same utility and solving one problem per robot and task in allocation order.

#include <cstdint>
#include <optional>
#include <ostream>
#include <string>
#include <vector>

#include "tamp/common/deadline.h"
#include "tamp/domains/clutter/clutter_failures.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/multi_clutter/multi_clutter_instance.h"
#include "tamp/domains/multi_clutter/multi_clutter_state.h"
#include "tamp/domains/multi_clutter/multi_clutter_world.h"
#include "tamp/domains/run_observer.h"
#include "tamp/domains/run_record.h"
#include "tamp/domains/world_kind.h"
#include "tamp/idan/task_allocator.h"

namespace tamp::domains::multi_clutter {

struct MultiClutterRunConfig {
  MultiClutterSceneOptions scene;
  WorldKind world = WorldKind::kSymbolic;
  std::string robots_dir;            ///< geometric: folder with panda.urdf; empty: the project's
  double motion_time_limit_s = 1.0;  ///< geometric: s per OMPL attempt
  /// geometric: the simulator's steady contacts (GeometricMultiClutterWorldOptions); off only
  /// to compare with Bullet's defaults.
  bool steady_contacts = true;
  /// geometric: the targets' grasp angles of 5.2.1 planned with the Pandas' motion planner
  /// (geometric_grasp_angles.h), as the paper does; false: the plane's 60-degree model, as the
  /// symbolic world (to compare the two on the same scenes).
  bool plan_grasp_angles = true;
  bool failures = false;
  clutter::FailureModel failure_model = clutter::FailureModel::experiments();
  int candidates = 2;                ///< candidate motions per transition
  std::size_t depth_limit = 10'000;  ///< per network (TMP-IDAN); replans (PDDL)
  double time_limit_s = 60.0;        ///< task planning of the whole run, both robots; <= 0: none
  std::string graph_spec;            ///< default: the domain's multi_clutter.graph.yaml
  /// Everything the run does stops here (status time_limit); default: never.
  Deadline deadline;
  /// Resident memory at which the run stops (status memory_limit); 0: none.
  std::size_t memory_bytes = 0;
  /// Told the run's events (run traces), the networks named "robot: target"; null: none.
  RunObserver* observer = nullptr;
  /// PDDL runs: every problem text the loop writes is appended here; null: none.
  std::vector<std::string>* problems_written = nullptr;
};

/// A PDDL planner name for multi_clutter: a clutter PDDL planner name without encoding or `+rel`
/// ("astar-ff", "gbfs-lmcut", "lama", ...), optionally followed by `+alloc`.
struct MultiClutterPddlPlanner {
  clutter::PddlPlannerConfig pddl;
  bool allocate = false;  ///< allocate by utility, then one problem per robot and task
  std::string name() const;
};
std::optional<MultiClutterPddlPlanner> parseMultiClutterPddlPlanner(const std::string& name);

struct RobotFigures {
  std::string robot;
  std::vector<ObjectId> tasks;  ///< targets allotted (TMP-IDAN, +alloc) or retrieved (joint)
  std::size_t depth = 0;        ///< TMP-IDAN: graphs over its networks
  std::size_t retry_graphs = 0;
  double tp_time_s = 0, tp_graph_s = 0, tp_search_s = 0, tp_grounding_s = 0, kb_time_s = 0;
  double mp_time_s = 0;
  std::size_t mp_attempts = 0, executions = 0, execution_failures = 0;
  std::size_t objects_rearranged = 0;  ///< non-targets it took off the table
  std::size_t targets_retrieved = 0;
  std::size_t subtasks_planned = 0;  ///< sub-tasks of its tasks' decomposition
};

/// What the geometric world checked in the simulator during a run.
struct GeometricChecks {
  std::size_t robot_contacts = 0;         ///< robot states at which the two robots touched
  std::string first_contact;              ///< the first such pair, "link touches link"
  std::vector<std::string> lost;          ///< objects not where the state has them at some point
  std::size_t grasps_without_way_in = 0;  ///< in-the-loop grasp queries without one
};

struct MultiClutterRun {
  RunRecord record;
  std::optional<GeometricChecks> geometric;  ///< geometric world only
  std::size_t targets = 0;
  /// The utility allocation (TMP-IDAN and +alloc); nothing for the joint PDDL problem.
  std::optional<idan::Allocation> allocation;
  /// subtasks[t]: planned pick-and-place sub-tasks of task t (utility allocation only).
  std::vector<std::size_t> subtasks;
  std::vector<RobotFigures> robots;
  /// Tasks another robot took over when the allotted one found no feasible transition.
  std::size_t tasks_taken_over = 0;
  /// Times a task no robot found a feasible transition for waited behind the other tasks, to be
  /// tried again after them.
  std::size_t tasks_waited = 0;
  /// Sub-tasks of clearing for another robot (paper 5.2.3: a task's pick-and-place sub-tasks
  /// may be divided among the robots): when no robot found a feasible transition for a task, a
  /// robot asked to take off the table an object another robot needed and has no way in to;
  /// `cleared_for_others` of them took it off.
  std::size_t clearing_subtasks = 0;
  std::size_t cleared_for_others = 0;
  /// Primitives believed without motion after ExecutionFailures::kTries executions found none
  /// (MultiClutterKnowledgeBase::executionFailed).
  std::size_t learned_from_executions = 0;
  /// retrieved_by[t]: the robot holding or having retrieved target t at the end.
  std::vector<std::optional<RobotId>> retrieved_by;
  std::vector<Location> final_locations;
};

/// The instance of a run configuration.
MultiClutterInstance makeMultiClutterInstance(const MultiClutterRunConfig& config);
std::string defaultMultiClutterGraphSpec();

MultiClutterRun runMultiClutterIdan(const MultiClutterInstance& instance,
                                    const MultiClutterRunConfig& config);
MultiClutterRun runMultiClutterPddl(const MultiClutterInstance& instance,
                                    const MultiClutterRunConfig& config,
                                    const MultiClutterPddlPlanner& planner);
/// The same runs on a world and motion level of the caller's (one the configuration's world kind
/// does not build, such as a test's scripted one); `config.world` only names it in the record.
MultiClutterRun runMultiClutterIdan(const MultiClutterInstance& instance,
                                    const MultiClutterRunConfig& config, MultiClutterWorld& world,
                                    MultiClutterMotionPlanner& motion);
MultiClutterRun runMultiClutterPddl(const MultiClutterInstance& instance,
                                    const MultiClutterRunConfig& config,
                                    const MultiClutterPddlPlanner& planner,
                                    MultiClutterWorld& world, MultiClutterMotionPlanner& motion);

/// The run's RunRecord with multi_clutter's columns in its domain_fields: `targets`,
/// `allocation`, `robots` and, geometric world, `geometric_checks` (docs/run_records.md), written
/// after every common column.
RunRecord recordOf(const MultiClutterRun& run, const MultiClutterInstance& instance);
/// recordOf(run, instance) as one JSON line.
void writeJsonLine(std::ostream& out, const MultiClutterRun& run,
                   const MultiClutterInstance& instance);

}  // namespace tamp::domains::multi_clutter
