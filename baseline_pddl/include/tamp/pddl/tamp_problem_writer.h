#pragma once
// Where the PDDL-TAMP loop (pddl_tamp_loop.h) gets its problems: a domain's encoding, written
// from its knowledge base's current picture each time the loop plans, as PDDL text, so that the
// problems the loop solves are files any external planner could read too.
#include <string>

#include "tamp/pddl/ast.h"

namespace tamp::pddl {

class TampProblemWriter {
 public:
  virtual ~TampProblemWriter() = default;
  /// The parsed domain every problem is written against (the same throughout a run).
  virtual const Domain& domain() const = 0;
  /// The problem of the knowledge base's current picture.
  virtual std::string writeProblem() = 0;
  /// Whether the goal the problems state already holds in that picture: the loop ends there.
  virtual bool goalReached() const = 0;
  /// Of writeProblem()'s time so far, what went to the knowledge base's queries (which objects
  /// block, which arm reaches): the same kind of work TMP-IDAN's grounding of hyper-arcs does,
  /// reported beside it; the rest (writing the text) is the planner's own.
  virtual double knowledgeBaseSeconds() const { return 0.0; }
};

}  // namespace tamp::pddl
