#pragma once
// The PDDL loop with GBFS h_FF on a kitchen world, motion planner and knowledge base the test
// builds (the world wrapped as a run wraps it, when the test wants failures learned).
#include "tamp/domains/kitchen/kitchen_problem_writer.h"
#include "tamp/domains/pddl_planner_config.h"
#include "tamp/pddl/pddl_tamp_loop.h"

namespace tamp::domains::kitchen {

inline pddl::PddlTampResult runGbfsFfLoop(KitchenWorld& world, KitchenMotionPlanner& motion,
                                          KitchenKnowledgeBase& kb) {
  KitchenProblemWriter writer(kb);
  KitchenActionBinding binding(world.state());
  pddl::PddlTampConfig loop;
  loop.solve = parsePddlPlannerName("gbfs-ff")->solveConfig();
  loop.time_limit_s = 30.0;
  return pddl::runPddlTamp<Primitive>(world, motion, kb, writer, binding, loop);
}

}  // namespace tamp::domains::kitchen
