#include "tamp/geometry/skills/base_navigation.h"

#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/spaces/SE2StateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>

#include <cmath>
#include <random>

#include "tamp/common/stopwatch.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/planning/planning_context.h"

namespace tamp::geometry {

namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// A uniform SE(2) sampler on our own seeded generator, so that a request gives the same samples
// in every run whatever else OMPL sampled before.
class SeededSe2Sampler : public ob::StateSampler {
 public:
  SeededSe2Sampler(const ob::StateSpace* space, std::uint64_t seed)
      : ob::StateSampler(space), gen_(seed) {}
  void sampleUniform(ob::State* state) override {
    const auto* se2 = space_->as<ob::SE2StateSpace>();
    const ob::RealVectorBounds& b = se2->getBounds();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setX(uniform(b.low[0], b.high[0]));
    s->setY(uniform(b.low[1], b.high[1]));
    s->setYaw(uniform(-M_PI, M_PI));
  }
  void sampleUniformNear(ob::State* state, const ob::State* near, double distance) override {
    const auto* n = near->as<ob::SE2StateSpace::StateType>();
    auto* s = state->as<ob::SE2StateSpace::StateType>();
    s->setX(n->getX() + uniform(-distance, distance));
    s->setY(n->getY() + uniform(-distance, distance));
    s->setYaw(n->getYaw() + uniform(-distance, distance));
    space_->enforceBounds(state);
  }
  void sampleGaussian(ob::State* state, const ob::State* mean, double stddev) override {
    sampleUniformNear(state, mean, stddev);
  }

 private:
  double uniform(double lo, double hi) {
    return std::uniform_real_distribution<double>(lo, hi)(gen_);
  }
  std::mt19937_64 gen_;
};

}  // namespace

bool FloorPlan::isFree(const Eigen::Vector2d& xy, double radius) const {
  if ((xy.array() - radius < min.array()).any() || (xy.array() + radius > max.array()).any())
    return false;
  for (const FloorObstacle& o : obstacles) {
    // The point in the rectangle's frame, then its distance to the rectangle.
    const Eigen::Vector2d d = xy - o.centre;
    const double c = std::cos(o.yaw), s = std::sin(o.yaw);
    const Eigen::Vector2d local(c * d.x() + s * d.y(), -s * d.x() + c * d.y());
    const Eigen::Vector2d outside = (local.cwiseAbs() - o.half_extents).cwiseMax(0.0);
    if (outside.norm() < radius) return false;
  }
  return true;
}

BasePath planBaseMotion(const FloorPlan& plan, const Eigen::Vector3d& start,
                        const Eigen::Vector3d& goal, const BaseNavigationOptions& options) {
  MotionPlanner::setUpOmpl();
  BasePath out;
  const double r = options.footprint_radius;
  if (!plan.isFree(start.head<2>(), r)) {
    out.status = PlanStatus::InvalidStart;
    return out;
  }
  if (!plan.isFree(goal.head<2>(), r)) {
    out.status = PlanStatus::InvalidGoal;
    return out;
  }
  auto space = std::make_shared<ob::SE2StateSpace>();
  ob::RealVectorBounds bounds(2);
  for (int i = 0; i < 2; ++i) {
    bounds.setLow(i, plan.min[i]);
    bounds.setHigh(i, plan.max[i]);
  }
  space->setBounds(bounds);
  const std::uint64_t seed = options.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSe2Sampler>(s, seed); });
  auto si = std::make_shared<ob::SpaceInformation>(space);
  si->setStateValidityChecker([&plan, r](const ob::State* state) {
    const auto* s = state->as<ob::SE2StateSpace::StateType>();
    return plan.isFree(Eigen::Vector2d(s->getX(), s->getY()), r);
  });
  si->setStateValidityCheckingResolution(options.step / space->getMaximumExtent());
  si->setup();
  auto pdef = std::make_shared<ob::ProblemDefinition>(si);
  ob::ScopedState<ob::SE2StateSpace> from(space), to(space);
  from->setXY(start.x(), start.y());
  from->setYaw(start.z());
  to->setXY(goal.x(), goal.y());
  to->setYaw(goal.z());
  pdef->setStartAndGoalStates(from, to);
  auto planner = std::make_shared<og::RRTConnect>(si);
  planner->setProblemDefinition(pdef);
  planner->setup();
  const Stopwatch watch;
  const ob::PlannerStatus status =
      planner->solve(ob::timedPlannerTerminationCondition(options.time_limit));
  out.planning_time = watch.seconds();
  if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution()) return out;
  auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  og::PathSimplifier(si).simplifyMax(path);
  path.interpolate(static_cast<unsigned>(std::ceil(path.length() / options.step)) + 1);
  for (std::size_t k = 0; k < path.getStateCount(); ++k) {
    const auto* s = path.getState(k)->as<ob::SE2StateSpace::StateType>();
    out.poses.emplace_back(s->getX(), s->getY(), s->getYaw());
  }
  out.status = PlanStatus::Solved;
  return out;
}

Eigen::Vector3d basePose(const Agent& base, const Eigen::VectorXd& state) {
  if (base.variables.size() != 3)
    throw GeometryError("basePose: agent '" + base.spec.name + "' has " +
                        std::to_string(base.variables.size()) +
                        " variables; expected a planar base (x, y, yaw)");
  return jointsOf(base, state);
}

std::vector<Eigen::VectorXd> baseStates(const Agent& base, const Eigen::VectorXd& state,
                                        const BasePath& path) {
  double yaw = basePose(base, state).z();
  std::vector<Eigen::VectorXd> out;
  out.reserve(path.poses.size());
  for (const Eigen::Vector3d& pose : path.poses) {
    yaw += std::remainder(pose.z() - yaw, 2 * M_PI);
    out.push_back(withJoints(base, state, Eigen::Vector3d(pose.x(), pose.y(), yaw)));
  }
  return out;
}

}  // namespace tamp::geometry
