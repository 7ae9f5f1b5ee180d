#pragma once
// One clutter problem as every planner gets it: the world it runs in, the instance (objects,
// target, blocking relation) and, for the geometric world, the scene the instance was derived
// from. Made once per run and shared by reference, so the geometric scene is generated once and
// the planners' backends cannot disagree on it.

#include <memory>
#include <string>

#include "tamp/domains/clutter/clutter_instance.h"
#include "tamp/domains/world_kind.h"

namespace tamp::domains::clutter {

struct GeometricClutterScene;

struct ClutterProblem {
  WorldKind world = WorldKind::kSymbolic;
  ClutterInstance instance;
  /// The scene `instance` describes; set iff world is kGeometric.
  std::shared_ptr<const GeometricClutterScene> scene;

  /// A symbolic problem on a given (possibly edited) instance; implicit, so that a symbolic
  /// instance is a problem wherever one is expected.
  ClutterProblem(ClutterInstance symbolic_instance);
  /// A geometric problem on a given scene (hand-built problems in tests).
  explicit ClutterProblem(std::shared_ptr<const GeometricClutterScene> geometric_scene);
};

/// The problem of `world` generated from `options`: generateClutterInstance for `symbolic`;
/// for `geometric`, generateGeometricClutterScene with options.objects, options.seed and
/// options.geometric_area_per_object (the other options describe the symbolic generator).
ClutterProblem makeClutterProblem(WorldKind world, const ClutterInstanceOptions& options);

/// The first PDDL problem the PDDL baseline's loop writes on `problem` (a fresh knowledge base:
/// every object on the table, nothing learned yet), in `encoding` (conditional, counts or chain),
/// with only the relevant objects when `relevant_only` (PddlPlannerConfig::relevant_only). It is
/// what `tamp pddl-write clutter` writes, so external planners get the run's very problem.
std::string initialPddlProblem(const ClutterProblem& problem, const std::string& encoding,
                               bool relevant_only);

}  // namespace tamp::domains::clutter
