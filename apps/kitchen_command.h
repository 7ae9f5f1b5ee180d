#pragma once
// `tamp run --domain kitchen`: one run on a kitchen problem (symbolic world), its record with the
// kitchen's figures (docs/kitchen.md); and what `tamp compare --domain kitchen` needs of it.

#include "run_commands.h"
#include "tamp/domains/run_record.h"

namespace tamp::apps {

/// The largest --diners (the symbolic world takes more; the sweeps stop far below).
inline constexpr std::size_t kMaxDiners = 1'000;

/// Checks what only a kitchen run can check (world, planner, diners, options it has no use for);
/// one error line and kExitUsage on failure, kExitOk otherwise.
int validateKitchen(const RunOptions& options);
/// One run's RunRecord (validated options; --objects is the number of diners).
domains::RunRecord runKitchenRecord(const RunOptions& options);

}  // namespace tamp::apps
