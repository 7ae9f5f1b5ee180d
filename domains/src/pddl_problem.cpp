#include "tamp/domains/pddl_problem.h"

#include <algorithm>
#include <stdexcept>

#include "tamp/domains/clutter/clutter_problem.h"
#include "tamp/domains/kitchen/kitchen_layout.h"
#include "tamp/domains/kitchen/kitchen_problem_writer.h"
#include "tamp/domains/multi_clutter/multi_clutter_problem_writer.h"
#include "tamp/domains/multi_clutter/multi_clutter_runs.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/pddl_error.h"

namespace tamp::domains {

int maxPddlProblemSize(const std::string& domain) {
  pddl_writers::encodingNames(domain);  // validates the name
  if (domain == "clutter") return 20'000;
  if (domain == "kitchen") return 1'000;
  return 2'000;  // hanoi (discs: the smaller-than facts grow with their square), multi_clutter
}

std::string writePddlProblem(const PddlProblemSpec& spec) {
  pddl_writers::domainFile(spec.domain, spec.encoding);  // validates both names
  if (spec.size < 1) throw pddl::PddlError("problem size must be at least 1");
  if (spec.size > maxPddlProblemSize(spec.domain))
    throw pddl::PddlError("problem size " + std::to_string(spec.size) + ": " + spec.domain +
                          " problems are written for at most " +
                          std::to_string(maxPddlProblemSize(spec.domain)) +
                          " (larger ones pass the 64 MiB a reader accepts)");
  if (spec.domain == "clutter") {
    clutter::ClutterInstanceOptions options;
    options.objects = static_cast<std::size_t>(spec.size);
    options.seed = spec.seed;
    return clutter::initialPddlProblem(clutter::makeClutterProblem(spec.world, options),
                                       spec.encoding, spec.relevant_only);
  }
  if (spec.domain == "hanoi") return pddl_writers::writeHanoiProblem(spec.size, spec.encoding);
  if (spec.domain == "kitchen") {
    // The initial problem of `tamp run --domain kitchen --diners N --radishes R --seed S`'s PDDL
    // loop.
    const int radishes =
        spec.radishes < 0 ? kitchen::KitchenLayout::defaultRadishes(spec.size) : spec.radishes;
    const auto layout = kitchen::KitchenLayout::generate(spec.size, radishes, spec.seed);
    return kitchen::writeKitchenProblem(layout, layout.initialState());
  }
  // The instance of `tamp run --domain multi_clutter --objects N --seed S` with its default
  // --targets (fewer on a smaller table), and the first problem its joint PDDL loop writes.
  multi_clutter::MultiClutterRunConfig config;
  config.scene.objects = static_cast<std::size_t>(spec.size);
  config.scene.seed = spec.seed;
  config.scene.targets = std::min(config.scene.targets, config.scene.objects);
  try {
    return multi_clutter::initialMultiClutterProblem(
        multi_clutter::makeMultiClutterInstance(config));
  } catch (const std::invalid_argument& e) {
    throw pddl::PddlError(std::string("multi_clutter: ") + e.what());
  }
}

}  // namespace tamp::domains
