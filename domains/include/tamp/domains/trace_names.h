#pragma once
// Object lists as run traces' notes write them ("o3 o7", or "none" for an empty list): the names
// of `ids` among a domain's `objects` (anything indexable by id with a `name`).

#include <string>

namespace tamp::domains {

template <typename Objects, typename Ids>
std::string traceNames(const Objects& objects, const Ids& ids) {
  std::string text;
  for (const auto id : ids) text += (text.empty() ? "" : " ") + objects[id].name;
  return text.empty() ? "none" : text;
}

}  // namespace tamp::domains
