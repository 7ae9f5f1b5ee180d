#include "tamp/domains/clutter/clutter_problem.h"

#include "tamp/domains/clutter/clutter_knowledge_base.h"
#include "tamp/domains/clutter/clutter_problem_writer.h"
#include "tamp/domains/clutter/geometric_clutter_instance.h"

namespace tamp::domains::clutter {

ClutterProblem::ClutterProblem(ClutterInstance symbolic_instance)
    : world(WorldKind::kSymbolic), instance(std::move(symbolic_instance)) {}

ClutterProblem::ClutterProblem(std::shared_ptr<const GeometricClutterScene> geometric_scene)
    : world(WorldKind::kGeometric),
      instance(geometric_scene->instance),
      scene(std::move(geometric_scene)) {}

ClutterProblem makeClutterProblem(WorldKind world, const ClutterInstanceOptions& options) {
  switch (world) {
    case WorldKind::kSymbolic:
      return ClutterProblem(generateClutterInstance(options));
    case WorldKind::kGeometric: {
      GeometricClutterOptions geometric;
      geometric.objects = options.objects;
      geometric.seed = options.seed;
      geometric.area_per_object = options.geometric_area_per_object;
      return ClutterProblem(
          std::make_shared<const GeometricClutterScene>(generateGeometricClutterScene(geometric)));
    }
  }
  throw std::logic_error("clutter: unknown world kind");
}

std::string initialPddlProblem(const ClutterProblem& problem, const std::string& encoding,
                               bool relevant_only) {
  // The very writer and knowledge base a run starts with (runClutterPddl), not a copy of them.
  const ClutterKnowledgeBase kb(problem.instance);
  ClutterProblemWriter writer(kb, encoding, relevant_only);
  return writer.writeProblem();
}

}  // namespace tamp::domains::clutter
