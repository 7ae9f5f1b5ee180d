#pragma once
// "a, b or c": the valid choices in an error message, from the table that defines them.
#include <string>
#include <vector>

namespace tamp::pddl::detail {

inline std::string nameList(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

}  // namespace tamp::pddl::detail
