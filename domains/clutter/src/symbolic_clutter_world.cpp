#include "tamp/domains/clutter/symbolic_clutter_world.h"

#include <stdexcept>
#include <string>

namespace tamp::domains::clutter {

double FailureModel::probability(PrimitiveKind kind) const {
  switch (kind) {
    case PrimitiveKind::kGrasp: return grasp;
    case PrimitiveKind::kPush: return push;
    case PrimitiveKind::kPlaceInStorage: return place;
    case PrimitiveKind::kHandOver: return handover;
    case PrimitiveKind::kLift: return 0.0;
  }
  return 0.0;
}

namespace {
// SplitMix64: a well-mixed hash of the draw's coordinates.
std::uint64_t mix(std::uint64_t x) {
  x += 0x9E3779B97F4A7C15ULL;
  x = (x ^ (x >> 30)) * 0xBF58476D1CE4E5B9ULL;
  x = (x ^ (x >> 27)) * 0x94D049BB133111EBULL;
  return x ^ (x >> 31);
}
}  // namespace

SymbolicClutterWorld::SymbolicClutterWorld(const ClutterInstance& instance, FailureModel failures,
                                           std::uint64_t seed)
    : state_(instance), failures_(failures), seed_(seed) {}

bool SymbolicClutterWorld::execute(const Primitive& p) {
  if (!state_.applicable(p))
    throw std::logic_error(std::string("world: ") + toString(p.kind) + " of object " +
                           std::to_string(p.object) + " is not applicable");
  ++executions_;
  const std::uint64_t key = (static_cast<std::uint64_t>(p.kind) << 32) | p.object;
  const std::uint32_t n = tries_[key]++;
  const double draw =
      static_cast<double>(mix(seed_ ^ mix(key ^ (static_cast<std::uint64_t>(n) << 40))) >> 11) *
      0x1.0p-53;
  if (draw < failures_.probability(p.kind)) {
    ++failed_;
    return false;
  }
  state_.apply(p);
  return true;
}

}  // namespace tamp::domains::clutter
