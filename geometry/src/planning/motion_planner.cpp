#include "tamp/geometry/planning/motion_planner.h"

#include <ompl/base/MotionValidator.h>
#include <ompl/base/PlannerTerminationCondition.h>
#include <ompl/base/ProblemDefinition.h>
#include <ompl/base/ScopedState.h>
#include <ompl/base/SpaceInformation.h>
#include <ompl/base/goals/GoalStates.h>
#include <ompl/base/spaces/RealVectorStateSpace.h>
#include <ompl/geometric/PathGeometric.h>
#include <ompl/geometric/PathSimplifier.h>
#include <ompl/geometric/planners/kpiece/BKPIECE1.h>
#include <ompl/geometric/planners/kpiece/KPIECE1.h>
#include <ompl/geometric/planners/prm/PRM.h>
#include <ompl/geometric/planners/rrt/BiTRRT.h>
#include <ompl/geometric/planners/rrt/RRT.h>
#include <ompl/geometric/planners/rrt/RRTConnect.h>
#include <ompl/geometric/planners/rrt/RRTstar.h>
#include <ompl/util/Console.h>
#include <ompl/util/RandomNumbers.h>

#include <cmath>
#include <mutex>

#include "tamp/common/stopwatch.h"
#include "tamp/geometry/geometry_error.h"
#include "tamp/geometry/planning/planning_context.h"
#include "tamp/geometry/robot/kinematic_chain.h"

namespace tamp::geometry {
namespace {

namespace ob = ompl::base;
namespace og = ompl::geometric;

// A uniform sampler whose random stream is seeded by the request, so that a query gives the
// same samples every run.
class SeededSampler : public ob::RealVectorStateSampler {
 public:
  SeededSampler(const ob::StateSpace* space, std::uint64_t seed)
      : ob::RealVectorStateSampler(space) {
    rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed * 2654435761u + 1));
  }
};

// OMPL's validity checker over the agent's joints: the other variables come from the start.
class AgentValidityChecker : public ob::StateValidityChecker {
 public:
  AgentValidityChecker(const ob::SpaceInformationPtr& si, CollisionChecker& checker,
                       const Eigen::VectorXd& full, const std::vector<int>& variables)
      : ob::StateValidityChecker(si), checker_(checker), full_(full), variables_(variables) {}

  bool isValid(const ob::State* state) const override {
    const auto* s = state->as<ob::RealVectorStateSpace::StateType>();
    for (std::size_t i = 0; i < variables_.size(); ++i) full_[variables_[i]] = s->values[i];
    return checker_.isValid(full_);
  }

 private:
  CollisionChecker& checker_;
  mutable Eigen::VectorXd full_;  // OMPL calls isValid const; the buffer is ours alone
  const std::vector<int>& variables_;
};

// Checks an edge in edgeChecks' steps: no point of the arm moves more than the bound between two
// checked states, whatever the joints' lever arms (OMPL's own validator steps by joint distance).
class DisplacementMotionValidator : public ob::MotionValidator {
 public:
  DisplacementMotionValidator(const ob::SpaceInformationPtr& si, Eigen::VectorXd lever,
                              double max_displacement)
      : ob::MotionValidator(si), lever_(std::move(lever)), max_displacement_(max_displacement) {}

  bool checkMotion(const ob::State* s1, const ob::State* s2) const override {
    std::pair<ob::State*, double> unused{nullptr, 0.0};
    return checkMotion(s1, s2, unused);
  }

  bool checkMotion(const ob::State* s1, const ob::State* s2,
                   std::pair<ob::State*, double>& last_valid) const override {
    const int n = edgeChecks(values(s1), values(s2), lever_, max_displacement_);
    ob::State* test = si_->allocState();
    bool ok = true;
    int k = 1;
    for (; k <= n && ok; ++k) {
      si_->getStateSpace()->interpolate(s1, s2, static_cast<double>(k) / n, test);
      ok = si_->isValid(test);
    }
    if (!ok) {
      last_valid.second = static_cast<double>(k - 2) / n;
      if (last_valid.first)
        si_->getStateSpace()->interpolate(s1, s2, last_valid.second, last_valid.first);
      ++invalid_;
    } else {
      ++valid_;
    }
    si_->freeState(test);
    return ok;
  }

 private:
  Eigen::VectorXd values(const ob::State* s) const {
    const auto* v = s->as<ob::RealVectorStateSpace::StateType>();
    Eigen::VectorXd q(lever_.size());
    for (Eigen::Index i = 0; i < q.size(); ++i) q[i] = v->values[i];
    return q;
  }
  Eigen::VectorXd lever_;
  double max_displacement_;
};

