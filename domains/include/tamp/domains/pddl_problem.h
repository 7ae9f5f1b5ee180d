#pragma once
// The PDDL problem of a testbed domain from a size and a seed, in one of its encodings
// (pddl_writers::encodingNames): what `tamp pddl-write` writes and what the PDDL tests and
// benchmarks solve. A clutter problem is the first one a clutter run's PDDL loop writes on the
// instance `tamp run --seed S --objects N` generates (clutter::initialPddlProblem): one instance
// per seed, whichever command made it. A kitchen problem is likewise the first one the kitchen
// PDDL loop writes for `--diners N --seed S`, and a multi_clutter problem the first one the joint
// PDDL loop writes for `--objects N --seed S` with the default --targets 2 (N on one object).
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

/// The largest size a problem of `domain` is written for: the sizes whose problem text stays
/// within the 64 MiB every reader accepts (common/text_file.h), with a margin, so writing one
/// takes seconds and bounded memory (measured: clutter 20,000 objects about 40 MB, hanoi 2,000
/// discs 42 MB, multi_clutter 2,000 objects 27 MB; kitchen grows linearly). Throws
/// pddl::PddlError for an unknown domain.
int maxPddlProblemSize(const std::string& domain);

/// The problem text. Throws pddl::PddlError for an unknown domain or encoding, a size below 1 or
/// above maxPddlProblemSize.
std::string writePddlProblem(const PddlProblemSpec& spec);

}  // namespace tamp::domains
