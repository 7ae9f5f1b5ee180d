#pragma once
// The clutter domain's problem writer for the PDDL-TAMP loop (tamp/pddl/pddl_tamp_loop.h): the
// knowledge base's picture in one of the clutter encodings (domains/clutter/pddl/), written by
// pddl_writers. Objects still on the table or in a hand are renumbered for each problem;
// objectOf() says which knowledge-base object a problem object stands for.

#include <optional>
#include <string>
#include <string_view>
#include <unordered_map>
#include <vector>

#include "tamp/domains/clutter/clutter_knowledge_base.h"
#include "tamp/pddl/tamp_problem_writer.h"

namespace tamp::domains::clutter {

class ClutterProblemWriter final : public pddl::TampProblemWriter {
 public:
  /// `encoding`: conditional, counts or chain. `relevant_only`: write only the target, its
  /// current blocking set and held objects (PddlPlannerConfig::relevant_only).
  ClutterProblemWriter(const ClutterKnowledgeBase& kb, const std::string& encoding,
                       bool relevant_only);

  const pddl::Domain& domain() const override { return domain_; }
  std::string writeProblem() override;
  /// The target is in a hand.
  bool goalReached() const override;
  /// Reading the knowledge base's picture (blocking sets, reach) for the problems so far.
  double knowledgeBaseSeconds() const override { return kb_seconds_; }

  /// The knowledge-base object behind a PDDL object name of the last problem written.
  std::optional<ObjectId> objectOf(std::string_view pddl_name) const;

 private:
  const ClutterKnowledgeBase& kb_;
  double kb_seconds_ = 0.0;
  std::string encoding_;
  bool relevant_only_;
  pddl::Domain domain_;
  std::unordered_map<std::string, ObjectId> objects_;  // of the last problem written
};

}  // namespace tamp::domains::clutter
