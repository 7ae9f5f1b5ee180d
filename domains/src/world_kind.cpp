#include "tamp/domains/world_kind.h"

namespace tamp::domains {

std::string_view toString(WorldKind world) {
  switch (world) {
    case WorldKind::kSymbolic:
      return "symbolic";
    case WorldKind::kGeometric:
      return "geometric";
  }
  return "?";
}

std::optional<WorldKind> parseWorldKind(std::string_view name) {
  for (WorldKind w : {WorldKind::kSymbolic, WorldKind::kGeometric})
    if (toString(w) == name) return w;
  return std::nullopt;
}

std::ostream& operator<<(std::ostream& out, WorldKind world) {
  return out << toString(world);
}

}  // namespace tamp::domains