// RRT and RRTConnect with their own random stream (goal bias, goal sampling) seeded by the
// request too: OMPL seeds a planner's RNG from a process-wide sequence, so without this the same
// request would plan differently depending on how many planners the process made before.
template <class Planner>
class Seeded final : public Planner {
 public:
  Seeded(const ob::SpaceInformationPtr& si, std::uint64_t seed) : Planner(si) {
    this->rng_.setLocalSeed(static_cast<std::uint_fast32_t>(seed * 0x9e3779b97f4a7c15ull + 7));
  }
};

ob::PlannerPtr makePlanner(const std::string& name, const ob::SpaceInformationPtr& si,
                           std::uint64_t seed) {
  if (name == "RRTConnect") return std::make_shared<Seeded<og::RRTConnect>>(si, seed);
  if (name == "RRT") return std::make_shared<Seeded<og::RRT>>(si, seed);
  if (name == "RRTstar") return std::make_shared<og::RRTstar>(si);
  if (name == "BiTRRT") return std::make_shared<og::BiTRRT>(si);
  if (name == "KPIECE1") return std::make_shared<og::KPIECE1>(si);
  if (name == "BKPIECE1") return std::make_shared<og::BKPIECE1>(si);
  if (name == "PRM") return std::make_shared<og::PRM>(si);
  std::string known;
  for (const std::string& n : MotionPlanner::plannerNames())
    known += (known.empty() ? "" : ", ") + n;
  throw GeometryError("MotionPlanner: unknown planner '" + name + "' (expected one of: " + known +
                      ")");
}

}  // namespace

int edgeChecks(const Eigen::VectorXd& from, const Eigen::VectorXd& to, const Eigen::VectorXd& lever,
               double max_displacement) {
  const double sweep = (to - from).cwiseAbs().dot(lever);
  return std::max(1, static_cast<int>(std::ceil(sweep / max_displacement)));
}

Eigen::VectorXd leverArms(const RobotModel& robot, const Agent& agent, const Eigen::VectorXd& state,
                          double margin) {
  std::vector<Eigen::Vector3d> frames;
  for (int v : agent.variables)
    for (const Joint& j : robot.joints())
      if (j.variable == v) frames.push_back(robot.linkPose(state, j.child_link).translation());
  const int tool = agent.spec.gripper
                       ? robot.linkIndex(agent.spec.gripper->tool_link).value_or(agent.tip_link)
                       : agent.tip_link;
  frames.push_back(robot.linkPose(state, tool).translation());
  Eigen::VectorXd lever =
      Eigen::VectorXd::Constant(static_cast<Eigen::Index>(agent.variables.size()), margin);
  for (Eigen::Index i = lever.size() - 1; i >= 0; --i) {
    const auto k = static_cast<std::size_t>(i);
    lever[i] +=
        (frames[k + 1] - frames[k]).norm() + (i + 1 < lever.size() ? lever[i + 1] - margin : 0.0);
  }
  return lever;
}

bool segmentValid(const RobotModel& robot, const Agent& agent, CollisionChecker& checker,
                  const Eigen::VectorXd& from, const Eigen::VectorXd& to, double max_displacement,
                  double reach_margin) {
  const Eigen::VectorXd lever = leverArms(robot, agent, from, reach_margin);
  const int n = edgeChecks(jointsOf(agent, from), jointsOf(agent, to), lever, max_displacement);
  for (int k = 0; k <= n; ++k)
    if (!checker.isValid(from + (to - from) * (static_cast<double>(k) / n))) return false;
  return true;
}

std::string_view planStatusName(PlanStatus status) {
  switch (status) {
    case PlanStatus::Solved:
      return "solved";
    case PlanStatus::Timeout:
      return "timeout";
    case PlanStatus::InvalidStart:
      return "invalid_start";
    case PlanStatus::InvalidGoal:
      return "invalid_goal";
    case PlanStatus::NoIkSolution:
      return "no_ik_solution";
  }
  return "?";
}

std::vector<std::string> MotionPlanner::plannerNames() {
  return {"RRTConnect", "RRT", "RRTstar", "BiTRRT", "KPIECE1", "BKPIECE1", "PRM"};
}

void MotionPlanner::setUpOmpl() {
  // OMPL seeds every RNG it creates from one process-wide generator; fixing it once makes runs
  // repeatable (it must happen before OMPL creates its first RNG). Its INFO lines are noise here.
  static std::once_flag once;
  std::call_once(once, [] {
    ompl::msg::setLogLevel(ompl::msg::LOG_ERROR);
    ompl::RNG::setSeed(20261213u);
  });
}

MotionPlanner::MotionPlanner(std::shared_ptr<const RobotModel> robot,
                             const Eigen::Isometry3d& robot_base, const CollisionChecker& checker,
                             MotionPlannerOptions options)
    : robot_(std::move(robot)),
      robot_base_(robot_base),
      checker_(checker.clone()),
      options_(options) {
  setUpOmpl();
}

