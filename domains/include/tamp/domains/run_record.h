#pragma once
// One run of a planner on a problem, as one JSON line (docs/run_records.md). Every field is
// always written, so every record has the same columns.

#include <cstdint>
#include <map>
#include <nlohmann/json.hpp>
#include <ostream>
#include <string>
#include <vector>

#include "tamp/domains/run_status.h"
#include "tamp/domains/world_kind.h"

namespace tamp::domains {

/// The motion level of one agent of a run (an arm): what "agents" lists in a record.
struct AgentMotionFigures {
  std::string agent;
  double mp_time_s = 0;
  std::size_t mp_attempts = 0, executions = 0;
};

struct RunRecord {
  std::string domain;
  std::string planner;
  std::map<std::string, std::string> planner_options;
  WorldKind world = WorldKind::kSymbolic;
  std::size_t objects = 0;
  std::uint64_t seed = 0;
  bool failures = false;
  RunStatus status = RunStatus::kSolved;
  std::size_t depth = 0;  ///< TMP-IDAN's network depth d (0 for PDDL: see plans)
  std::size_t plans = 0;  ///< PDDL: problems solved, the first plan and every replan (0: IDAN)
  std::size_t retry_graphs = 0;
  /// TP = core + KB for both planners (docs/run_records.md); set by finishTaskPlanning().
  double tp_time_s = 0, tp_core_s = 0, tp_graph_s = 0, tp_search_s = 0, tp_grounding_s = 0;
  std::size_t replans = 0;
  double kb_time_s = 0;  ///< every knowledge-base query the planner's loop makes
  double mp_time_s = 0;
  /// Failed motion queries by cause (geometric clutter world); empty where not counted.
  std::map<std::string, std::size_t> mp_failures;
  std::size_t mp_attempts = 0, executions = 0, execution_failures = 0;
  std::size_t objects_rearranged = 0, blocking_set_size = 0;
  std::size_t states_expanded = 0, states_generated = 0;  ///< PDDL (0 for TMP-IDAN)
  std::size_t states_registered = 0;                      ///< PDDL: over all plans
  std::int64_t reachable_states = -1;   ///< of the first ground task; -1: not counted
  std::size_t hyperarcs_evaluated = 0;  ///< TMP-IDAN: transitions asked for
  std::string error;                    ///< what ended an internal_error run
  double peak_memory_mb = 0, wall_time_s = 0;
  /// What the knowledge base learned from the motion level (clutter_knowledge_base.h): blocking
  /// edges added, failed queries counted against an arm; and the target's blocking set over the
  /// final relation, counting objects already removed (the blocking set it identified in all).
  std::size_t learned_blockers = 0, no_motion_noted = 0, blocking_set_known = 0;
  std::size_t dropped_blockers = 0;  ///< blocking edges the geometry contradicted
  /// Per agent, where a world counts them so (the geometric Hanoi world's arms); empty elsewhere.
  std::vector<AgentMotionFigures> agents;
  /// A domain's own columns (kitchen's diners, multi_clutter's robots...), written after the
  /// common ones, so `tamp run` and `tamp compare` write the same line; an object, or null.
  nlohmann::ordered_json domain_fields;
};

/// `git describe` of the source tree at the last build (cmake/WriteCodeVersion.cmake).
const char* codeVersion();
/// Peak resident memory of this process so far, in MB.
double peakMemoryMb();

/// tp_core_s = the planner's own parts (AND/OR graph + graph-net search; writing, parsing,
/// grounding and search less the knowledge-base reads), tp_time_s = core + kb_time_s.
void finishTaskPlanning(RunRecord& record);

/// Writes `record` as one JSON object and a newline.
void writeJsonLine(std::ostream& out, const RunRecord& record);

}  // namespace tamp::domains
