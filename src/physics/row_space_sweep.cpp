#include "row_space_sweep.hpp"

#include <cmath>

namespace vibwalk {

namespace {

/// vel += W's column k times d, element by element (a product and a sum each).
inline __attribute__((always_inline)) void add_column(Sweep& s, int k, btScalar d) {
  const btScalar* __restrict col = s.w + static_cast<size_t>(k) * static_cast<size_t>(s.n);
  btScalar* __restrict vel = s.vel;
  for (int i = 0; i < s.n; ++i) vel[i] += col[i] * d;
}

/// The row's unclamped impulse change: rhs - lambda cfm - v jacDiagABInv.
inline __attribute__((always_inline)) btScalar change(const Sweep& s, int k) {
  const SweepRow& r = s.rows[k];
  const btScalar d = r.rhs - r.lambda * r.cfm;
  return d - s.vel[k] * r.inv;
}

inline __attribute__((always_inline)) btScalar resolve(Sweep& s, int k) {
  SweepRow& r = s.rows[k];
  btScalar d = change(s, k);
  clamp_impulse(r.lambda, r.lo, r.hi, d);
  if (d != 0) add_column(s, k, d);
  return d / r.inv;
}

inline __attribute__((always_inline)) btScalar resolve_cone(Sweep& s, int ka, int kb) {
  SweepRow& a = s.rows[ka];
  SweepRow& b = s.rows[kb];
  btScalar db = change(s, kb);
  const btScalar sum_b = b.lambda + db;
  btScalar da = change(s, ka);
  const btScalar sum_a = a.lambda + da;
  cone_clip(a.lambda, b.lambda, a.lo, b.lo, sum_a, sum_b, da, db);
  if (da != 0) add_column(s, ka, da);
  if (db != 0) add_column(s, kb, db);
  return da / a.inv + db / b.inv;
}

/// btMax's a > b ? a : b (its answer with a NaN too).
inline __attribute__((always_inline)) btScalar larger(btScalar a, btScalar b) {
  return a > b ? a : b;
}

inline __attribute__((always_inline)) void limit(SweepRow& r, btScalar total) {
  r.lo = -(r.friction * total);
  r.hi = r.friction * total;
}

inline __attribute__((always_inline)) btScalar iteration(Sweep& s, bool within, bool odd,
                                                         int inner) {
  btScalar residual = 0;
  const int nc = static_cast<int>(s.non_contact.size());
  btScalar non_contact_residual = 0;
  for (int i = 0; i < inner; ++i) {
    non_contact_residual = 0;
    for (int j = 0; j < nc; ++j) {
      const int k = s.non_contact[static_cast<size_t>(odd ? j : nc - 1 - j)];
      const btScalar r = resolve(s, k);
      non_contact_residual = larger(non_contact_residual, r * r);
    }
  }
  residual = larger(residual, non_contact_residual);
  if (!within) return residual;
  auto keep = [&](btScalar r) { residual = larger(residual, r * r); };
  for (int k : s.normal) keep(resolve(s, k));
  for (int k : s.spinning) {
    const btScalar total = s.rows[s.rows[k].normal].lambda;
    if (total > btScalar(0)) {
      limit(s.rows[k], total);
      keep(resolve(s, k));
    }
  }
  for (const Sweep::Pair& p : s.torsional) {
    const btScalar total = s.rows[s.rows[p.a].normal].lambda;
    if (total > btScalar(0) && p.paired) {
      limit(s.rows[p.a], total);
      limit(s.rows[p.b], total);
      keep(resolve_cone(s, p.a, p.b));
    }
  }
  for (const Sweep::Pair& p : s.friction) {
    if (!p.paired) continue;
    const btScalar total = s.rows[s.rows[p.a].normal].lambda;
    limit(s.rows[p.a], total);
    limit(s.rows[p.b], total);
    keep(resolve_cone(s, p.a, p.b));
  }
  return residual;
}

__attribute__((target("avx2"))) btScalar iteration_avx2(Sweep& s, bool within, bool odd,
                                                        int inner) {
  return iteration(s, within, odd, inner);
}
btScalar iteration_plain(Sweep& s, bool within, bool odd, int inner) {
  return iteration(s, within, odd, inner);
}
using Iteration = btScalar (*)(Sweep&, bool, bool, int);
const Iteration best_iteration = [] {
  __builtin_cpu_init();
  return __builtin_cpu_supports("avx2") ? iteration_avx2 : iteration_plain;
}();

}  // namespace

btScalar sweep_iteration(Sweep& s, bool within, bool odd, int inner) {
  return best_iteration(s, within, odd, inner);
}

}  // namespace vibwalk
