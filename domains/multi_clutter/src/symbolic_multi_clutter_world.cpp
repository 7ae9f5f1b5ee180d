#include "tamp/domains/multi_clutter/symbolic_multi_clutter_world.h"

#include <numeric>
#include <stdexcept>
#include <string>

#include "tamp/common/stopwatch.h"

namespace tamp::domains::multi_clutter {

clutter::PrimitiveKind failureKind(Primitive::Kind kind) {
  switch (kind) {
    case Primitive::Kind::kGrasp:
      return clutter::PrimitiveKind::kGrasp;
    case Primitive::Kind::kStore:
      return clutter::PrimitiveKind::kPlaceInStorage;
    case Primitive::Kind::kRetrieve:
      return clutter::PrimitiveKind::kLift;
  }
  return clutter::PrimitiveKind::kGrasp;
}

std::size_t MultiClutterWorld::executions() const {
  return std::accumulate(executions_.begin(), executions_.end(), std::size_t{0});
}
std::size_t MultiClutterWorld::failures() const {
  return std::accumulate(failed_.begin(), failed_.end(), std::size_t{0});
}

void MultiClutterWorld::executed(const Primitive& p, bool succeeded, bool drawn) {
  ++executions_[p.robot];
  if (!succeeded) ++failed_[p.robot];
  last_failure_drawn_ = !succeeded && drawn;
  for (const auto& observer : observers_) observer(p, succeeded);
}

std::size_t MultiClutterMotionPlanner::totalAttempts(std::size_t robots) const {
  std::size_t total = 0;
  for (RobotId r = 0; r < robots; ++r) total += attempts(r);
  return total;
}
double MultiClutterMotionPlanner::totalSeconds(std::size_t robots) const {
  double total = 0;
  for (RobotId r = 0; r < robots; ++r) total += seconds(r);
  return total;
}

SymbolicMultiClutterWorld::SymbolicMultiClutterWorld(const MultiClutterInstance& instance,
                                                     clutter::FailureModel failures,
                                                     std::uint64_t seed)
    : MultiClutterWorld(instance.numRobots()), state_(instance), failures_(failures, seed) {}

bool SymbolicMultiClutterWorld::execute(const Primitive& p) {
  if (!state_.applicable(p))
    throw std::logic_error(std::string("multi_clutter world: ") + toString(p.kind) + " of " +
                           state_.instance().scene().objects.at(p.object).name + " by robot " +
                           std::to_string(p.robot + 1) + " is not applicable");
  const bool succeeded = !failures_.nextFails(failureKind(p.kind), p.object);
  if (succeeded) state_.apply(p);
  executed(p, succeeded, true);  // the only failures here are the model's
  return succeeded;
}

SymbolicMultiClutterMotionPlanner::SymbolicMultiClutterMotionPlanner(std::size_t robots,
                                                                     int candidates)
    : candidates_(candidates), attempts_(robots, 0), seconds_(robots, 0.0) {}

int SymbolicMultiClutterMotionPlanner::simulate(const std::vector<Primitive>& plan,
                                                const MultiClutterState& state) {
  MultiClutterState scratch = state;
  for (const Primitive& p : plan) {
    const Stopwatch watch;
    const bool ok = scratch.applicable(p);
    attempts_[p.robot] += ok ? static_cast<std::size_t>(candidates_) : 1;
    if (ok) scratch.apply(p);
    seconds_[p.robot] += watch.seconds();
    if (!ok) return 0;
  }
  return candidates_;
}

}  // namespace tamp::domains::multi_clutter
