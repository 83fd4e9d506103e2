#include "vibwalk/sim/measures/walking_measures.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace vibwalk::measures {

namespace {

std::string number(double x) {
  std::string s = std::to_string(x);
  s.erase(s.find_last_not_of('0') + 1);
  if (!s.empty() && s.back() == '.') s.pop_back();
  return s;
}

StepStat stat(const std::vector<double>& v, const char* unit) {
  StepStat s;
  s.unit = unit;
  s.n = static_cast<int>(v.size());
  if (v.empty()) return s;
  double sum = 0;
  for (double x : v) sum += x;
  s.mean = sum / double(v.size());
  double sq = 0;
  for (double x : v) sq += (x - s.mean) * (x - s.mean);
  s.std = std::sqrt(sq / double(v.size()));
  s.cv = s.mean != 0 ? s.std / std::fabs(s.mean) : 0.0;
  return s;
}

}  // namespace

WalkingMeasures::WalkingMeasures(double threshold, double leg_length, double g, double body_mass,
                                 GaitDebounce debounce)
    : threshold_(threshold), body_mass_(body_mass), debounce_(debounce) {
  if (!(leg_length > 0))
    throw std::invalid_argument("walking measures: leg length must be > 0, got " +
                                number(leg_length));
  if (!(g > 0)) throw std::invalid_argument("walking measures: g must be > 0, got " + number(g));
  if (!(body_mass > 0))
    throw std::invalid_argument("walking measures: body mass must be > 0, got " +
                                number(body_mass));
  if (!(debounce.min_stance >= 0))
    throw std::invalid_argument("walking measures: min_stance must be >= 0, got " +
                                number(debounce.min_stance));
  if (!(debounce.min_swing >= 0))
    throw std::invalid_argument("walking measures: min_swing must be >= 0, got " +
                                number(debounce.min_swing));
  omega0_ = std::sqrt(g / leg_length);
  changed_t_.fill(-std::numeric_limits<double>::infinity());
}

int WalkingMeasures::accepted_events(const WalkingSample& s, GaitEvent found[2]) {
  int n = 0;
  for (size_t f = 0; f < 2; ++f) {
    const bool is = in_stance(s.load[f], threshold_);
    if (is == stance_[f]) continue;  // no change, or a bounce that is over
    // The raw state differs from the accepted one from `from` on: the crossing in this
    // interval, else (an earlier crossing waited for its minimum) the interval's start.
    double from = prev_.t;
    if (in_stance(prev_.load[f], threshold_) != is) {
      const double a = prev_.load[f], b = s.load[f];
      from = prev_.t + (s.t - prev_.t) * (threshold_ - a) / (b - a);
    }
    const double te =
        std::max(from, changed_t_[f] + (stance_[f] ? debounce_.min_stance : debounce_.min_swing));
    if (te > s.t) continue;  // too soon after the last event: wait (or it bounces back)
    found[n++] = {is ? GaitEventKind::heel_strike : GaitEventKind::toe_off, int(f), te};
    stance_[f] = is;
    changed_t_[f] = te;
  }
  if (n == 2 && found[1].t < found[0].t) std::swap(found[0], found[1]);
  return n;
}

void WalkingMeasures::heel_strike(int side, double t, const WalkingSample& s) {
  if (step_side_ >= 0 && step_side_ != side && t > step_t_) {
    const int from = step_side_;
    const double dt = t - step_t_;
    Step st;
    st.t_end = t;
    st.time = dt;
    st.length = s.foot_x[size_t(side)] - s.foot_x[size_t(from)];
    st.width = std::fabs(s.foot_z[size_t(side)] - s.foot_z[size_t(from)]);
    st.speed = (s.com_x - step_com_x_) / dt;
    st.ds = std::max(0.0, step_both_) / dt;
    st.sway = trunk_hi_ - trunk_lo_;
    const double xcom = (s.com_z - s.walkway_z) + (s.com_vz - s.walkway_vz) / omega0_;
    const double foot = s.foot_z[size_t(side)] - s.walkway_z;
    st.mos = side == 1 ? foot - xcom : xcom - foot;
    st.power = step_energy_ / (body_mass_ * dt);
    const double travel = s.com_x - step_com_x_;
    st.cot = travel > 0 ? step_energy_ / (body_mass_ * travel) : std::nan("");
    steps_.push_back(st);
  }
  step_side_ = side;
  step_t_ = t;
  step_com_x_ = s.com_x;
  step_both_ = 0;
  step_energy_ = 0;
  trunk_lo_ = trunk_hi_ = s.trunk_z - s.walkway_z;
}

void WalkingMeasures::add(const WalkingSample& s) {
  const double z = s.trunk_z - s.walkway_z;
  trunk_lo_ = std::min(trunk_lo_, z);
  trunk_hi_ = std::max(trunk_hi_, z);
  if (!have_prev_) {
    prev_ = s;
    have_prev_ = true;
    trunk_lo_ = trunk_hi_ = z;
    for (size_t f = 0; f < 2; ++f) stance_[f] = in_stance(s.load[f], threshold_);
    return;
  }
  // Double support over [prev.t, s.t), split at the heel strikes in it: the accepted phases
  // at the interval's start.
  const bool both = stance_[0] && stance_[1];
  // This interval's accepted events (debounced), in time order, left first at a tie.
  GaitEvent found[2];
  const int n = accepted_events(s, found);
  double from = prev_.t;
  for (int k = 0; k < n; ++k) {
    events_.push_back(found[k]);
    if (found[k].kind != GaitEventKind::heel_strike) continue;
    if (both && step_side_ >= 0) step_both_ += found[k].t - std::max(from, step_t_);
    step_energy_ += s.metabolic_power * (found[k].t - from);
    from = found[k].t;
    heel_strike(found[k].side, found[k].t, s);
  }
  if (both && step_side_ >= 0) step_both_ += s.t - std::max(from, step_t_);
  step_energy_ += s.metabolic_power * (s.t - from);
  prev_ = s;
}

WalkingSummary WalkingMeasures::summary(double until) const {
  WalkingSummary out;
  out.events = events_;
  out.until = until;
  std::vector<double> speed, length, width, time, cadence, ds, mos, sway, power, cot;
  for (const Step& st : steps_) {
    if (!(st.t_end <= until)) continue;
    speed.push_back(st.speed);
    length.push_back(st.length);
    width.push_back(st.width);
    time.push_back(st.time);
    cadence.push_back(60.0 / st.time);
    ds.push_back(st.ds);
    mos.push_back(st.mos);
    sway.push_back(st.sway);
    power.push_back(st.power);
    if (!std::isnan(st.cot)) cot.push_back(st.cot);
  }
  out.steps = static_cast<int>(time.size());
  out.speed = stat(speed, "m/s");
  out.step_length = stat(length, "m");
  out.step_width = stat(width, "m");
  out.step_time = stat(time, "s");
  out.cadence = stat(cadence, "steps/min");
  out.double_support_fraction = stat(ds, "-");
  out.mos_ml_heel_strike = stat(mos, "m");
  out.trunk_ml_sway = stat(sway, "m");
  out.metabolic_power = stat(power, "W/kg");
  out.cost_of_transport = stat(cot, "J/(kg m)");
  return out;
}

}  // namespace vibwalk::measures
