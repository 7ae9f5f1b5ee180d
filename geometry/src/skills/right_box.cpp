#include "tamp/geometry/skills/right_box.h"

#include <cmath>

#include "tamp/geometry/planning/grasp_generator.h"
#include "tamp/geometry/planning/planning_context.h"

namespace tamp::geometry {
namespace {

// The turn that stands a box on its end: its longest axis (`longest`, 0-2) onto the vertical.
Eigen::Matrix3d standingOnItsEnd(int longest) {
  if (longest == 0)
    return Eigen::AngleAxisd(-M_PI / 2, Eigen::Vector3d::UnitY()).toRotationMatrix();
  if (longest == 1) return Eigen::AngleAxisd(M_PI / 2, Eigen::Vector3d::UnitX()).toRotationMatrix();
  return Eigen::Matrix3d::Identity();
}

}  // namespace

ActionResult rightBox(Simulator& sim, const std::string& agent_name, const std::string& object,
                      const std::vector<Eigen::Vector3d>& spots, const RightingOptions& options,
                      std::mt19937_64& rng, const std::function<std::uint64_t()>& next_seed) {
  ActionResult result;
  result.status = ActionStatus::NoGrasp;
  PickOptions pick_options = options.pick;
  {
    PlanningContext ctx = PlanningContext::observe(sim, options.pick.motion.backend);
    const Agent& agent = ctx.agent(agent_name);
    const Body* body = ctx.scene.findBody(object);
    if (!body || sim.held(agent_name) || !agent.spec.gripper || !liesOnALongSide(*body))
      return result;
    ctx.robot->setGripperOpening(agent, agent.spec.gripper->max_opening, ctx.state);
    auto checker = ctx.checker({.without = object});
    pick_options.grasps = rightingGrasps(ctx, *body, agent, rng, options.pick.grasp, checker.get());
  }
  const ActionResult picked = pick(sim, agent_name, object, pick_options, rng, next_seed);
  result.add(picked);
  result.status = picked.status;
  if (!picked.ok()) return result;

  const PlanningContext ctx = PlanningContext::observe(sim, options.place.motion.backend);
  const Agent& agent = ctx.agent(agent_name);
  const Body& body = *ctx.scene.findBody(object);
  int longest = 0;
  body.shape.box_size.maxCoeff(&longest);
  const Eigen::Matrix3d upright = standingOnItsEnd(longest);
  // The hand's approach with the box standing unturned: level (the grasp was square to a face).
  const Eigen::Isometry3d object_to_tool = body.pose.inverse() * ctx.toolPose(agent, ctx.state);
  const Eigen::Vector3d approach =
      upright * (object_to_tool.linear() * agent.spec.gripper->approach_axis);
  const Eigen::Vector3d from = ctx.chainBase(agent).translation();
  std::vector<Eigen::Isometry3d> poses;
  for (const Eigen::Vector3d& spot : spots) {
    const double bearing = std::atan2(spot.y() - from.y(), spot.x() - from.x());
    const double turn = bearing - std::atan2(approach.y(), approach.x());
    for (const double yaw : options.place.yaws) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = Eigen::AngleAxisd(turn + yaw, Eigen::Vector3d::UnitZ()) * upright;
      pose.translation() = spot + Eigen::Vector3d(0, 0, 0.5 * body.shape.box_size[longest]);
      poses.push_back(pose);
    }
  }
  const ActionResult placed = placeAt(sim, agent_name, poses, options.place, rng, next_seed);
  result.add(placed);
  result.status = placed.status;
  return result;
}

}  // namespace tamp::geometry
