// PhysicsWorld::forward_dynamics_mismatch: the factor's forward dynamics against Bullet's
// articulated-body pass, for the tests of PhysicsOptions::factored_dynamics.
#include <algorithm>
#include <cmath>
#include <limits>
#include <random>

#include "world_impl.hpp"

namespace vibwalk {

double PhysicsWorld::forward_dynamics_mismatch(unsigned seed, int trials,
                                               bool gyroscopic_term) const {
  btMultiBody& mb = *impl_->body;
  const int n = 6 + mb.getNumDofs();
  const std::vector<double> rates(mb.getVelocityVector(), mb.getVelocityVector() + n);
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> u(-1.0, 1.0);
  auto vec = [&](double scale) { return btVector3(u(rng), u(rng), u(rng)) * scale; };
  MultibodyInertia inertia;
  inertia.snapshot(mb);
  if (!inertia.factor(mb)) return std::numeric_limits<double>::infinity();
  std::vector<double> fast(static_cast<size_t>(n)), random_rates(static_cast<size_t>(n));
  btAlignedObjectArray<btScalar> r;
  btAlignedObjectArray<btVector3> v;
  btAlignedObjectArray<btMatrix3x3> m;
  double worst = 0;
  for (int t = 0; t < trials; ++t) {
    for (double& x : random_rates) x = 2 * u(rng);
    mb.clearForcesAndTorques();
    mb.clearVelocities();
    mb.applyDeltaVeeMultiDof(random_rates.data(), 1);
    mb.addBaseForce(vec(100));
    mb.addBaseTorque(vec(10));
    for (int i = 0; i < mb.getNumLinks(); ++i) {
      mb.addLinkForce(i, vec(100));
      mb.addLinkTorque(i, vec(10));
      for (int d = 0; d < mb.getLink(i).m_dofCount; ++d)
        mb.addJointTorqueMultiDof(i, d, 50 * u(rng));
    }
    inertia.accelerations(mb, fast.data(), gyroscopic_term);
    mb.computeAccelerationsArticulatedBodyAlgorithmMultiDof(0, r, v, m, false, false, false);
    // Bullet leaves its answer after the joints' Y values in its first scratch array.
    double largest = 0, diff = 0;
    for (int k = 0; k < n; ++k) {
      const double slow = r[mb.getNumDofs() + k];
      largest = std::max(largest, std::fabs(slow));
      diff = std::max(diff, std::fabs(fast[static_cast<size_t>(k)] - slow));
    }
    worst = std::max(worst, diff / largest);
  }
  mb.clearForcesAndTorques();
  mb.clearVelocities();
  mb.applyDeltaVeeMultiDof(rates.data(), 1);
  return worst;
}

}  // namespace vibwalk
