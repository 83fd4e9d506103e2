// The frontal mode's natural frequency and damping ratio, fitted to the complex lateral
// apparent mass (issue 18). Model: the body's mass m on a spring k and damper c on the
// platform (a base-excited single degree of freedom), whose apparent mass is
//   M(w) / m = (k + i c w) / (k - m w^2 + i c w) = (p + i q w) / (p - w^2 + i q w),
// p = k / m = w_n^2, q = c / m = 2 zeta w_n. For each drive frequency the measured
// T = M / m gives one complex equation linear in p and q, (T - 1)(p + i q w) = T w^2; the
// fit is their least-squares solution (exact for one frequency). Pure, no physics.
#pragma once

#include <complex>
#include <vector>

namespace vibwalk::measures {

struct FrontalMode {
  bool fitted = false;           ///< false: no frequency, singular, or p <= 0 (no mode)
  double natural_frequency = 0;  ///< f_n = sqrt(p) / (2 pi) [Hz]
  double damping_ratio = 0;      ///< zeta = q / (2 sqrt(p)) [-]
};

/// `frequency` [Hz] and `apparent_mass` [kg] (force over platform acceleration, complex,
/// phase of the force minus that of the acceleration) per drive frequency; `mass` [kg].
FrontalMode fit_frontal_mode(const std::vector<double>& frequency,
                             const std::vector<std::complex<double>>& apparent_mass, double mass);

/// The model's apparent mass at f [Hz] (for tests and the docs): m (p + i q w)/(p - w^2 + i q w).
std::complex<double> sdof_apparent_mass(double mass, double natural_frequency, double damping_ratio,
                                        double f);

}  // namespace vibwalk::measures
