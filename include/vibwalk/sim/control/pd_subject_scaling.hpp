// How the posture gains follow the subject (issue 18): geometric similarity of a body of mass
// M and height H with every segment's mass proportional to M and every length to H.
// mu = M / M_ref, eta = H / H_ref, (M_ref, H_ref) the subject the gains were tuned on. The
// time scale of the body's gravity dynamics is sqrt(H / g): rates go as eta^-0.5.
//
// Joint PD (pd_gain_factors):
//   joint kp   [N m/rad]     with the gravity moment  M g H   : factor  mu eta
//   joint kd   [N m s/rad]   keeping the damping ratio kd / (2 sqrt(kp I)), I ~ M H^2:
//                                                               factor  mu eta^1.5
//   balance kp [N m/m]       with the gravity moment per COM offset M g : factor mu
//   balance kd [N m s/m]     the same damping ratio:                     factor mu eta^0.5
// Every natural frequency then goes as sqrt(g / H) and every damping ratio is unchanged, so a
// rescaled subject's explicit stability margin kd h / I changes only as eta^-0.5.
//
// Reflex law (reflex_gain_factors): its gains turn signals into excitations. A muscle's
// force is a F_max f_l f_v with F_max ~ M^(2/3) (Subject::force_factor) and its moment arm
// ~ H, so its largest moment goes as M^(2/3) H while the moment standing needs goes as M g H:
// the same posture needs the excitation (and gives the normalized force F~) times
// rho = mu^(1/3). A gain keeps the loop the same when it gives rho times the excitation for
// the same motion, so its factor is rho over how its signal scales:
//   prestim S0 [-]                      excitation itself:         rho
//   force gains G_F, sol_ta_gain [-]    on F~, which is rho F~:    1 (loop gain G_F f_l kept)
//   length gains G_L [-]                on l~ (l_CE and l_opt ~ H): rho
//   velocity gains G_V [s]              on v~ = v_CE / l_opt ~ eta^-0.5: rho eta^0.5
//   lean, roll kp [1/rad]               on an angle:                rho
//   lean, roll kd [s/rad]               on an angular rate ~ eta^-0.5: rho eta^0.5
//   COM balance, frontal kp [1/m]       on a COM offset ~ H:        rho / eta
//   COM balance, frontal kd [s/m]       on a COM velocity ~ eta^0.5: rho eta^-0.5
// Ratios (balance_inhibition, frontal_had_share), offsets in l_opt and the reference angles
// are dimensionless and stay. Not similar, and so not scaled: the delays, tau_act and v_max
// are fixed in seconds (the body's time scale is not), and the activation floor a_min and
// the passive elements give forces ~ F_max, not ~ M (docs/posture-control.md "Gains and the
// subject").
#pragma once

#include "vibwalk/model/model.hpp"
#include "vibwalk/sim/control/pd_posture.hpp"

namespace vibwalk {

struct ReflexParams;

struct PdGainFactors {
  double joint_kp = 1, joint_kd = 1, balance_kp = 1, balance_kd = 1;
};

/// The factors for a subject of mass [kg] and height [m] against the reference.
PdGainFactors pd_gain_factors(double mass, double height, double reference_mass,
                              double reference_height);
/// `p` with every gain (kind, joint, coordinate, fallback, balance) multiplied by the factors
/// for `subject` (its built height = height * scale_length, its mass = mass_total()) against
/// p.gain_reference_*; scale_with_subject is cleared. p unchanged if scale_with_subject is false.
PdPostureParams pd_scaled_to_subject(PdPostureParams p, const Subject& subject);

/// The reflex gains' factors (see above), each by what its signal is.
struct ReflexGainFactors {
  double excitation = 1;    ///< prestim S0: rho = mu^(1/3)
  double force = 1;         ///< force_gain, sol_ta_gain: 1
  double position = 1;      ///< length_gain (on l~), lean and roll kp (on angles): rho
  double rate = 1;          ///< velocity_gain; lean and roll kd: rho eta^0.5
  double com_offset = 1;    ///< balance_kp, frontal_kp [1/m]: rho / eta
  double com_velocity = 1;  ///< balance_kd, frontal_kd [s/m]: rho eta^-0.5
};

ReflexGainFactors reflex_gain_factors(double mass, double height, double reference_mass,
                                      double reference_height);
/// `p` with the reflex law's gains multiplied by the factors for `subject` against
/// p.pd.gain_reference_* when p.pd.scale_with_subject (controller.gain_scaling="subject");
/// p.pd itself is left as it is (PdPostureController scales it). p unchanged otherwise.
ReflexParams reflex_scaled_to_subject(ReflexParams p, const Subject& subject);

}  // namespace vibwalk
