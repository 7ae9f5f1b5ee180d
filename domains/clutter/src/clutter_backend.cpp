#include "tamp/domains/clutter/clutter_backend.h"

#include <stdexcept>

#include "tamp/domains/clutter/geometric_clutter_instance.h"
#include "tamp/domains/clutter/geometric_clutter_motion_planner.h"
#include "tamp/domains/clutter/geometric_clutter_world.h"
#include "tamp/domains/clutter/symbolic_motion_planner.h"

namespace tamp::domains::clutter {

namespace {

GeometricClutterOptions geometricOptions(std::size_t objects, std::uint64_t seed) {
  GeometricClutterOptions o;
  o.objects = objects;
  o.seed = seed;
  return o;
}

struct GeometricContext {
  GeometricClutterScene scene;
  GeometricMotionStats stats;
};

}  // namespace

ClutterInstance generateClutterInstanceFor(const std::string& world,
                                           const ClutterInstanceOptions& options) {
  if (world == "symbolic") return generateClutterInstance(options);
  if (world == "geometric")
    return generateGeometricClutterScene(geometricOptions(options.objects, options.seed)).instance;
  throw std::invalid_argument("clutter: unknown world '" + world +
                              "', expected symbolic or geometric");
}

ClutterBackend makeClutterBackend(const ClutterInstance& instance,
                                  const ClutterBackendOptions& options) {
  const FailureModel failures = options.failures ? options.failure_model : FailureModel::none();
  if (options.world == "symbolic") {
    ClutterBackend backend;
    backend.world = std::make_unique<SymbolicClutterWorld>(instance, failures, instance.seed);
    backend.motion_planner = std::make_unique<SymbolicMotionPlanner>(options.candidates);
    return backend;
  }
  if (options.world == "geometric") {
    auto context = std::make_shared<GeometricContext>();
    context->scene = options.geometric_scene ? *options.geometric_scene
                                             : generateGeometricClutterScene(geometricOptions(
                                                   instance.objects.size(), instance.seed));
    const ClutterInstance& g = context->scene.instance;
    bool same = g.target == instance.target && g.objects.size() == instance.objects.size() &&
                g.blockers == instance.blockers;
    for (std::size_t i = 0; same && i < g.objects.size(); ++i)
      same = g.objects[i].name == instance.objects[i].name;
    if (!same)
      throw std::invalid_argument(
          "clutter: world 'geometric' needs the instance of generateClutterInstanceFor"
          "(\"geometric\", ...) (objects " +
          std::to_string(instance.objects.size()) + ", seed " + std::to_string(instance.seed) +
          ")");
    ClutterBackend backend;
    auto world = std::make_unique<GeometricClutterWorld>(context->scene, failures, instance.seed,
                                                         context->stats);
    backend.motion_planner =
        std::make_unique<GeometricClutterMotionPlanner>(*world, context->stats, options.candidates);
    backend.world = std::move(world);
    backend.context = std::move(context);
    return backend;
  }
  throw std::invalid_argument("clutter: world '" + options.world +
                              "' is not available, expected symbolic or geometric");
}

}  // namespace tamp::domains::clutter
