#pragma once
// The PDDL problem of a testbed domain from a size and a seed, in one of its encodings
// (pddl_writers::encodingNames): what `tamp pddl-write` writes and what the PDDL tests and
// benchmarks solve. A clutter problem is the first one a clutter run's PDDL loop writes on the
// instance `tamp run --seed S --objects N` generates (clutter::initialPddlProblem): one instance
// per seed, whichever command made it. A kitchen problem is likewise the first one the kitchen
// PDDL loop writes for `--diners N --seed S`.
#include <cstdint>
#include <string>

#include "tamp/domains/world_kind.h"

namespace tamp::domains {

struct PddlProblemSpec {
  std::string domain;    ///< clutter, hanoi, kitchen or multi_clutter
  std::string encoding;  ///< one of pddl_writers::encodingNames(domain)
  int size = 8;          ///< objects (clutter, multi_clutter), discs (hanoi), diners (kitchen)
  std::uint64_t seed = 1;
  /// clutter only: the world whose instance generator is used (the geometric scene's instance
  /// differs from the symbolic one for the same seed).
  WorldKind world = WorldKind::kSymbolic;
  /// clutter only: only the target, its blocking set and held objects (the `+rel` planners).
  bool relevant_only = false;
  /// kitchen only: radishes; < 0: one per diner (KitchenLayout::defaultRadishes).
  int radishes = -1;
};

/// The problem text. Throws pddl::PddlError for an unknown domain or encoding or a size below 1.
std::string writePddlProblem(const PddlProblemSpec& spec);

}  // namespace tamp::domains
