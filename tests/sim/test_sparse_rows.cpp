// The solver without its zero terms (PhysicsOptions::sparse_rows) against Bullet's own
// btMultiBodyConstraintSolver: the same numbers, to the last bit, in a run with many kinds of
// rows (the unactuated body collapses onto the moving platform: foot, knee, hip and hand
// contacts, joint-limit rows of both kinds), with the body's velocity change in Bullet's order
// and Bullet's contact rows; the deferred body update and the factored contact rows (both
// defaults) against that; the row-space iterations (the default) against the packed ones; the
// factored forward dynamics (the default) against Bullet's articulated-body pass.
#include <gtest/gtest.h>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <string>

#include "vibwalk/model/diagnostics.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/sim/channels.hpp"
#include "vibwalk/sim/simulation.hpp"

using namespace vibwalk;

namespace {

std::vector<double> run(const Model& m, bool sparse, double duration, int* contacts_max,
                        bool deferred = false, bool factored = false, bool limits = true,
                        bool row_space = false, bool dynamics = false) {
  SimulationOptions o;
  o.platform_motion = PlatformMotion::sines({{0.02, 1.5, 0}, {0.005, 4.0, 30}});
  o.sparse_rows = sparse;
  o.deferred_body_update = deferred;
  o.factored_contacts = factored;
  o.factored_limits = limits;
  o.row_space = row_space;
  o.factored_dynamics = dynamics;
  Simulation sim(m, o);
  const StateChannels ch(m);
  std::vector<double> all, row;
  *contacts_max = 0;
  while (sim.time() < duration) {
    EXPECT_TRUE(sim.step()) << sim.stop_message();
    ch.fill(sim.state(), row);
    all.insert(all.end(), row.begin(), row.end());
    *contacts_max = std::max(*contacts_max, sim.state().contact_points);
  }
  return all;
}

/// The largest difference of the COM and sacrum position channels between two runs' rows.
double com_and_sacrum_distance(const Model& m, const std::vector<double>& a,
                               const std::vector<double>& b) {
  const StateChannels ch(m);
  const size_t n = ch.size(), steps = a.size() / n;
  double worst = 0;
  for (size_t i = 0; i < n; ++i) {
    const std::string& name = ch.channels()[i].name;
    if (name.rfind("com.", 0) != 0 && name.rfind("seg.sacrum.pos", 0) != 0) continue;
    for (size_t s = 0; s < steps; ++s)
      worst = std::max(worst, std::fabs(a[s * n + i] - b[s * n + i]));
  }
  return worst;
}

}  // namespace

