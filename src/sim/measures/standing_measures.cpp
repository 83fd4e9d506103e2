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
    seg_.push_back(std::move(a));
  }
  for (double f : opt_.frequencies) {
    plat_fit_z_.emplace_back(f);
    plat_fit_acc_.emplace_back(f);
    force_fit_.emplace_back(f);
  }
  act_.resize(model_.muscles.size());
  const double weight = model_.total_mass() * opt_.gravity;
  const char* foot_names[2] = {"foot_l", "foot_r"};
  for (int side = 0; side < 2; ++side) {
    FootAcc& f = feet_[static_cast<size_t>(side)];
    f.slip = FootSlip(opt_.slip_load_fraction * weight);
    f.segment = model_.segment_index(foot_names[side]);
  }
  if (opt_.substep > 0) {
    const double rate = 1.0 / opt_.substep;
    plat_aa_ = Decimator(rate, opt_.decimation);
    for (SegmentAcc& a : seg_) a.aa = Decimator(rate, opt_.decimation);
  }
}

void StandingMeasures::add_substep(const BodyState& s) {
  if (opt_.substep <= 0 || fall_time_ >= 0) return;
  double v = 0;
  const bool keep = plat_aa_.push(s.platform.az, v);
  const bool use = keep && s.time >= opt_.start_time - 1e-12;
  if (use) plat_acc_samples_.push_back(v);
  for (SegmentAcc& a : seg_)
    if (a.aa.push(s.segments[static_cast<size_t>(a.index)].a_W.z(), v) && use)
      a.acc_samples.push_back(v);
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
    return;
  }
  if (s.time < opt_.start_time - 1e-12) return;
  if (samples_++ == 0) t_first_ = s.time;
  t_last_ = s.time;
  const PlatformState& p = s.platform;
  plat_z_.add(p.z);
  plat_az_.add(p.az);
  const double lateral_force = s.feet[0].force_W.z() + s.feet[1].force_W.z();
  for (size_t k = 0; k < plat_fit_z_.size(); ++k) {
    plat_fit_z_[k].add(s.time, p.z);
    plat_fit_acc_[k].add(s.time, p.az);
    force_fit_[k].add(s.time, lateral_force);
  }
  for (SegmentAcc& a : seg_) {
    const SegmentState& g = s.segments[static_cast<size_t>(a.index)];
    a.z.add(g.pose.p_W.z());
    a.z_rel.add(g.pose.p_W.z() - p.z);
    a.acc.add(g.a_W.z());
    for (size_t k = 0; k < a.fit_z.size(); ++k) {
      a.fit_z[k].add(s.time, g.pose.p_W.z());
      a.fit_acc[k].add(s.time, g.a_W.z());
    }
  }
  com_rel_.add(s.com_W.z() - p.z);
  const double xi = xcom_z(s.com_W.z(), s.com_v_W.z(), p.z, p.vz, pendulum_, opt_.gravity);
  xcom_.add(xi);
  const BaseOfSupport bos = base_of_support(model_, s, opt_.fall.contact_tolerance);
  if (!bos.empty()) mos_.add(margin_of_stability(xi, bos));
  for (int side = 0; side < 2; ++side) {
    const FootContact& c = s.feet[static_cast<size_t>(side)];
    FootAcc& f = feet_[static_cast<size_t>(side)];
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
  for (size_t i = 0; i < activations.size() && i < act_.size(); ++i) act_[i].add(activations[i]);
}

