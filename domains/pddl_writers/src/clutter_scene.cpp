#include "tamp/domains/pddl_writers/clutter_scene.h"

namespace tamp::domains::pddl_writers {

std::vector<int> ClutterScene::blockerCounts(int viewpoint) const {
  std::vector<int> count(objects, 0);
  for (const auto& [b, o] : blocks[viewpoint]) ++count[o];
  return count;
}

}  // namespace tamp::domains::pddl_writers
