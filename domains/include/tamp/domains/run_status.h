#pragma once
// How a run ended: one enum for every planner and command, with one spelling (the run records',
// docs/run_records.md). Each planner keeps its own status type (a search knows nothing of depth
// limits, a graph network nothing of memory limits); runStatusOf maps each to this one, and the
// command line maps this one to exit codes (apps/exit_codes.h).
#include <cstdint>
#include <ostream>
#include <string_view>

namespace tamp::idan {
enum class NetworkStatus : std::uint8_t;
}
namespace tamp::pddl {
enum class SearchStatus;
enum class PddlTampStatus;
}  // namespace tamp::pddl

namespace tamp::domains {

enum class RunStatus {
  kSolved,
  kUnsolvable,            ///< no plan exists (for what the planner knows)
  kNoFeasibleTransition,  ///< no motion for any remaining action, nothing new learned
  kDepthLimit,            ///< TMP-IDAN's network depth limit, the PDDL loop's replan limit
  kTimeLimit,
  kMemoryLimit,
  kInternalError,  ///< the run threw (a bug); its record carries the message
};

/// "solved", "unsolvable", "no_feasible_transition", "depth_limit", "time_limit",
/// "memory_limit", "internal_error".
std::string_view toString(RunStatus status);
std::ostream& operator<<(std::ostream& out, RunStatus status);

/// The status of a finished TMP-IDAN loop (throws std::logic_error for a network still running).
RunStatus runStatusOf(idan::NetworkStatus status);
/// The status of a finished PDDL-TAMP loop.
RunStatus runStatusOf(pddl::PddlTampStatus status);
/// The status of one PDDL solve (`tamp plan`).
RunStatus runStatusOf(pddl::SearchStatus status);

}  // namespace tamp::domains
