#include "vibwalk/sim/measures/transfer_function.hpp"

#include <algorithm>
#include <cmath>

namespace vibwalk::measures {

LowPass4::LowPass4(double cutoff_hz, double sample_rate_hz) {
  pass_ = !(cutoff_hz > 0 && sample_rate_hz > 0 && cutoff_hz < 0.5 * sample_rate_hz);
  if (pass_) return;
  // The two pole pairs of the 4th-order Butterworth low-pass: Q = 1 / (2 cos(pi/8)) and
  // 1 / (2 cos(3 pi/8)). Each section is the bilinear transform of 1 / (s^2 + s/Q + 1),
  // prewarped so that the cutoff maps exactly (gain 1/sqrt(2) there for the cascade).
  const double q[2] = {1 / (2 * std::cos(M_PI / 8)), 1 / (2 * std::cos(3 * M_PI / 8))};
  const double w0 = 2 * M_PI * cutoff_hz / sample_rate_hz;
  for (int i = 0; i < 2; ++i) {
    const double alpha = std::sin(w0) / (2 * q[i]), c = std::cos(w0), a0 = 1 + alpha;
    Biquad& b = s_[static_cast<size_t>(i)];
    b.b0 = (1 - c) / 2 / a0;
    b.b1 = (1 - c) / a0;
    b.b2 = b.b0;
    b.a1 = -2 * c / a0;
    b.a2 = (1 - alpha) / a0;
  }
}

double LowPass4::filter(double x) {
  if (pass_) return x;
  if (!started_) {
    // At rest at x: the transposed direct form II's state for a constant input x (gain 1).
    for (Biquad& b : s_) {
      b.z2 = (b.b2 - b.a2) * x;
      b.z1 = (b.b1 - b.a1) * x + b.z2;
    }
    started_ = true;
  }
  for (Biquad& b : s_) {
    const double y = b.b0 * x + b.z1;
    b.z1 = b.b1 * x - b.a1 * y + b.z2;
    b.z2 = b.b2 * x - b.a2 * y;
    x = y;
  }
  return x;
}

Decimator::Decimator(double input_rate, int decimation, double cutoff_fraction)
    : lp_(cutoff_fraction * input_rate / std::max(1, decimation), input_rate),
      n_(std::max(1, decimation)) {}

bool Decimator::push(double x, double& out) {
  const double y = lp_.filter(x);
  const bool keep = count_++ % n_ == 0;
  if (keep) out = y;
  return keep;
}

std::vector<TransferBin> welch_transfer(const std::vector<double>& x, const std::vector<double>& y,
                                        double fs, std::size_t segment, double max_frequency,
                                        int* segments_used) {
  std::vector<TransferBin> out;
  const std::size_t n = std::min(x.size(), y.size());
  if (segments_used) *segments_used = 0;
  if (segment < 2 || n < segment || !(fs > 0)) return out;
  const double df = fs / static_cast<double>(segment);
  std::size_t bins = 0;
  while (static_cast<double>(bins + 1) * df <= max_frequency * (1 + 1e-12) &&
         2 * (bins + 1) < segment)
    ++bins;
  std::vector<double> w(segment);
  for (std::size_t i = 0; i < segment; ++i)
    w[i] = 0.5 - 0.5 * std::cos(2 * M_PI * static_cast<double>(i) / static_cast<double>(segment));
  std::vector<std::complex<double>> sxy(bins);
  std::vector<double> sxx(bins, 0.0), syy(bins, 0.0);
  const std::size_t hop = std::max<std::size_t>(1, segment / 2);
  int count = 0;
  std::vector<double> xs(segment), ys(segment);
  for (std::size_t start = 0; start + segment <= n; start += hop, ++count) {
    double mx = 0, my = 0;
    for (std::size_t i = 0; i < segment; ++i) {
      mx += x[start + i];
      my += y[start + i];
    }
    mx /= static_cast<double>(segment);
    my /= static_cast<double>(segment);
    for (std::size_t i = 0; i < segment; ++i) {
      xs[i] = w[i] * (x[start + i] - mx);
      ys[i] = w[i] * (y[start + i] - my);
    }
    for (std::size_t k = 0; k < bins; ++k) {
      std::complex<double> X, Y;
      const double step = -2 * M_PI * static_cast<double>(k + 1) / static_cast<double>(segment);
      for (std::size_t i = 0; i < segment; ++i) {
        const std::complex<double> e = std::polar(1.0, step * static_cast<double>(i));
        X += xs[i] * e;
        Y += ys[i] * e;
      }
      sxy[k] += std::conj(X) * Y;
      sxx[k] += std::norm(X);
      syy[k] += std::norm(Y);
    }
  }
  // Bins whose input power is below 1e-12 of the largest (the rounding floor of the DFT)
  // have no input: H and coherence 0 there.
  const double sxx_max = bins ? *std::max_element(sxx.begin(), sxx.end()) : 0.0;
  const double syy_max = bins ? *std::max_element(syy.begin(), syy.end()) : 0.0;
  for (std::size_t k = 0; k < bins; ++k) {
    TransferBin b;
    b.frequency = static_cast<double>(k + 1) * df;
    const bool has_in = sxx[k] > 1e-12 * sxx_max, has_out = syy[k] > 1e-12 * syy_max;
    if (has_in) b.h = sxy[k] / sxx[k];
    if (has_in && has_out) b.coherence = std::min(1.0, std::norm(sxy[k]) / (sxx[k] * syy[k]));
    out.push_back(b);
  }
  if (segments_used) *segments_used = count;
  return out;
}

std::size_t welch_segment(std::size_t n, double fs, double drive_frequency) {
  if (n < 16 || !(fs > 0)) return 0;
  const double half = static_cast<double>(n / 2);
  double len = std::min(4.0 * fs, half);
  if (drive_frequency > 0) {
    const double period = fs / drive_frequency;  // [samples]
    double periods = std::max(1.0, std::round(4.0 * drive_frequency));
    while (periods > 1 && periods * period > half) periods -= 1;
    if (periods * period <= half) len = periods * period;
  }
  return std::max<std::size_t>(8, static_cast<std::size_t>(std::lround(len)));
}

}  // namespace vibwalk::measures
