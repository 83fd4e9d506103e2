#include "mass_matrix.hpp"

#include <cmath>

#include "bullet_convert.hpp"

namespace vibwalk {

namespace {
Eigen::Matrix3d skew(const Eigen::Vector3d& v) {
  Eigen::Matrix3d s;
  s << 0, -v.z(), v.y(), v.z(), 0, -v.x(), -v.y(), v.x(), 0;
  return s;
}
}  // namespace

void MultibodyInertia::snapshot(const btMultiBody& mb) {
  const int nl = mb.getNumLinks();
  rotation_.resize(static_cast<size_t>(nl + 1));
  com_.resize(static_cast<size_t>(nl + 1));
  // Bullet's cached parent-to-link rotations and COM offsets (the ones its forward dynamics
  // use), chained from the base. A link's frame has its origin at the link's COM.
  rotation_[0] = to_eigen(btMatrix3x3(mb.getWorldToBaseRot())).transpose();
  com_[0] = to_eigen(mb.getBasePos());
  for (int i = 0; i < nl; ++i) {
    const btMultibodyLink& link = mb.getLink(i);
    const size_t b = static_cast<size_t>(i + 1), p = static_cast<size_t>(mb.getParent(i) + 1);
    rotation_[b] = rotation_[p] * to_eigen(btMatrix3x3(link.m_cachedRotParentToThis)).transpose();
    com_[b] = com_[p] + rotation_[b] * to_eigen(link.m_cachedRVector);
  }
}

bool MultibodyInertia::factor(const btMultiBody& mb) {
  const int nl = mb.getNumLinks();
  const size_t nb = static_cast<size_t>(nl + 1);
  // Each body's spatial inertia about the world origin, for motion vectors [w; v_O]:
  // [[I_c - m [c]x [c]x, m [c]x], [-m [c]x, m 1]]; then the composite of each subtree
  // (Bullet numbers a link after its parent, so one backward pass sums the subtrees).
  composite_.resize(nb);
  mass_.resize(nb);
  inertia_.resize(nb);
  for (size_t b = 0; b < nb; ++b) {
    const int link = static_cast<int>(b) - 1;
    const double m = link < 0 ? mb.getBaseMass() : mb.getLinkMass(link);
    const Eigen::Vector3d d = to_eigen(link < 0 ? mb.getBaseInertia() : mb.getLinkInertia(link));
    const Eigen::Matrix3d& R = rotation_[b];
    const Eigen::Matrix3d C = skew(com_[b]);
    Mat6& I = composite_[b];
    mass_[b] = m;
    inertia_[b] = R * d.asDiagonal() * R.transpose();
    I.topLeftCorner<3, 3>() = inertia_[b] - m * C * C;
    I.topRightCorner<3, 3>() = m * C;
    I.bottomLeftCorner<3, 3>() = -m * C;
    I.bottomRightCorner<3, 3>() = m * Eigen::Matrix3d::Identity();
  }
  for (int i = nl - 1; i >= 0; --i)
    composite_[static_cast<size_t>(mb.getParent(i) + 1)] += composite_[static_cast<size_t>(i + 1)];

  // The dofs' motion vectors at the world origin. A floating base's six are any basis of
  // its motion: the blocks of M^-1 on the joints' dofs do not depend on that choice.
  base_dofs_ = mb.hasFixedBase() ? 0 : 6;
  const size_t n = static_cast<size_t>(base_dofs_ + mb.getNumDofs());
  axis_.resize(n);
  dof_body_.resize(n);
  for (int k = 0; k < base_dofs_; ++k) {
    axis_[static_cast<size_t>(k)] = Vec6::Unit(k);
    dof_body_[static_cast<size_t>(k)] = 0;
  }
  for (int i = 0; i < nl; ++i) {
    const btMultibodyLink& link = mb.getLink(i);
    const Eigen::Matrix3d& R = rotation_[static_cast<size_t>(i + 1)];
    const Eigen::Vector3d& c = com_[static_cast<size_t>(i + 1)];
    for (int d = 0; d < link.m_dofCount; ++d) {
      // Bullet's axis: the link's angular velocity (top) and its COM's velocity (bottom) per
      // unit dof rate, in the link frame. At the origin: v_O = v_c + c x w.
      const Eigen::Vector3d w = R * to_eigen(link.getAxisTop(d));
      const Eigen::Vector3d v = R * to_eigen(link.getAxisBottom(d)) + c.cross(w);
      const size_t k = static_cast<size_t>(base_dofs_ + link.m_dofOffset + d);
      axis_[k] << w, v;
      dof_body_[k] = i + 1;
    }
  }

  // The dof chains: each dof's predecessor on the way to the root.
  parent_dof_.resize(n);
  last_dof_.resize(nb);
  for (int k = 0; k < base_dofs_; ++k) parent_dof_[static_cast<size_t>(k)] = k - 1;
  last_dof_[0] = base_dofs_ - 1;
  for (int i = 0; i < nl; ++i) {
    const btMultibodyLink& link = mb.getLink(i);
    int before = last_dof_[static_cast<size_t>(mb.getParent(i) + 1)];
    for (int d = 0; d < link.m_dofCount; ++d) {
      const int k = base_dofs_ + link.m_dofOffset + d;
      parent_dof_[static_cast<size_t>(k)] = before;
      before = k;
    }
    last_dof_[static_cast<size_t>(i + 1)] = before;
  }
  const auto up = [&](int k) { return parent_dof_[static_cast<size_t>(k)]; };

  // Each dof's way to the root, packed: dof k's entries are [chain_begin_[k],
  // chain_begin_[k + 1]), k first, then each dof before it to the root (chain_dof_). The way
  // of a dof m on k's way is the rest of k's way from m on, so a row of M, L or L^-1 packed
  // this way reads another's entries as one contiguous run.
  chain_begin_.resize(n + 1);
  chain_dof_.resize(0);
  for (int k = 0; k < static_cast<int>(n); ++k) {
    chain_begin_[static_cast<size_t>(k)] = static_cast<int>(chain_dof_.size());
    for (int j = k; j >= 0; j = up(j)) chain_dof_.push_back(j);
  }
  chain_begin_[n] = static_cast<int>(chain_dof_.size());
  const int* begin = chain_begin_.data();

  // Composite-rigid-body algorithm: M_kj = S_k^T I^C_b S_j for dof j on dof k's way to the
  // root, b the body of k (the other entries are 0), packed as above.
  lower_.resize(chain_dof_.size());
  for (size_t k = 0; k < n; ++k) {
    const Vec6 f = composite_[static_cast<size_t>(dof_body_[k])] * axis_[k];
    for (int t = begin[k]; t < begin[k + 1]; ++t)
      lower_[static_cast<size_t>(t)] =
          axis_[static_cast<size_t>(chain_dof_[static_cast<size_t>(t)])].dot(f);
  }
  // M = L^T L in place, from the last dof back (no fill-in: L has M's pattern). Row k
  // scaled by its diagonal's root, then each dof i on k's way loses L_ki L_kj on its own
  // way j: row i's run is row k's from i on.
  double* l = lower_.data();
  for (int k = static_cast<int>(n) - 1; k >= 0; --k) {
    double* row = l + begin[k];
    const int d = begin[k + 1] - begin[k];
    if (!(row[0] > 0)) return false;
    const double lkk = std::sqrt(row[0]);
    row[0] = lkk;
    for (int a = 1; a < d; ++a) row[a] /= lkk;
    for (int a = 1; a < d; ++a) {
      double* row_i = l + begin[chain_dof_[static_cast<size_t>(begin[k] + a)]];
      const double lki = row[a];
      for (int b = a; b < d; ++b) row_i[b - a] -= lki * row[b];
    }
  }
  // X = L^-1, row by row from the root: L_kk X_kj = delta_kj - sum over m on k's way to
  // the root of L_km X_mj, the m from k's parent dof down to j; X_mj is nonzero only for j
  // on m's way. Each X_kj sums its terms in that order, one m at a time over all the j.
  chain_x_.resize(chain_dof_.size());
  double* x = chain_x_.data();
  for (int k = 0; k < static_cast<int>(n); ++k) {
    const double* row = l + begin[k];
    double* out = x + begin[k];
    const int d = begin[k + 1] - begin[k];
    for (int b = 0; b < d; ++b) out[b] = 0;
    for (int a = 1; a < d; ++a) {
      const double lkm = row[a];
      const double* row_m = x + begin[chain_dof_[static_cast<size_t>(begin[k] + a)]];
      for (int b = a; b < d; ++b) out[b] += lkm * row_m[b - a];
    }
    const double lkk = row[0];
    out[0] = 1.0 / lkk;
    for (int b = 1; b < d; ++b) out[b] = -out[b] / lkk;
  }
  return true;
}

Eigen::Matrix3d MultibodyInertia::inverse_block(int offset, int count) const {
  // M^-1 = L^-1 L^-T, so its (a, b) entry is row a of L^-1 dotted with row b: over the dofs
  // on the way to the root of both (the dofs of one link share that way: b's way is a's
  // from its (a - b)-th entry on).
  const int k = base_dofs_ + offset;
  const double* x = chain_x_.data();
  Eigen::Matrix3d out = Eigen::Matrix3d::Zero();
  for (int a = 0; a < count; ++a)
    for (int b = 0; b <= a; ++b) {
      const double* row_a = x + chain_begin_[static_cast<size_t>(k + a)] + (a - b);
      const double* row_b = x + chain_begin_[static_cast<size_t>(k + b)];
      const int d =
          chain_begin_[static_cast<size_t>(k + b + 1)] - chain_begin_[static_cast<size_t>(k + b)];
      double sum = 0;
      for (int t = 0; t < d; ++t) sum += row_a[t] * row_b[t];
      out(a, b) = out(b, a) = sum;
    }
  return out;
}

void MultibodyInertia::contact_jacobian(int link, const Eigen::Vector3d& point,
                                        const Eigen::Vector3d& normal, double* jac) const {
  const int n = static_cast<int>(parent_dof_.size());
  const int joints = n - base_dofs_;
  for (int i = 0; i < 6 + joints; ++i) jac[i] = 0;
  if (base_dofs_ == 6) {  // v_point = v_c + w x (p - c): (p - c) x n on w, n on v_c
    const Eigen::Vector3d arm = (point - com_[0]).cross(normal);
    for (int i = 0; i < 3; ++i) {
      jac[i] = arm[i];
      jac[3 + i] = normal[i];
    }
  }
  // A dof's motion at the world origin (w, v_O) moves the point at v_O + w x p, whose part
  // along n is v_O . n + w . (p x n).
  const Eigen::Vector3d pxn = point.cross(normal);
  for (int k = last_dof_[static_cast<size_t>(link + 1)]; k >= base_dofs_;
       k = parent_dof_[static_cast<size_t>(k)]) {
    const Vec6& s = axis_[static_cast<size_t>(k)];
    jac[6 + k - base_dofs_] = s.head<3>().dot(pxn) + s.tail<3>().dot(normal);
  }
}

void MultibodyInertia::response(const double* jac, double* out) const {
  mid_.resize(static_cast<Eigen::Index>(parent_dof_.size()));
  half_response(jac, mid_.data());
  response_from_half(mid_.data(), out);
}

void MultibodyInertia::half_response(const double* jac, double* y) const {
  const int n = static_cast<int>(parent_dof_.size());
  const int joints = n - base_dofs_;
  rhs_.resize(n);
  // The factor's base dofs are the base's spatial motion at the world origin, (w, v_O) with
  // v_O = v_c + c x w (c the base COM); Bullet's are (w, v_c). With u' = T u, M = T^T M' T,
  // so M^-1 j = T^-1 M'^-1 T^-T j: the torque part gains c x f (here), and the answer's
  // velocity part loses c x (the angular part; response_from_half).
  if (base_dofs_ == 6) {
    const Eigen::Vector3d t(jac[0], jac[1], jac[2]), f(jac[3], jac[4], jac[5]);
    rhs_.head<3>() = t + com_[0].cross(f);
    rhs_.segment<3>(3) = f;
  }
  for (int k = 0; k < joints; ++k) rhs_[base_dofs_ + k] = jac[6 + k];
  // M'^-1 = X X^T with X = L^-1: y = X^T rhs (y_m sums the dofs k whose way to the root
  // passes m; the packed chains, in parent_dof_'s order).
  for (int m = 0; m < n; ++m) y[m] = 0;
  const int* begin = chain_begin_.data();
  const int* dof = chain_dof_.data();
  const double* x = chain_x_.data();
  for (int k = 0; k < n; ++k) {
    const double r = rhs_[k];
    if (r == 0) continue;
    for (int t = begin[k]; t < begin[k + 1]; ++t) y[dof[t]] += x[t] * r;
  }
}

void MultibodyInertia::half_response(const double* jac, double* y, int link) const {
  const int n = static_cast<int>(parent_dof_.size());
  rhs_.resize(n);
  if (base_dofs_ == 6) {  // as half_response above
    const Eigen::Vector3d t(jac[0], jac[1], jac[2]), f(jac[3], jac[4], jac[5]);
    rhs_.head<3>() = t + com_[0].cross(f);
    rhs_.segment<3>(3) = f;
  }
  // The body's dofs from the root out (Bullet numbers a link after its parent, so in
  // increasing order, as half_response's loop meets them).
  way_.clear();
  for (int k = last_dof_[static_cast<size_t>(link + 1)]; k >= 0;
       k = parent_dof_[static_cast<size_t>(k)])
    way_.push_back(k);
  for (int m = 0; m < n; ++m) y[m] = 0;
  const int* begin = chain_begin_.data();
  const int* dof = chain_dof_.data();
  const double* x = chain_x_.data();
  for (size_t w = way_.size(); w-- > 0;) {
    const int k = way_[w];
    const double r = k < base_dofs_ ? rhs_[k] : jac[6 + k - base_dofs_];
    if (r == 0) continue;
    for (int t = begin[k]; t < begin[k + 1]; ++t) y[dof[t]] += x[t] * r;
  }
}

void MultibodyInertia::response_from_half(const double* y, double* out) const {
  const int n = static_cast<int>(parent_dof_.size());
  const int joints = n - base_dofs_;
  rhs_.resize(n);
  // out = X y (over the dofs on each dof's way to the root), then back to Bullet's base
  // coordinates.
  const int* begin = chain_begin_.data();
  const int* dof = chain_dof_.data();
  const double* x = chain_x_.data();
  for (int a = 0; a < n; ++a) {
    double sum = 0;
    for (int t = begin[a]; t < begin[a + 1]; ++t) sum += x[t] * y[dof[t]];
    rhs_[a] = sum;
  }
  if (base_dofs_ == 6) {
    const Eigen::Vector3d w = rhs_.head<3>(), v = rhs_.segment<3>(3);
    const Eigen::Vector3d vc = v - com_[0].cross(w);
    for (int i = 0; i < 3; ++i) {
      out[i] = w[i];
      out[3 + i] = vc[i];
    }
  } else {
    for (int i = 0; i < 6; ++i) out[i] = 0;
  }
  for (int k = 0; k < joints; ++k) out[6 + k] = rhs_[base_dofs_ + k];
}

}  // namespace vibwalk
