// Bullet's multibody sequential-impulse solver with the same arithmetic, minus the terms that
// are exactly zero. Private to src/physics.
//
// A contact on a foot has a Jacobian row over all of the body's dofs (46 for the default
// model), but only the dofs between the foot and the root are nonzero (about 13). Each row,
// in each of the 50 iterations, Bullet's btMultiBodyConstraintSolver dots the full row with
// the solver's velocity change, and then adds the row's full response to it. Here:
// - the dot runs over the row's nonzero Jacobian entries only, in Bullet's order (a skipped
//   term is 0 * dv, so every partial sum is the same number);
// - the solver's velocity change is updated only on the dofs some row reads (nothing else
//   reads it: the body's own velocity change, which the step applies, is still updated on
//   every dof, by Bullet's btMultiBody::applyDeltaVeeMultiDof2, in Bullet's order);
// - during the iterations that velocity change lives packed, one contiguous vector per
//   multibody over the dofs some row reads, with each row's response copied onto the same
//   dofs: the same products and sums element by element, without the gaps (it is written
//   back when the iterations end).
// With the deferred body update (the default), that body velocity change gets each row's
// impulse summed over the iterations once, when they end, instead of in every iteration: no
// row reads it, so only its rounding changes (set_deferred_body_update(false): Bullet's).
// Everything else (the rows, their order, the clamping, the cone friction, the residual) is
// btMultiBodyConstraintSolver's of Bullet 3.24, so a run gives the same numbers.
//
// With the row-space iterations (set_row_space, the default; row_space.cpp) the iterations
// keep each row's velocity instead of the body's velocity change: the same Gauss-Seidel
// sweeps on the rows' Delassus matrix W = J M^-1 J^T, made once a step. A row's update then
// reads its own velocity and adds one column of W to all of them, where the packed path
// dots the row's Jacobian with the velocity change and adds the row's response to it. The
// same numbers in exact arithmetic; the sums' rounding differs (docs/performance.md, "A
// tenth change").
#pragma once

#include <BulletDynamics/Featherstone/btMultiBodyConstraintSolver.h>

#include <vector>

#include "row_space_sweep.hpp"

namespace vibwalk {

class MultibodyInertia;
class ArticulatedCaches;

class SparseRowSolver : public btMultiBodyConstraintSolver {
 public:
  /// false: Bullet's own iterations (for the tests that compare the two).
  void set_sparse(bool on) { sparse_ = on; }
  /// true: the body's own velocity change once per row after the iterations (see above).
  void set_deferred_body_update(bool on) { deferred_ = on; }
  /// The mass matrix's factor of `body` at this step's pose: its contact rows' velocity
  /// changes come from it (contact_rows.cpp). nullptr: Bullet's own contact rows.
  void set_factor(const MultibodyInertia* factor, const btMultiBody* body) {
    factor_ = factor;
    factored_body_ = body;
  }
  /// Bullet's articulated-body caches, made before any row Bullet makes itself here (a
  /// factored step's forward dynamics leave them stale; PhysicsOptions::factored_dynamics).
  void set_articulated_caches(ArticulatedCaches* caches) { caches_ = caches; }
  /// true: with a factor, the revolute joint limits' rows too (limit_rows.cpp).
  void set_factored_limits(bool on) { factored_limits_ = on; }
  /// true: with set_sparse and the deferred body update, the iterations on the rows'
  /// Delassus matrix (above; row_space.cpp) whenever every row's sides are multibodies or
  /// immovable bodies; otherwise, or false, the packed iterations.
  void set_row_space(bool on) { row_space_ = on; }
  /// Whether the last solve ran its iterations in row space (for the tests).
  bool ran_row_space() const { return in_row_space_; }

 protected:
  btScalar solveGroupCacheFriendlySetup(btCollisionObject** bodies, int numBodies,
                                        btPersistentManifold** manifoldPtr, int numManifolds,
                                        btTypedConstraint** constraints, int numConstraints,
                                        const btContactSolverInfo& infoGlobal,
                                        btIDebugDraw* debugDrawer) override;
  btScalar solveSingleIteration(int iteration, btCollisionObject** bodies, int numBodies,
                                btPersistentManifold** manifoldPtr, int numManifolds,
                                btTypedConstraint** constraints, int numConstraints,
                                const btContactSolverInfo& infoGlobal,
                                btIDebugDraw* debugDrawer) override;
  btScalar solveGroupCacheFriendlyFinish(btCollisionObject** bodies, int numBodies,
                                         const btContactSolverInfo& infoGlobal) override;
  void convertContacts(btPersistentManifold** manifoldPtr, int numManifolds,
                       const btContactSolverInfo& infoGlobal) override;

