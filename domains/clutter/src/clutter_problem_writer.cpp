#include "tamp/domains/clutter/clutter_problem_writer.h"

#include <optional>

#include "tamp/common/data_dir.h"
#include "tamp/common/stopwatch.h"
#include "tamp/domains/pddl_writers/problem_writer.h"
#include "tamp/pddl/parser.h"

namespace tamp::domains::clutter {
namespace {

bool inHand(Location l) {
  return l == Location::kLeftHand || l == Location::kRightHand;
}

// The knowledge base's picture as the PDDL writers take it: objects still on the table or in a
// hand, renumbered; `ids[k]` is the object behind scene object k.
struct SceneFromKb {
  pddl_writers::ClutterScene scene;
  std::vector<ObjectId> ids;
};

SceneFromKb sceneFromKb(const ClutterKnowledgeBase& kb, bool relevant_only) {
  const ClutterState& state = kb.state();
  const ClutterInstance& inst = kb.instance();
  SceneFromKb out;
  std::vector<char> relevant(inst.objects.size(), !relevant_only);
  if (relevant_only) {
    relevant[inst.target] = 1;
    for (ObjectId o : kb.currentBlockingSet()) relevant[o] = 1;
  }
  std::vector<int> index(inst.objects.size(), -1);
  for (ObjectId o = 0; o < inst.objects.size(); ++o) {
    const Location l = state.location(o);
    if ((l == Location::kTable && relevant[o]) || inHand(l)) {
      index[o] = static_cast<int>(out.ids.size());
      out.ids.push_back(o);
    }
  }
  auto& s = out.scene;
  s.objects = static_cast<int>(out.ids.size());
  s.reach.assign(2, std::vector<bool>(out.ids.size(), false));
  s.held = {-1, -1};
  s.blocks.resize(1);
  for (std::size_t k = 0; k < out.ids.size(); ++k) {
    const ClutterObject& obj = inst.objects[out.ids[k]];
    s.x.push_back(obj.x);
    s.y.push_back(obj.y);
    s.large.push_back(obj.large);
    // The arm TMP-IDAN would ground the pick to: the closest one the KB believes reaches it.
    if (const auto arms = kb.reachingArms(out.ids[k]); !arms.empty())
      s.reach[arms.front() == Arm::kLeft ? 0 : 1][k] = true;
    const Location l = state.location(out.ids[k]);
    if (l == Location::kLeftHand) s.held[0] = static_cast<int>(k);
    if (l == Location::kRightHand) s.held[1] = static_cast<int>(k);
    if (l != Location::kTable) continue;
    for (ObjectId b : inst.blockers[out.ids[k]])
      if (state.location(b) == Location::kTable && index[b] >= 0)
        s.blocks[0].push_back({index[b], static_cast<int>(k)});
  }
  s.targets = {index[inst.target]};
  return out;
}

}  // namespace

ClutterProblemWriter::ClutterProblemWriter(const ClutterKnowledgeBase& kb,
                                           const std::string& encoding, bool relevant_only)
    : kb_(kb),
      encoding_(encoding),
      relevant_only_(relevant_only),
      domain_(pddl::parseDomain(pddl::readTextFile(common::domainsDir() + "/" +
                                                   pddl_writers::domainFile("clutter", encoding)),
                                "clutter-" + encoding)) {}

std::string ClutterProblemWriter::writeProblem() {
  std::optional<SceneFromKb> read;
  {
    const ScopedTimer timer(kb_seconds_);
    read.emplace(sceneFromKb(kb_, relevant_only_));
  }
  const SceneFromKb& scene = *read;
  objects_.clear();
  for (std::size_t k = 0; k < scene.ids.size(); ++k)
    objects_.emplace(pddl_writers::sceneObjectName(static_cast<int>(k)), scene.ids[k]);
  return pddl_writers::writeClutterProblem(scene.scene, encoding_);
}

bool ClutterProblemWriter::goalReached() const {
  return inHand(kb_.state().location(kb_.instance().target));
}

std::optional<ObjectId> ClutterProblemWriter::objectOf(std::string_view pddl_name) const {
  const auto it = objects_.find(std::string(pddl_name));
  if (it == objects_.end()) return std::nullopt;
  return it->second;
}

}  // namespace tamp::domains::clutter
