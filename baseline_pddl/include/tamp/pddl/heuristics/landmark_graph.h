#pragma once
// Fact landmarks of a ground task and orders between them, for the landmark-count heuristic.
//
// Landmarks: Zhu & Givan's propagation over the relaxed planning graph ("Landmark extraction via
// planning graph propagation", ICAPS 2003 doctoral consortium), which is h^m landmark extraction
// with m = 1 (Keyder, Richter & Helmert, "Sound and complete landmarks for and/or graphs", ECAI
// 2010): from the initial state, every atom a gets the label L(a) = {a} ∪ ⋂ over its reached
// achievers o of L(o), with L(o) = ⋃ over o's preconditions of their labels (the greatest fixpoint,
// found by a worklist that only ever shrinks labels). The landmarks are ⋃ over the goal atoms of
// their labels: exactly the atoms that every relaxed plan, so every plan, makes true (the method
// is complete for atomic landmarks of the delete relaxation). Negative conditions are ignored and
// each conditional effect is its own relaxed operator, as in the relaxation heuristics.
//
// Orders (Richter & Westphal, "The LAMA planner", JAIR 2010, section 3):
// - natural p -> q: p ∈ L(q), p ≠ q (p is true at some point before q first becomes true);
// - greedy-necessary p ->gn q: p is a precondition of every possible first achiever of q (an
//   achiever o with q ∉ L(o)), so p is true in the state where q first becomes true;
// - reasonable p ->r q for a goal landmark q (Hoffmann, Porteous & Sebastia, JAIR 2004, as Fast
//   Downward's lm_reasonable_orders_hps for goals): achieving p makes q false, because p and q are
//   mutex (mutex_groups.h) or every achiever of p deletes q, so q is best achieved after p.
// Landmarks true in the initial state are kept (they matter when they must be true again).
#include <vector>

#include "tamp/pddl/ground_task.h"

namespace tamp::pddl {

class LandmarkGraph {
 public:
  struct Landmark {
    int atom = 0;
    bool is_goal = false;
    bool true_initially = false;
    std::vector<int> achievers;  ///< ground operators that add the atom (conditionally too)
    std::vector<int> greedy_necessary_children;  ///< landmark ids q with this ->gn q
    std::vector<int> reasonable_children;        ///< landmark ids q with this ->r q
    std::vector<int> natural_parents;            ///< landmark ids p with p -> this
  };

  /// The landmarks of `task` from its initial state; none if the goal is relaxed-unreachable.
  explicit LandmarkGraph(const GroundTask& task);

  const std::vector<Landmark>& landmarks() const { return landmarks_; }
  int size() const { return static_cast<int>(landmarks_.size()); }
  /// The landmark id of `atom`, or -1.
  int landmarkOf(int atom) const { return id_of_atom_[atom]; }
  int numGreedyNecessaryOrders() const { return gn_orders_; }
  int numReasonableOrders() const { return reasonable_orders_; }
  int numNaturalOrders() const { return natural_orders_; }

 private:
  std::vector<Landmark> landmarks_;
  std::vector<int> id_of_atom_;
  int gn_orders_ = 0;
  int reasonable_orders_ = 0;
  int natural_orders_ = 0;
};

}  // namespace tamp::pddl
