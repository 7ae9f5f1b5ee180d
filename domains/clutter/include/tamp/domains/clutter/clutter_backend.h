#pragma once
// The world and motion planner a clutter run uses, chosen by name: `symbolic` (the blocking
// structure, symbolic_clutter_world.h) or `geometric` (geometry/: Bullet world, OMPL,
// geometric_clutter_world.h, on the instance of geometric_clutter_instance.h).

#include <memory>
#include <string>

#include "tamp/domains/clutter/clutter_instance.h"
#include "tamp/domains/clutter/clutter_world.h"
#include "tamp/domains/clutter/symbolic_clutter_world.h"

namespace tamp::domains::clutter {

struct GeometricClutterScene;

struct ClutterBackendOptions {
  std::string world = "symbolic";
  bool failures = false;
  FailureModel failure_model = FailureModel::experiments();
  int candidates = 2;
  /// `geometric` only: this scene instead of the generated one (hand-built problems in tests).
  std::shared_ptr<const GeometricClutterScene> geometric_scene;
};

struct ClutterBackend {
  /// What world and planner refer to (the geometric scene, shared figures); declared first so
  /// that it is destroyed last.
  std::shared_ptr<void> context;
  std::unique_ptr<ClutterWorld> world;
  std::unique_ptr<ClutterMotionPlanner> motion_planner;
};

/// The instance of `world` for `options`: generateClutterInstance for `symbolic`; for
/// `geometric` the instance of generateGeometricClutterScene (options.objects and options.seed;
/// the other options describe the symbolic generator). Throws std::invalid_argument for an
/// unknown world.
ClutterInstance generateClutterInstanceFor(const std::string& world,
                                           const ClutterInstanceOptions& options);

/// The backend named by `options.world` on `instance` (which must outlive it). For `geometric`,
/// `instance` must be the one generateClutterInstanceFor("geometric", ...) gives (the scene is
/// regenerated from its size and seed, or taken from options.geometric_scene, and checked
/// against it). Throws std::invalid_argument
/// naming the world when it is unknown or the instance does not fit.
ClutterBackend makeClutterBackend(const ClutterInstance& instance,
                                  const ClutterBackendOptions& options);

}  // namespace tamp::domains::clutter
