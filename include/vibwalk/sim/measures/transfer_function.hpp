// Transfer function H(f) and coherence of an output signal against an input signal
// (issue 18), from anti-aliased samples: a 4th-order Butterworth low-pass applied to every
// substep before decimation, then Welch's averaged cross-spectra. Pure, no physics
// (docs/posture-control.md "Measures").
#pragma once

#include <array>
#include <complex>
#include <cstddef>
#include <vector>

namespace vibwalk::measures {

/// 4th-order Butterworth low-pass: two biquads (bilinear transform prewarped at the cutoff,
/// Q = 0.5412 and 1.3066, the poles of the 4th-order Butterworth polynomial). A cutoff at or
/// above half the sample rate passes the signal through. The state starts at rest at the
/// first sample's value (no start transient for a constant).
class LowPass4 {
 public:
  LowPass4() = default;
  LowPass4(double cutoff_hz, double sample_rate_hz);
  double filter(double x);

 private:
  struct Biquad {
    double b0 = 1, b1 = 0, b2 = 0, a1 = 0, a2 = 0, z1 = 0, z2 = 0;
  };
  std::array<Biquad, 2> s_;
  bool pass_ = true, started_ = false;
};

/// Low-pass at `cutoff_fraction` of the output rate, then every `decimation`-th sample.
class Decimator {
 public:
  Decimator() = default;
  /// `input_rate` [Hz]; the output rate is input_rate / decimation.
  Decimator(double input_rate, int decimation, double cutoff_fraction = 0.4);
  /// Filters x; true when this sample is kept (`out` then holds it).
  bool push(double x, double& out);

 private:
  LowPass4 lp_;
  int n_ = 1;
  long count_ = 0;
};

struct TransferBin {
  double frequency = 0;    ///< [Hz]
  std::complex<double> h;  ///< S_xy / S_xx (H1 estimator): output over input
  double coherence = 0;    ///< |S_xy|^2 / (S_xx S_yy) in [0, 1]; 0 without power
};

/// Welch's estimate over segments of `segment` samples with 50% overlap, each with its mean
/// removed and a periodic Hann window; bins k / (segment / fs) for k = 1 ... up to
/// max_frequency [Hz] (and below fs / 2). Empty if x has fewer than `segment` samples.
/// Where S_xx (S_yy) is below 1e-12 of its largest bin (no input or output power, the DFT's
/// rounding floor), H (and the coherence) are 0.
/// `segments_used` (if given) receives the number of segments averaged.
std::vector<TransferBin> welch_transfer(const std::vector<double>& x, const std::vector<double>& y,
                                        double fs, std::size_t segment, double max_frequency,
                                        int* segments_used = nullptr);

/// Welch segment length [samples] for n samples at fs [Hz]: a whole number of periods of
/// `drive_frequency` [Hz] (so that it falls on a bin) closest to 4 s, shortened to at most
/// n / 2 samples so that at least three segments are averaged; without a drive frequency
/// (<= 0), min(4 s, n / 2). At least 8 samples (0 if n < 16).
std::size_t welch_segment(std::size_t n, double fs, double drive_frequency);

}  // namespace vibwalk::measures