 private:
  /// One multibody's solver velocity change packed over the dofs any of its rows reads
  /// (`dofs`, ascending): `dv_[dv, dv + n)` during the iterations.
  struct Packed {
    int start = 0;  ///< the multibody's first entry in m_data.m_deltaVelocities
    std::vector<int> dofs;
    int dv = 0;
  };
  /// One side of a row on a multibody: its nonzero Jacobian entries as positions in its
  /// packed velocity (`nz_pos_`, `nz_jac_` [begin, end), ascending dof as Bullet sums them),
  /// and its velocity change per unit impulse on the packed dofs (`unit_` from `unit`).
  struct Side {
    /// >= 0: the multibody's packed velocity; -1: a solver body; kImmovable: a solver body
    /// no impulse moves (a kinematic or static one: zero inverse mass and angular term,
    /// zero velocity change), whose part of the row's velocity is exactly 0.
    int packed = -1;
    int nz_begin = 0, nz_end = 0;
    int unit = 0;
  };
  struct Row {
    Side a, b;
    int id = 0;  ///< the row's position in the row space (its column of w_)
  };
  static constexpr int kImmovable = -2;
  enum Kind { non_contact, normal, friction, torsional, spinning, kinds };

  btAlignedObjectArray<btMultiBodySolverConstraint>& rows(int kind);
  /// One row's velocity along it from one side (a multibody or a solver body).
  btScalar side_velocity(const btMultiBodySolverConstraint& c, bool a, const Side& s);
  /// Applies an impulse change to one side.
  void apply(const btMultiBodySolverConstraint& c, bool a, const Side& s, btScalar impulse);
  btScalar resolve_row(const btMultiBodySolverConstraint& c, const Row& r);
  btScalar resolve_cone(const btMultiBodySolverConstraint& cA, const Row& rA,
                        const btMultiBodySolverConstraint& cB, const Row& rB);
  /// Unconstrained velocity error of a row: rhs - cfm applied - v_A jacDiagABInv - v_B ...
  btScalar impulse_change(const btMultiBodySolverConstraint& c, const Row& r);
  void mark_updated(const btMultiBodySolverConstraint& c);
  /// An impulse change `d` on both sides of a row (in row space: the rows' velocities).
  void apply_row(const btMultiBodySolverConstraint& c, const Row& r, btScalar d);

  // row_space.cpp: the iterations on the Delassus matrix
  /// Whether every side of every row is a packed multibody, an immovable body or none.
  bool row_space_applies() const;
  /// Numbers the rows and makes w_ and vel_ from the packed rows and velocity change.
  void build_row_space();
  /// The packed velocity change from the rows' impulse changes (before it is written back).
  void finish_row_space();
  /// Whether the rows' multibody sides are all on the factored body and the iterations can
  /// run in row space (then W comes from the responses' first halves).
  bool row_space_applies_to_factored() const;
  /// Whether every manifold is between the factored body and a static or kinematic object
  /// and every multibody constraint is on the factored body: then the rows keep only their
  /// responses' first halves (half_setup_).
  bool only_factored_and_fixed(btPersistentManifold** manifolds, int n) const;
  /// Each first half kept by the contact rows made into the full response, in
  /// m_data.m_deltaVelocitiesUnitImpulse, for the packed iterations: a guard for rows that
  /// cannot run in row space although only_factored_and_fixed() said they could (not
  /// reached by any of vibwalk's scenes, whose only dynamic body is the humanoid).
  void complete_halves();
  /// Fills sweep_ from the rows (after build_row_space numbers them).
  void make_sweep();
  /// One iteration in row space over sweep_ (row_space_sweep.cpp), its impulses and limits
  /// written back to the rows; the largest squared residual.
  btScalar sweep_row_space(int iteration, const btContactSolverInfo& infoGlobal);
  /// The packed side of a row's multibody `mb` (jacobian and unit-response offsets, first
  /// velocity entry), or an empty side.
  Side pack_side(const btMultiBody* mb, int jac, int start);
  /// Whether impulses leave `sb` (and so its part of a row with this angular term) unmoved.
  static bool immovable(btSolverBody& sb, const btVector3& angular);

