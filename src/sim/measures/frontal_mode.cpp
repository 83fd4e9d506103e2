#include "vibwalk/sim/measures/frontal_mode.hpp"

#include <cmath>

namespace vibwalk::measures {

FrontalMode fit_frontal_mode(const std::vector<double>& frequency,
                             const std::vector<std::complex<double>>& apparent_mass, double mass) {
  FrontalMode out;
  if (!(mass > 0)) return out;
  // Rows of the real system A [p q]^T = b: per frequency, the real and imaginary parts of
  // (T - 1) p + i w (T - 1) q = T w^2.
  double ata[2][2] = {{0, 0}, {0, 0}}, atb[2] = {0, 0};
  for (size_t k = 0; k < frequency.size() && k < apparent_mass.size(); ++k) {
    const double w = 2 * M_PI * frequency[k];
    const std::complex<double> t = apparent_mass[k] / mass, d = t - 1.0;
    const double rows[2][3] = {{d.real(), -w * d.imag(), t.real() * w * w},
                               {d.imag(), w * d.real(), t.imag() * w * w}};
    for (const auto& r : rows) {
      for (int i = 0; i < 2; ++i) {
        for (int j = 0; j < 2; ++j) ata[i][j] += r[i] * r[j];
        atb[i] += r[i] * r[2];
      }
    }
  }
  const double det = ata[0][0] * ata[1][1] - ata[0][1] * ata[1][0];
  const double scale = ata[0][0] * ata[1][1];
  if (!(std::fabs(det) > 1e-12 * scale) || scale == 0) return out;
  const double p = (atb[0] * ata[1][1] - ata[0][1] * atb[1]) / det;
  const double q = (ata[0][0] * atb[1] - ata[1][0] * atb[0]) / det;
  if (!(p > 0)) return out;
  out.fitted = true;
  out.natural_frequency = std::sqrt(p) / (2 * M_PI);
  out.damping_ratio = q / (2 * std::sqrt(p));
  return out;
}

std::complex<double> sdof_apparent_mass(double mass, double natural_frequency, double damping_ratio,
                                        double f) {
  const double wn = 2 * M_PI * natural_frequency, w = 2 * M_PI * f;
  const std::complex<double> num(wn * wn, 2 * damping_ratio * wn * w);
  return mass * num / (num - w * w);
}

}  // namespace vibwalk::measures
