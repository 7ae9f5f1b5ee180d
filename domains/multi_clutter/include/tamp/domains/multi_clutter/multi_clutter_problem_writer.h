#pragma once
// The PDDL problems of the multi_clutter encoding (multi_clutter/pddl/multi-clutter.pddl),
// written from the knowledge base's picture at every (re)plan of the PDDL-TAMP loop: the objects
// on the table or in a hand, (reach ?r ?o) when robot r can grasp o (and the KB does not believe
// it has no way in here), (blocks ?r ?b ?o) for every b of O_{r,o} still on the table (the KB's
// blocking relation: the plane's and what the motion level taught), each robot's blocker counts,
// what each hand holds. A target in a hand or retrieved is done; the goal is (grasped t) for the
// others. The encoding's `store` of a target is the world's retrieval (the binding maps it).
//
// Joint (default): both robots act and the goal is every remaining target, so the search decides
// who retrieves what. Focused: only one robot reaches anything and the goal is the targets given
// (one PDDL problem per robot and task of an allocation: the fair variant).

#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "tamp/domains/multi_clutter/multi_clutter_knowledge_base.h"
#include "tamp/pddl/tamp_problem_writer.h"

namespace tamp::domains::multi_clutter {

class MultiClutterProblemWriter final : public pddl::TampProblemWriter {
 public:
  explicit MultiClutterProblemWriter(const MultiClutterKnowledgeBase& kb);

  /// Only `robot` acts and the goal is `targets`; nothing: the joint problem of every target.
  void focus(std::optional<RobotId> robot, std::vector<ObjectId> targets);

  const pddl::Domain& domain() const override { return domain_; }
  std::string writeProblem() override;
  /// Every goal target is off the table (in a hand or retrieved).
  bool goalReached() const override;
  double knowledgeBaseSeconds() const override { return kb_seconds_; }

  /// The object behind a PDDL object name of the last problem written.
  std::optional<ObjectId> objectOf(std::string_view pddl_name) const;
  /// Appends every problem written from now on to `problems` (null: none).
  void keepProblems(std::vector<std::string>* problems) { kept_ = problems; }

 private:
  const MultiClutterKnowledgeBase& kb_;
  pddl::Domain domain_;
  std::optional<RobotId> robot_;
  std::vector<ObjectId> targets_;
  double kb_seconds_ = 0.0;
  std::unordered_map<std::string, ObjectId> objects_;  // of the last problem written
  std::vector<std::string>* kept_ = nullptr;
};

/// The first problem a PDDL run's joint loop writes on `instance` (what `tamp pddl-write
/// multi_clutter` writes): every object on the table, both robots free, every target the goal.
std::string initialMultiClutterProblem(const MultiClutterInstance& instance);

}  // namespace tamp::domains::multi_clutter
