#include "vibwalk/sim/measures/standing_measures.hpp"

#include <algorithm>
#include <cmath>
#include <complex>
#include <stdexcept>

namespace vibwalk::measures {

namespace {

SignalSummary summarise(const RunningStats& s) {
  SignalSummary o;
  o.mean = s.mean();
  o.rms = s.rms();
  o.std = s.std_dev();
  o.min = s.min();
  o.max = s.max();
  o.peak = s.peak();
  return o;
}

// [m/s] (x, z) velocity of a foot's contact material points relative to the platform's
// material at the centre of pressure: the platform translates along z at vz and rolls about
// +X through its top surface's centre line (0, 0, z) (PhysicsWorld::Impl::platform_transform).
Eigen::Vector2d slide_velocity(const FootContact& c, const PlatformState& p) {
  const Eigen::Vector3d r = c.cop_W - Eigen::Vector3d(0, 0, p.z);
  const Eigen::Vector3d v_platform =
      Eigen::Vector3d(0, 0, p.vz) + Eigen::Vector3d(p.roll_rate, 0, 0).cross(r);
  const Eigen::Vector3d v = c.contact_v_W - v_platform;
  return {v.x(), v.z()};
}

double ratio(double a, double b) {
  return b > 0 ? a / b : 0.0;
}

std::complex<double> sine_phasor(const SineFit& fit) {
  return std::polar(fit.amplitude(), fit.phase());
}

}  // namespace

StandingMeasures::StandingMeasures(const Model& model, MeasureOptions options)
    : model_(model), opt_(std::move(options)) {
  for (const auto& name : opt_.segments) {
    SegmentAcc a;
    a.index = model_.segment_index(name);
    if (a.index < 0) {  // a model named otherwise: that segment is not measured, and said so
      missing_.push_back(name);
      continue;
    }
    for (double f : opt_.frequencies) {
      a.fit_z.emplace_back(f);
      a.fit_acc.emplace_back(f);
    }
    sums_.seg.push_back(std::move(a));
  }
  for (double f : opt_.frequencies) {
    sums_.plat_fit_z.emplace_back(f);
    sums_.plat_fit_acc.emplace_back(f);
    sums_.force_fit.emplace_back(f);
  }
  sums_.act.resize(model_.muscles.size());
  const double weight = model_.total_mass() * opt_.gravity;
  const char* foot_names[2] = {"foot_l", "foot_r"};
  for (int side = 0; side < 2; ++side) {
    FootAcc& f = sums_.feet[static_cast<size_t>(side)];
    f.slip = FootSlip(opt_.slip_load_fraction * weight);
    f.slide = FootSlip(opt_.slip_load_fraction * weight);
    f.segment = model_.segment_index(foot_names[side]);
  }
  const size_t channels = 1 + sums_.seg.size();  // the platform, then each segment
  acc_samples_.resize(channels);
  sums_.transfer_sizes.assign(channels, 0);
  if (opt_.substep > 0) aa_.assign(channels, Decimator(1.0 / opt_.substep, opt_.decimation));
  standing_ = sums_;
}

void StandingMeasures::add_substep(const BodyState& s) {
  if (opt_.substep <= 0 || fall_time_ >= 0) return;
  const bool use = s.time >= opt_.start_time - 1e-12;
  double v = 0;
  if (aa_[0].push(s.platform.az, v) && use) acc_samples_[0].push_back(v);
  if (use) {
    for (size_t side = 0; side < 2; ++side) {
      const FootContact& c = s.feet[side];
      FootAcc& f = sums_.feet[side];
      if (c.points > 0) f.slide_xz += opt_.substep * slide_velocity(c, s.platform);
      f.slide.add(s.time, f.slide_xz, c.force_W.y());
    }
  }
  for (size_t k = 0; k < sums_.seg.size(); ++k) {
    const int i = sums_.seg[k].index;
    if (aa_[k + 1].push(s.segments[static_cast<size_t>(i)].a_W.z(), v) && use)
      acc_samples_[k + 1].push_back(v);
  }
}

void StandingMeasures::restore_standing_part() {
  if (outside_) sums_ = standing_;  // the fall's excursion outside the base is not standing
  for (size_t k = 0; k < acc_samples_.size(); ++k)
    acc_samples_[k].resize(std::min(acc_samples_[k].size(), sums_.transfer_sizes[k]));
}

void StandingMeasures::add(const BodyState& s, const std::vector<double>& activations) {
  if (seen_++ == 0) {
    l_ = opt_.com_height > 0 ? opt_.com_height : s.com_W.y();
    double ankle = 0;
    if (opt_.pendulum_length > 0) {
      pendulum_ = opt_.pendulum_length;
      pendulum_from_ = "option";
    } else if (ankle_height(model_, s, &ankle)) {
      pendulum_ = s.com_W.y() - ankle;
      pendulum_from_ = "ankle";
    } else {
      pendulum_ = s.com_W.y();
      pendulum_from_ = "platform";
    }
  }
  if (fall_time_ >= 0) return;  // fallen: the measures cover the standing part only
  const FallCheck fall = check_fall(model_, s, l_, opt_.fall);
  if (fall.fallen) {
    fall_time_ = s.time;
    fall_reason_ = fall.reason;
    restore_standing_part();
    return;
  }
  // The standing part ends where the XcoM last left the base of support (Hof et al. 2005's
  // condition for standing without a step) or the COM last sank below standing_com_ratio of
  // its height (a collapse, or a fall onto a wide split stance, with the XcoM between the
  // feet): keep the sums up to the sample before.
  const PlatformState& p = s.platform;
  const double xi = xcom_z(s.com_W.z(), s.com_v_W.z(), p.z, p.vz, pendulum_, opt_.gravity);
  const BaseOfSupport bos = base_of_support(model_, s, opt_.fall.contact_tolerance);
  const bool inside = (bos.empty() || margin_of_stability(xi, bos) >= 0) &&
                      fall.com_height >= opt_.fall.standing_com_ratio * l_;
  if (!inside && !outside_) standing_ = sums_;
  outside_ = !inside;
  if (s.time >= opt_.start_time - 1e-12) add_sample(s, xi, bos, activations);
  for (size_t k = 0; k < acc_samples_.size(); ++k) sums_.transfer_sizes[k] = acc_samples_[k].size();
}

void StandingMeasures::add_sample(const BodyState& s, double xi, const BaseOfSupport& bos,
                                  const std::vector<double>& activations) {
  Sums& m = sums_;
  if (m.samples++ == 0) m.t_first = s.time;
  m.t_last = s.time;
  const PlatformState& p = s.platform;
  m.plat_z.add(p.z);
  m.plat_az.add(p.az);
  const double lateral_force = s.feet[0].force_W.z() + s.feet[1].force_W.z();
  for (size_t k = 0; k < m.plat_fit_z.size(); ++k) {
    m.plat_fit_z[k].add(s.time, p.z);
    m.plat_fit_acc[k].add(s.time, p.az);
    m.force_fit[k].add(s.time, lateral_force);
  }
  for (SegmentAcc& a : m.seg) {
    const SegmentState& g = s.segments[static_cast<size_t>(a.index)];
    a.z.add(g.pose.p_W.z());
    a.z_rel.add(g.pose.p_W.z() - p.z);
    a.acc.add(g.a_W.z());
    for (size_t k = 0; k < a.fit_z.size(); ++k) {
      a.fit_z[k].add(s.time, g.pose.p_W.z());
      a.fit_acc[k].add(s.time, g.a_W.z());
    }
  }
  m.com_rel.add(s.com_W.z() - p.z);
  m.xcom.add(xi);
  if (!bos.empty()) m.mos.add(margin_of_stability(xi, bos));
  for (int side = 0; side < 2; ++side) {
    const FootContact& c = s.feet[static_cast<size_t>(side)];
    FootAcc& f = m.feet[static_cast<size_t>(side)];
    if (f.segment >= 0) {
      const Eigen::Vector3d& x = s.segments[static_cast<size_t>(f.segment)].pose.p_W;
      f.slip.add(s.time, Eigen::Vector2d(x.x(), x.z() - p.z), c.force_W.y());
    }
    if (c.force_W.y() <= opt_.contact_force) continue;
    ++f.in_contact;
    f.gx.add(c.force_W.x());
    f.gy.add(c.force_W.y());
    f.gz.add(c.force_W.z());
    f.cx.add(c.cop_W.x());
    f.cz.add(c.cop_W.z() - p.z);
  }
  for (size_t i = 0; i < activations.size() && i < m.act.size(); ++i) m.act[i].add(activations[i]);
}

StandingSummary StandingMeasures::summary() const {
  StandingSummary o;
  const Sums& m = sums_;
  o.samples = m.samples;
  o.span_start = m.samples ? m.t_first : 0.0;
  o.span_end = m.samples ? m.t_last : 0.0;
  o.duration = o.span_end - o.span_start;
  o.com_height = l_;
  o.pendulum_length = pendulum_;
  o.pendulum_from = pendulum_from_;
  o.frame_acceleration_peak = ratio(m.plat_az.peak(), opt_.gravity);
  const double drive = opt_.frequencies.empty() ? 0.0 : opt_.frequencies.front();
  if (opt_.substep > 0) {
    o.transfer_rate = 1.0 / (opt_.substep * std::max(1, opt_.decimation));
    o.transfer_segment = welch_segment(acc_samples_[0].size(), o.transfer_rate, drive);
  }
  o.platform_z = summarise(m.plat_z);
  o.platform_az = summarise(m.plat_az);
  for (size_t n = 0; n < m.seg.size(); ++n) {
    const SegmentAcc& a = m.seg[n];
    SegmentSummary g;
    g.name = model_.segments[static_cast<size_t>(a.index)].name;
    g.z = summarise(a.z);
    g.z_relative = summarise(a.z_rel);
    g.acc_z = summarise(a.acc);
    g.transmissibility = ratio(a.acc.rms(), m.plat_az.rms());
    for (size_t k = 0; k < a.fit_z.size(); ++k) {
      FrequencyResponse r;
      r.frequency = a.fit_z[k].frequency();
      r.displacement_ratio = ratio(a.fit_z[k].amplitude(), m.plat_fit_z[k].amplitude());
      r.acceleration_ratio = ratio(a.fit_acc[k].amplitude(), m.plat_fit_acc[k].amplitude());
      double dphi = a.fit_z[k].phase() - m.plat_fit_z[k].phase();
      dphi = std::remainder(dphi, 2 * M_PI);
      r.displacement_phase_deg = dphi * 180 / M_PI;
      g.response.push_back(r);
    }
    if (o.transfer_segment > 0) {
      g.transfer =
          welch_transfer(acc_samples_[0], acc_samples_[n + 1], o.transfer_rate, o.transfer_segment,
                         opt_.transfer_max_frequency, &o.transfer_segments);
      const double df = o.transfer_rate / static_cast<double>(o.transfer_segment);
      for (const TransferBin& b : g.transfer)
        if (drive > 0 && std::fabs(b.frequency - drive) < 0.5 * df) g.transfer_at_drive = b;
    }
    o.segments.push_back(std::move(g));
  }
  o.com_z_relative = summarise(m.com_rel);
  o.com_excursion = m.com_rel.range();
  o.xcom_z = summarise(m.xcom);
  o.margin_of_stability = summarise(m.mos);
  for (int side = 0; side < 2; ++side) {
    const FootAcc& f = m.feet[static_cast<size_t>(side)];
    FootSummary& s = o.feet[static_cast<size_t>(side)];
    s.grf_x = summarise(f.gx);
    s.grf_y = summarise(f.gy);
    s.grf_z = summarise(f.gz);
    s.cop_x = summarise(f.cx);
    s.cop_z = summarise(f.cz);
    s.contact_fraction =
        m.samples ? static_cast<double>(f.in_contact) / static_cast<double>(m.samples) : 0.0;
    s.slip_max = f.slip.slip_max();
    s.unloaded_time = f.slip.unloaded_time();
    s.slide_max = f.slide.slip_max();
    o.slipped = o.slipped || s.slip_max > opt_.slip_limit;
    o.slid = o.slid || s.slide_max > opt_.slip_limit;
  }
  for (size_t i = 0; i < model_.muscles.size(); ++i) {
    o.muscle_names.push_back(model_.muscles[i].name);
    o.activation_rms.push_back(m.act[i].rms());
  }
  const double mass = model_.total_mass();
  std::vector<double> freqs;
  std::vector<std::complex<double>> phasors;
  for (size_t k = 0; k < m.force_fit.size(); ++k) {
    ApparentMass am;
    am.frequency = m.force_fit[k].frequency();
    am.magnitude = ratio(m.force_fit[k].amplitude(), m.plat_fit_acc[k].amplitude());
    am.normalized = mass > 0 ? am.magnitude / mass : 0.0;
    am.phase_deg =
        std::remainder(m.force_fit[k].phase() - m.plat_fit_acc[k].phase(), 2 * M_PI) * 180 / M_PI;
    o.apparent_mass.push_back(am);
    freqs.push_back(am.frequency);
    phasors.push_back(ratio(1.0, m.plat_fit_acc[k].amplitude()) * sine_phasor(m.force_fit[k]) *
                      std::polar(1.0, -m.plat_fit_acc[k].phase()));
  }
  o.frontal_mode = fit_frontal_mode(freqs, phasors, mass);
  o.fell = fall_time_ >= 0;
  o.fall_time = fall_time_;
  o.fall_reason = fall_reason_;
  o.missing_segments = missing_;
  return o;
}

}  // namespace vibwalk::measures
