// How the PD posture gains follow the subject (issue 18): geometric similarity of a body of
// mass M and height H with every segment's mass proportional to M and every length to H.
//   joint kp   [N m/rad]     with the gravity moment  M g H   : factor  mu eta
//   joint kd   [N m s/rad]   keeping the damping ratio kd / (2 sqrt(kp I)), I ~ M H^2:
//                                                               factor  mu eta^1.5
//   balance kp [N m/m]       with the gravity moment per COM offset M g : factor mu
//   balance kd [N m s/m]     the same damping ratio:                     factor mu eta^0.5
// mu = M / M_ref, eta = H / H_ref, (M_ref, H_ref) the subject the gains were tuned on.
// Every natural frequency then goes as sqrt(g / H) and every damping ratio is unchanged, so a
// rescaled subject's explicit stability margin kd h / I changes only as eta^-0.5.
#pragma once

#include "vibwalk/model/model.hpp"
#include "vibwalk/sim/control/pd_posture.hpp"

namespace vibwalk {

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

}  // namespace vibwalk