  // contact_rows.cpp: Bullet's convertMultiBodyContact and its helpers
  /// The two bodies of a manifold as its rows name them.
  struct ManifoldSides {
    btMultiBody* mbA = nullptr;
    btMultiBody* mbB = nullptr;
    int linkA = -1, linkB = -1;
    btCollisionObject* colObj0 = nullptr;
    btCollisionObject* colObj1 = nullptr;
    int solverBodyIdA = -1, solverBodyIdB = -1;
  };
  ManifoldSides manifold_sides(btPersistentManifold* manifold,
                               const btContactSolverInfo& infoGlobal);
  static void set_sides(btMultiBodySolverConstraint& row, const ManifoldSides& m);
  void convert_manifold(btPersistentManifold* manifold, const btContactSolverInfo& infoGlobal);
  void add_friction_row(const btVector3& normalAxis, const ManifoldSides& sides, int frictionIndex,
                        btManifoldPoint& cp, btScalar relaxation,
                        const btContactSolverInfo& infoGlobal, btScalar desiredVelocity,
                        btScalar cfmSlip);
  void setup_contact_row(btMultiBodySolverConstraint& row, const btVector3& contactNormal,
                         btManifoldPoint& cp, const btContactSolverInfo& infoGlobal,
                         btScalar& relaxation, bool isFriction, btScalar desiredVelocity,
                         btScalar cfmSlip);
  void setup_multibody_side(btMultiBodySolverConstraint& row, btMultiBody& mb, int link,
                            const btVector3& point, const btVector3& axis, bool a);
  void row_response(btMultiBody& mb, const btScalar* jac, btScalar* delta);

  // limit_rows.cpp: Bullet's btMultiBodyJointLimitConstraint::createConstraintRows
  /// Makes the rows of `c` from the factor if it is a revolute joint limit on the factored
  /// body (true); false: not such a limit, nothing done.
  bool factored_limit_rows(btMultiBodyConstraint* c, const btContactSolverInfo& infoGlobal);

  const MultibodyInertia* factor_ = nullptr;
  ArticulatedCaches* caches_ = nullptr;
  const btMultiBody* factored_body_ = nullptr;
  std::vector<Row> index_[kinds];
  std::vector<Packed> packed_;
  std::vector<int> nz_pos_;
  std::vector<btScalar> nz_jac_, unit_, dv_;
  /// Each row's impulse when the iterations start (the deferred body update adds the change).
  std::vector<btScalar> start_[kinds];
  bool sparse_ = true;
  bool deferred_ = true;
  bool factored_limits_ = true;
  bool row_space_ = true;
  bool in_row_space_ = false;
  /// Row space: the number of rows n, W column by column (w_[k * n + i]: row i's velocity
  /// change per unit impulse on row k), and each row's velocity along it from the solver's
  /// velocity change.
  int n_rows_ = 0;
  std::vector<btScalar> w_, vel_;
  /// The contact rows' response first halves (MultibodyInertia::half_response) at their
  /// Jacobian's offset, and which offsets have one; half_setup_: the rows keep them (set
  /// before the rows are made); in_half_: W and the finish use them.
  std::vector<btScalar> half_y_;
  std::vector<char> half_has_;
  bool half_setup_ = false;
  bool in_half_ = false;
  std::vector<btScalar> y_rows_, z_, u_;  ///< each row's first half; the finish's sums
  std::vector<btScalar> start_lambda_;    ///< each row's impulse when the iterations start
  std::vector<btScalar> jd_, ud_;         ///< build_row_space's dense rows on one multibody
  std::vector<char> on_;                  ///< ... and which rows have a side on it
  /// The iterations' flat copy of the rows (row_space_sweep.hpp), the rows by id, and the
  /// multibodies they touch.
  Sweep sweep_;
  std::vector<SweepRow> sweep_rows_;
  std::vector<btMultiBodySolverConstraint*> by_id_;
  std::vector<btMultiBody*> touched_;
};

namespace detail {
/// out[i] += in[i] * s, element by element (a product and a sum each, no fused multiply-add),
/// four at once where the processor has AVX2.
void add_scaled(btScalar* out, const btScalar* in, int n, btScalar s);
}  // namespace detail

}  // namespace vibwalk