MotionPlanner::~MotionPlanner() = default;

std::vector<Eigen::VectorXd> MotionPlanner::goalConfigurations(const Agent& agent,
                                                               const Eigen::VectorXd& start,
                                                               const Eigen::Isometry3d& pose,
                                                               int count, std::uint64_t seed,
                                                               const Deadline& deadline) {
  std::mt19937_64 rng(seed);
  const Eigen::Isometry3d base = robot_base_ * robot_->linkPose(start, agent.base_link);
  const Eigen::Isometry3d target = base.inverse() * pose;
  Eigen::VectorXd full = start;
  IkOptions ik;
  ik.filter = [&](const Eigen::VectorXd& q) {
    setJoints(agent, q, full);
    return checker_->isValid(full);
  };
  std::vector<Eigen::VectorXd> out;
  Eigen::VectorXd seed_q = jointsOf(agent, start);
  for (int n = 0; n < count * 3 && static_cast<int>(out.size()) < count; ++n) {
    if (deadline.expired()) break;
    IkResult r = agent.chain->inverse(target, n == 0 ? seed_q : Eigen::VectorXd(), rng, ik);
    if (!r.solution) break;  // all restarts failed once: more tries will rarely help
    bool distinct = true;
    for (const Eigen::VectorXd& q : out) distinct &= (q - *r.solution).norm() > 1e-3;
    if (distinct) out.push_back(*r.solution);
  }
  return out;
}

