#include "vibwalk/sim/control/pd_subject_scaling.hpp"

#include <cmath>

#include "vibwalk/sim/control/reflex.hpp"

namespace vibwalk {

PdGainFactors pd_gain_factors(double mass, double height, double reference_mass,
                              double reference_height) {
  const double mu = mass / reference_mass, eta = height / reference_height;
  PdGainFactors f;
  f.joint_kp = mu * eta;
  f.joint_kd = mu * eta * std::sqrt(eta);
  f.balance_kp = mu;
  f.balance_kd = mu * std::sqrt(eta);
  return f;
}

PdPostureParams pd_scaled_to_subject(PdPostureParams p, const Subject& subject) {
  if (!p.scale_with_subject) return p;
  p.scale_with_subject = false;
  const PdGainFactors f =
      pd_gain_factors(subject.mass_total(), subject.height * subject.scale_length,
                      p.gain_reference_mass, p.gain_reference_height);
  auto scale = [&f](PdGains& g) {
    g.kp *= f.joint_kp;
    g.kd *= f.joint_kd;
  };
  for (auto* m : {&p.kind_gains, &p.joint_gains, &p.coord_gains})
    for (auto& kv : *m) scale(kv.second);
  scale(p.fallback);
  p.balance.kp_x *= f.balance_kp;
  p.balance.kp_z *= f.balance_kp;
  p.balance.kd_x *= f.balance_kd;
  p.balance.kd_z *= f.balance_kd;
  return p;
}

ReflexGainFactors reflex_gain_factors(double mass, double height, double reference_mass,
                                      double reference_height) {
  const double mu = mass / reference_mass, eta = height / reference_height;
  // rho: the excitation the same posture needs, the moment needed (M g H) over the muscles'
  // largest moment (F_max ~ M^(2/3) times an arm ~ H); sqrt(eta): the body's time scale.
  const double rho = std::cbrt(mu), t = std::sqrt(eta);
  ReflexGainFactors f;
  f.excitation = rho;
  f.force = 1;  // F~ already carries rho
  f.position = rho;
  f.rate = rho * t;
  f.com_offset = rho / eta;
  f.com_velocity = rho / t;
  return f;
}

ReflexParams reflex_scaled_to_subject(ReflexParams p, const Subject& subject) {
  if (!p.pd.scale_with_subject) return p;
  const ReflexGainFactors f =
      reflex_gain_factors(subject.mass_total(), subject.height * subject.scale_length,
                          p.pd.gain_reference_mass, p.pd.gain_reference_height);
  for (auto& kv : p.muscles) {
    MuscleReflex& r = kv.second;
    r.prestim *= f.excitation;
    r.force_gain *= f.force;
    r.length_gain *= f.position;
    r.velocity_gain *= f.rate;
  }
  p.sol_ta_gain *= f.force;
  p.lean_kp *= f.position;
  p.lean_kd *= f.rate;
  p.roll_kp *= f.position;
  p.roll_kd *= f.rate;
  p.balance_kp *= f.com_offset;
  p.balance_kd *= f.com_velocity;
  p.frontal_kp *= f.com_offset;
  p.frontal_kd *= f.com_velocity;
  return p;
}

}  // namespace vibwalk
