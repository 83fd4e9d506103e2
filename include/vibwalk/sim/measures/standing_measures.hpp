// The streaming accumulator of issue 8's study measures: fed one BodyState (and the
// muscle activations) per sample, it keeps running statistics and sine fits, and returns
// the summary of a case. See docs/posture-control.md "Measures" for every definition.
#pragma once

#include <array>
#include <string>
#include <vector>

#include "vibwalk/model/model.hpp"
#include "vibwalk/physics/body_state.hpp"
#include "vibwalk/sim/measures/balance.hpp"
#include "vibwalk/sim/measures/foot_slip.hpp"
#include "vibwalk/sim/measures/frontal_mode.hpp"
#include "vibwalk/sim/measures/signal_stats.hpp"
#include "vibwalk/sim/measures/transfer_function.hpp"

namespace vibwalk::measures {

struct MeasureOptions {
  /// Segments whose mediolateral motion is measured.
  std::vector<std::string> segments = {"sacrum", "spine", "head"};
  /// Drive frequencies [Hz] at which the sine fits (transmissibility against frequency)
  /// are taken; empty: the platform motion's own frequencies are passed by the caller.
  std::vector<double> frequencies;
  /// Samples before this time [s] are ignored (the transient), except for the fall test.
  double start_time = 0;
  /// Standing height of the COM above the platform top [m] (the fall reference); <= 0:
  /// taken from the first sample.
  double com_height = 0;
  /// Hof's pendulum length l [m] for the XcoM; <= 0: the COM's height above the ankle
  /// joints' centres at the first sample (the COM's height above the platform top if the
  /// model has no ankle joint).
  double pendulum_length = 0;
  double gravity = 9.81;  ///< [m/s^2]
  FallOptions fall;
  /// A foot counts as in contact for its GRF and COP statistics when its vertical force
  /// exceeds this [N].
  double contact_force = 1.0;
  /// Slip: a foot is loaded while its vertical force exceeds this fraction of the body's
  /// weight (issue 18: 10%), and the run has slipped when a foot's slip_max exceeds
  /// slip_limit [m] (issue 18: 5 mm).
  double slip_load_fraction = 0.1;
  double slip_limit = 0.005;
  /// Transfer functions (add_substep): the substep [s] of the samples given to
  /// add_substep (<= 0: no transfer functions and no slide_max), the decimation (substeps per
  /// analysed sample; the anti-aliasing low-pass cuts at 0.4 of the analysed rate), and the highest
  /// frequency reported [Hz].
  double substep = 0;
  int decimation = 1;
  double transfer_max_frequency = 10;
};

/// Statistics of one signal. rms: about zero; std: about the mean.
struct SignalSummary {
  double mean = 0, rms = 0, std = 0, min = 0, max = 0, peak = 0;
};

/// Amplitude ratio and phase of a segment signal against the platform's at one frequency.
struct FrequencyResponse {
  double frequency = 0;               ///< [Hz]
  double displacement_ratio = 0;      ///< amplitude of seg z / amplitude of platform z
  double acceleration_ratio = 0;      ///< amplitude of seg a_z / amplitude of platform a_z
  double displacement_phase_deg = 0;  ///< phase of seg z minus phase of platform z [deg]
};

/// Lateral apparent mass at one drive frequency: the amplitude of the platform's total
/// mediolateral force on the feet (sum of both feet's GRF z) over the amplitude of the
/// platform's acceleration, from the sine fits. A rigid body moving with the platform has
/// the apparent mass of its own mass at phase 0.
struct ApparentMass {
  double frequency = 0;   ///< [Hz]
  double magnitude = 0;   ///< [kg]
  double normalized = 0;  ///< magnitude / the model's total mass [-]
  double phase_deg = 0;   ///< phase of the force minus phase of the acceleration [deg]
};

struct SegmentSummary {
  std::string name;
  SignalSummary z;           ///< absolute mediolateral position [m]
  SignalSummary z_relative;  ///< position relative to the platform, z - platform.z [m]
  SignalSummary acc_z;       ///< mediolateral acceleration [m/s^2]
  /// RMS(segment a_z) / RMS(platform a_z) (0 if the platform does not accelerate).
  double transmissibility = 0;
  std::vector<FrequencyResponse> response;  ///< per drive frequency
  /// H(f) of seg a_z over platform a_z with its coherence (Welch, anti-aliased samples);
  /// empty without add_substep samples.
  std::vector<TransferBin> transfer;
  /// The bin of `transfer` at the (lowest) drive frequency; frequency 0 if none.
  TransferBin transfer_at_drive;
};

struct FootSummary {
  SignalSummary grf_x, grf_y, grf_z;  ///< [N] over the samples in contact
  SignalSummary cop_x, cop_z;         ///< [m]; cop_z relative to the platform; in contact
  double contact_fraction = 0;        ///< of the samples
  double slip_max = 0;                ///< [m] FootSlip::slip_max (loaded: > slip_load_fraction m g)
  double unloaded_time = 0;           ///< [s] FootSlip::unloaded_time
  /// [m] the largest sliding of the foot's contact over a loaded stretch: the integral of
  /// the contact points' velocity relative to the platform (FootContact::contact_v_W), every
  /// substep. Unlike slip_max (the foot segment's displacement) it leaves out a foot rolling
  /// over its heel or toes; 0 unless substep > 0.
  double slide_max = 0;
};

struct StandingSummary {
  double duration = 0;  ///< [s] time span of the samples used: span_end - span_start
  /// [s] times of the first and last samples used (0, 0: none). After a fall, span_end is
  /// the last sample before the fall's final excursion of the XcoM outside the base of
  /// support (or the last sample before fall_time if the XcoM stayed inside).
  double span_start = 0, span_end = 0;
  std::size_t samples = 0;
  double com_height = 0;               ///< [m] the fall reference used
  double pendulum_length = 0;          ///< [m] Hof's l used
  std::string pendulum_from;           ///< "ankle", "platform" (no ankle joint) or "option"
  double frame_acceleration_peak = 0;  ///< peak |platform a_z| / g [-] (see the docs' note)
  std::vector<SegmentSummary> segments;
  SignalSummary platform_z, platform_az;
  SignalSummary com_z_relative;             ///< COM z - platform z [m]; .max - .min = excursion
  double com_excursion = 0;                 ///< max - min of com_z_relative [m]
  SignalSummary xcom_z;                     ///< Hof's XcoM, platform coordinates [m]
  SignalSummary margin_of_stability;        ///< [m]; .min is the study's value
  std::array<FootSummary, 2> feet;          ///< kLeft, kRight
  std::vector<ApparentMass> apparent_mass;  ///< per drive frequency
  FrontalMode frontal_mode;                 ///< fitted to apparent_mass
  double transfer_rate = 0;                 ///< [Hz] of the analysed samples (0: none)
  std::size_t transfer_segment = 0;         ///< Welch segment [samples]
  int transfer_segments = 0;                ///< segments averaged
  bool slipped = false;                     ///< any foot's slip_max > slip_limit
  bool slid = false;                        ///< any foot's slide_max > slip_limit
  std::vector<std::string> muscle_names;
  std::vector<double> activation_rms;  ///< per muscle [-]
  bool fell = false;
  double fall_time = -1;  ///< [s] first sample that fell (-1: none)
  std::string fall_reason;
  /// MeasureOptions::segments the model has no segment for: not measured.
  std::vector<std::string> missing_segments;
};

class StandingMeasures {
 public:
  /// A segment name the model does not have is skipped (summary().missing_segments).
  StandingMeasures(const Model& model, MeasureOptions options = {});

