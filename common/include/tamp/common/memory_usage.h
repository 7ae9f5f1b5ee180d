#pragma once
// This process's resident memory, read from Linux /proc: what every memory limit of the testbed
// holds (PDDL grounding and search, the TMP-IDAN loop).
#include <cstddef>

namespace tamp {

/// Resident set size of this process in bytes (Linux /proc); 0 if unknown.
std::size_t currentResidentBytes();
/// Peak resident set size (VmHWM) in bytes; 0 if unknown.
std::size_t peakResidentBytes();

}  // namespace tamp
