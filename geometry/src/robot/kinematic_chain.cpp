#include "tamp/geometry/robot/kinematic_chain.h"

#include <cmath>
#include <kdl/chain.hpp>
#include <kdl/chainfksolverpos_recursive.hpp>
#include <kdl/chainiksolverpos_lma.hpp>
#include <kdl/frames.hpp>
#include <kdl/jntarray.hpp>

#include "kdl_conversions.h"

namespace tamp::geometry {
namespace {

using detail::toEigen;
using detail::toKdl;

double uniform(std::mt19937_64& rng, double lo, double hi) {
  // Own mapping (not std::uniform_real_distribution) so that seeds give the same numbers on
  // every standard library.
  const double u = static_cast<double>(rng() >> 11) * (1.0 / 9007199254740992.0);
  return lo + u * (hi - lo);
}

}  // namespace

KinematicChain::KinematicChain(std::unique_ptr<KDL::Chain> chain, Eigen::VectorXd lower,
                               Eigen::VectorXd upper, std::vector<bool> revolute)
    : chain_(std::move(chain)),
      lower_(std::move(lower)),
      upper_(std::move(upper)),
      revolute_(std::move(revolute)) {}

KinematicChain::~KinematicChain() = default;

Eigen::Isometry3d KinematicChain::forward(const Eigen::VectorXd& q) const {
  KDL::ChainFkSolverPos_recursive fk(*chain_);
  KDL::JntArray jq(dof());
  for (int i = 0; i < dof(); ++i) jq(i) = q[i];
  KDL::Frame f;
  fk.JntToCart(jq, f);
  return toEigen(f);
}

IkResult KinematicChain::inverse(const Eigen::Isometry3d& target, const Eigen::VectorXd& seed,
                                 std::mt19937_64& rng, const IkOptions& options) const {
  IkResult result;
  // Orientation weighted 0.1 against position so that a 1 mm error weighs like 10 mrad.
  Eigen::Matrix<double, 6, 1> weights;
  weights << 1.0, 1.0, 1.0, 0.1, 0.1, 0.1;
  KDL::ChainIkSolverPos_LMA ik(*chain_, weights, 1e-7, options.max_iterations, 1e-15);
  const KDL::Frame goal = toKdl(target);
  KDL::JntArray init(dof());
  KDL::JntArray out(dof());
  for (int attempt = 0; attempt < options.max_attempts; ++attempt) {
    ++result.attempts;
    for (int i = 0; i < dof(); ++i)
      init(i) = attempt == 0 && seed.size() == dof() ? seed[i] : uniform(rng, lower_[i], upper_[i]);
    ik.CartToJnt(init, goal, out);  // the return code is not trusted: the pose is checked below
    Eigen::VectorXd q(dof());
    bool ok = true;
    for (int i = 0; i < dof() && ok; ++i) {
      double v = out(i);
      if (revolute_[i]) {
        // The same pose repeats every 2*pi; pick the copy inside the limits if there is one.
        while (v > upper_[i] + 1e-9 && v - 2.0 * M_PI >= lower_[i] - 1e-9) v -= 2.0 * M_PI;
        while (v < lower_[i] - 1e-9 && v + 2.0 * M_PI <= upper_[i] + 1e-9) v += 2.0 * M_PI;
      }
      ok = v >= lower_[i] - 1e-9 && v <= upper_[i] + 1e-9 && std::isfinite(v);
      q[i] = std::clamp(v, lower_[i], upper_[i]);
    }
    if (!ok) continue;
    const Eigen::Isometry3d reached = forward(q);
    const double dp = (reached.translation() - target.translation()).norm();
    const double dr = Eigen::AngleAxisd(reached.linear().transpose() * target.linear()).angle();
    if (dp > options.position_tolerance || dr > options.orientation_tolerance) continue;
    if (options.filter && !options.filter(q)) continue;
    result.solution = q;
    return result;
  }
  return result;
}

}  // namespace tamp::geometry
