#include "tamp/domains/multi_clutter/multi_clutter_problem_writer.h"

#include "tamp/common/data_dir.h"
#include "tamp/common/stopwatch.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/parser.h"

namespace tamp::domains::multi_clutter {
namespace {

// The knowledge base's picture as the PDDL writers take it: objects on the table or in a hand,
// renumbered; ids[k] is the object behind scene object k.
struct SceneFromKb {
  pddl_writers::ClutterScene scene;
  std::vector<ObjectId> ids;
};

SceneFromKb sceneFromKb(const MultiClutterKnowledgeBase& kb, std::optional<RobotId> only,
                        const std::vector<ObjectId>& goal) {
  const MultiClutterState& state = kb.state();
  const MultiClutterInstance& inst = kb.instance();
  SceneFromKb out;
  std::vector<int> index(inst.numObjects(), -1);
  for (ObjectId o = 0; o < inst.numObjects(); ++o)
    if (state.location(o).kind == Location::Kind::kTable ||
        state.location(o).kind == Location::Kind::kHand) {
      index[o] = static_cast<int>(out.ids.size());
      out.ids.push_back(o);
    }
  auto& s = out.scene;
  const std::size_t robots = inst.numRobots();
  s.objects = static_cast<int>(out.ids.size());
  s.reach.assign(robots, std::vector<bool>(out.ids.size(), false));
  s.blocks.resize(robots);
  s.held.assign(robots, -1);
  s.place_blocked.assign(robots, false);
  for (RobotId r = 0; r < robots; ++r) s.place_blocked[r] = kb.placeBlocked(r);
  s.large.assign(out.ids.size(), false);
  for (std::size_t k = 0; k < out.ids.size(); ++k) {
    const ObjectId o = out.ids[k];
    s.x.push_back(inst.scene().objects[o].center.x);
    s.y.push_back(inst.scene().objects[o].center.y);
    const Location l = state.location(o);
    if (l.kind == Location::Kind::kHand) {
      s.held[l.robot] = static_cast<int>(k);
      continue;  // a held object blocks nothing
    }
    for (RobotId r = 0; r < robots; ++r) {
      if (only && r != *only) continue;
      const auto& obstacles = inst.obstacles(r, o);
      if (!obstacles || kb.noWayIn(r, o)) continue;
      s.reach[r][k] = true;
      for (ObjectId b : *obstacles)
        if (state.onTable(b)) s.blocks[r].push_back({index[b], static_cast<int>(k)});
    }
  }
  for (ObjectId t : goal)
    if (state.onTable(t)) s.targets.push_back(index[t]);
  return out;
}

}  // namespace

MultiClutterProblemWriter::MultiClutterProblemWriter(const MultiClutterKnowledgeBase& kb)
    : kb_(kb),
      domain_(pddl::parseDomain(
          pddl::readTextFile(common::domainsDir() + "/" +
                             pddl_writers::domainFile("multi_clutter", "conditional")),
          "multi-clutter")),
      targets_(kb.instance().scene().targets) {}

void MultiClutterProblemWriter::focus(std::optional<RobotId> robot, std::vector<ObjectId> targets) {
  robot_ = robot;
  targets_ = std::move(targets);
}

std::string MultiClutterProblemWriter::writeProblem() {
  std::optional<SceneFromKb> read;
  {
    const ScopedTimer timer(kb_seconds_);
    read.emplace(sceneFromKb(kb_, robot_, targets_));
  }
  objects_.clear();
  for (std::size_t k = 0; k < read->ids.size(); ++k)
    objects_.emplace(pddl_writers::sceneObjectName(static_cast<int>(k)), read->ids[k]);
  std::string text = pddl_writers::writeMultiClutterProblem(read->scene);
  if (kept_) kept_->push_back(text);
  return text;
}

bool MultiClutterProblemWriter::goalReached() const {
  for (ObjectId t : targets_)
    if (kb_.state().onTable(t)) return false;
  return true;
}

std::optional<ObjectId> MultiClutterProblemWriter::objectOf(std::string_view pddl_name) const {
  const auto it = objects_.find(std::string(pddl_name));
  if (it == objects_.end()) return std::nullopt;
  return it->second;
}

std::string initialMultiClutterProblem(const MultiClutterInstance& instance) {
  const MultiClutterKnowledgeBase kb(instance);
  MultiClutterProblemWriter writer(kb);
  return writer.writeProblem();
}

}  // namespace tamp::domains::multi_clutter