PlanResult MotionPlanner::plan(const PlanRequest& request) {
  const Agent& agent = robot_->agent(request.agent);
  if (request.start.size() != robot_->variableCount())
    throw GeometryError("MotionPlanner: start state has " + std::to_string(request.start.size()) +
                        " values, robot '" + robot_->name() + "' expects " +
                        std::to_string(robot_->variableCount()));
  if (request.goal_joints.size() == 0 && request.goal_poses.empty() && request.goal_states.empty())
    throw GeometryError("MotionPlanner: request for agent '" + request.agent +
                        "' has no goal_joints, goal_poses or goal_states");
  const int dof = static_cast<int>(agent.variables.size());
  if (request.goal_joints.size() != 0 && request.goal_joints.size() != dof)
    throw GeometryError("MotionPlanner: goal_joints has " +
                        std::to_string(request.goal_joints.size()) + " values, agent '" +
                        request.agent + "' has " + std::to_string(dof) + " joints");
  PlanResult result;
  const std::uint64_t checks_before = checker_->checkCount();
  auto finish = [&](PlanStatus status) {
    result.status = status;
    result.collision_checks = checker_->checkCount() - checks_before;
    return result;
  };
  if (request.deadline.expired()) return finish(PlanStatus::Timeout);
  if (!robot_->withinLimits(request.start, 1e-6) || !checker_->isValid(request.start))
    return finish(PlanStatus::InvalidStart);

  // Goal configurations.
  std::vector<Eigen::VectorXd> goals;
  const Stopwatch ik_watch;
  if (request.goal_joints.size() != 0) {
    Eigen::VectorXd full = request.start;
    setJoints(agent, request.goal_joints, full);
    if (!robot_->withinLimits(full, 1e-6) || !checker_->isValid(full))
      return finish(PlanStatus::InvalidGoal);
    goals.push_back(request.goal_joints);
  }
  // goal_states next: the path's end tells which of them it reached.
  std::vector<int> goal_state_of;  // goals[first + k] is goal_states[goal_state_of[k]]
  for (std::size_t k = 0; k < request.goal_states.size(); ++k) {
    if (request.goal_states[k].size() != dof)
      throw GeometryError("MotionPlanner: a goal state has " +
                          std::to_string(request.goal_states[k].size()) + " values, agent '" +
                          request.agent + "' has " + std::to_string(dof) + " joints");
    Eigen::VectorXd full = request.start;
    setJoints(agent, request.goal_states[k], full);
    if (!robot_->withinLimits(full, 1e-6) || !checker_->isValid(full)) continue;
    goal_state_of.push_back(static_cast<int>(k));
    goals.push_back(request.goal_states[k]);
  }
  if (goals.empty() && !request.goal_states.empty() && request.goal_joints.size() == 0 &&
      request.goal_poses.empty())
    return finish(PlanStatus::InvalidGoal);
  for (std::size_t p = 0; p < request.goal_poses.size(); ++p)
    for (Eigen::VectorXd& q :
         goalConfigurations(agent, request.start, request.goal_poses[p],
                            request.ik_samples_per_pose, request.seed + 7919 * p, request.deadline))
      goals.push_back(std::move(q));
  result.ik_time = ik_watch.seconds();
  result.goal_configurations = static_cast<int>(goals.size());
  if (goals.empty()) return finish(PlanStatus::NoIkSolution);

  auto space = std::make_shared<ob::RealVectorStateSpace>(dof);
  ob::RealVectorBounds bounds(dof);
  for (int i = 0; i < dof; ++i) {
    bounds.setLow(i, agent.chain->lower()[i]);
    bounds.setHigh(i, agent.chain->upper()[i]);
  }
  space->setBounds(bounds);
  const std::uint64_t seed = request.seed;
  space->setStateSamplerAllocator(
      [seed](const ob::StateSpace* s) { return std::make_shared<SeededSampler>(s, seed); });
  const Eigen::VectorXd lever = leverArms(*robot_, agent, request.start, options_.reach_margin);
  // Planned with OMPL's joint-distance steps; a solution whose edges fail the displacement bound
  // (edgeChecks) is planned once more with the bound on every edge.
  ob::SpaceInformationPtr si;
  ob::ProblemDefinitionPtr pdef;
  for (const bool bounded : {false, true}) {
    si = std::make_shared<ob::SpaceInformation>(space);
    si->setStateValidityChecker(
        std::make_shared<AgentValidityChecker>(si, *checker_, request.start, agent.variables));
    si->setStateValidityCheckingResolution(options_.max_step / space->getMaximumExtent());
    if (bounded)
      si->setMotionValidator(
          std::make_shared<DisplacementMotionValidator>(si, lever, options_.max_displacement));
    si->setup();

    pdef = std::make_shared<ob::ProblemDefinition>(si);
    ob::ScopedState<> start(space);
    const Eigen::VectorXd q0 = jointsOf(agent, request.start);
    for (int i = 0; i < dof; ++i) start[i] = q0[i];
    pdef->addStartState(start);
    auto goal = std::make_shared<ob::GoalStates>(si);
    for (const Eigen::VectorXd& g : goals) {
      ob::ScopedState<> gs(space);
      for (int i = 0; i < dof; ++i) gs[i] = g[i];
      goal->addState(gs);
    }
    pdef->setGoal(goal);

    ob::PlannerPtr planner = makePlanner(request.planner, si, request.seed);
    for (const auto& [key, value] : request.planner_params)
      if (!planner->params().setParam(key, value))
        throw GeometryError("MotionPlanner: planner '" + request.planner + "' has no parameter '" +
                            key + "' accepting '" + value + "'");
    planner->setProblemDefinition(pdef);
    planner->setup();
    const Stopwatch solve_watch;
    const ob::PlannerStatus status = planner->solve(
        ob::timedPlannerTerminationCondition(request.deadline.cap(request.time_limit)));
    result.planning_time += solve_watch.seconds();
    if (status != ob::PlannerStatus::EXACT_SOLUTION || !pdef->hasExactSolution())
      return finish(PlanStatus::Timeout);
    auto& solution = *pdef->getSolutionPath()->as<og::PathGeometric>();
    if (request.simplify) {
      const Stopwatch simplify_watch;
      og::PathSimplifier simplifier(si);
      simplifier.simplifyMax(solution);
      result.simplify_time += simplify_watch.seconds();
    }
    if (bounded) break;
    const DisplacementMotionValidator fine(si, lever, options_.max_displacement);
    bool swept_clear = true;
    for (std::size_t k = 0; k + 1 < solution.getStateCount() && swept_clear; ++k)
      swept_clear = fine.checkMotion(solution.getState(k), solution.getState(k + 1));
    if (swept_clear) break;
    ++result.replanned_bounded;
  }

  auto& path = *pdef->getSolutionPath()->as<og::PathGeometric>();
  result.path_length = path.length();
  {
    const auto* end =
        path.getState(path.getStateCount() - 1)->as<ob::RealVectorStateSpace::StateType>();
    const std::size_t first_state = request.goal_joints.size() != 0 ? 1 : 0;
    double nearest = 1e-3;  // OMPL ends a path at a goal state, or within its threshold of it
    for (std::size_t k = 0; k < goal_state_of.size(); ++k) {
      double d = 0.0;
      for (int i = 0; i < dof; ++i) d += std::abs(end->values[i] - goals[first_state + k][i]);
      if (d < nearest) {
        nearest = d;
        result.goal_state = goal_state_of[k];
      }
    }
  }
  for (std::size_t k = 0; k < path.getStateCount(); ++k) {
    const auto* s = path.getState(k)->as<ob::RealVectorStateSpace::StateType>();
    Eigen::VectorXd full = request.start;
    for (int i = 0; i < dof; ++i) full[agent.variables[i]] = s->values[i];
    result.path.push_back(std::move(full));
  }
  return finish(PlanStatus::Solved);
}

}  // namespace tamp::geometry
