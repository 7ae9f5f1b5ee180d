#pragma once
// Time and memory limits of one planner run. Grounding and search check the same limits and end
// with a status (never an exception), which the CLI maps to one exit code (apps/exit_codes.h).
#include <cstddef>

namespace tamp::pddl {

struct ResourceLimits {
  double time_seconds = 0.0;     ///< <= 0: none; measured from the start of the phase
  std::size_t memory_bytes = 0;  ///< 0: none; checked against the process's resident size
};

}  // namespace tamp::pddl
