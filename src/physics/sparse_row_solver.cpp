#include "sparse_row_solver.hpp"

#include <BulletDynamics/Featherstone/btMultiBody.h>

#include <cmath>

namespace vibwalk {

namespace {
/// out[i] += in[i] * s, element by element: each element a product and a sum, rounded as in
/// Bullet's loops, whatever the vector width (no fused multiply-add: AVX2 alone does not
/// enable FMA). The AVX2 copy does four elements at once where the processor has it.
__attribute__((target("avx2"))) void add_scaled_avx2(btScalar* __restrict out,
                                                     const btScalar* __restrict in, int n,
                                                     btScalar s) {
  for (int i = 0; i < n; ++i) out[i] += in[i] * s;
}
void add_scaled_sse2(btScalar* __restrict out, const btScalar* __restrict in, int n, btScalar s) {
  for (int i = 0; i < n; ++i) out[i] += in[i] * s;
}
using AddScaled = void (*)(btScalar* __restrict, const btScalar* __restrict, int, btScalar);
const AddScaled best_add_scaled = [] {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") ? add_scaled_avx2 : add_scaled_sse2;
}();
}  // namespace

void detail::add_scaled(btScalar* out, const btScalar* in, int n, btScalar s) {
  best_add_scaled(out, in, n, s);
}

btAlignedObjectArray<btMultiBodySolverConstraint>& SparseRowSolver::rows(int kind) {
  switch (kind) {
    case non_contact:
      return m_multiBodyNonContactConstraints;
    case normal:
      return m_multiBodyNormalContactConstraints;
    case friction:
      return m_multiBodyFrictionContactConstraints;
    case torsional:
      return m_multiBodyTorsionalFrictionContactConstraints;
    default:
      return m_multiBodySpinningFrictionContactConstraints;
  }
}

btScalar SparseRowSolver::solveGroupCacheFriendlySetup(
    btCollisionObject** bodies, int numBodies, btPersistentManifold** manifoldPtr, int numManifolds,
    btTypedConstraint** constraints, int numConstraints, const btContactSolverInfo& infoGlobal,
    btIDebugDraw* debugDrawer) {
  in_row_space_ = false;
  in_half_ = false;
  // Contact rows on the factored body keep only their response's first half (row_space.cpp)
  // when the iterations can run in row space; complete_halves() makes the rest otherwise.
  half_setup_ = sparse_ && row_space_ && deferred_ && factor_ != nullptr &&
                only_factored_and_fixed(manifoldPtr, numManifolds);
  half_y_.clear();
  half_has_.clear();
  const btScalar value = btMultiBodyConstraintSolver::solveGroupCacheFriendlySetup(
      bodies, numBodies, manifoldPtr, numManifolds, constraints, numConstraints, infoGlobal,
      debugDrawer);
  if (!sparse_) return value;
  in_half_ = half_setup_ && row_space_applies_to_factored();
  if (half_setup_ && !in_half_) complete_halves();
  // Which solver-velocity entries any row reads: per multibody (its first entry), a flag per
  // dof. A multibody's rows all use the same entries (its companion id).
  struct Slot {
    int start = 0;
    std::vector<char> read;
  };
  std::vector<Slot> slots;
  auto slot_of = [&](int start, int ndof) -> size_t {
    for (size_t i = 0; i < slots.size(); ++i)
      if (slots[i].start == start) return i;
    slots.push_back({start, std::vector<char>(static_cast<size_t>(ndof), 0)});
    return slots.size() - 1;
  };
  auto scan = [&](const btMultiBody* mb, int jac, int start) {
    if (!mb) return;
    const int ndof = mb->getNumDofs() + 6;
    Slot& s = slots[slot_of(start, ndof)];
    for (int i = 0; i < ndof; ++i)
      if (m_data.m_jacobians[jac + i] != 0) s.read[static_cast<size_t>(i)] = 1;
  };
  for (int kind = 0; kind < kinds; ++kind) {
    btAlignedObjectArray<btMultiBodySolverConstraint>& r = rows(kind);
    for (int k = 0; k < r.size(); ++k) {
      scan(r[k].m_multiBodyA, r[k].m_jacAindex, r[k].m_deltaVelAindex);
      scan(r[k].m_multiBodyB, r[k].m_jacBindex, r[k].m_deltaVelBindex);
    }
  }
  // The packed velocity change: each slot's read dofs, from the setup's values (warm start).
  packed_.resize(slots.size());
  dv_.clear();
  for (size_t i = 0; i < slots.size(); ++i) {
    Packed& p = packed_[i];
    p.start = slots[i].start;
    p.dofs.clear();
    for (size_t d = 0; d < slots[i].read.size(); ++d)
      if (slots[i].read[d]) p.dofs.push_back(static_cast<int>(d));
    p.dv = static_cast<int>(dv_.size());
    for (int d : p.dofs) dv_.push_back(m_data.m_deltaVelocities[p.start + d]);
  }
  nz_pos_.clear();
  nz_jac_.clear();
  unit_.clear();
  for (int kind = 0; kind < kinds; ++kind) {
    btAlignedObjectArray<btMultiBodySolverConstraint>& r = rows(kind);
    std::vector<Row>& index = index_[kind];
    index.resize(static_cast<size_t>(r.size()));
    start_[kind].resize(static_cast<size_t>(r.size()));
    for (int k = 0; k < r.size(); ++k) {
      start_[kind][static_cast<size_t>(k)] = r[k].m_appliedImpulse;
      index[static_cast<size_t>(k)].a =
          pack_side(r[k].m_multiBodyA, r[k].m_jacAindex, r[k].m_deltaVelAindex);
      index[static_cast<size_t>(k)].b =
          pack_side(r[k].m_multiBodyB, r[k].m_jacBindex, r[k].m_deltaVelBindex);
      for (bool a : {true, false}) {
        Side& side = a ? index[static_cast<size_t>(k)].a : index[static_cast<size_t>(k)].b;
        const int body = a ? r[k].m_solverBodyIdA : r[k].m_solverBodyIdB;
        if (side.packed == -1 && body >= 0 &&
            immovable(m_tmpSolverBodyPool[body],
                      a ? r[k].m_angularComponentA : r[k].m_angularComponentB))
          side.packed = kImmovable;
      }
    }
  }
  in_row_space_ = row_space_ && deferred_ && row_space_applies();
  if (in_row_space_) build_row_space();
  return value;
}

bool SparseRowSolver::immovable(btSolverBody& sb, const btVector3& angular) {
  const btVector3 zero(0, 0, 0);
  return sb.internalGetInvMass() == zero && angular == zero &&
         sb.internalGetDeltaLinearVelocity() == zero &&
         sb.internalGetDeltaAngularVelocity() == zero;
}

SparseRowSolver::Side SparseRowSolver::pack_side(const btMultiBody* mb, int jac, int start) {
  Side out;
  if (!mb) return out;
  for (size_t i = 0; i < packed_.size(); ++i)
    if (packed_[i].start == start) out.packed = static_cast<int>(i);
  const Packed& p = packed_[static_cast<size_t>(out.packed)];
  out.nz_begin = static_cast<int>(nz_pos_.size());
  out.unit = static_cast<int>(unit_.size());
  for (size_t k = 0; k < p.dofs.size(); ++k) {
    const btScalar j = m_data.m_jacobians[jac + p.dofs[k]];
    if (j != 0) {
      nz_pos_.push_back(static_cast<int>(k));
      nz_jac_.push_back(j);
    }
    if (!in_half_) unit_.push_back(m_data.m_deltaVelocitiesUnitImpulse[jac + p.dofs[k]]);
  }
  out.nz_end = static_cast<int>(nz_pos_.size());
  return out;
}

btScalar SparseRowSolver::side_velocity(const btMultiBodySolverConstraint& c, bool a,
                                        const Side& s) {
  btScalar v = 0;
  const int body = a ? c.m_solverBodyIdA : c.m_solverBodyIdB;
  if (s.packed >= 0) {
    const btScalar* dv = &dv_[static_cast<size_t>(packed_[static_cast<size_t>(s.packed)].dv)];
    const int* pos = nz_pos_.data();
    const btScalar* jac = nz_jac_.data();
    for (int k = s.nz_begin; k < s.nz_end; ++k) v += jac[k] * dv[pos[k]];
  } else if (body >= 0 && s.packed != kImmovable) {
    btSolverBody& sb = m_tmpSolverBodyPool[body];
    v += a ? c.m_contactNormal1.dot(sb.internalGetDeltaLinearVelocity()) +
                 c.m_relpos1CrossNormal.dot(sb.internalGetDeltaAngularVelocity())
           : c.m_contactNormal2.dot(sb.internalGetDeltaLinearVelocity()) +
                 c.m_relpos2CrossNormal.dot(sb.internalGetDeltaAngularVelocity());
  }
  return v;
}

void SparseRowSolver::apply(const btMultiBodySolverConstraint& c, bool a, const Side& s,
                            btScalar impulse) {
  const int body = a ? c.m_solverBodyIdA : c.m_solverBodyIdB;
  if (s.packed >= 0) {
    const Packed& p = packed_[static_cast<size_t>(s.packed)];
    detail::add_scaled(&dv_[static_cast<size_t>(p.dv)], &unit_[static_cast<size_t>(s.unit)],
                       static_cast<int>(p.dofs.size()), impulse);
    // The body's own velocity change on every dof, as btMultiBody::applyDeltaVeeMultiDof2
    // does it (its storage is Bullet's; the API hands it out read-only); deferred: in
    // solveGroupCacheFriendlyFinish.
    if (!deferred_) {
      btMultiBody* mb = a ? c.m_multiBodyA : c.m_multiBodyB;
      detail::add_scaled(const_cast<btScalar*>(mb->getDeltaVelocityVector()),
                         &m_data.m_deltaVelocitiesUnitImpulse[a ? c.m_jacAindex : c.m_jacBindex],
                         mb->getNumDofs() + 6, impulse);
    }
  } else if (body >= 0 && s.packed != kImmovable) {
    btSolverBody& sb = m_tmpSolverBodyPool[body];
    if (a)
      sb.internalApplyImpulse(c.m_contactNormal1 * sb.internalGetInvMass(), c.m_angularComponentA,
                              impulse);
    else
      sb.internalApplyImpulse(c.m_contactNormal2 * sb.internalGetInvMass(), c.m_angularComponentB,
                              impulse);
  }
}

btScalar SparseRowSolver::impulse_change(const btMultiBodySolverConstraint& c, const Row& r) {
  btScalar d = c.m_rhs - btScalar(c.m_appliedImpulse) * c.m_cfm;
  if (in_row_space_) return d - vel_[static_cast<size_t>(r.id)] * c.m_jacDiagABInv;
  const btScalar va = side_velocity(c, true, r.a);
  const btScalar vb = side_velocity(c, false, r.b);
  d -= va * c.m_jacDiagABInv;
  d -= vb * c.m_jacDiagABInv;
  return d;
}

void SparseRowSolver::apply_row(const btMultiBodySolverConstraint& c, const Row& r, btScalar d) {
  if (!in_row_space_) {
    apply(c, true, r.a, d);
    apply(c, false, r.b, d);
  } else if (d != 0) {  // a zero change adds +0 or -0 to each velocity: it moves none
    detail::add_scaled(vel_.data(), &w_[static_cast<size_t>(r.id) * static_cast<size_t>(n_rows_)],
                       n_rows_, d);
  }
}

void SparseRowSolver::mark_updated(const btMultiBodySolverConstraint& c) {
  if (c.m_multiBodyA) c.m_multiBodyA->setPosUpdated(false);
  if (c.m_multiBodyB) c.m_multiBodyB->setPosUpdated(false);
}

btScalar SparseRowSolver::resolve_row(const btMultiBodySolverConstraint& c, const Row& r) {
  btScalar d = impulse_change(c, r);
  clamp_impulse(c.m_appliedImpulse, c.m_lowerLimit, c.m_upperLimit, d);
  apply_row(c, r, d);
  return d / c.m_jacDiagABInv;
}

btScalar SparseRowSolver::resolve_cone(const btMultiBodySolverConstraint& cA, const Row& rA,
                                       const btMultiBodySolverConstraint& cB, const Row& rB) {
  // Both friction rows of a contact at once, their impulse clipped to the friction cone's
  // circle (Bullet evaluates B first; the order matters for nothing here but is kept).
  btScalar dB = impulse_change(cB, rB);
  const btScalar sumB = btScalar(cB.m_appliedImpulse) + dB;
  btScalar dA = impulse_change(cA, rA);
  const btScalar sumA = btScalar(cA.m_appliedImpulse) + dA;
  cone_clip(cA.m_appliedImpulse, cB.m_appliedImpulse, cA.m_lowerLimit, cB.m_lowerLimit, sumA, sumB,
            dA, dB);
  apply_row(cA, rA, dA);
  apply_row(cB, rB, dB);
  return dA / cA.m_jacDiagABInv + dB / cB.m_jacDiagABInv;
}

btScalar SparseRowSolver::solveSingleIteration(int iteration, btCollisionObject** bodies,
                                               int numBodies, btPersistentManifold** manifoldPtr,
                                               int numManifolds, btTypedConstraint** constraints,
                                               int numConstraints,
                                               const btContactSolverInfo& infoGlobal,
                                               btIDebugDraw* debugDrawer) {
  if (!sparse_)
    return btMultiBodyConstraintSolver::solveSingleIteration(
        iteration, bodies, numBodies, manifoldPtr, numManifolds, constraints, numConstraints,
        infoGlobal, debugDrawer);
  // The order of btMultiBodyConstraintSolver::solveSingleIteration (Bullet 3.24): rigid
  // bodies' rows, the non-contact rows (limits, the hold; alternating direction), the
  // normal contacts, then the friction rows with limits from their normal's impulse.
  btScalar residual = btSequentialImpulseConstraintSolver::solveSingleIteration(
      iteration, bodies, numBodies, manifoldPtr, numManifolds, constraints, numConstraints,
      infoGlobal, debugDrawer);
  const bool cone = infoGlobal.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS &&
                    (infoGlobal.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION) == 0;
  if (in_row_space_ && cone) return btMax(residual, sweep_row_space(iteration, infoGlobal));
  const bool within = iteration < infoGlobal.m_numIterations;
  btAlignedObjectArray<btMultiBodySolverConstraint>& nc = rows(non_contact);
  btScalar non_contact_residual = 0;
  for (int i = 0; i < infoGlobal.m_numNonContactInnerIterations; ++i) {
    non_contact_residual = 0;
    for (int j = 0; j < nc.size(); ++j) {
      const int k = iteration & 1 ? j : nc.size() - 1 - j;
      const btScalar r = resolve_row(nc[k], index_[non_contact][static_cast<size_t>(k)]);
      non_contact_residual = btMax(non_contact_residual, r * r);
      mark_updated(nc[k]);
    }
  }
  residual = btMax(residual, non_contact_residual);

  btAlignedObjectArray<btMultiBodySolverConstraint>& n = rows(normal);
  for (int j = 0; j < n.size(); ++j) {
    btScalar r = 0;
    if (within) r = resolve_row(n[j], index_[normal][static_cast<size_t>(j)]);
    residual = btMax(residual, r * r);
    mark_updated(n[j]);
  }
  auto limit = [&](btMultiBodySolverConstraint& c, btScalar total) {
    c.m_lowerLimit = -(c.m_friction * total);
    c.m_upperLimit = c.m_friction * total;
  };
  btAlignedObjectArray<btMultiBodySolverConstraint>& fr = rows(friction);
  const std::vector<Row>& fi = index_[friction];
  if (infoGlobal.m_solverMode & SOLVER_USE_2_FRICTION_DIRECTIONS &&
      (infoGlobal.m_solverMode & SOLVER_DISABLE_IMPLICIT_CONE_FRICTION) == 0) {
    btAlignedObjectArray<btMultiBodySolverConstraint>& sp = rows(spinning);
    for (int j = 0; j < sp.size() && within; ++j) {
      const btScalar total = n[sp[j].m_frictionIndex].m_appliedImpulse;
      if (total > btScalar(0)) {
        limit(sp[j], total);
        const btScalar r = resolve_row(sp[j], index_[spinning][static_cast<size_t>(j)]);
        residual = btMax(residual, r * r);
        mark_updated(sp[j]);
      }
    }
    // The torsional and the friction rows come in pairs, solved together on the friction
    // cone; Bullet skips a torsional pair whose normal carries no load, a friction pair not.
    auto cone_pairs = [&](int kind, bool needs_load) {
      btAlignedObjectArray<btMultiBodySolverConstraint>& pairs = rows(kind);
      const std::vector<Row>& index = index_[kind];
      for (int j = 0; j < pairs.size() && within; ++j) {
        btMultiBodySolverConstraint& a = pairs[j];
        const btScalar total = n[a.m_frictionIndex].m_appliedImpulse;
        const int ia = j++;
        btMultiBodySolverConstraint& b = pairs[j];
        if ((!needs_load || total > btScalar(0)) && a.m_frictionIndex == b.m_frictionIndex) {
          limit(a, total);
          limit(b, total);
          const btScalar r =
              resolve_cone(a, index[static_cast<size_t>(ia)], b, index[static_cast<size_t>(j)]);
          residual = btMax(residual, r * r);
          mark_updated(a);
          mark_updated(b);
        }
      }
    };
    cone_pairs(torsional, true);
    cone_pairs(friction, false);
  } else {
    for (int j = 0; j < fr.size() && within; ++j) {
      const btScalar total = n[fr[j].m_frictionIndex].m_appliedImpulse;
      if (total > btScalar(0)) {
        limit(fr[j], total);
        const btScalar r = resolve_row(fr[j], fi[static_cast<size_t>(j)]);
        residual = btMax(residual, r * r);
        mark_updated(fr[j]);
      }
    }
  }
  return residual;
}

btScalar SparseRowSolver::solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int numBodies,
                                                        const btContactSolverInfo& infoGlobal) {
  if (in_row_space_) finish_row_space();
  if (sparse_)  // the packed velocity change back where Bullet keeps it
    for (const Packed& p : packed_)
      for (size_t k = 0; k < p.dofs.size(); ++k)
        m_data.m_deltaVelocities[p.start + p.dofs[k]] = dv_[static_cast<size_t>(p.dv) + k];
  if (sparse_ && deferred_ && !in_half_) {
    // Each row's impulse change over the iterations, once, into its multibodies' velocity
    // change (Bullet's finish then writes the rows back and the world applies it).
    for (int kind = 0; kind < kinds; ++kind) {
      btAlignedObjectArray<btMultiBodySolverConstraint>& r = rows(kind);
      for (int k = 0; k < r.size(); ++k) {
        const btMultiBodySolverConstraint& c = r[k];
        const btScalar d = btScalar(c.m_appliedImpulse) - start_[kind][static_cast<size_t>(k)];
        if (d == 0) continue;
        if (btMultiBody* a = c.m_multiBodyA)
          detail::add_scaled(const_cast<btScalar*>(a->getDeltaVelocityVector()),
                             &m_data.m_deltaVelocitiesUnitImpulse[c.m_jacAindex],
                             a->getNumDofs() + 6, d);
        if (btMultiBody* b = c.m_multiBodyB)
          detail::add_scaled(const_cast<btScalar*>(b->getDeltaVelocityVector()),
                             &m_data.m_deltaVelocitiesUnitImpulse[c.m_jacBindex],
                             b->getNumDofs() + 6, d);
      }
    }
  }
  return btMultiBodyConstraintSolver::solveGroupCacheFriendlyFinish(bodies, numBodies, infoGlobal);
}

}  // namespace vibwalk
