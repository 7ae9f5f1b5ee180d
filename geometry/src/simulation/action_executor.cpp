#include "tamp/geometry/simulation/action_executor.h"

namespace tamp::geometry {

std::string_view actionStatusName(ActionStatus status) {
  switch (status) {
    case ActionStatus::Done:
      return "done";
    case ActionStatus::NoGrasp:
      return "no_grasp";
    case ActionStatus::NoPlan:
      return "no_plan";
    case ActionStatus::NoPlacePose:
      return "no_place_pose";
    case ActionStatus::NotHolding:
      return "not_holding";
    case ActionStatus::Failed:
      return "failed";
  }
  return "?";
}

ActionExecutor::ActionExecutor(Simulator& simulator, ActionFailures& failures,
                               ExecutorOptions options)
    : sim_(simulator),
      failures_(failures),
      options_(options),
      rng_(options.seed),
      seeds_(options.seed, {{"plan", {1000003u, 0u}}}) {}

MotionOptions ActionExecutor::motion() const {
  MotionOptions m;
  m.attempts = options_.attempts;
  m.time_limit = options_.time_limit;
  m.backend = options_.backend;
  return m;
}

ActionResult ActionExecutor::pick(const std::string& agent, const std::string& object) {
  PickOptions o;
  o.motion = motion();
  o.grasp = options_.grasp;
  o.lift = options_.lift;
  return geometry::pick(
      sim_, agent, object, o, rng_, [this] { return nextSeed(); },
      [this] { return failures_.shouldFail(ActionKind::Pick); });
}

ActionResult ActionExecutor::place(const std::string& agent, const Region& region) {
  PlaceOptions o;
  o.motion = motion();
  o.poses = options_.place_poses;
  o.yaws = {0.0};  // the object keeps its orientation as held
  o.failure = PlaceFailure::Drop;
  const bool fail = sim_.held(agent) && failures_.shouldFail(ActionKind::Place);
  ActionResult r = geometry::place(
      sim_, agent, region, o, rng_, [this] { return nextSeed(); }, fail);
  if (!r.ok()) return r;
  RetreatOptions back;
  back.motion = o.motion;
  back.ik = IkOptions{};
  r.add(retreat(sim_, agent, back, rng_, [this] { return nextSeed(); }));
  return r;
}

}  // namespace tamp::geometry
