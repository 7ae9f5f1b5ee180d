#include "tamp/domains/clutter/symbolic_clutter_world.h"

#include <stdexcept>
#include <string>

namespace tamp::domains::clutter {

SymbolicClutterWorld::SymbolicClutterWorld(const ClutterInstance& instance, FailureModel failures,
                                           std::uint64_t seed)
    : state_(instance), failures_(failures, seed) {}

bool SymbolicClutterWorld::execute(const Primitive& p) {
  if (!state_.applicable(p))
    throw std::logic_error(std::string("world: ") + toString(p.kind) + " of object " +
                           std::to_string(p.object) + " is not applicable");
  ++executions_;
  if (failures_.nextFails(p.kind, p.object)) {
    ++failed_;
    return false;
  }
  state_.apply(p);
  return true;
}

}  // namespace tamp::domains::clutter
