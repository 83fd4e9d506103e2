// One muscle update per substep, and a per-muscle object that owns state and delay line.
#pragma once

#include <optional>

#include "vibwalk/model/model.hpp"
#include "vibwalk/muscle/delay_line.hpp"
#include "vibwalk/muscle/muscle_params.hpp"
#include "vibwalk/muscle/velocity_solver.hpp"

namespace vibwalk::muscle {

/// Advance one muscle by h > 0 at MTU length l_mtu (rate v_mtu: recorded, and the
/// l_MTU predictor of the linearly implicit velocity-integration step):
///  1. activation <- activation_step(activation, state.excitation, h, k) (end-of-step a);
///  2. newton_raphson: solve_newton from state.l_ce (search from d = v_ce h);
///     state <- (l_CE + d, d/h); the forces hold at the new l_CE.
///     velocity_integration: solve_velocity at state.l_ce (the forces hold there);
///     state.l_ce <- l_ce_next, state.v_ce <- v_CE.
/// Throws std::invalid_argument "muscle update: h must be positive and finite (got <h>)".
MuscleUpdate update(const MuscleParams& p, const MuscleConstants& k, SolverKind solver,
                    MuscleState& state, double l_mtu, double v_mtu, double h,
                    FibreIntegration scheme = FibreIntegration::linearly_implicit);

/// One muscle: parameters, constants, state, neural delay line (k.neural_delay) and an
/// optional solver override (else the muscle's own solver).
class MuscleUnit {
 public:
  MuscleUnit(const MuscleParams& p, const MuscleConstants& k);

  /// Isometric equilibrium at l_mtu with activation a (>= a_min); excitation = a, and
  /// the delay line is filled with a.
  void initialise(double l_mtu, double a);
  /// Excitation from the controller (clamped to [0, 1]); reaches the muscle after the delay.
  void set_excitation(double e) { excitation_in_ = clamp_input(e); }
  void set_solver_override(std::optional<SolverKind> s) { override_ = s; }
  /// The muscle's own solver (used when there is no override).
  void set_own_solver(SolverKind s) { params_.solver = s; }
  SolverKind solver() const { return override_ ? *override_ : params_.solver; }
  void set_fibre_integration(FibreIntegration s) { scheme_ = s; }

  const MuscleUpdate& step(double l_mtu, double v_mtu, double h);

  const MuscleParams& params() const { return params_; }
  const MuscleConstants& constants() const { return constants_; }
  const MuscleState& state() const { return state_; }
  const MuscleUpdate& last() const { return last_; }

 private:
  static double clamp_input(double e);
  MuscleParams params_;
  MuscleConstants constants_;
  MuscleState state_;
  DelayLine delay_;
  std::optional<SolverKind> override_;
  FibreIntegration scheme_ = FibreIntegration::linearly_implicit;
  double excitation_in_ = 0;
  MuscleUpdate last_;
};

}  // namespace vibwalk::muscle
