#pragma once
// Whether two planned paths are the same states in the same order (an executed plan against the
// one a simulation offered).
#include <Eigen/Core>
#include <vector>

namespace tamp::domains {

inline bool samePath(const std::vector<Eigen::VectorXd>& a, const std::vector<Eigen::VectorXd>& b) {
  if (a.size() != b.size()) return false;
  for (std::size_t i = 0; i < a.size(); ++i)
    if (!a[i].isApprox(b[i], 1e-12)) return false;
  return true;
}

}  // namespace tamp::domains
