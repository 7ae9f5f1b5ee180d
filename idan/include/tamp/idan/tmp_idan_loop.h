#pragma once
// The TMP-IDAN loop (paper Workflow 1): NAG, GFTS, FNOTS, and for each optimal transition a
// request to the TMP interface; Update with the new configuration; a transition whose actions
// cannot be grounded is marked infeasible (the search moves to the next cheapest); when every
// optimal transition came back NULL (no motion, or every execution failed) a retry graph is grown
// with the same configuration, so a motion failure deepens the network; a failure node grows the
// next graph; the loop ends when a success node is reached, nothing feasible is left, or the
// depth limit is hit, or when its task planning has used the time limit. Task-planning time is
// split as the paper's tables: the AND/OR graph module (NAG, Update, marking) and graph-net search
// (GFTS, FNOTS), plus the interface's knowledge-base grounding
// (TmpInterface::knowledgeBaseSeconds). The time limit holds their sum, as the PDDL loop's holds
// its writing, grounding and search: checked before every graph-net search and after it (a
// search that ends past the limit ends the run, as a PDDL search reaching its deadline does).
// The run's overall deadline (everything: also the interface's motion planning and execution) is
// checked at the same points and before every transition request; a memory limit, at the first
// of them.

#include <memory>

#include "tamp/common/deadline.h"
#include "tamp/idan/task_planner.h"
#include "tamp/idan/tmp_interface.h"

namespace tamp::idan {

struct TmpIdanOptions {
  std::size_t depth_limit = 10'000;
  double time_limit_s = 0.0;     ///< task planning over the whole run; <= 0: none
  Deadline deadline;             ///< the whole run's (tmp's work included); default: none
  std::size_t memory_bytes = 0;  ///< resident memory that ends the loop; 0: none
  NetworkReset reset = NetworkReset::kInPlace;  ///< how each next graph is made
};

struct TmpIdanResult {
  /// The network's status; kRunning when a limit ended the loop (time_limit_reached or
  /// memory_limit_reached).
  NetworkStatus status = NetworkStatus::kNotStarted;
  bool time_limit_reached = false;
  bool memory_limit_reached = false;  ///< the process's resident memory passed memory_bytes
  std::size_t depth = 0;
  std::size_t failure_graphs = 0;  ///< graphs that ended in a failure node
  std::size_t retry_graphs = 0;    ///< graphs that ended because every transition was NULL
  double graph_seconds = 0.0;      ///< AND/OR graph module: NAG, Update, infeasible marking
  double search_seconds = 0.0;     ///< graph-net search: GFTS and FNOTS
  std::size_t transitions_requested = 0;
  std::size_t no_motion = 0;
  std::size_t null_results = 0;
  std::size_t executed = 0;
};

/// Runs Workflow 1 with `planner` (not started yet) through `tmp` until the network is solved
/// or ends, task planning exceeds `time_limit_s` (<= 0: no limit), `deadline` passes or the
/// process's resident memory passes `memory_bytes` (0: no limit; read every 64 iterations); the
/// network stays in `planner` for inspection (summaries, DOT).
TmpIdanResult runTmpIdan(TaskPlanner& planner, TmpInterface& tmp, double time_limit_s = 0.0,
                         const Deadline& deadline = {}, std::size_t memory_bytes = 0);
/// The same with a planner made from `graph` and `options`.
TmpIdanResult runTmpIdan(std::shared_ptr<const AndOrGraph> graph, TmpInterface& tmp,
                         const TmpIdanOptions& options = {});

}  // namespace tamp::idan
