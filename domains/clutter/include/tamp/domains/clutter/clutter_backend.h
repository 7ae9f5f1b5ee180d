#pragma once
// The world and motion planner a clutter run uses, chosen by name: `symbolic` (the blocking
// structure, symbolic_clutter_world.h) today; `geometric` (geometry/: Bullet world, OMPL) is the
// next to join here.

#include <memory>
#include <string>

#include "tamp/domains/clutter/clutter_instance.h"
#include "tamp/domains/clutter/clutter_world.h"
#include "tamp/domains/clutter/symbolic_clutter_world.h"

namespace tamp::domains::clutter {

struct ClutterBackendOptions {
  std::string world = "symbolic";
  bool failures = false;
  FailureModel failure_model = FailureModel::experiments();
  int candidates = 2;
};

struct ClutterBackend {
  std::unique_ptr<ClutterWorld> world;
  std::unique_ptr<ClutterMotionPlanner> motion_planner;
};

/// The backend named by `options.world` on `instance` (which must outlive it). Throws
/// std::invalid_argument naming the world when it is unknown or not available.
ClutterBackend makeClutterBackend(const ClutterInstance& instance,
                                  const ClutterBackendOptions& options);

}  // namespace tamp::domains::clutter
