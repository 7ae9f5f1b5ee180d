#include "tamp/domains/clutter/clutter_backend.h"

#include <stdexcept>

#include "tamp/domains/clutter/geometric_clutter_instance.h"
#include "tamp/domains/clutter/geometric_clutter_motion_planner.h"
#include "tamp/domains/clutter/geometric_clutter_world.h"
#include "tamp/domains/clutter/symbolic_motion_planner.h"

namespace tamp::domains::clutter {

namespace {

struct GeometricContext {
  std::shared_ptr<const GeometricClutterScene> scene;
  GeometricMotionStats stats;
};

}  // namespace

ClutterBackend makeClutterBackend(const ClutterProblem& problem,
                                  const ClutterBackendOptions& options) {
  const FailureModel failures = options.failures ? options.failure_model : FailureModel::none();
  const ClutterInstance& instance = problem.instance;
  ClutterBackend backend;
  switch (problem.world) {
    case WorldKind::kSymbolic:
      backend.world = std::make_unique<SymbolicClutterWorld>(instance, failures, instance.seed);
      backend.motion_planner = std::make_unique<SymbolicMotionPlanner>(options.candidates);
      return backend;
    case WorldKind::kGeometric: {
      if (!problem.scene)
        throw std::invalid_argument(
            "clutter: world 'geometric' needs the problem's scene (makeClutterProblem)");
      auto context = std::make_shared<GeometricContext>();
      context->scene = problem.scene;
      auto world = std::make_unique<GeometricClutterWorld>(*context->scene, failures, instance.seed,
                                                           context->stats);
      backend.motion_planner = std::make_unique<GeometricClutterMotionPlanner>(
          *world, context->stats, options.candidates);
      backend.world = std::move(world);
      backend.context = std::move(context);
      return backend;
    }
  }
  throw std::invalid_argument("clutter: unknown world kind");
}

}  // namespace tamp::domains::clutter
