#pragma once
// The one exception type of the PDDL baseline: bad input (syntax, unknown names, unsupported
// requirements). Messages read `file:line:column: what was expected`. Expected search outcomes
// (unsolvable, time-out...) are values (search/search_status.h), never exceptions.
#include <stdexcept>
#include <string>

namespace tamp::pddl {

class PddlError : public std::runtime_error {
 public:
  using std::runtime_error::runtime_error;
};

/// Builds the `file:line:column: message` text used by every parse error.
inline std::string formatLocation(const std::string& file, int line, int column,
                                  const std::string& message) {
  return file + ":" + std::to_string(line) + ":" + std::to_string(column) + ": " + message;
}

}  // namespace tamp::pddl
