#pragma once
// How a domain's knowledge base counts the failed executions of a primitive in one configuration
// before it takes the primitive as having no motion there (and so both loops stop trying it):
// a geometric world draws other IK samples and OMPL seeds at every execution, so one failure may
// be chance; kTries in the same configuration are not. The key names the configuration and the
// primitive as the domain spells them.
#include <string>
#include <unordered_map>

namespace tamp::domains {

class ExecutionFailures {
 public:
  static constexpr int kTries = 2;
  /// Counts one failure under `key`; true from the kTries-th on (learn it as infeasible then).
  bool failed(const std::string& key) { return ++counts_[key] >= kTries; }

 private:
  std::unordered_map<std::string, int> counts_;
};

}  // namespace tamp::domains
