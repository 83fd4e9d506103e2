// One iteration of the solver in row space over flat arrays (row_space.cpp fills them; the
// SparseRowSolver calls it): the same rows in the same order with the same arithmetic as
// SparseRowSolver::solveSingleIteration's row-space path, so it gives the same numbers,
// without the per-row calls and the solver rows' large structs. Private to src/physics.
#pragma once

#include <LinearMath/btScalar.h>

#include <vector>

namespace vibwalk {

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
