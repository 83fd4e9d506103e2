// One iteration of the solver in row space over flat arrays (row_space.cpp fills them; the
// SparseRowSolver calls it): the same rows in the same order with the same arithmetic as
// SparseRowSolver::solveSingleIteration's row-space path, so it gives the same numbers,
// without the per-row calls and the solver rows' large structs. Private to src/physics.
#pragma once

#include <LinearMath/btScalar.h>

#include <cmath>

#include <vector>

namespace vibwalk {

/// Bullet 3.24's clamp of a row's impulse (resolveSingleConstraintRowGeneric): the impulse
/// `lambda` plus its change `d` kept within [lo, hi]; `d` becomes the change applied.
template <class Impulse>
inline void clamp_impulse(Impulse& lambda, btScalar lo, btScalar hi, btScalar& d) {
  const btScalar sum = btScalar(lambda) + d;
  if (sum < lo) {
    d = lo - lambda;
    lambda = lo;
  } else if (sum > hi) {
    d = hi - lambda;
    lambda = hi;
  } else {
    lambda = sum;
  }
}

/// Bullet 3.24's friction cone for a pair of friction rows (btMultiBodyConstraintSolver's
/// resolveConeFrictionConstraintRows): with their impulses' unclamped sums outside the circle
/// of the rows' lower limits (-mu N), each is clipped to that circle's extent along its
/// direction; the impulses `a`, `b` get their new values and `da`, `db` the changes applied.
/// Both the packed and the row-space iterations take it, so they clip alike.
template <class Impulse>
inline void cone_clip(Impulse& a, Impulse& b, btScalar lo_a, btScalar lo_b, btScalar sum_a,
                      btScalar sum_b, btScalar& da, btScalar& db) {
  if (sum_a * sum_a + sum_b * sum_b >= lo_a * lo_b) {
    const btScalar angle = std::atan2(sum_a, sum_b);
    const btScalar clip_a = std::fabs(lo_a * std::sin(angle));
    const btScalar clip_b = std::fabs(lo_b * std::cos(angle));
    auto clip = [](Impulse& lambda, btScalar sum, btScalar lim, btScalar& d) {
      if (sum < -lim) {
        d = -lim - lambda;
        lambda = -lim;
      } else if (sum > lim) {
        d = lim - lambda;
        lambda = lim;
      } else {
        lambda = sum;
      }
    };
    clip(a, sum_a, clip_a, da);
    clip(b, sum_b, clip_b, db);
  } else {
    a = sum_a;
    b = sum_b;
  }
}

/// A row's numbers for the iterations: btMultiBodySolverConstraint's m_rhs, m_cfm,
/// m_jacDiagABInv, m_lowerLimit, m_upperLimit, m_appliedImpulse and m_friction, and for a
/// friction-like row the row space id of its normal row (-1: none).
struct SweepRow {
  btScalar rhs, cfm, inv, lo, hi, lambda, friction;
  int normal;
};

/// The rows in the order Bullet 3.24's btMultiBodyConstraintSolver::solveSingleIteration
/// takes them, as row space ids; the velocities and W as in SparseRowSolver.
struct Sweep {
  int n = 0;
  btScalar* w = nullptr;    ///< column by column: w[k * n + i]
  btScalar* vel = nullptr;  ///< each row's velocity along it
  SweepRow* rows = nullptr;
  std::vector<int> non_contact, normal, spinning;
  /// Torsional and friction rows in pairs (a, b) solved on the friction cone; a pair whose
  /// rows name different normals is skipped, as Bullet does (`paired` false).
  struct Pair {
    int a, b;
    bool paired;
  };
  std::vector<Pair> torsional, friction;
};

/// One iteration: `within` as iteration < m_numIterations (false: the non-contact rows
/// only), `odd` the iteration's parity (the non-contact rows' direction), `inner`
/// m_numNonContactInnerIterations. Returns the largest squared row residual.
btScalar sweep_iteration(Sweep& s, bool within, bool odd, int inner);

}  // namespace vibwalk
