#pragma once
// The two worlds a domain runs in (DESIGN.md, "Two worlds for the task level"): `geometric`,
// the full backend, and `symbolic`, the same instances with geometry replaced by its symbolic
// structure. Parsed once where the name comes in (the command line); everything else passes
// the enum.
#include <optional>
#include <ostream>
#include <string_view>

namespace tamp::domains {

enum class WorldKind { kSymbolic, kGeometric };

/// "symbolic", "geometric": the names of the command line and the run records.
std::string_view toString(WorldKind world);
/// The world of a name; nothing for any other text.
std::optional<WorldKind> parseWorldKind(std::string_view name);
std::ostream& operator<<(std::ostream& out, WorldKind world);

}  // namespace tamp::domains
