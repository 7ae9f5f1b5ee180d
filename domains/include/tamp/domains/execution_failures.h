#pragma once
// Learning from executions that failed, alike in every domain and for both loops: the world's IK
// samples and OMPL seeds differ at each execution, so one execution that found no motion may be
// chance; after kExecutionTries of them, of the same primitive in the same configuration, the
// knowledge base takes the primitive as without motion there, and what it answers both loops
// (TMP-IDAN's grounding or costs, the PDDL problem written next) leaves it out. Without that the
// loops would try the same primitive from the same configuration again and again.

#include <map>

namespace tamp::domains {

inline constexpr int kExecutionTries = 2;

/// Executions that failed for want of a motion, by Key: a configuration and a primitive (ordered
/// by operator<).
template <class Key>
class ExecutionFailures {
 public:
  /// Counts one failure of `key`; true from its kExecutionTries-th on (learn it now).
  bool count(const Key& key) { return ++failures_[key] >= kExecutionTries; }
  int failures(const Key& key) const {
    const auto it = failures_.find(key);
    return it == failures_.end() ? 0 : it->second;
  }

 private:
  std::map<Key, int> failures_;
};

}  // namespace tamp::domains
