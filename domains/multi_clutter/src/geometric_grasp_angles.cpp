#include "tamp/domains/multi_clutter/geometric_grasp_angles.h"

#include <numbers>

#include "tamp/domains/multi_clutter/obstacle_identification.h"
#include "tamp/geometry/planning/seed_stream.h"
#include "tamp/geometry/skills/free_grasp_angles.h"

namespace tamp::domains::multi_clutter {

namespace tg = tamp::geometry;

GivenGraspAngles planGraspAngles(const MultiClutterScene& plane,
                                 const GeometricMultiClutterScene& scene,
                                 const GraspAnglePlanning& options) {
  GivenGraspAngles out;
  out.source = "motion plans (targets)";
  const std::size_t robots = plane.robots.size(), objects = plane.objects.size();
  out.angles.assign(robots, std::vector<std::vector<double>>(objects));
  out.seconds.assign(robots, 0.0);
  out.plan_attempts.assign(robots, 0);
  const tg::PlanningContext start = startContext(scene);
  tg::PickOptions pick;
  pick.grasp = scene.grasp;
  pick.grasp.angle_count = plane.grasp.angle_steps;
  pick.grasp.min_angle = -std::numbers::pi / 2;
  pick.grasp.max_angle = std::numbers::pi / 2;
  pick.approach_step = 0.01;
  pick.motion.time_limit = options.time_limit;
  pick.motion.attempts = options.attempts;
  for (RobotId r = 0; r < robots; ++r) {
    const tg::Agent& agent = start.agent(plane.robots[r].name);
    for (ObjectId o = 0; o < objects; ++o) {
      if (!plane.objects[o].target) {
        out.angles[r][o] = feasibleGraspAngles(plane, r, o);
        continue;
      }
      const tg::FreeGraspAngles found = tg::freeGraspAngles(
          start, agent, plane.objects[o].name, pick, tg::SeedStream::mix({plane.seed, r, o}));
      out.angles[r][o] = found.angles;
      out.seconds[r] += found.seconds;
      out.plan_attempts[r] += found.plan_attempts;
    }
  }
  return out;
}

}  // namespace tamp::domains::multi_clutter
