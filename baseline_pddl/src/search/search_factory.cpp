#include "tamp/pddl/search/search_factory.h"

#include "../name_table.h"
#include "tamp/pddl/heuristics/heuristic_factory.h"
#include "tamp/pddl/pddl_error.h"
#include "tamp/pddl/search/eager_search.h"

namespace tamp::pddl {

const std::vector<SearchEntry>& searchTable() {
  static const std::vector<SearchEntry> table = {
      {"astar", ""},     {"gbfs", ""},        {"ucs", "blind"},       {"wastar", ""},
      {"lazy-gbfs", ""}, {"lazy-wastar", ""}, {"lama", "ff+lmcount"},
  };
  return table;
}

const SearchEntry* lookupSearch(std::string_view name) {
  return detail::entryNamed(searchTable(), name);
}

const SearchEntry& findSearch(std::string_view name) {
  if (const SearchEntry* e = lookupSearch(name)) return *e;
  throw PddlError("unknown search '" + std::string(name) + "'; expected " +
                  detail::nameList(searchNames()));
}

const std::vector<std::string>& searchNames() {
  static const std::vector<std::string> names = detail::namesOf(searchTable());
  return names;
}

std::string effectiveHeuristic(const SearchEntry& search, const std::string& heuristic) {
  return search.fixed_heuristic.empty() ? heuristic : std::string(search.fixed_heuristic);
}

std::string plannerName(const SearchEntry& search, const std::string& heuristic) {
  if (!search.fixed_heuristic.empty()) return std::string(search.name);
  return std::string(search.name) + "-" + heuristic;
}

}  // namespace tamp::pddl
