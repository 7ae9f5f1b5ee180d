#pragma once
// `tamp run --domain multi_clutter`: one run on a multi-robot clutter instance (symbolic world),
// its record with the allocation and each robot's figures (docs/run_records.md).

#include "run_commands.h"

namespace tamp::apps {

/// One run; exit code 0 solved, 2 bad command line (a geometric world, an unknown planner, more
/// targets than objects), 3 an unwritable output, 4 unsolved, 5 a limit.
int runMultiClutterRun(const RunOptions& options);

}  // namespace tamp::apps
