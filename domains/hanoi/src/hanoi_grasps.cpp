#include "tamp/domains/hanoi/hanoi_grasps.h"

namespace tamp::domains::hanoi {

namespace tg = tamp::geometry;

namespace {

constexpr double kStandoff = 0.10;  // m, pre-grasp back along the approach
constexpr int kBranches = 2;        // IK solutions tried per grasp pose

}  // namespace

std::vector<tg::Grasp> rimGrasps(const HanoiScene& scene, const tg::PlanningContext& ctx,
                                 const tg::Agent& agent, const Eigen::Vector3d& centre,
                                 const Eigen::Vector3d& from, int size,
                                 tg::CollisionChecker& checker, std::mt19937_64& rng) {
  std::vector<tg::Grasp> out;
  // The fingers close on the rim's chord (HanoiScene::grasp_depth): open a little wider.
  const double opening = scene.graspChord(size) + 0.005;
  Eigen::VectorXd open = ctx.state;
  if (agent.spec.gripper) ctx.robot->setGripperOpening(agent, opening + 0.01, open);
  for (const double pitch : scene.approach_pitches)
    for (const bool flipped : {false, true}) {
      tg::Grasp g;
      g.angle = pitch;
      g.tool_pose = scene.graspPose(centre, from, size, pitch, flipped);
      g.pre_grasp = g.tool_pose;
      g.pre_grasp.translation() -= kStandoff * (g.tool_pose.linear() * Eigen::Vector3d::UnitX());
      g.opening = opening;
      g.axis_distance = scene.diskRadius(size) - scene.grasp_depth;
      tg::IkOptions ik;
      ik.max_attempts = 8;
      ik.filter = tg::validIn(agent, open, checker);
      // Solutions in a few IK branches (and both flips): in some the arm's rolls would cross
      // +-pi (a full turn of the wrist) before the lift clears the rod.
      for (int branch = 0; branch < kBranches; ++branch) {
        const auto q = tg::solveIkAt(ctx, agent, g.tool_pose,
                                     tg::ikBranchSeed(agent, ctx.state, branch), rng, ik);
        if (!q) continue;
        g.joints = *q;
        out.push_back(g);
      }
    }
  return out;
}

}  // namespace tamp::domains::hanoi
