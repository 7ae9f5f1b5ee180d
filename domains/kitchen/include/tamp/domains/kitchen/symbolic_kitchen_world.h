#pragma once
// What the kitchen loops need of a world and of a motion planner, and the symbolic ones: the
// ground truth KitchenState, and the in-the-loop simulation answering from the layout
// (kitchen_layout.h) whether a primitive has a motion in a state. The motion level counts its
// attempts and time per agent (the paper's three: right arm, left arm, base); the non-geometric
// actions have no motion to plan. No execution failures are modelled: every feasible execution
// succeeds.
#include <array>
#include <cstddef>
#include <optional>
#include <string>
#include <vector>

#include "tamp/domains/kitchen/kitchen_layout.h"
#include "tamp/domains/kitchen/kitchen_state.h"

namespace tamp::domains::kitchen {

/// The motion level's agents, in the order of the paper's table.
enum class Agent : std::uint8_t { kRightArm, kLeftArm, kBase };
inline constexpr int kAgents = 3;
const char* toString(Agent agent);
/// The agent of a geometric primitive; nothing for the non-geometric ones.
std::optional<Agent> agentOf(const Primitive& p);

/// What a world counts of its executions: by agent (the non-geometric ones in none), and the
/// picks of a radish from its initial pose (the times one was moved off it).
struct KitchenExecutionCounts {
  std::array<std::size_t, kAgents> by_agent{};
  std::size_t non_geometric = 0, radish_moves = 0;
  /// Counts `p`, executed from `before`.
  void count(const KitchenState& before, const Primitive& p);
};

class KitchenWorld {
 public:
  virtual ~KitchenWorld() = default;
  /// Executes `p`: true when it succeeded.
  virtual bool execute(const Primitive& p) = 0;
  virtual const KitchenState& state() const = 0;
  virtual std::size_t executions() const = 0;
  virtual std::size_t failures() const = 0;
  virtual const KitchenExecutionCounts& counts() const = 0;
  /// What keeps the goal from holding in the world, one line each (the run record's
  /// `goal_unmet`); empty when it holds. Default: the state's (KitchenState::unmetGoal).
  virtual std::vector<std::string> goalUnmet() const { return state().unmetGoal(); }
};

/// What the motion level found: `primitive` has no motion in the state it was asked in.
struct KitchenObstruction {
  Primitive primitive;
  /// The state a query of the simulator was made in, when that query found no motion (its draws
  /// are chance, as a failed execution's are); nothing when the layout or a rule refused it.
  std::optional<KitchenState> queried_in;
};

struct AgentFigures {
  std::size_t attempts = 0, executions = 0;
  double seconds = 0.0;
};

/// The attempts and seconds of every agent together.
std::size_t totalAttempts(const std::array<AgentFigures, kAgents>& agents);
double totalSeconds(const std::array<AgentFigures, kAgents>& agents);

class KitchenMotionPlanner {
 public:
  virtual ~KitchenMotionPlanner() = default;
  /// Candidate motions realising `plan` from `state`; 0 when a primitive has none.
  virtual int simulate(const std::vector<Primitive>& plan, const KitchenState& state) = 0;
  virtual std::size_t attempts() const = 0;
  virtual double seconds() const = 0;
  virtual const std::array<AgentFigures, kAgents>& agents() const = 0;
  /// Why the last simulate() that returned 0 found no motion; nothing when a rule of the task
  /// failed (not a geometric obstruction).
  virtual std::optional<KitchenObstruction> lastObstruction() const = 0;
};

/// The ground truth. Throws std::logic_error for a primitive that is not possible or has no motion
/// (a planner bug: the loops simulate before they execute).
class SymbolicKitchenWorld final : public KitchenWorld {
 public:
  SymbolicKitchenWorld(const KitchenLayout& layout, KitchenState start);
  bool execute(const Primitive& p) override;
  const KitchenState& state() const override { return state_; }
  std::size_t executions() const override { return executions_; }
  std::size_t failures() const override { return 0; }
  const KitchenExecutionCounts& counts() const override { return counts_; }

 private:
  const KitchenLayout& layout_;
  KitchenState state_;
  std::size_t executions_ = 0;
  KitchenExecutionCounts counts_;
};

/// The in-the-loop simulation on the layout: one candidate motion per feasible plan, one attempt
/// per geometric primitive simulated (by its agent).
class SymbolicKitchenMotionPlanner final : public KitchenMotionPlanner {
 public:
  explicit SymbolicKitchenMotionPlanner(const KitchenLayout& layout) : layout_(layout) {}
  int simulate(const std::vector<Primitive>& plan, const KitchenState& state) override;
  std::size_t attempts() const override { return totalAttempts(agents_); }
  double seconds() const override { return totalSeconds(agents_); }
  const std::array<AgentFigures, kAgents>& agents() const override { return agents_; }
  std::optional<KitchenObstruction> lastObstruction() const override { return obstruction_; }

 private:
  const KitchenLayout& layout_;
  std::array<AgentFigures, kAgents> agents_{};
  std::optional<KitchenObstruction> obstruction_;
};

}  // namespace tamp::domains::kitchen
