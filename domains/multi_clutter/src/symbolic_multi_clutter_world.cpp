#include "tamp/domains/multi_clutter/symbolic_multi_clutter_world.h"

#include <numeric>
#include <stdexcept>
#include <string>

#include "tamp/common/stopwatch.h"

namespace tamp::domains::multi_clutter {
namespace {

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

}  // namespace

SymbolicMultiClutterWorld::SymbolicMultiClutterWorld(const MultiClutterInstance& instance,
                                                     clutter::FailureModel failures,
                                                     std::uint64_t seed)
    : state_(instance),
      failures_(failures, seed),
      executions_(instance.numRobots(), 0),
      failed_(instance.numRobots(), 0) {}

bool SymbolicMultiClutterWorld::execute(const Primitive& p) {
  if (!state_.applicable(p))
    throw std::logic_error(std::string("multi_clutter world: ") + toString(p.kind) + " of " +
                           state_.instance().scene().objects.at(p.object).name + " by robot " +
                           std::to_string(p.robot + 1) + " is not applicable");
  ++executions_[p.robot];
  const bool succeeded = !failures_.nextFails(failureKind(p.kind), p.object);
  if (succeeded)
    state_.apply(p);
  else
    ++failed_[p.robot];
  if (observer_) observer_(p, succeeded);
  return succeeded;
}

std::size_t SymbolicMultiClutterWorld::executions() const {
  return std::accumulate(executions_.begin(), executions_.end(), std::size_t{0});
}
std::size_t SymbolicMultiClutterWorld::failures() const {
  return std::accumulate(failed_.begin(), failed_.end(), std::size_t{0});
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

std::size_t SymbolicMultiClutterMotionPlanner::attempts() const {
  return std::accumulate(attempts_.begin(), attempts_.end(), std::size_t{0});
}
double SymbolicMultiClutterMotionPlanner::seconds() const {
  return std::accumulate(seconds_.begin(), seconds_.end(), 0.0);
}

}  // namespace tamp::domains::multi_clutter
