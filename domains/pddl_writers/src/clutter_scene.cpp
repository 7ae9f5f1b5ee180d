#include "tamp/domains/pddl_writers/clutter_scene.h"

namespace tamp::domains::pddl_writers {

std::vector<int> ClutterScene::blockerCounts(int viewpoint) const {
  std::vector<int> count(objects, 0);
  for (const auto& [b, o] : blocks[viewpoint]) ++count[o];
  return count;
}

std::vector<std::vector<bool>> ClutterScene::usableReach() const {
  const std::size_t agents = reach.size();
  const auto viewOf = [&](std::size_t a) { return blocks.size() == 1 ? 0 : a; };
  // pending[a][o]: blockers of o from a's viewpoint not yet known to leave; blocked[v][b]: what b
  // blocks from viewpoint v.
  std::vector<std::vector<int>> pending(agents, std::vector<int>(objects, 0));
  std::vector<std::vector<std::vector<int>>> blocked(blocks.size(),
                                                     std::vector<std::vector<int>>(objects));
  for (std::size_t v = 0; v < blocks.size(); ++v)
    for (const auto& [b, o] : blocks[v]) blocked[v][b].push_back(o);
  for (std::size_t a = 0; a < agents; ++a)
    for (const auto& [b, o] : blocks[viewOf(a)]) ++pending[a][o];
  std::vector<char> leaves(objects, 0);
  std::vector<int> next;
  const auto mayLeave = [&](int o) {
    if (leaves[o]) return;
    for (std::size_t a = 0; a < agents; ++a)
      if (reach[a][o] && pending[a][o] == 0) {
        leaves[o] = 1;
        next.push_back(o);
        return;
      }
  };
  for (int o = 0; o < objects; ++o) mayLeave(o);
  while (!next.empty()) {
    const int b = next.back();
    next.pop_back();
    for (std::size_t v = 0; v < blocks.size(); ++v)
      for (int o : blocked[v][b]) {
        for (std::size_t a = 0; a < agents; ++a)
          if (viewOf(a) == v) --pending[a][o];
        mayLeave(o);
      }
  }
  std::vector<std::vector<bool>> usable = reach;
  for (std::size_t a = 0; a < agents; ++a)
    for (int o = 0; o < objects; ++o) usable[a][o] = reach[a][o] && pending[a][o] == 0;
  return usable;
}

}  // namespace tamp::domains::pddl_writers
