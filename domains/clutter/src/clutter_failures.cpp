#include "tamp/domains/clutter/clutter_failures.h"

namespace tamp::domains::clutter {

double FailureModel::probability(PrimitiveKind kind) const {
  switch (kind) {
    case PrimitiveKind::kGrasp:
      return grasp;
    case PrimitiveKind::kPush:
      return push;
    case PrimitiveKind::kPlaceInStorage:
      return place;
    case PrimitiveKind::kHandOver:
      return handover;
    case PrimitiveKind::kLift:
      return 0.0;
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

bool FailureDraws::nextFails(PrimitiveKind kind, ObjectId object) {
  const std::uint64_t key = (static_cast<std::uint64_t>(kind) << 32) | object;
  const std::uint32_t n = tries_[key]++;
  const double draw =
      static_cast<double>(mix(seed_ ^ mix(key ^ (static_cast<std::uint64_t>(n) << 40))) >> 11) *
      0x1.0p-53;
  return draw < model_.probability(kind);
}

}  // namespace tamp::domains::clutter
