#pragma once
// The TMP Interface as the task planner sees it (paper section 5.1.1, Workflow 1 lines 13-27):
// it receives a symbolic transition, grounds its actions and agents with the knowledge base,
// has the motion planner simulate candidate motions P, executes the best one (FBT) and the next
// ones while execution fails, and answers with the new configuration, or NULL when P was empty
// (no motion) or every candidate failed, or that the actions cannot be grounded in this
// configuration at all (a task-level fact: the arc is infeasible in this graph). Domains
// implement it; the TMP-IDAN loop (tmp_idan_loop.h) drives it.

#include <string>
#include <utility>
#include <vector>

#include "tamp/idan/augmented_graph.h"

namespace tamp::idan {

struct TransitionResult {
  enum class Kind : std::uint8_t {
    kExecuted,  ///< a candidate executed: the workspace is new_configuration
    /// The actions cannot be grounded here (an argument, an arm, a precondition): the arc is
    /// infeasible in this graph.
    kNoMotion,
    /// NULL: no candidate motion (P empty), or every execution failed; with no other optimal
    /// transition executed, the loop grows a new graph from the same configuration.
    kAllExecutionsFailed
  };
  Kind kind = Kind::kNoMotion;
  ConfigurationId new_configuration = 0;
  /// For run traces, not read by the loop: what the interface grounded the arc's actions to, one
  /// entry per primitive (e.g. "grasp robot2 o14"; empty when they could not be grounded), and
  /// what it can tell of why there was no motion (e.g. what was in the way).
  std::vector<std::string> grounded;
  std::string note;

  static TransitionResult executed(ConfigurationId nc) { return {Kind::kExecuted, nc, {}, {}}; }
  static TransitionResult noMotion() { return {Kind::kNoMotion, 0, {}, {}}; }
  static TransitionResult allFailed() { return {Kind::kAllExecutionsFailed, 0, {}, {}}; }
  /// This result with what the interface grounded and noted (for traces).
  TransitionResult with(std::vector<std::string> grounded_primitives, std::string why = {}) && {
    grounded = std::move(grounded_primitives);
    note = std::move(why);
    return std::move(*this);
  }
};

class TmpInterface {
 public:
  virtual ~TmpInterface() = default;
  /// The knowledge base's current configuration (what NAG binds INIT#i to).
  virtual ConfigurationId currentConfiguration() = 0;
  /// Req(TMPI, [a, r]) for hyper-arc `arc` of the live graph `graph`.
  virtual TransitionResult execute(const AugmentedGraph& graph, ArcId arc) = 0;
  /// Seconds of task-planning work done inside execute() so far (grounding a hyper-arc's
  /// arguments with the knowledge base): part of the task planning the loop's time limit holds.
  virtual double knowledgeBaseSeconds() const { return 0.0; }
  /// Run-time costs of hyper-arcs of `graph`, which has just become the live graph (the first,
  /// a next or a retry graph): (arc, cost) pairs the loop sets before searching it, so that the
  /// knowledge base's grounding of a choice (which move, which object) is a cost the graph-net
  /// search sees. Default: none, the spec's costs. Time spent here is knowledge-base time.
  virtual std::vector<std::pair<ArcId, double>> groundCosts(const AugmentedGraph& graph) {
    (void)graph;
    return {};
  }
};

}  // namespace tamp::idan
