#include "tamp/domains/pddl_problem.h"

#include "tamp/domains/clutter/clutter_problem.h"
#include "tamp/domains/kitchen/kitchen_layout.h"
#include "tamp/domains/kitchen/kitchen_problem_writer.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/pddl_error.h"

namespace tamp::domains {

std::string writePddlProblem(const PddlProblemSpec& spec) {
  pddl_writers::domainFile(spec.domain, spec.encoding);  // validates both names
  if (spec.size < 1) throw pddl::PddlError("problem size must be at least 1");
  if (spec.domain == "clutter") {
    clutter::ClutterInstanceOptions options;
    options.objects = static_cast<std::size_t>(spec.size);
    options.seed = spec.seed;
    return clutter::initialPddlProblem(clutter::makeClutterProblem(spec.world, options),
                                       spec.encoding, spec.relevant_only);
  }
  const auto seed = static_cast<unsigned>(spec.seed);
  if (spec.domain == "hanoi") return pddl_writers::writeHanoiProblem(spec.size, spec.encoding);
  if (spec.domain == "kitchen") {
    // The initial problem of `tamp run --domain kitchen --diners N --radishes R --seed S`'s PDDL
    // loop.
    const int radishes =
        spec.radishes < 0 ? kitchen::KitchenLayout::defaultRadishes(spec.size) : spec.radishes;
    const auto layout = kitchen::KitchenLayout::generate(spec.size, radishes, spec.seed);
    return kitchen::writeKitchenProblem(layout, layout.initialState());
  }
  return pddl_writers::writeMultiClutterProblem(
      pddl_writers::randomMultiClutterScene(spec.size, seed));
}

}  // namespace tamp::domains
