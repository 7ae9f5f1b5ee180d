#pragma once
// Exit codes of the `tamp` command line (documented in the README). Every failure also prints
// one line on stderr that names the file, line and what was expected.

namespace tamp::apps {

enum ExitCode : int {
  kExitOk = 0,
  kExitInternalError = 1,  ///< a bug: an exception nobody expected
  kExitUsage = 2,          ///< bad command line
  kExitBadInput = 3,       ///< a malformed or invalid input file (spec, PDDL, scene, URDF)
  kExitUnsolved = 4,       ///< the problem is unsolvable / no feasible transition is left
  kExitLimit = 5,          ///< a time, memory or depth limit ended the run unsolved
};

}  // namespace tamp::apps
