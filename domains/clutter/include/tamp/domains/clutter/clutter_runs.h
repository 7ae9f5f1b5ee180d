#pragma once
// One run of a planner on a clutter problem, turned into a RunRecord. The problem, the failure
// model and its seed are the same for every planner: TMP-IDAN runs through idan's runTmpIdan,
// the PDDL baseline through baseline_pddl's runPddlTamp, both on one backend (clutter_backend.h)
// and one knowledge base.

#include <cstdint>
#include <optional>
#include <string>
#include <vector>

#include "tamp/domains/clutter/clutter_backend.h"
#include "tamp/domains/clutter/clutter_problem.h"
#include "tamp/domains/pddl_planner_config.h"
#include "tamp/domains/run_observer.h"
#include "tamp/domains/run_record.h"

namespace tamp::domains::clutter {

struct ClutterRunConfig {
  ClutterInstanceOptions instance;  ///< what runClutterIdan(config) generates
  bool failures = false;            ///< the execution-failure model on or off
  FailureModel failure_model = FailureModel::experiments();
  int candidates = 2;                  ///< candidate motions per transition (Workflow 1's P)
  std::string motion_planner = "RRT";  ///< the geometric world's OMPL planner (clutter_backend.h)
  /// The geometric world's hand-over: "in_air" (the dual-arm exchange) or "spot"
  /// (geometric_clutter_world.h).
  std::string hand_over = "in_air";
  /// The geometric world's simulated contacts: steady (GeometricWorldOptions::steady_contacts)
  /// or Bullet's defaults (`tamp run --contacts`).
  bool steady_contacts = false;
  /// Both loops: the motion planner, not the blocking relation, decides once per configuration
  /// whether the target has a grasp (target_grasp_query.h; the geometric world only). False: the
  /// relation decides (`tamp run --target-grasp relation`).
  bool target_by_motion = true;
  std::size_t depth_limit = 10'000;  ///< TMP-IDAN's network depth limit
  /// TMP-IDAN's task planning (graph + search + knowledge base) for the whole run, seconds;
  /// <= 0: none. The PDDL planner's is PddlPlannerConfig::time_limit_s (`tamp run --time-limit`
  /// sets both).
  double time_limit_s = 60.0;
  /// Everything the run does (task planning, motion planning, execution) stops at this point:
  /// the run ends with status time_limit. Default: never (`tamp run --wall-time-limit`).
  Deadline deadline;
  /// Resident memory at which the run stops (status memory_limit): the PDDL loop's grounding
  /// and searches, TMP-IDAN's loop every 64 iterations; 0: none.
  std::size_t memory_bytes = 0;
  /// PDDL runs: > 0 counts the reachable states of the first problem's ground task
  /// (pddl::countReachableStates) up to this many into RunRecord::reachable_states, after the
  /// run and outside every timing field; 0: not counted (-1 in the record).
  std::int64_t count_states_limit = 0;
  std::string graph_spec;             ///< clutter graph spec (default: the domain's)
  ExecutionObserver after_execution;  ///< called after every execution (tests); empty: none
  RunObserver* observer = nullptr;    ///< told the run's events (run traces); null: none
};

// The PDDL planner's configuration is domain-neutral (pddl_planner_config.h); clutter's callers
// name it here as before.
using domains::parsePddlPlannerName;
using domains::PddlPlannerConfig;

/// The PDDL baseline's TAMP loop (pddl::runPddlTamp) on `problem`, with the clutter problem
/// writer and action binding. Stores where every object ended in `final_locations` and the text
/// of every problem the loop wrote, in order, in `problems_written`, when given.
RunRecord runClutterPddl(const ClutterProblem& problem, const ClutterRunConfig& config,
                         const PddlPlannerConfig& planner,
                         std::vector<Location>* final_locations = nullptr,
                         std::vector<std::string>* problems_written = nullptr);

/// The domain's clutter graph spec.
std::string defaultClutterGraphSpec();

class ClutterKnowledgeBase;
/// The run record's fields that come from the knowledge base (blocking sets, what it learned).
void recordKnowledge(const ClutterKnowledgeBase& kb, RunRecord& record);

/// The backend options of a run configuration.
ClutterBackendOptions backendOptions(const ClutterRunConfig& config);
/// The record's planner options that say how the geometric world moved (the same for every
/// planner): its OMPL planner and its hand-over. Nothing for the symbolic world.
void recordGeometricOptions(const ClutterProblem& problem, const ClutterRunConfig& config,
                            RunRecord& record);

/// TMP-IDAN (Workflow 1) on `problem`. Stores where every object ended in `final_locations`
/// when given.
RunRecord runClutterIdan(const ClutterProblem& problem, const ClutterRunConfig& config,
                         std::vector<Location>* final_locations = nullptr);
/// The same on the symbolic instance generated from `config.instance`.
RunRecord runClutterIdan(const ClutterRunConfig& config,
                         std::vector<Location>* final_locations = nullptr);

}  // namespace tamp::domains::clutter
