#include "tamp/domains/run_status.h"

#include <stdexcept>

#include "tamp/idan/graph_network.h"
#include "tamp/pddl/pddl_tamp_loop.h"

namespace tamp::domains {

std::string_view toString(RunStatus status) {
  switch (status) {
    case RunStatus::kSolved:
      return "solved";
    case RunStatus::kUnsolvable:
      return "unsolvable";
    case RunStatus::kNoFeasibleTransition:
      return "no_feasible_transition";
    case RunStatus::kDepthLimit:
      return "depth_limit";
    case RunStatus::kTimeLimit:
      return "time_limit";
    case RunStatus::kMemoryLimit:
      return "memory_limit";
    case RunStatus::kInternalError:
      return "internal_error";
  }
  return "?";
}

std::ostream& operator<<(std::ostream& out, RunStatus status) {
  return out << toString(status);
}

RunStatus runStatusOf(idan::NetworkStatus status) {
  switch (status) {
    case idan::NetworkStatus::kSolved:
      return RunStatus::kSolved;
    case idan::NetworkStatus::kDepthLimit:
      return RunStatus::kDepthLimit;
    case idan::NetworkStatus::kNoFeasibleTransition:
      return RunStatus::kNoFeasibleTransition;
    case idan::NetworkStatus::kNotStarted:
    case idan::NetworkStatus::kRunning:
      break;
  }
  throw std::logic_error("run status: the TMP-IDAN loop ended with its network " +
                         std::string(idan::toString(status)));
}

RunStatus runStatusOf(pddl::PddlTampStatus status) {
  switch (status) {
    case pddl::PddlTampStatus::kSolved:
      return RunStatus::kSolved;
    case pddl::PddlTampStatus::kUnsolvable:
      return RunStatus::kUnsolvable;
    case pddl::PddlTampStatus::kTimeLimit:
      return RunStatus::kTimeLimit;
    case pddl::PddlTampStatus::kMemoryLimit:
      return RunStatus::kMemoryLimit;
    case pddl::PddlTampStatus::kReplanLimit:
      return RunStatus::kDepthLimit;
    case pddl::PddlTampStatus::kNoFeasibleTransition:
      return RunStatus::kNoFeasibleTransition;
  }
  throw std::logic_error("run status: unknown PDDL-TAMP status");
}

RunStatus runStatusOf(pddl::SearchStatus status) {
  return runStatusOf(pddl::tampStatusOf(status));
}

}  // namespace tamp::domains
