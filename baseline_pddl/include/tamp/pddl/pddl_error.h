#pragma once
// The exception types of the PDDL baseline: PddlError for bad input (syntax, unknown names,
// unsupported requirements), with messages `file:line:column: what was expected`; and
// ParseTimeLimit, thrown only when a deadline the caller gave the parser passes (parsing returns
// its tree by value, so the limit cannot be a status there). Expected search outcomes
// (unsolvable, time-out...) are values (search/search_status.h), never exceptions.
#include <stdexcept>
#include <string>

namespace tamp::pddl {

class PddlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// ParseOptions::deadline passed while reading `file`; the message names the file.
class ParseTimeLimit : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Builds the `file:line:column: message` text used by every parse error.
inline std::string formatLocation(const std::string& file, int line, int column,
                                  const std::string& message) {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
}

}  // namespace tamp::pddl
