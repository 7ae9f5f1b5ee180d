#pragma once
// The lexical layer of the PDDL parser: text -> a tree of S-expressions with source positions.
// PDDL is case-insensitive, so every name is lower-cased here; `;` starts a comment that runs to
// the end of the line; `?` always starts a new token (`(at?x)` reads as `(at ?x)`). Parenthesis
// balance is checked here so that the parser proper (parser.h) only ever sees well-formed trees.
#include <string>
#include <vector>

#include "tamp/common/deadline.h"

namespace tamp::pddl {

struct SExpression {
  bool is_list = false;
  std::string atom;  ///< lower-cased text of a non-list element
  std::vector<SExpression> children;
  int line = 0;
  int column = 0;

  bool isAtom(const char* text) const { return !is_list && atom == text; }
};

/// Reads every top-level expression of `text`; throws PddlError on unbalanced parentheses and
/// ParseTimeLimit once `deadline` has passed (checked every few thousand tokens).
std::vector<SExpression> readSExpressions(const std::string& text, const std::string& file_name,
                                          const Deadline& deadline = {});

}  // namespace tamp::pddl
