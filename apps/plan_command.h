#pragma once
// `tamp plan DOMAIN PROBLEM`: the grounded PDDL baseline on one problem, and `tamp pddl-write`:
// the PDDL encodings of the testbed's domains written to files for any external planner.
#include <cstddef>
#include <cstdint>
#include <optional>
#include <string>

#include "tamp/domains/world_kind.h"

namespace tamp::apps {

struct PlanOptions {
  std::string domain_file;
  std::string problem_file;
  std::string search = "astar";     ///< pddl::searchNames(): astar, gbfs, ucs, wastar, lama, ...
  std::string heuristic = "lmcut";  ///< pddl::heuristicNames(); ignored by lama
  int weight = 1;                   ///< wastar, lazy-wastar
  bool preferred = false;           ///< use the heuristic's preferred operators
  double time_limit_s = 0;          ///< 0: none; covers parsing, grounding and search
  std::string memory_limit;         ///< e.g. "4G", "512M", bytes if no suffix; empty: none
  bool json = false;                ///< one JSON object on stdout instead of the IPC plan text
  bool strict = false;  ///< reject what is otherwise accepted with a warning (pddl::ParseOptions)
};

/// Parses, grounds, searches, validates and prints. Exit code from exit_codes.h.
int runPlan(const PlanOptions& options);

struct PddlWriteOptions {
  std::string domain;    ///< clutter, hanoi, kitchen, multi_clutter
  std::string encoding;  ///< per domain, e.g. clutter: conditional, counts; empty: the default
  int size = 8;          ///< objects (clutter, multi_clutter), discs (hanoi), items (kitchen)
  std::uint64_t seed = 1;
  int radishes = -1;  ///< kitchen: radishes; < 0: one per diner
  /// clutter: the world whose instance `tamp run --world` would solve
  domains::WorldKind world = domains::WorldKind::kSymbolic;
  bool relevant_only = false;  ///< clutter: the problem of the `+rel` planners
  std::string out_dir = ".";
};

/// Writes <out_dir>/<domain>-<encoding>-domain.pddl and ...-<encoding>[-rel][-geometric]-<size>-
/// <seed>.pddl: for clutter, the first problem `tamp run` with that seed and size writes. Exit
/// code.
int runPddlWrite(const PddlWriteOptions& options);

}  // namespace tamp::apps
