#pragma once
#include <cstddef>

namespace tamp::pddl {

/// Resident set size of this process in bytes (Linux /proc); 0 if unknown.
std::size_t currentResidentBytes();
/// Peak resident set size (VmHWM) in bytes; 0 if unknown.
std::size_t peakResidentBytes();

}  // namespace tamp::pddl
