#include "tamp/pddl/s_expression.h"

#include <cctype>

#include "tamp/pddl/pddl_error.h"

namespace tamp::pddl {

namespace {
// The parser and SExpression's destructor recurse over the tree; bounding the depth keeps
// hostile input from overflowing the stack. Real PDDL rarely nests deeper than 20.
constexpr std::size_t kMaxDepth = 500;
}  // namespace

std::vector<SExpression> readSExpressions(const std::string& text, const std::string& file_name,
                                          const Deadline& deadline) {
  std::vector<SExpression> top;
  // Explicit stack instead of recursion: deeply nested input must not overflow the call stack.
  std::vector<SExpression> stack;
  int line = 1;
  int column = 1;
  std::size_t i = 0;
  auto advance = [&]() {
    if (text[i] == '\n') {
      ++line;
      column = 1;
    } else {
      ++column;
    }
    ++i;
  };
  std::size_t steps = 0;
  while (i < text.size()) {
    if ((++steps & 0xFFFF) == 0 && deadline.expired())
      throw ParseTimeLimit(file_name + ": the time limit passed while reading it (line " +
                           std::to_string(line) + ")");
    const char c = text[i];
    if (c == ';') {
      while (i < text.size() && text[i] != '\n') advance();
    } else if (std::isspace(static_cast<unsigned char>(c))) {
      advance();
    } else if (c == '(') {
      if (stack.size() >= kMaxDepth) {
        throw PddlError(formatLocation(
            file_name, line, column,
            "expected at most " + std::to_string(kMaxDepth) + " nested parentheses"));
      }
      SExpression list;
      list.is_list = true;
      list.line = line;
      list.column = column;
      stack.push_back(std::move(list));
      advance();
    } else if (c == ')') {
      if (stack.empty()) {
        throw PddlError(formatLocation(file_name, line, column,
                                       "unbalanced parenthesis: ')' without a matching '('"));
      }
      SExpression done = std::move(stack.back());
      stack.pop_back();
      (stack.empty() ? top : stack.back().children).push_back(std::move(done));
      advance();
    } else {
      SExpression atom;
      atom.line = line;
      atom.column = column;
      // `?` cannot be part of a name, so it starts a new token: `(at?x)` is `(at ?x)`, as
      // established planners read it.
      while (i < text.size() && text[i] != '(' && text[i] != ')' && text[i] != ';' &&
             !std::isspace(static_cast<unsigned char>(text[i])) &&
             !(text[i] == '?' && !atom.atom.empty())) {
        atom.atom.push_back(static_cast<char>(std::tolower(static_cast<unsigned char>(text[i]))));
        advance();
      }
      if (stack.empty()) {
        throw PddlError(formatLocation(file_name, atom.line, atom.column,
                                       "expected '(' but found '" + atom.atom + "'"));
      }
      stack.back().children.push_back(std::move(atom));
    }
  }
  if (!stack.empty()) {
    const SExpression& open = stack.back();
    throw PddlError(formatLocation(file_name, open.line, open.column,
                                   "unbalanced parenthesis: expected ')' to close this '(' "
                                   "before the end of the file"));
  }
  return top;
}

}  // namespace tamp::pddl
