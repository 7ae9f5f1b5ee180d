#pragma once
// The grounded PDDL baseline as a run names it: which search, heuristic and (for clutter) encoding,
// and its limits. Every domain's PDDL runs take one (clutter, hanoi, multi_clutter, kitchen); the
// encoding and relevance options mean something only for clutter's encodings
// (domains/clutter/pddl/), the other domains refuse anything but their defaults.

#include <cstddef>
#include <optional>
#include <string>

#include "tamp/common/deadline.h"
#include "tamp/pddl/pddl_tamp_loop.h"
#include "tamp/pddl/solve.h"

namespace tamp::domains {

class RunObserver;

struct PddlPlannerConfig {
  std::string search = "astar";     ///< a search of pddl::searchTable()
  std::string heuristic = "ff";     ///< a heuristic of pddl::heuristicTable()
  std::string encoding = "counts";  ///< clutter: conditional, counts or chain
  /// Clutter: write only the objects that matter (the target, its current blocking set, held
  /// objects) into each problem, instead of every object on the table: the knowledge base's
  /// geometric reasoning doing relevance analysis for the planner. Off: what a plain encoding gets.
  bool relevant_only = false;
  double time_limit_s = 60.0;  ///< task-planning time for the whole run
  std::size_t max_replans = 10'000;
  /// "astar-ff", "ucs", "astar-ff@chain+rel", ...: the planner's name in run records.
  std::string name() const;
  pddl::SolveConfig solveConfig() const { return {search, heuristic}; }
  /// Neither an "@encoding" nor a "+rel" suffix was given (what single-encoding domains take).
  bool plain() const { return encoding == PddlPlannerConfig{}.encoding && !relevant_only; }
  /// The PDDL loop's settings for one run: this planner and its limits, the run's deadline and
  /// memory limit, and `observer` (may be null) told every plan.
  pddl::PddlTampConfig loopConfig(const Deadline& deadline, std::size_t memory_bytes,
                                  RunObserver* observer) const;
};

/// Parses "astar-ff", "gbfs-lmcut", "ucs" or "lama" (searches that fix their heuristics), with
/// "@chain" (a clutter encoding: conditional, counts or chain) and "+rel" (relevant objects only)
/// as optional suffixes; nothing when the name is not a PDDL planner.
std::optional<PddlPlannerConfig> parsePddlPlannerName(const std::string& name);

}  // namespace tamp::domains
