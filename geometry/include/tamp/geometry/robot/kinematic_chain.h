#pragma once
// KinematicChain: the KDL chain of one agent (base link to tip link) with forward kinematics and
// an inverse kinematics that respects joint limits by random restarts.
//
// IK runs KDL's Levenberg-Marquardt solver (ChainIkSolverPos_LMA) from the seed, then from
// uniformly random configurations within the limits; a solution is accepted when it reaches the
// pose within the tolerances and, after wrapping revolute joints by 2*pi, lies within the limits
// (and passes the optional filter, e.g. a collision check). The chain is immutable; the KDL
// solvers are created per call, so one chain may be used from several threads.

#include <Eigen/Geometry>
#include <cstdint>
#include <functional>
#include <memory>
#include <optional>
#include <random>
#include <vector>

namespace KDL {
class Chain;
}

namespace tamp::geometry {

struct IkOptions {
  int max_attempts = 50;                ///< restarts including the seed
  double position_tolerance = 1e-4;     ///< m
  double orientation_tolerance = 1e-3;  ///< rad
  int max_iterations = 300;             ///< per LMA run
  /// Extra acceptance test on the chain's joint values (e.g. collision-free); empty accepts all.
  std::function<bool(const Eigen::VectorXd&)> filter;
};

struct IkResult {
  std::optional<Eigen::VectorXd> solution;  ///< chain joint values, base to tip
  int attempts = 0;
};

class KinematicChain {
 public:
  KinematicChain(std::unique_ptr<KDL::Chain> chain, Eigen::VectorXd lower, Eigen::VectorXd upper,
                 std::vector<bool> revolute);
  ~KinematicChain();
  KinematicChain(const KinematicChain&) = delete;
  KinematicChain& operator=(const KinematicChain&) = delete;

  int dof() const { return static_cast<int>(lower_.size()); }
  const Eigen::VectorXd& lower() const { return lower_; }
  const Eigen::VectorXd& upper() const { return upper_; }

  /// Tip pose in the chain's base frame.
  Eigen::Isometry3d forward(const Eigen::VectorXd& q) const;
  /// Joint values that put the tip at `target` (in the chain's base frame).
  IkResult inverse(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                   std::mt19937_64& rng, const IkOptions& options = {}) const;

 private:
  std::unique_ptr<KDL::Chain> chain_;
  Eigen::VectorXd lower_;
  Eigen::VectorXd upper_;
  std::vector<bool> revolute_;
};

}  // namespace tamp::geometry
