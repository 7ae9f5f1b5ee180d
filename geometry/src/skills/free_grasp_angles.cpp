#include "tamp/geometry/skills/free_grasp_angles.h"

#include <algorithm>
#include <random>

#include "tamp/common/stopwatch.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/motion_planner.h"
#include "tamp/geometry/planning/plan_attempts.h"
#include "tamp/geometry/planning/seed_stream.h"

namespace tamp::geometry {

FreeGraspAngles freeGraspAngles(const PlanningContext& context, const Agent& agent,
                                const std::string& object, const PickOptions& options,
                                std::uint64_t seed) {
  FreeGraspAngles out;
  const Stopwatch watch;
  PlanningContext alone = context;
  const Body* body = context.scene.findBody(object);
  if (!body || !std::any_of(context.scene.movable.begin(), context.scene.movable.end(),
                            [&](const Body& b) { return b.name == object; }))
    throw GeometryError("freeGraspAngles: no movable object '" + object + "' in the scene");
  alone.scene.movable.clear();
  alone.scene.movable.push_back(*body);
  const RobotModel& robot = *alone.robot;
  robot.setGripperOpening(agent, agent.spec.gripper ? agent.spec.gripper->max_opening : 0.0,
                          alone.state);
  auto without_object = alone.checker({.without = object});
  auto full = alone.checker();
  MotionPlanner planner(alone.robot, alone.robot_base, *full, options.motion.planner);

  // One grasp per angle of the grid, each asked alone so that its index keys its seeds.
  GraspOptions one = options.grasp;
  one.angle_count = 1;
  one.square_to_box_faces = false;
  const std::vector<double> grid = gridAngles(options.grasp);
  for (std::size_t i = 0; i < grid.size(); ++i) {
    const double angle = grid[i];
    one.min_angle = one.max_angle = angle;
    std::mt19937_64 rng(SeedStream::mix({seed, static_cast<std::uint64_t>(i)}));
    bool feasible = false;
    for (const Grasp& g : sideGrasps(alone, *body, agent, rng, one, without_object.get())) {
      const auto goal = pickGoal(alone, agent, g, options, *full, rng);
      if (!goal) continue;
      PlanRequest req;
      req.agent = agent.spec.name;
      req.start = alone.state;
      robot.setGripperOpening(agent, g.opening + 0.01, req.start);
      req.goal_joints = jointsOf(agent, goal->path.back());
      req.time_limit = options.motion.time_limit;
      req.deadline = options.motion.deadline;
      AttemptOptions attempts;
      attempts.attempts = options.motion.attempts;
      attempts.after = [&](const PlanResult&) { ++out.plan_attempts; };
      std::uint64_t k = 0;
      const auto next_seed = [&] {
        return SeedStream::mix({seed, static_cast<std::uint64_t>(i), k++});
      };
      if (planWithAttempts(planner, req, next_seed, attempts).ok()) {
        feasible = true;
        break;
      }
    }
    if (feasible) out.angles.push_back(angle);
  }
  out.seconds = watch.seconds();
  return out;
}

}  // namespace tamp::geometry
