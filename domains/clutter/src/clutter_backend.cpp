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

// The world with an observer called after each execution; everything else is the inner world.
class ObservedClutterWorld final : public ClutterWorld {
 public:
  ObservedClutterWorld(std::unique_ptr<ClutterWorld> inner, ExecutionObserver observer)
      : inner_(std::move(inner)), observer_(std::move(observer)) {}
  bool execute(const Primitive& p) override {
    const bool succeeded = inner_->execute(p);
    observer_(*inner_, p, succeeded);
    return succeeded;
  }
  const ClutterState& state() const override { return inner_->state(); }
  std::size_t executions() const override { return inner_->executions(); }
  std::size_t failures() const override { return inner_->failures(); }

 private:
  std::unique_ptr<ClutterWorld> inner_;
  ExecutionObserver observer_;
};

ClutterBackend observed(ClutterBackend backend, const ExecutionObserver& observer) {
  if (observer)
    backend.world = std::make_unique<ObservedClutterWorld>(std::move(backend.world), observer);
  return backend;
}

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
      return observed(std::move(backend), options.after_execution);
    case WorldKind::kGeometric: {
      if (!problem.scene)
        throw std::invalid_argument(
            "clutter: world 'geometric' needs the problem's scene (makeClutterProblem)");
      auto context = std::make_shared<GeometricContext>();
      context->scene = problem.scene;
      GeometricWorldOptions world_options;
      world_options.planner = options.motion_planner;
      world_options.deadline = options.deadline;
      world_options.hand_over = options.hand_over;
      world_options.steady_contacts = options.steady_contacts;
      auto world = std::make_unique<GeometricClutterWorld>(*context->scene, failures, instance.seed,
                                                           context->stats, world_options);
      if (options.on_waypoint) world->simulator().observeWaypoints(options.on_waypoint);
      backend.motion_planner = std::make_unique<GeometricClutterMotionPlanner>(
          *world, context->stats, options.candidates);
      backend.world = std::move(world);
      backend.context = std::move(context);
      return observed(std::move(backend), options.after_execution);
    }
  }
  throw std::invalid_argument("clutter: unknown world kind");
}

}  // namespace tamp::domains::clutter
