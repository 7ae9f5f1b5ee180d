#pragma once
// One run of a planner on a Tower of Hanoi problem, turned into a RunRecord: n disks on rod 1 to
// be moved to rod 3, in the symbolic world whose reach and blocking are derived from the
// standard geometric scene (hanoi_geometry.h). TMP-IDAN runs through idan's runTmpIdan on the
// domain's graph spec with a move policy, the PDDL baseline through baseline_pddl's runPddlTamp on
// the two-arm encoding; both on one world, motion planner and knowledge base. In the record,
// `objects` is the number of disks and `objects_rearranged` the number of moves made.

#include <cstdint>
#include <functional>
#include <string>

#include "tamp/common/deadline.h"
#include "tamp/domains/clutter/clutter_runs.h"
#include "tamp/domains/hanoi/hanoi_geometry.h"
#include "tamp/domains/hanoi/hanoi_move_policy.h"
#include "tamp/domains/hanoi/symbolic_hanoi_world.h"
#include "tamp/domains/run_observer.h"
#include "tamp/domains/run_record.h"
#include "tamp/domains/world_kind.h"
#include "tamp/idan/replaying_reset.h"

namespace tamp::domains::hanoi {

/// Called after every execution with the world after it (tests check invariants there).
using HanoiExecutionObserver = std::function<void(const HanoiWorld& world, const Primitive& p)>;

struct HanoiRunConfig {
  int disks = 3;
  /// The geometric world's OMPL and IK seeds; the symbolic world has nothing random.
  std::uint64_t seed = 1;
  /// symbolic: the derived facts; geometric: Bullet, OMPL and the skills (geometric_hanoi_world.h).
  WorldKind world = WorldKind::kSymbolic;
  double motion_time_limit_s = 1.0;  ///< geometric: s per OMPL attempt
  int start_rod = 0, goal_rod = 2;
  MovePolicy policy = MovePolicy::kLookahead;  ///< TMP-IDAN's move costs
  /// TMP-IDAN: how each next graph is made (idan/replaying_reset.h).
  idan::NetworkReset network_reset = idan::NetworkReset::kInPlace;
  std::size_t depth_limit = 100'000;
  double time_limit_s = 60.0;  ///< TMP-IDAN's task planning for the run; <= 0: none
  std::string graph_spec;      ///< default: the domain's hanoi.graph.yaml
  /// Everything the run does stops here (status time_limit); default: never.
  Deadline deadline;
  /// Resident memory at which the run stops (status memory_limit); 0: none.
  std::size_t memory_bytes = 0;
  std::string scene = "standard";  ///< HanoiScene::named; its facts are derived for `disks`
  /// The seeded failure model (hanoi_failures.h: the experiments' rates, grasp 0.3, place and
  /// hand-over 0.1) in either world; the same draws for both planners.
  bool failures = false;
  /// symbolic: executions made to fail (tests); empty: none. The geometric world, and the
  /// failure model, refuse one.
  HanoiExecutionFault fault;
  HanoiExecutionObserver after_execution;
  RunObserver* observer = nullptr;  ///< told the run's events (run traces); null: none
};

std::string defaultHanoiGraphSpec();

/// TMP-IDAN (Workflow 1) with the config's move policy.
RunRecord runHanoiIdan(const HanoiRunConfig& config, HanoiState* final_state = nullptr);
/// The PDDL baseline's loop on hanoi-arms (planner.encoding must be the default: hanoi has one
/// two-arm encoding; relevant_only has no meaning here and is refused). Throws
/// std::invalid_argument for those.
RunRecord runHanoiPddl(const HanoiRunConfig& config, const clutter::PddlPlannerConfig& planner,
                       HanoiState* final_state = nullptr);

}  // namespace tamp::domains::hanoi
