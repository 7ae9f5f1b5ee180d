#pragma once
// PDDL parser: S-expressions (s_expression.h) -> AST (ast.h). Supported requirements are
// :strips :typing :negative-preconditions :equality :conditional-effects :action-costs and ADL's
// conditions (:disjunctive-preconditions :existential-preconditions :universal-preconditions
// :quantified-preconditions, and :adl, which implies them all); ADL conditions are kept as trees
// that adl_normaliser.h compiles into the core the grounder handles. Any other requirement is
// rejected by name. Every error is a PddlError `file:line:column: expected ...`.
#include <string>

#include "tamp/common/deadline.h"
#include "tamp/pddl/ast.h"

namespace tamp::pddl {

struct ParseOptions {
  /// Reject what established planners accept with a warning (a negative condition in a domain
  /// that does not declare :negative-preconditions) instead of recording the warning.
  bool strict = false;
  /// Past it parsing throws ParseTimeLimit (pddl_error.h); default: none.
  Deadline deadline;
};

/// Parses domain text; `file_name` is only used in error messages.
Domain parseDomain(const std::string& text, const std::string& file_name = "domain",
                   const ParseOptions& options = {});

/// Parses problem text against an already parsed domain.
Problem parseProblem(const std::string& text, const Domain& domain,
                     const std::string& file_name = "problem", const ParseOptions& options = {});

/// Reads a whole input file (common::readTextFile: regular files only, size capped); throws
/// PddlError `path: problem` if it cannot be read.
std::string readTextFile(const std::string& path);

Domain parseDomainFile(const std::string& path, const ParseOptions& options = {});
Problem parseProblemFile(const std::string& path, const Domain& domain,
                         const ParseOptions& options = {});

}  // namespace tamp::pddl
