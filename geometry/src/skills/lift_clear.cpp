#include "tamp/geometry/skills/lift_clear.h"

#include <algorithm>

#include "tamp/geometry/skills/pick.h"

namespace tamp::geometry {

std::optional<std::vector<Eigen::VectorXd>> liftClearPath(const PlanningContext& context,
                                                          const Agent& agent,
                                                          CollisionChecker& checker,
                                                          const LiftClearOptions& options,
                                                          std::mt19937_64& rng) {
  const std::optional<std::string> held = context.heldBy(agent.spec.name);
  if (!held || checker.isValid(context.state)) return std::nullopt;
  const Body& body = *context.scene.findBody(*held);
  double top = 0.0;  // of every other movable body
  for (const Body& o : context.scene.movable)
    if (o.name != body.name) top = std::max(top, o.pose.translation().z() + o.shape.halfHeight());
  const double rise =
      top + options.clearance - (body.pose.translation().z() - body.shape.halfHeight());
  if (rise <= 0.0) return std::nullopt;
  // Back out: against the approach axis, in the horizontal plane.
  const Eigen::Vector3d approach =
      context.toolPose(agent, context.state).linear() * agent.spec.gripper->approach_axis;
  Eigen::Vector3d back(-approach.x(), -approach.y(), 0.0);
  if (back.norm() > 1e-9) back.normalize();
  std::vector<double> parts{1.0};
  parts.insert(parts.end(), options.partial.begin(), options.partial.end());
  // The whole rise by every way first: a partial one ends among the other objects' tops.
  for (const double part : parts)
    for (const double share : options.back_off) {
      if (share > 0.0 && back.norm() < 0.5) continue;  // a top grasp: no way back out sideways
      const Eigen::Vector3d offset = part * rise * (Eigen::Vector3d::UnitZ() + share * back);
      const auto path = straightToolPath(context, agent, context.state, offset, options.step, rng);
      if (path && checker.isValid(path->back())) return path;
    }
  return std::nullopt;
}

LiftClearOutcome liftClear(Simulator& sim, const std::string& agent, const MotionOptions& motion,
                           const LiftClearOptions& options,
                           const std::function<std::uint64_t()>& ik_seed) {
  const PlanningContext now = PlanningContext::observe(sim, motion.backend);
  if (!now.heldBy(agent)) return LiftClearOutcome::NotNeeded;
  const auto checker = now.checker(motion.world());
  if (checker->isValid(now.state)) return LiftClearOutcome::NotNeeded;
  std::mt19937_64 rng(ik_seed());
  const auto path = liftClearPath(now, now.agent(agent), *checker, options, rng);
  if (!path) return LiftClearOutcome::NoRise;
  sim.executePath(*path);
  return LiftClearOutcome::Lifted;
}

}  // namespace tamp::geometry
