#include "tamp/pddl/pddl_tamp_loop.h"

#include <stdexcept>

#include "tamp/pddl/parser.h"
#include "tamp/pddl/pddl_error.h"

namespace tamp::pddl {

PddlTampStatus tampStatusOf(SearchStatus status) {
  switch (status) {
    case SearchStatus::kSolved:
      return PddlTampStatus::kSolved;
    case SearchStatus::kUnsolvable:
      return PddlTampStatus::kUnsolvable;
    case SearchStatus::kTimeout:
      return PddlTampStatus::kTimeLimit;
    case SearchStatus::kMemoryLimit:
      return PddlTampStatus::kMemoryLimit;
  }
  throw std::logic_error("pddl: unknown search status");
}

namespace detail {

std::optional<SolveResult> planOnce(TampProblemWriter& writer, const PddlTampConfig& config,
                                    PddlTampResult& result) {
  std::optional<Problem> problem;
  try {
    ScopedTimer timer(result.grounding_seconds);
    ParseOptions parsing;
    parsing.deadline = config.deadline;
    problem.emplace(parseProblem(writer.writeProblem(), writer.domain(), "kb-problem", parsing));
  } catch (const ParseTimeLimit&) {
    result.status = PddlTampStatus::kTimeLimit;
    return std::nullopt;
  }
  ResourceLimits limits;
  limits.memory_bytes = config.memory_bytes;
  // All the task planning so far counts, binding ground actions included (a run record's
  // tp_time_s), as the TMP-IDAN loop counts its knowledge-base grounding.
  limits.time_seconds = config.deadline.cap(config.time_limit_s - result.grounding_seconds -
                                            result.search_seconds - result.binding_seconds);
  if (limits.time_seconds <= 0) {
    result.status = PddlTampStatus::kTimeLimit;
    return std::nullopt;
  }
  SolveResult solved = solve(writer.domain(), *problem, config.solve, limits);
  result.grounding_seconds += solved.grounding_seconds;
  result.search_seconds += solved.search_seconds;
  result.states_expanded += static_cast<std::size_t>(solved.stats.expanded);
  result.states_generated += static_cast<std::size_t>(solved.stats.generated);
  result.states_registered += static_cast<std::size_t>(solved.stats.registered_states);
  if (solved.status != SearchStatus::kSolved) {
    result.status = tampStatusOf(solved.status);
    return std::nullopt;
  }
  if (!solved.planValidated())
    throw std::logic_error("pddl: the search returned an invalid plan: " + solved.validation.error);
  return solved;
}

}  // namespace detail
}  // namespace tamp::pddl
