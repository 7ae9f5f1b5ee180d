#pragma once
// `tamp run` and `tamp compare`: planners on domain problems, one run record (JSON line) each.

#include <cstdint>
#include <string>
#include <vector>

#include "tamp/domains/clutter/clutter_instance.h"
#include "tamp/domains/run_record.h"
#include "tamp/domains/world_kind.h"

namespace tamp::apps {

/// The largest --objects: symbolic instances (the generator is near-linear; a million objects
/// is far beyond where the PDDL baseline can ground), and geometric scenes (the paper's largest;
/// the scene generator cannot place more on its table).
inline constexpr std::size_t kMaxSymbolicObjects = 1'000'000;
inline constexpr std::size_t kMaxGeometricObjects = 64;

struct RunOptions {
  std::string domain = "clutter";
  std::string planner =
      "idan";  ///< idan, astar-<h>, gbfs-<h>, ucs; `@encoding` picks a PDDL encoding
  domains::WorldKind world = domains::WorldKind::kGeometric;
  std::size_t objects = 8;
  std::size_t targets = 2;  ///< multi_clutter: target objects (tasks)
  int radishes = -1;        ///< kitchen: radishes; < 0: one per diner
  std::uint64_t seed = 1;
  bool failures = false;
  int candidates = 2;
  std::string motion_planner = "rrt";  ///< geometric world: rrt (the paper's) or rrtconnect
  std::string hand_over = "in_air";    ///< geometric clutter: in_air (the paper's), or spot
  /// geometric clutter and multi_clutter's simulator contacts: bullet or steady; empty: the
  /// world's default
  std::string contacts;
  /// geometric multi_clutter: the targets' grasp angles planned (planned) or the plane's (plane)
  std::string grasp_angles = "planned";
  /// geometric clutter: whether the target has a grasp is a motion query (motion) or the
  /// blocking relation's verdict (relation)
  std::string target_grasp = "motion";
  /// geometric clutter generator: table area per object (m^2); 0: the fixed 0.36 x 0.9 m area
  double clutter_area = domains::clutter::kGeometricAreaPerObject;
  std::size_t depth_limit = 10'000;
  double time_limit_s = 60.0;
  /// Everything one run does, from generating its problem to its last execution; <= 0: none.
  double wall_time_limit_s = 0.0;
  /// Resident memory at which a run stops, e.g. "4G" (both planners' loops); empty: none.
  std::string memory_limit;
  bool count_states = false;  ///< PDDL: reachable states of the first ground task
  std::int64_t count_states_limit = 1'000'000;
  std::string out = "-";  ///< JSON Lines file (appended), or "-" for stdout
  /// hanoi: TMP-IDAN's move policy (schedule, oracle, uniform, lookahead); empty: lookahead.
  std::string policy;
  /// hanoi TMP-IDAN: how each next graph is made (in-place, replay-all); empty: in-place.
  std::string network_reset;
  std::string trace;  ///< run trace file to write (docs/run_traces.md); empty: none
  /// A hand-built geometric scene file (run only; replaces --objects, the seed still seeds the
  /// queries and failures); empty: the seeded generator.
  std::string scene;
  /// kitchen TMP-IDAN: the graph spec file to run (run only); empty: the domain's.
  std::string graph;
};
/// One run; exit code 0 when solved, 4 unsolved, 5 limit.
/// Adds the run's overall limits, where given, to its record's planner_options.
void recordRunLimits(const RunOptions& options, domains::RunRecord& record);
/// --memory-limit in bytes; 0: none.
std::size_t memoryBytes(const RunOptions& options);

int runRun(const RunOptions& options);

struct CompareOptions {
  RunOptions base;
  std::vector<std::size_t> objects{4, 8, 16, 32, 64};
  std::size_t seeds = 3;  ///< seeds 1..seeds
  std::vector<std::string> planners{"idan", "astar-ff", "astar-blind"};
  std::string shard = "1/1";  ///< k/n: this process runs every n-th run, starting at the k-th
  /// Each run in a child process (`tamp run`), killed after `isolate_timeout_s`: a crash or a
  /// hang costs that run (recorded internal_error / time_limit), not the sweep.
  bool isolate = false;
  double isolate_timeout_s = 0;  ///< 0: 10 x --time-limit + 60 s
  /// Skip the runs whose record is already in `base.out` (same domain, planner, world, objects,
  /// seed and failures): a stopped sweep goes on where it stopped.
  bool resume = false;
};
/// Every planner on every (size, seed), in one process so ratios come from one machine state
/// (unless isolated). Progress goes to stderr. Exit code 0 unless a run could not be made.
int runCompare(const CompareOptions& options);

}  // namespace tamp::apps
