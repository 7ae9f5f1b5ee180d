#include "tamp/domains/clutter/clutter_backend.h"

#include <stdexcept>

#include "tamp/domains/clutter/symbolic_motion_planner.h"

namespace tamp::domains::clutter {

ClutterBackend makeClutterBackend(const ClutterInstance& instance,
                                  const ClutterBackendOptions& options) {
  if (options.world == "symbolic") {
    ClutterBackend backend;
    backend.world = std::make_unique<SymbolicClutterWorld>(
        instance, options.failures ? options.failure_model : FailureModel::none(), instance.seed);
    backend.motion_planner = std::make_unique<SymbolicMotionPlanner>(options.candidates);
    return backend;
  }
  throw std::invalid_argument("clutter: world '" + options.world +
                              "' is not available, expected symbolic");
}

}  // namespace tamp::domains::clutter
