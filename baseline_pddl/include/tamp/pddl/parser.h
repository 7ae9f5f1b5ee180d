#pragma once
// PDDL parser: S-expressions (s_expression.h) -> AST (ast.h). Supported requirements are
// :strips :typing :negative-preconditions :equality :conditional-effects :action-costs; any other
// requirement is rejected by name. Every error is a PddlError `file:line:column: expected ...`.
#include <string>

#include "tamp/pddl/ast.h"

namespace tamp::pddl {

/// Parses domain text; `file_name` is only used in error messages.
Domain parseDomain(const std::string& text, const std::string& file_name = "domain");

/// Parses problem text against an already parsed domain.
Problem parseProblem(const std::string& text, const Domain& domain,
                     const std::string& file_name = "problem");

/// Reads a whole input file (common::readTextFile: regular files only, size capped); throws
/// PddlError `path: problem` if it cannot be read.
std::string readTextFile(const std::string& path);

Domain parseDomainFile(const std::string& path);
Problem parseProblemFile(const std::string& path, const Domain& domain);

}  // namespace tamp::pddl
