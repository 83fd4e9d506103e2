#include "vibwalk/sim/control/pd_subject_scaling.hpp"

#include <cmath>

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

}  // namespace vibwalk
