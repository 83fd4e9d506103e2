// The solver's iterations in row space (SparseRowSolver::set_row_space): the same
// Gauss-Seidel sweeps over the same rows, in the same order, with the same clamping and cone,
// but each row's velocity along it is kept for every row instead of the body's velocity
// change. A row k's impulse change d moves the velocity of every row i by W_ik d, where
// W = J M^-1 J^T (Delassus) is made once when the rows are set up: W_ik is row i's Jacobian
// dotted with row k's velocity change per unit impulse, over the packed dofs the two share.
// Per update that is one contiguous column of n numbers (n rows, about 17 standing), where
// the packed path dots about 13 Jacobian entries through an index and adds a response over
// every packed dof (about 25).
#include <BulletCollision/NarrowPhaseCollision/btPersistentManifold.h>
#include <BulletDynamics/Featherstone/btMultiBody.h>
#include <BulletDynamics/Featherstone/btMultiBodyLinkCollider.h>

#include <immintrin.h>

#include <algorithm>

#include "mass_matrix.hpp"
#include "sparse_row_solver.hpp"

namespace vibwalk {

namespace {
/// a . b over n entries, four partial sums at once where the processor has AVX2 (the
/// order of the sums is this function's; W is made once a step, not in the iterations).
__attribute__((target("avx2"))) btScalar dot_avx2(const btScalar* a, const btScalar* b, int n) {
  __m256d acc = _mm256_setzero_pd();
  int i = 0;
  for (; i + 4 <= n; i += 4)
    acc = _mm256_add_pd(acc, _mm256_mul_pd(_mm256_loadu_pd(a + i), _mm256_loadu_pd(b + i)));
  alignas(32) btScalar part[4];
  _mm256_store_pd(part, acc);
  btScalar sum = (part[0] + part[1]) + (part[2] + part[3]);
  for (; i < n; ++i) sum += a[i] * b[i];
  return sum;
}
btScalar dot_plain(const btScalar* a, const btScalar* b, int n) {
  btScalar part[4] = {0, 0, 0, 0};
  int i = 0;
  for (; i + 4 <= n; i += 4)
    for (int j = 0; j < 4; ++j) part[j] += a[i + j] * b[i + j];
  btScalar sum = (part[0] + part[1]) + (part[2] + part[3]);
  for (; i < n; ++i) sum += a[i] * b[i];
  return sum;
}
using Dot = btScalar (*)(const btScalar*, const btScalar*, int);
const Dot dot = [] {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") ? dot_avx2 : dot_plain;
}();
}  // namespace

bool SparseRowSolver::row_space_applies() const {
  for (int kind = 0; kind < kinds; ++kind) {
    const btAlignedObjectArray<btMultiBodySolverConstraint>& r =
        const_cast<SparseRowSolver*>(this)->rows(kind);
    for (int k = 0; k < r.size(); ++k) {
      const Row& row = index_[kind][static_cast<size_t>(k)];
      // A side on a solver body that impulses move (a dynamic rigid body) keeps its own
      // velocity change, which only the packed path updates.
      if (row.a.packed == -1 && r[k].m_solverBodyIdA >= 0) return false;
      if (row.b.packed == -1 && r[k].m_solverBodyIdB >= 0) return false;
    }
  }
  return true;
}

bool SparseRowSolver::row_space_applies_to_factored() const {
  auto* self = const_cast<SparseRowSolver*>(this);
  for (int kind = 0; kind < kinds; ++kind) {
    btAlignedObjectArray<btMultiBodySolverConstraint>& r = self->rows(kind);
    for (int k = 0; k < r.size(); ++k) {
      const btMultiBodySolverConstraint& c = r[k];
      for (bool a : {true, false}) {
        const btMultiBody* mb = a ? c.m_multiBodyA : c.m_multiBodyB;
        const int body = a ? c.m_solverBodyIdA : c.m_solverBodyIdB;
        if (mb) {
          if (mb != factored_body_) return false;
        } else if (body >= 0 && !immovable(self->m_tmpSolverBodyPool[body],
                                           a ? c.m_angularComponentA : c.m_angularComponentB)) {
          return false;
        }
      }
    }
  }
  return true;
}

bool SparseRowSolver::only_factored_and_fixed(btPersistentManifold** manifolds, int n) const {
  // Whether the rows about to be made can run in row space on the factor's first halves:
  // every contact between the factored body and a static or kinematic object (vibwalk's
  // platform), every multibody constraint (limits, the hold) on the factored body.
  auto fixed_or_factored = [&](const btCollisionObject* o) {
    const btMultiBodyLinkCollider* link = btMultiBodyLinkCollider::upcast(o);
    return link ? link->m_multiBody == factored_body_ : o->isStaticOrKinematicObject();
  };
  for (int i = 0; i < n; ++i)
    if (!fixed_or_factored(manifolds[i]->getBody0()) ||
        !fixed_or_factored(manifolds[i]->getBody1()))
      return false;
  for (int i = 0; i < m_tmpNumMultiBodyConstraints; ++i) {
    btMultiBodyConstraint* c = m_tmpMultiBodyConstraints[i];
    for (const btMultiBody* mb : {c->getMultiBodyA(), c->getMultiBodyB()})
      if (mb && mb != factored_body_) return false;
  }
  return true;
}

void SparseRowSolver::complete_halves() {
  for (size_t i = 0; i < half_has_.size(); ++i)
    if (half_has_[i])
      factor_->response_from_half(&half_y_[i],
                                  &m_data.m_deltaVelocitiesUnitImpulse[static_cast<int>(i)]);
}

void SparseRowSolver::build_row_space() {
  struct Ref {
    const btMultiBodySolverConstraint* c;
    Row* r;
  };
  std::vector<Ref> all;
  for (int kind = 0; kind < kinds; ++kind) {
    btAlignedObjectArray<btMultiBodySolverConstraint>& r = rows(kind);
    for (int k = 0; k < r.size(); ++k) {
      Row& row = index_[kind][static_cast<size_t>(k)];
      row.id = static_cast<int>(all.size());
      all.push_back({&r[k], &row});
    }
  }
  const size_t n = all.size();
  n_rows_ = static_cast<int>(n);
  make_sweep();
  w_.assign(n * n, 0);
  vel_.resize(n);
  for (size_t i = 0; i < n; ++i)
    vel_[i] =
        side_velocity(*all[i].c, true, all[i].r->a) + side_velocity(*all[i].c, false, all[i].r->b);
  if (in_half_) {
    // W_ik = y_i . y_k with y = L^-T T^-T j (MultibodyInertia::half_response): each row's
    // first halves (both sides, summed), then the dots, k >= i, mirrored.
    const size_t nf = static_cast<size_t>(factor_->dofs());
    y_rows_.assign(n * nf, 0);
    z_.resize(nf);
    for (size_t i = 0; i < n; ++i) {
      const btMultiBodySolverConstraint& c = *all[i].c;
      for (bool a : {true, false}) {
        if (!(a ? c.m_multiBodyA : c.m_multiBodyB)) continue;
        const size_t jac = static_cast<size_t>(a ? c.m_jacAindex : c.m_jacBindex);
        const btScalar* y = &z_[0];
        if (jac < half_has_.size() && half_has_[jac])
          y = &half_y_[jac];
        else  // a row Bullet or limit_rows.cpp made, with its full response
          factor_->half_response(&m_data.m_jacobians[static_cast<int>(jac)], &z_[0]);
        for (size_t d = 0; d < nf; ++d) y_rows_[i * nf + d] += y[d];
      }
    }
    for (size_t i = 0; i < n; ++i)
      for (size_t k = i; k < n; ++k) {
        const btScalar w = dot(&y_rows_[i * nf], &y_rows_[k * nf], static_cast<int>(nf));
        w_[k * n + i] = w;
        w_[i * n + k] = w;
      }
    return;
  }
  // Per packed multibody: each row's Jacobian and response on it, dense over its packed
  // dofs, then W_ik = J_i . (M^-1 J_k^T) for k >= i, and W_ki the same number (W is
  // symmetric).
  for (size_t p = 0; p < packed_.size(); ++p) {
    const size_t np = packed_[p].dofs.size();
    jd_.assign(n * np, 0);
    ud_.assign(n * np, 0);
    on_.assign(n, 0);
    for (size_t i = 0; i < n; ++i)
      for (const Side* s : {&all[i].r->a, &all[i].r->b}) {
        if (s->packed != static_cast<int>(p)) continue;
        on_[i] = 1;
        for (int m = s->nz_begin; m < s->nz_end; ++m)
          jd_[i * np + static_cast<size_t>(nz_pos_[static_cast<size_t>(m)])] +=
              nz_jac_[static_cast<size_t>(m)];
        const btScalar* unit = &unit_[static_cast<size_t>(s->unit)];
        for (size_t d = 0; d < np; ++d) ud_[i * np + d] += unit[d];
      }
    for (size_t i = 0; i < n; ++i) {
      if (!on_[i]) continue;
      for (size_t k = i; k < n; ++k) {
        if (!on_[k]) continue;
        const btScalar w = dot(&jd_[i * np], &ud_[k * np], static_cast<int>(np));
        w_[k * n + i] += w;
        if (k != i) w_[i * n + k] += w;
      }
    }
  }
}

void SparseRowSolver::make_sweep() {
  const size_t n = static_cast<size_t>(n_rows_);
  sweep_rows_.resize(n);
  by_id_.resize(n);
  touched_.clear();
  sweep_.non_contact.clear();
  sweep_.normal.clear();
  sweep_.spinning.clear();
  sweep_.torsional.clear();
  sweep_.friction.clear();
  for (int kind = 0; kind < kinds; ++kind) {
    btAlignedObjectArray<btMultiBodySolverConstraint>& r = rows(kind);
    const std::vector<Row>& index = index_[kind];
    for (int k = 0; k < r.size(); ++k) {
      btMultiBodySolverConstraint& c = r[k];
      const int id = index[static_cast<size_t>(k)].id;
      const bool on_normal = kind == friction || kind == torsional || kind == spinning;
      const int normal_id =
          on_normal ? index_[normal][static_cast<size_t>(c.m_frictionIndex)].id : -1;
      sweep_rows_[static_cast<size_t>(id)] = {c.m_rhs,          c.m_cfm,
                                              c.m_jacDiagABInv, c.m_lowerLimit,
                                              c.m_upperLimit,   btScalar(c.m_appliedImpulse),
                                              c.m_friction,     normal_id};
      by_id_[static_cast<size_t>(id)] = &c;
      for (btMultiBody* mb : {c.m_multiBodyA, c.m_multiBodyB})
        if (mb && std::find(touched_.begin(), touched_.end(), mb) == touched_.end())
          touched_.push_back(mb);
      if (kind == non_contact) sweep_.non_contact.push_back(id);
      if (kind == normal) sweep_.normal.push_back(id);
      if (kind == spinning) sweep_.spinning.push_back(id);
    }
    // Bullet takes the torsional and friction rows two by two (a pair's rows follow each
    // other; a pair naming two normals is skipped).
    if (kind == torsional || kind == friction)
      for (int k = 0; k + 1 < r.size(); k += 2)
        (kind == torsional ? sweep_.torsional : sweep_.friction)
            .push_back({index[static_cast<size_t>(k)].id, index[static_cast<size_t>(k + 1)].id,
                        r[k].m_frictionIndex == r[k + 1].m_frictionIndex});
  }
  sweep_.n = n_rows_;
  sweep_.rows = sweep_rows_.data();
  start_lambda_.resize(n);
  for (size_t id = 0; id < n; ++id) start_lambda_[id] = sweep_rows_[id].lambda;
}

btScalar SparseRowSolver::sweep_row_space(int iteration, const btContactSolverInfo& infoGlobal) {
  sweep_.w = w_.data();
  sweep_.vel = vel_.data();
  const btScalar residual =
      sweep_iteration(sweep_, iteration < infoGlobal.m_numIterations, (iteration & 1) != 0,
                      infoGlobal.m_numNonContactInnerIterations);
  for (size_t id = 0; id < by_id_.size(); ++id) {
    btMultiBodySolverConstraint& c = *by_id_[id];
    const SweepRow& r = sweep_rows_[id];
    c.m_appliedImpulse = r.lambda;
    c.m_lowerLimit = r.lo;
    c.m_upperLimit = r.hi;
  }
  for (btMultiBody* mb : touched_) mb->setPosUpdated(false);
  return residual;
}

void SparseRowSolver::finish_row_space() {
  if (in_half_) {
    // sum_k d_k M^-1 j_k = T^-1 L^-1 (sum_k d_k y_k): one second half for all the rows, into
    // the body's own velocity change (every dof) and the packed one.
    const size_t nf = static_cast<size_t>(factor_->dofs());
    z_.assign(nf, 0);
    for (size_t id = 0; id < by_id_.size(); ++id) {
      const btScalar d = sweep_rows_[id].lambda - start_lambda_[id];
      if (d != 0) detail::add_scaled(z_.data(), &y_rows_[id * nf], static_cast<int>(nf), d);
    }
    const int ndof = factored_body_->getNumDofs() + 6;
    u_.resize(static_cast<size_t>(ndof));
    factor_->response_from_half(z_.data(), u_.data());
    auto* body = const_cast<btScalar*>(factored_body_->getDeltaVelocityVector());
    for (int i = 0; i < ndof; ++i) body[i] += u_[static_cast<size_t>(i)];
    for (const Packed& p : packed_)
      for (size_t k = 0; k < p.dofs.size(); ++k)
        dv_[static_cast<size_t>(p.dv) + k] += u_[static_cast<size_t>(p.dofs[k])];
    return;
  }
  // The velocity change the packed path would hold: its start plus each row's impulse change
  // times its response (the same sum, summed by row instead of by update).
  for (int kind = 0; kind < kinds; ++kind) {
    btAlignedObjectArray<btMultiBodySolverConstraint>& r = rows(kind);
    for (int k = 0; k < r.size(); ++k) {
      const btScalar d = btScalar(r[k].m_appliedImpulse) - start_[kind][static_cast<size_t>(k)];
      if (d == 0) continue;
      const Row& row = index_[kind][static_cast<size_t>(k)];
      for (const Side* s : {&row.a, &row.b}) {
        if (s->packed < 0) continue;
        const Packed& p = packed_[static_cast<size_t>(s->packed)];
        detail::add_scaled(&dv_[static_cast<size_t>(p.dv)], &unit_[static_cast<size_t>(s->unit)],
                           static_cast<int>(p.dofs.size()), d);
      }
    }
  }
}

}  // namespace vibwalk
