#pragma once
// The run records of a JSON Lines text (what `tamp run` and `tamp compare` print), one per
// non-empty line.
#include <nlohmann/json.hpp>
#include <sstream>
#include <string>
#include <vector>

namespace tamp::test {

inline std::vector<nlohmann::json> parseJsonLines(const std::string& text) {
  std::vector<nlohmann::json> out;
  std::istringstream in(text);
  for (std::string line; std::getline(in, line);)
    if (!line.empty()) out.push_back(nlohmann::json::parse(line));
  return out;
}

}  // namespace tamp::test
