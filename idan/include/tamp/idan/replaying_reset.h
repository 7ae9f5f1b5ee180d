#pragma once
// The reset of the group's earlier AND/OR graph software, reproduced to measure what it costs
// (DESIGN.md: a plausible cause of the paper's Hanoi task-planning time growing like d^2). At
// every new graph of a network that software kept the finished graph whole, scanned every graph
// created so far for the last one of the same name, loaded a fresh copy and replayed that graph's
// solved nodes and hyper-arcs into it by name, each replayed item followed by a feasibility pass
// over the graph. The scan is the only part whose work grows with the depth.
//
// Here the replay goes into a copy that is kept and never searched: a graph of this network is
// bound to its configuration by its root, so nothing needs carrying over, and the network's
// choices are the same with or without it. Only the work (and the memory: every graph is kept)
// is added, which is what the measurement needs.

#include <cstddef>
#include <cstdint>
#include <vector>

#include "tamp/idan/augmented_graph.h"

namespace tamp::idan {

/// How a network makes its next graph.
enum class NetworkReset : std::uint8_t {
  kInPlace,    ///< re-bind the one live graph in O(n), independent of the depth (the default)
  kReplayAll,  ///< also do the earlier software's scan-and-replay (ReplayingReset)
};

/// "in-place" or "replay-all".
const char* toString(NetworkReset reset);
/// The reset named `name`, false for an unknown name.
bool parseNetworkReset(const char* name, NetworkReset& reset);

class ReplayingReset {
 public:
  /// The work of one reset after `finished` ended: keep it, scan every kept graph for the last
  /// one with its graph's name, replay that one into a fresh copy (kept too).
  void onGraphFinished(const AugmentedGraph& finished);

  /// Graphs kept so far (two per reset: the finished one and its replayed copy).
  std::size_t keptGraphs() const { return kept_.size(); }
  /// Items replayed over all resets (solved nodes and executed hyper-arcs).
  std::size_t replayedItems() const { return replayed_; }
  /// Feasible hyper-arcs the passes counted, summed (what the earlier software read from them).
  std::size_t feasibleArcsSeen() const { return feasible_seen_; }
  /// Bytes held by the kept graphs.
  std::size_t memoryBytes() const;

 private:
  std::vector<AugmentedGraph> kept_;
  std::size_t replayed_ = 0;
  std::size_t feasible_seen_ = 0;
};

}  // namespace tamp::idan
