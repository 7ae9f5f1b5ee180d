#pragma once
// One run of a planner on a kitchen problem (paper 6.1.3) in the symbolic world, turned into a
// KitchenRun: the RunRecord every domain writes, and the kitchen's own figures (simulated time,
// the motion level per agent: right arm, left arm, base, as the paper's table). TMP-IDAN runs
// through idan's runTmpIdan on the domain's graph spec (one graph per serving), the PDDL baseline
// through baseline_pddl's runPddlTamp on kitchen.pddl; both on one world, motion planner and
// knowledge base. In the record, `objects` is the number of diners and `objects_rearranged` the
// number of times a radish left its initial pose.
#include <array>
#include <cstdint>
#include <functional>
#include <ostream>
#include <string>
#include <vector>

#include "tamp/common/deadline.h"
#include "tamp/domains/kitchen/kitchen_layout.h"
#include "tamp/domains/kitchen/symbolic_kitchen_world.h"
#include "tamp/domains/pddl_planner_config.h"
#include "tamp/domains/run_observer.h"
#include "tamp/domains/run_record.h"

namespace tamp::domains::kitchen {

/// Called after every execution with the world after it (tests check invariants there).
using KitchenExecutionObserver = std::function<void(const KitchenWorld& world, const Primitive& p)>;

struct KitchenRunConfig {
  /// symbolic (the layout), or geometric: the paper's problem only (2 diners, 2 radishes) on the
  /// PR2 in Bullet (geometric_kitchen_world.h).
  WorldKind world = WorldKind::kSymbolic;
  int diners = 2;
  int radishes = -1;       ///< < 0: KitchenLayout::defaultRadishes(diners)
  std::uint64_t seed = 1;  ///< the layout's generator (not used for the paper's problem)
  KitchenDurations durations;
  int motion_attempts = 3;           ///< geometric world: OMPL attempts per motion
  double motion_time_limit_s = 1.0;  ///< geometric world: seconds per attempt
  std::size_t depth_limit = 10'000;
  double time_limit_s = 60.0;  ///< TMP-IDAN's task planning for the run; <= 0: none
  std::string graph_spec;      ///< default: the domain's kitchen.graph.yaml
  KitchenExecutionObserver after_execution;
  RunObserver* observer = nullptr;  ///< told the run's events (run traces); null: none
  /// Everything the run does stops here (status time_limit); default: never.
  Deadline deadline;
  /// Resident memory at which the run stops (status memory_limit); 0: none.
  std::size_t memory_bytes = 0;
};

struct KitchenRun {
  RunRecord record;
  int diners = 0, radishes = 0;
  int cabbages_behind_radish = 0;
  double simulated_time_s = 0.0;               ///< the clock at the end: durations, not wall time
  std::array<AgentFigures, kAgents> agents{};  ///< motion level and executions by agent
  std::size_t non_geometric_executions = 0;    ///< wash, cook, wait
  int plates_set = 0;
  /// Geometric world: executions after which an item was not where the state has it (fallen,
  /// knocked off its place, or lost from a hand); 0 in the symbolic world.
  std::size_t executions_with_misplaced_items = 0;
  /// Geometric world: toppled items righted, and rightings tried (GeometricKitchenWorld).
  std::size_t rightings = 0, rightings_tried = 0;
  /// What the world shows short of the goal at the end (KitchenWorld::goalUnmet): empty when
  /// solved; why an unsolved run is not.
  std::vector<std::string> goal_unmet;
};

/// The paper's unfolded single step (one fixed order), the graph runs take by default.
std::string defaultKitchenGraphSpec();
/// The folded graph: the cabbage's and the glass's sequences in any order, the radish
/// sub-sequence once (repeated through the network).
std::string foldedKitchenGraphSpec();
/// The layout of a run configuration; throws std::invalid_argument for a bad size. The paper's
/// problem (2 diners, 2 radishes) has, in either world, the obstruction and the approach relation
/// of its geometric scene (geometricLayout); a larger one the offset rule (kitchen_layout.h).
KitchenLayout makeKitchenLayout(const KitchenRunConfig& config);

/// TMP-IDAN (Workflow 1) on the kitchen graph. Stores the final state when given.
KitchenRun runKitchenIdan(const KitchenRunConfig& config, KitchenState* final_state = nullptr);
/// The PDDL baseline's loop on kitchen.pddl (one encoding: no @encoding or +rel suffix; throws
/// std::invalid_argument for one).
KitchenRun runKitchenPddl(const KitchenRunConfig& config, const PddlPlannerConfig& planner,
                          KitchenState* final_state = nullptr);

/// The run's RunRecord with the kitchen's columns in its domain_fields: `diners`, `radishes`,
/// `cabbages_behind_radish`, `simulated_time_s`, `plates_set`, `non_geometric_executions`,
/// `executions_with_misplaced_items`, `goal_unmet` and `agents` (docs/kitchen.md), written after
/// every common column.
RunRecord recordOf(const KitchenRun& run);
/// recordOf(run) as one JSON line.
void writeJsonLine(std::ostream& out, const KitchenRun& run);

}  // namespace tamp::domains::kitchen