StandingSummary StandingMeasures::summary() const {
  StandingSummary o;
  o.duration = samples_ ? t_last_ - t_first_ : 0.0;
  o.samples = samples_;
  o.com_height = l_;
  o.pendulum_length = pendulum_;
  o.pendulum_from = pendulum_from_;
  o.frame_acceleration_peak = ratio(plat_az_.peak(), opt_.gravity);
  const double drive = opt_.frequencies.empty() ? 0.0 : opt_.frequencies.front();
  if (opt_.substep > 0) {
    o.transfer_rate = 1.0 / (opt_.substep * std::max(1, opt_.decimation));
    o.transfer_segment = welch_segment(plat_acc_samples_.size(), o.transfer_rate, drive);
  }
  o.platform_z = summarise(plat_z_);
  o.platform_az = summarise(plat_az_);
  for (const SegmentAcc& a : seg_) {
    SegmentSummary g;
    g.name = model_.segments[static_cast<size_t>(a.index)].name;
    g.z = summarise(a.z);
    g.z_relative = summarise(a.z_rel);
    g.acc_z = summarise(a.acc);
    g.transmissibility = ratio(a.acc.rms(), plat_az_.rms());
    for (size_t k = 0; k < a.fit_z.size(); ++k) {
      FrequencyResponse r;
      r.frequency = a.fit_z[k].frequency();
      r.displacement_ratio = ratio(a.fit_z[k].amplitude(), plat_fit_z_[k].amplitude());
      r.acceleration_ratio = ratio(a.fit_acc[k].amplitude(), plat_fit_acc_[k].amplitude());
      double dphi = a.fit_z[k].phase() - plat_fit_z_[k].phase();
      dphi = std::remainder(dphi, 2 * M_PI);
      r.displacement_phase_deg = dphi * 180 / M_PI;
      g.response.push_back(r);
    }
    if (o.transfer_segment > 0) {
      g.transfer =
          welch_transfer(plat_acc_samples_, a.acc_samples, o.transfer_rate, o.transfer_segment,
                         opt_.transfer_max_frequency, &o.transfer_segments);
      const double df = o.transfer_rate / static_cast<double>(o.transfer_segment);
      for (const TransferBin& b : g.transfer)
        if (drive > 0 && std::fabs(b.frequency - drive) < 0.5 * df) g.transfer_at_drive = b;
    }
    o.segments.push_back(std::move(g));
  }
  o.com_z_relative = summarise(com_rel_);
  o.com_excursion = com_rel_.range();
  o.xcom_z = summarise(xcom_);
  o.margin_of_stability = summarise(mos_);
  for (int side = 0; side < 2; ++side) {
    const FootAcc& f = feet_[static_cast<size_t>(side)];
    FootSummary& s = o.feet[static_cast<size_t>(side)];
    s.grf_x = summarise(f.gx);
    s.grf_y = summarise(f.gy);
    s.grf_z = summarise(f.gz);
    s.cop_x = summarise(f.cx);
    s.cop_z = summarise(f.cz);
    s.contact_fraction = samples_ ? static_cast<double>(f.in_contact) / samples_ : 0.0;
    s.slip_max = f.slip.slip_max();
    s.unloaded_time = f.slip.unloaded_time();
    o.slipped = o.slipped || s.slip_max > opt_.slip_limit;
  }
  for (size_t i = 0; i < model_.muscles.size(); ++i) {
    o.muscle_names.push_back(model_.muscles[i].name);
    o.activation_rms.push_back(act_[i].rms());
  }
  const double mass = model_.total_mass();
  std::vector<double> freqs;
  std::vector<std::complex<double>> phasors;
  for (size_t k = 0; k < force_fit_.size(); ++k) {
    ApparentMass am;
    am.frequency = force_fit_[k].frequency();
    am.magnitude = ratio(force_fit_[k].amplitude(), plat_fit_acc_[k].amplitude());
    am.normalized = mass > 0 ? am.magnitude / mass : 0.0;
    am.phase_deg =
        std::remainder(force_fit_[k].phase() - plat_fit_acc_[k].phase(), 2 * M_PI) * 180 / M_PI;
    o.apparent_mass.push_back(am);
    freqs.push_back(am.frequency);
    phasors.push_back(ratio(1.0, plat_fit_acc_[k].amplitude()) * sine_phasor(force_fit_[k]) *
                      std::polar(1.0, -plat_fit_acc_[k].phase()));
  }
  o.frontal_mode = fit_frontal_mode(freqs, phasors, mass);
  o.fell = fall_time_ >= 0;
  o.fall_time = fall_time_;
  o.fall_reason = fall_reason_;
  o.missing_segments = missing_;
  return o;
}

}  // namespace vibwalk::measures
