#include "tamp/geometry/skills/store.h"

#include <algorithm>
#include <cmath>

#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/scene/table_scene_generator.h"

namespace tamp::geometry {

std::vector<Eigen::Vector2d> arcSlots(const Eigen::Vector2d& centre,
                                      const std::vector<double>& radii, double pitch,
                                      const Region& region, double margin) {
  std::vector<Eigen::Vector2d> slots;
  for (const double r : radii) {
    if (r <= 0.0 || pitch >= 2 * r) continue;
    const double step = 2 * std::asin(pitch / (2 * r));
    const int n = static_cast<int>(std::floor(2 * M_PI / step));
    for (int i = 0; i < n; ++i) {
      const double bearing = -M_PI + i * step;
      const Eigen::Vector2d at = centre + r * Eigen::Vector2d(std::cos(bearing), std::sin(bearing));
      if (region.containsFootprint(at, margin)) slots.push_back(at);
    }
  }
  return slots;
}

std::vector<Eigen::Isometry3d> storePoses(const PlanningContext& context,
                                          const std::string& agent_name,
                                          const std::vector<Eigen::Vector2d>& slots,
                                          double surface_z, const StoreOptions& options) {
  const std::optional<std::string> held = context.heldBy(agent_name);
  if (!held) return {};
  const Body& body = *context.scene.findBody(*held);
  const Agent& agent = context.agent(agent_name);
  const Eigen::Vector2d base = context.chainBase(agent).translation().head<2>();
  const Eigen::Vector2d approach =
      (context.toolPose(agent, context.state).linear() * agent.spec.gripper->approach_axis)
          .head<2>();
  const double held_bearing = std::atan2(approach.y(), approach.x());
  std::vector<Eigen::Isometry3d> poses;
  int tried = 0;
  for (const Eigen::Vector2d& slot : slots) {
    const bool taken =
        std::any_of(context.scene.movable.begin(), context.scene.movable.end(), [&](const Body& o) {
          return o.name != body.name &&
                 (o.pose.translation().head<2>() - slot).norm() <
                     footprintRadius(body) + footprintRadius(o) + options.slot_clearance;
        });
    if (taken) continue;
    const Eigen::Vector2d out = slot - base;
    for (const double turn : options.turns) {
      Eigen::Isometry3d pose = Eigen::Isometry3d::Identity();
      pose.linear() = Eigen::AngleAxisd(std::atan2(out.y(), out.x()) - held_bearing + turn,
                                        Eigen::Vector3d::UnitZ()) *
                      body.pose.linear();
      pose.translation() = Eigen::Vector3d(slot.x(), slot.y(), surface_z + body.shape.halfHeight());
      poses.push_back(pose);
    }
    if (++tried == options.slots) break;
  }
  return poses;
}

ActionResult storeInSlots(Simulator& sim, const std::string& agent_name,
                          const std::vector<Eigen::Vector2d>& slots, double surface_z,
                          const StoreOptions& options, std::mt19937_64& rng,
                          const std::function<std::uint64_t()>& next_seed, bool fail) {
  ActionResult r;
  if (!sim.held(agent_name)) {
    r.status = ActionStatus::NotHolding;
    return r;
  }
  const std::vector<Eigen::Isometry3d> poses =
      storePoses(PlanningContext::observe(sim, options.place.motion.backend), agent_name, slots,
                 surface_z, options);
  if (poses.empty()) {
    r.status = ActionStatus::NoPlacePose;
    return r;
  }
  return placeAt(sim, agent_name, poses, options.place, rng, next_seed, fail);
}

}  // namespace tamp::geometry
