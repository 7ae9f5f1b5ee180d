#pragma once
// `tamp run --domain multi_clutter`: one run on a multi-robot clutter instance (symbolic or
// geometric world), its record with
// the allocation and each robot's figures (docs/run_records.md); and what `tamp compare --domain
// multi_clutter` needs of it.

#include <string>

#include "run_commands.h"

namespace tamp::apps {

/// Checks what only a multi_clutter run can check (world, planner, targets, options it has no
/// use for); one error line and kExitUsage on failure, kExitOk otherwise.
int validateMultiClutter(const RunOptions& options);
/// One run (validated options), its record line as `tamp run` writes it. Throws
/// std::invalid_argument when the seed's table has fewer graspable objects than --targets.
std::string multiClutterRecordLine(const RunOptions& options);
/// One run; exit code 0 solved, 2 bad command line (an unknown planner, more targets than
/// objects or graspable objects, a geometric trace), 3 an unwritable output or robot model, 4
/// unsolved, 5 a limit.
int runMultiClutterRun(const RunOptions& options);

}  // namespace tamp::apps