TEST(SparseRows, SameBitsAsBulletsSolverWhileTheBodyCollapses) {
  Diagnostics diag;
  const auto m = load_model(std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml", diag);
  ASSERT_TRUE(m) << diag.format();
  int contacts_sparse = 0, contacts_dense = 0;
  // Bullet's order for the body's velocity change too (deferred_body_update = false).
  const std::vector<double> a = run(*m, true, 1.5, &contacts_sparse, false);
  const std::vector<double> b = run(*m, false, 1.5, &contacts_dense, false);
  ASSERT_EQ(a.size(), b.size());
  EXPECT_EQ(std::memcmp(a.data(), b.data(), a.size() * sizeof(double)), 0);
  EXPECT_EQ(contacts_sparse, contacts_dense);
  EXPECT_GT(contacts_sparse, 8);  // more than the feet's
}

TEST(SparseRows, DeferredBodyUpdateFollowsTheSameFallAsBulletsOrder) {
  // The deferred body update (the default) sums each row's impulse over the iterations and
  // adds it once: the same sum in arithmetic, another rounding. Rounding alone changes which
  // joint-limit rows exist in the next step (a wrist at its bound by 1e-17 rad), so the two
  // runs part slowly; measured: COM and sacrum within 1.9e-10 after the first contact step,
  // 1.2e-7 at 0.3 s and 2.6e-6 (m, m/s) at 0.5 s. A row's impulse left out of the body's
  // velocity, or added twice, moves them by centimetres within 0.1 s.
  Diagnostics diag;
  const auto m = load_model(std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml", diag);
  ASSERT_TRUE(m) << diag.format();
  int contacts_deferred = 0, contacts_bullet = 0;
  const std::vector<double> a = run(*m, true, 0.5, &contacts_deferred, true);
  const std::vector<double> b = run(*m, true, 0.5, &contacts_bullet, false);
  ASSERT_EQ(a.size(), b.size());
  const double worst = com_and_sacrum_distance(*m, a, b);
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(worst, 0.0);  // not the same bits: the option is on
  EXPECT_EQ(contacts_deferred, contacts_bullet);
}

TEST(SparseRows, FactoredContactRowsFollowTheSameFallAsBulletsRows) {
  // PhysicsOptions::factored_contacts: each contact row's velocity change per unit impulse
  // from the mass matrix's factor instead of Bullet's articulated-body pass, the same
  // numbers to about 1e-14 relative (MassMatrix.ContactResponseMatchesBulletsSolves...);
  // every other field of the rows is Bullet's arithmetic. Over the collapse's 0.5 s the COM
  // and sacrum agree to 6.8e-14 (m, m/s; measured). A response with the base's lever arm
  // left out (T^-T j without c x f) parts them by 1.8 within the 0.5 s (checked).
  Diagnostics diag;
  const auto m = load_model(std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml", diag);
  ASSERT_TRUE(m) << diag.format();
  int contacts_factored = 0, contacts_bullet = 0;
  const std::vector<double> a = run(*m, true, 0.5, &contacts_factored, true, true);
  const std::vector<double> b = run(*m, true, 0.5, &contacts_bullet, true, false);
  ASSERT_EQ(a.size(), b.size());
  const double worst = com_and_sacrum_distance(*m, a, b);
  EXPECT_LT(worst, 1e-5);
  EXPECT_GT(worst, 0.0);  // not the same bits: the option is on
  EXPECT_EQ(contacts_factored, contacts_bullet);
  EXPECT_GT(contacts_factored, 6);  // more than the standing feet's 5 or 6
}

TEST(SparseRows, FactoredLimitRowsFollowTheSameFallAsBulletsRows) {
  // PhysicsOptions::factored_limits: each revolute joint-limit row's velocity change per unit
  // impulse from the factor (limit_rows.cpp) instead of Bullet's pass, every other field of
  // the row as Bullet's createConstraintRows makes it; both runs take the contact rows from
  // the factor. The rows agree with Bullet's to about 1e-13 relative (jacDiagABInv, rhs and
  // responses, compared row by row in a debug build), but a joint resting on its bound
  // (its row's rhs about 1e-22 N m s) gets its row or not by rounding, so the runs part more
  // than the contact rows' do: 6.8e-6 over the 0.5 s (measured). A response 1.5 times too
  // large on the limited dof parts them by 0.021 (checked).
  Diagnostics diag;
  const auto m = load_model(std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml", diag);
  ASSERT_TRUE(m) << diag.format();
  int contacts_on = 0, contacts_off = 0;
  const std::vector<double> a = run(*m, true, 0.5, &contacts_on, true, true, true);
  const std::vector<double> b = run(*m, true, 0.5, &contacts_off, true, true, false);
  ASSERT_EQ(a.size(), b.size());
  const double worst = com_and_sacrum_distance(*m, a, b);
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(worst, 0.0);  // not the same bits: the option is on
  EXPECT_EQ(contacts_on, contacts_off);
}

TEST(SparseRows, RowSpaceIterationsFollowTheSameFallAsThePackedOnes) {
  // PhysicsOptions::row_space: the iterations keep each row's velocity and update them with
  // a column of the Delassus matrix J M^-1 J^T (row_space.cpp) instead of the packed
  // velocity change; the same sweeps in exact arithmetic. W comes from the responses'
  // first halves, W_ik = y_i . y_k, and so does each contact row's diagonal (y . y). Both
  // runs take the contact and limit rows from the factor. Over the collapse's 0.5 s the COM
  // and sacrum agree to 6.7e-6 (m, m/s; measured; 5.0e-14 with W from the full responses):
  // rounding decides whether a joint resting on its bound gets a limit row, as in the
  // factored limit rows' runs (6.8e-6). W with its lower triangle left out (W_ki = 0 for
  // k > i) parts them by 0.72, and the diagonals summed over one entry too few fail too
  // (checked).
  Diagnostics diag;
  const auto m = load_model(std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml", diag);
  ASSERT_TRUE(m) << diag.format();
  int contacts_on = 0, contacts_off = 0;
  const std::vector<double> a = run(*m, true, 0.5, &contacts_on, true, true, true, true);
  const std::vector<double> b = run(*m, true, 0.5, &contacts_off, true, true, true, false);
  ASSERT_EQ(a.size(), b.size());
  const double worst = com_and_sacrum_distance(*m, a, b);
  EXPECT_LT(worst, 1e-4);
  EXPECT_GT(worst, 0.0);  // not the same bits: the option is on
  EXPECT_EQ(contacts_on, contacts_off);
  // With Bullet's own contact rows (no factor) the row space takes W from the rows' full
  // responses, dense over the packed dofs: 3.7e-14 over the same fall (measured); that W
  // with its lower triangle left out parts them by 0.72 too (checked).
  const std::vector<double> c = run(*m, true, 0.5, &contacts_on, true, false, true, true);
  const std::vector<double> d = run(*m, true, 0.5, &contacts_off, true, false, true, false);
  const double bullet_rows = com_and_sacrum_distance(*m, c, d);
  EXPECT_LT(bullet_rows, 1e-4);
  EXPECT_GT(bullet_rows, 0.0);
}

TEST(SparseRows, FactoredDynamicsFollowTheSameFallAsBulletsPass) {
  // PhysicsOptions::factored_dynamics: the body's accelerations each step from a
  // Newton-Euler pass and the mass matrix's factor (forward_dynamics.cpp) instead of
  // Bullet's articulated-body pass, the same numbers to about 1e-13 relative
  // (MassMatrix.AccelerationsMatchBulletsArticulatedPass). Bullet's pass then runs only
  // when a ball joint's limit makes a row, whose velocity change reads its caches; the
  // collapse has them (its ball-limit torques reach 182 N m, checked below). Both runs
  // take every other option's default. Over the 0.5 s the COM and sacrum agree to 6.3e-14
  // (m, m/s; measured); with the packed iterations (the walkers' path) to 6.7e-6, where
  // rounding decides a joint's limit row, as in the tests above. Without the caches made
  // for the ball-limit rows (CoordinateLimit's ensure() left out) they part by 2.5e-5 and
  // 0.015 (checked).
  Diagnostics diag;
  const auto m = load_model(std::string(VIBWALK_SOURCE_DIR) + "/models/deleva_male.xml", diag);
  ASSERT_TRUE(m) << diag.format();
  int contacts_on = 0, contacts_off = 0;
  const std::vector<double> a = run(*m, true, 0.5, &contacts_on, true, true, true, true, true);
  const std::vector<double> b = run(*m, true, 0.5, &contacts_off, true, true, true, true, false);
  ASSERT_EQ(a.size(), b.size());
  const double worst = com_and_sacrum_distance(*m, a, b);
  EXPECT_LT(worst, 1e-6);
  EXPECT_GT(worst, 0.0);  // not the same bits: the option is on
  EXPECT_EQ(contacts_on, contacts_off);
  // The ball joints' limits acted: their largest torque over the run [N m].
  const StateChannels ch(*m);
  const size_t n = ch.size();
  double ball_limit = 0;
  for (const Joint& joint : m->joints) {
    if (joint.type != JointType::ball) continue;
    for (size_t i = 0; i < n; ++i) {
      const std::string& name = ch.channels()[i].name;
      if (name.rfind("joint." + joint.name + ".", 0) != 0 ||
          name.find(".torque.limit") == std::string::npos)
        continue;
      for (size_t s = 0; s < a.size() / n; ++s)
        ball_limit = std::max(ball_limit, std::fabs(a[s * n + i]));
    }
  }
  EXPECT_GT(ball_limit, 1.0);
  // The same with the packed iterations (the walkers' path), where the ball-limit rows'
  // velocity changes are Bullet's own.
  const std::vector<double> c = run(*m, true, 0.5, &contacts_on, true, true, true, false, true);
  const std::vector<double> d = run(*m, true, 0.5, &contacts_off, true, true, true, false, false);
  const double packed = com_and_sacrum_distance(*m, c, d);
  EXPECT_LT(packed, 1e-4);
  EXPECT_GT(packed, 0.0);
}
