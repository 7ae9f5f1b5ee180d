#pragma once
// The TMP Interface between TMP-IDAN's task planner and the Hanoi domain (paper 5.1.1, 6.1.2):
// grounds the costs of the graph's move choices with the knowledge base's move policy when a graph
// becomes live, decides the symbolic steps (a move i -> j is selectable when it is legal and has a
// motion; staged / all_done / not_done from the configuration), grounds pick, hand-over and place
// to the arms of the selected move's plan (the best arm per disk, computed at run time), has the
// motion planner simulate each transition and executes it in the world. A move is selected only
// when the motion planner finds a motion for each of its primitives (pick, hand-over, place);
// what it finds in the way, and every execution that fails, the knowledge base learns (the run's
// world tells it), so that the next choice, in this graph or the next, is another. A disk left in
// a hand by a failed place or hand-over goes on from there (select_move_ij from its rod), or is
// put back on the rod it came from (put_back_on_i, at the cost the policy gives the
// configuration before its pick): the way out when none of its moves has a motion.
//
// The graph's spec (domains/hanoi/hanoi.graph.yaml) is read by hyper-arc name: select_move_ij,
// put_back_on_i, pick_from_i_for_j, place_i_on_j, hand_to_left_from_i / hand_to_right_from_i,
// release_to_*, place_after_handover_on_j, check_after_j, all_disks_on_goal_rod,
// disks_left_to_move, and the augmented update_scene. Every other arc is an error in the spec
// (std::invalid_argument).

#include <optional>
#include <vector>

#include "tamp/domains/hanoi/hanoi_knowledge_base.h"
#include "tamp/domains/hanoi/symbolic_hanoi_world.h"
#include "tamp/idan/tmp_interface.h"

namespace tamp::domains::hanoi {

class HanoiIdanInterface final : public idan::TmpInterface {
 public:
  HanoiIdanInterface(HanoiWorld& world, HanoiKnowledgeBase& kb, HanoiMotionPlanner& planner);

  idan::ConfigurationId currentConfiguration() override { return kb_.configuration(); }
  idan::TransitionResult execute(const idan::AugmentedGraph& graph, idan::ArcId arc) override;
  std::vector<std::pair<idan::ArcId, double>> groundCosts(
      const idan::AugmentedGraph& graph) override;
  double knowledgeBaseSeconds() const override { return kb_seconds_; }

 private:
  /// The primitives of `arc` in the KB's state; nothing when it does not apply there.
  std::optional<std::vector<Primitive>> ground(const idan::HyperArc& arc);
  /// select_move_ij: the KB's best plan of the move whose every primitive the motion planner
  /// simulates with a motion, selected for the rest of the graph.
  idan::TransitionResult selectMove(Move move);
  /// put_back_on_i: the held disk back on `rod` by the KB's best plan with a motion.
  idan::TransitionResult putBack(int rod);
  /// The KB's best plan of `move` whose every primitive the motion planner simulates with a
  /// motion (what it finds in the way learned, the next plan tried); nothing when none is left.
  std::optional<MovePlan> simulatedPlan(Move move);
  /// Executes `plan` in the world, stopping at the first failure (NULL).
  idan::TransitionResult executeAll(const std::vector<Primitive>& plan);

  HanoiWorld& world_;
  HanoiKnowledgeBase& kb_;
  HanoiMotionPlanner& planner_;
  double kb_seconds_ = 0.0;
};

}  // namespace tamp::domains::hanoi
