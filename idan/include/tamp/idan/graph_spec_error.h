#pragma once

#include <string>

#include "tamp/idan/and_or_graph.h"

namespace tamp::idan {

/// A graph spec file that cannot be loaded. what() reads "file:line: problem, expected ...", or
/// "file: problem" when the problem is the file itself (missing, a directory, too large).
class GraphSpecError : public GraphError {
 public:
  GraphSpecError(const std::string& file, int line, const std::string& problem)
      : GraphError(file + (line > 0 ? ":" + std::to_string(line) : std::string()) + ": " + problem),
        file_(file),
        line_(line),
        problem_(problem) {}
  const std::string& file() const { return file_; }
  /// 1-based line of the offending entry (0 when the problem is the file itself).
  int line() const { return line_; }
  /// The message without the location.
  const std::string& problem() const { return problem_; }

 private:
  std::string file_;
  int line_;
  std::string problem_;
};

}  // namespace tamp::idan