  /// One sample. `activations` indexed like Model::muscles (empty: none recorded). The
  /// measures cover the standing part only: when a sample falls (check_fall), the samples
  /// from the last time the XcoM left the base of support (margin of stability < 0) on are
  /// dropped, and every later sample is ignored (docs/posture-control.md "Measures").
  void add(const BodyState& state, const std::vector<double>& activations = {});
  /// One substep's state for the transfer functions (every substep, before the sample of
  /// the same time is given to add): low-passed and decimated by options.decimation.
  void add_substep(const BodyState& state);
  StandingSummary summary() const;
  bool fell() const { return fall_time_ >= 0; }
  double summary_fall_time() const { return fall_time_; }  ///< [s]; -1: none
  const std::string& fall_reason() const { return fall_reason_; }
  double com_height() const { return l_; }

 private:
  struct SegmentAcc {
    int index = -1;
    RunningStats z, z_rel, acc;
    std::vector<SineFit> fit_z, fit_acc;
  };
  struct FootAcc {
    RunningStats gx, gy, gz, cx, cz;
    std::size_t in_contact = 0;
    FootSlip slip;
    /// Fed every substep (add_substep) with slide_xz: the integral of the contact's (x, z)
    /// velocity relative to the platform while the foot touches it [m].
    FootSlip slide;
    Eigen::Vector2d slide_xz = Eigen::Vector2d::Zero();
    int segment = -1;  // the foot's segment (foot_l, foot_r), -1: none
  };
  /// Everything the summary reads from the samples given to add: copied as the standing
  /// part when the XcoM leaves the base of support, put back if the excursion ends in a fall.
  struct Sums {
    std::vector<SegmentAcc> seg;  // one per measured segment
    std::vector<SineFit> plat_fit_z, plat_fit_acc, force_fit;
    RunningStats plat_z, plat_az, com_rel, xcom, mos;
    std::array<FootAcc, 2> feet;
    std::vector<RunningStats> act;
    std::size_t samples = 0;
    double t_first = 0, t_last = 0;
    // Counts of the anti-aliased samples (platform, then each segment) up to the last sample.
    std::vector<std::size_t> transfer_sizes;
  };
  void add_sample(const BodyState& s, double xcom, const BaseOfSupport& bos,
                  const std::vector<double>& activations);
  void restore_standing_part();

  const Model& model_;
  MeasureOptions opt_;
  double l_ = 0, pendulum_ = 0;
  std::string pendulum_from_;
  Sums sums_, standing_;
  bool outside_ = false;  // the XcoM is outside the base of support since standing_ was taken
  // Transfer functions: the substeps' low-pass state and anti-aliased samples (platform,
  // then one per measured segment), cut back to standing_.transfer_sizes after a fall.
  std::vector<Decimator> aa_;
  std::vector<std::vector<double>> acc_samples_;
  std::size_t seen_ = 0;
  double fall_time_ = -1;
  std::string fall_reason_;
  std::vector<std::string> missing_;
};

}  // namespace vibwalk::measures
