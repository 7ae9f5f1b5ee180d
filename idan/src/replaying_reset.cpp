#include "tamp/idan/replaying_reset.h"

#include <cstring>
#include <string>

namespace tamp::idan {
namespace {

// By name with a linear scan, as the earlier software's findByName did.
NodeId nodeNamed(const AndOrGraph& graph, const std::string& name) {
  for (NodeId n = 0; n < graph.numNodes(); ++n)
    if (graph.node(n).name == name) return n;
  return 0;
}

ArcId arcNamed(const AndOrGraph& graph, const std::string& name) {
  for (ArcId a = 0; a < graph.numArcs(); ++a)
    if (graph.arc(a).name == name) return a;
  return 0;
}

// The feasibility pass after every replayed item: which hyper-arcs have every child achieved.
std::size_t feasibleArcs(const AugmentedGraph& g) {
  std::size_t feasible = 0;
  for (ArcId a = 0; a < g.graph().numArcs(); ++a) {
    bool all = true;
    for (NodeId child : g.graph().arc(a).children) all = all && g.isAchieved(child);
    feasible += all ? 1 : 0;
  }
  return feasible;
}

}  // namespace

const char* toString(NetworkReset reset) {
  return reset == NetworkReset::kReplayAll ? "replay-all" : "in-place";
}

bool parseNetworkReset(const char* name, NetworkReset& reset) {
  if (std::strcmp(name, "in-place") == 0) {
    reset = NetworkReset::kInPlace;
    return true;
  }
  if (std::strcmp(name, "replay-all") == 0) {
    reset = NetworkReset::kReplayAll;
    return true;
  }
  return false;
}

void ReplayingReset::onGraphFinished(const AugmentedGraph& finished) {
  kept_.push_back(finished);
  const std::string& name = finished.graph().name();
  std::size_t last_same = 0;
  for (std::size_t i = 0; i < kept_.size(); ++i)
    if (kept_[i].graph().name() == name) last_same = i;
  const AugmentedGraph& source = kept_[last_same];
  const AndOrGraph& graph = source.graph();
  AugmentedGraph copy(source.sharedGraph(), kept_.size(), source.configuration());
  std::size_t feasible = 0;
  for (NodeId n = 0; n < graph.numNodes(); ++n) {
    if (!source.isAchieved(n)) continue;
    nodeNamed(graph, graph.node(n).name);
    feasible += feasibleArcs(copy);
    ++replayed_;
  }
  for (ArcId a : source.executedArcs()) {
    copy.recordExecution(arcNamed(graph, graph.arc(a).name));
    feasible += feasibleArcs(copy);
    ++replayed_;
  }
  kept_.push_back(std::move(copy));
  feasible_seen_ += feasible;
}

std::size_t ReplayingReset::memoryBytes() const {
  std::size_t bytes = sizeof(*this) + kept_.capacity() * sizeof(AugmentedGraph);
  for (const AugmentedGraph& g : kept_) bytes += g.memoryBytes() - sizeof(AugmentedGraph);
  return bytes;
}

}  // namespace tamp::idan
