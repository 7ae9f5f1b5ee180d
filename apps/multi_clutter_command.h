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
/// One run (validated options): its record with the allocation and each robot's figures in
/// domain_fields, its trace written when asked. Throws UsageError when the seed's table has fewer
/// graspable objects than --targets.
domains::RunRecord runMultiClutterRecord(const RunOptions& options);

}  // namespace tamp::apps
