#pragma once
// Exit codes of the `tamp` command line (documented in the README). Every failure also prints
// one line on stderr that names the file, line and what was expected.

#include <stdexcept>

#include "tamp/domains/run_status.h"

namespace tamp::apps {

enum ExitCode : int {
  kExitOk = 0,
  kExitInternalError = 1,  ///< a bug: an exception nobody expected
  kExitUsage = 2,          ///< bad command line
  kExitBadInput = 3,       ///< a malformed or invalid input file (spec, PDDL, scene, URDF)
  kExitUnsolved = 4,       ///< the problem is unsolvable / no feasible transition is left
  kExitLimit = 5,          ///< a time, memory or depth limit ended the run unsolved
};

/// A command line that only the run itself finds wrong (e.g. more targets than the seed's table
/// has graspable objects): one error line and kExitUsage.
class UsageError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// The exit code of a run or solve that ended with `status`.
inline ExitCode exitCodeOf(domains::RunStatus status) {
  switch (status) {
    case domains::RunStatus::kSolved:
      return kExitOk;
    case domains::RunStatus::kUnsolvable:
    case domains::RunStatus::kNoFeasibleTransition:
      return kExitUnsolved;
    case domains::RunStatus::kDepthLimit:
    case domains::RunStatus::kTimeLimit:
    case domains::RunStatus::kMemoryLimit:
      return kExitLimit;
    case domains::RunStatus::kInternalError:
      return kExitInternalError;
  }
  return kExitInternalError;
}

}  // namespace tamp::apps
