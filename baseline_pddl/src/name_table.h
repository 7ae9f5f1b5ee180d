#pragma once
// Lookups in the tables that define the baseline's choices by name (searches, heuristics): each
// entry has a `name`; an error message lists the valid names, from the table itself.
#include <string>
#include <string_view>
#include <vector>

namespace tamp::pddl::detail {

/// The entry of `table` named `name`, or null.
template <class Entry>
const Entry* entryNamed(const std::vector<Entry>& table, std::string_view name) {
  for (const Entry& e : table)
    if (e.name == name) return &e;
  return nullptr;
}

/// The names of `table`, in its order.
template <class Entry>
std::vector<std::string> namesOf(const std::vector<Entry>& table) {
  std::vector<std::string> names;
  for (const Entry& e : table) names.emplace_back(e.name);
  return names;
}

/// "a, b or c".
inline std::string nameList(const std::vector<std::string>& names) {
  std::string out;
  for (std::size_t i = 0; i < names.size(); ++i) {
    if (i > 0) out += i + 1 == names.size() ? " or " : ", ";
    out += names[i];
  }
  return out;
}

}  // namespace tamp::pddl::detail
