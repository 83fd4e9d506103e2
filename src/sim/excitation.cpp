#include "vibwalk/sim/excitation.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "vibwalk/model/number_format.hpp"

namespace vibwalk {

const char* to_string(ScheduleKind k) {
  switch (k) {
    case ScheduleKind::constant:
      return "constant";
    case ScheduleKind::step:
      return "step";
    case ScheduleKind::ramp:
      return "ramp";
    case ScheduleKind::sine:
      return "sine";
    case ScheduleKind::pulse:
      return "pulse";
    case ScheduleKind::table:
      return "table";
    case ScheduleKind::csv:
      return "csv";
  }
  return "?";
}

ExcitationSchedule ExcitationSchedule::constant_value(double v) {
  ExcitationSchedule s;
  s.kind = ScheduleKind::constant;
  s.value = v;
  return s;
}

namespace {

double piecewise_linear(const std::vector<double>& t, const std::vector<double>& e, double x) {
  if (t.empty()) return 0;
  if (x <= t.front()) return e.front();
  if (x >= t.back()) return e.back();
  const auto it = std::upper_bound(t.begin(), t.end(), x);
  const size_t k = static_cast<size_t>(it - t.begin());
  const double u = (x - t[k - 1]) / (t[k] - t[k - 1]);
  return e[k - 1] + u * (e[k] - e[k - 1]);
}

}  // namespace

double ExcitationSchedule::at_time(double x) const {
  switch (kind) {
    case ScheduleKind::constant:
      return value;
    case ScheduleKind::step:
      return x < at ? before : after;
    case ScheduleKind::ramp:
      if (x <= start) return from;
      if (x >= end) return to;
      return from + (to - from) * (x - start) / (end - start);
    case ScheduleKind::sine:
      return offset + amplitude * std::sin(2.0 * M_PI * frequency * x + phase_deg * M_PI / 180.0);
    case ScheduleKind::pulse: {
      if (x < start) return low;
      const double phase = std::fmod(x - start, period);
      return phase < width ? high : low;
    }
    case ScheduleKind::table:
    case ScheduleKind::csv:
      return piecewise_linear(t, e, x);
  }
  return 0;
}

double ExcitationSchedule::min_value() const {
  switch (kind) {
    case ScheduleKind::constant:
      return value;
    case ScheduleKind::step:
      return std::min(before, after);
    case ScheduleKind::ramp:
      return std::min(from, to);
    case ScheduleKind::sine:
      return offset - std::fabs(amplitude);
    case ScheduleKind::pulse:
      return std::min(low, high);
    case ScheduleKind::table:
    case ScheduleKind::csv:
      return e.empty() ? 0 : *std::min_element(e.begin(), e.end());
  }
  return 0;
}

double ExcitationSchedule::max_value() const {
  switch (kind) {
    case ScheduleKind::constant:
      return value;
    case ScheduleKind::step:
      return std::max(before, after);
    case ScheduleKind::ramp:
      return std::max(from, to);
    case ScheduleKind::sine:
      return offset + std::fabs(amplitude);
    case ScheduleKind::pulse:
      return std::max(low, high);
    case ScheduleKind::table:
    case ScheduleKind::csv:
      return e.empty() ? 0 : *std::max_element(e.begin(), e.end());
  }
  return 0;
}

std::string ExcitationSchedule::describe() const {
  std::ostringstream s;
  s << to_string(kind);
  auto kv = [&s](const char* k, double v) { s << ' ' << k << '=' << format_double(v); };
  switch (kind) {
    case ScheduleKind::constant:
      kv("value", value);
      break;
    case ScheduleKind::step:
      kv("before", before);
      kv("after", after);
      kv("at", at);
      break;
    case ScheduleKind::ramp:
      kv("from", from);
      kv("to", to);
      kv("start", start);
      kv("end", end);
      break;
    case ScheduleKind::sine:
      kv("offset", offset);
      kv("amplitude", amplitude);
      kv("frequency", frequency);
      kv("phase", phase_deg);
      break;
    case ScheduleKind::pulse:
      kv("low", low);
      kv("high", high);
      kv("period", period);
      kv("width", width);
      kv("start", start);
      break;
    case ScheduleKind::table:
      s << " points=" << t.size();
      break;
    case ScheduleKind::csv:
      s << " file=" << file << " column=" << column << " rows=" << t.size();
      break;
  }
  return s.str();
}

ExcitationController::ExcitationController(MuscleSet& muscles,
                                           std::vector<ExcitationSchedule> schedules)
    : muscles_(muscles), schedules_(std::move(schedules)) {}

void ExcitationController::apply(double t, double /*h*/, const BodyState& /*state*/,
                                 BodyCommands& /*commands*/) {
  const int n = std::min(muscles_.size(), static_cast<int>(schedules_.size()));
  for (int i = 0; i < n; ++i)
    muscles_.set_excitation(i, schedules_[static_cast<size_t>(i)].at_time(t));
}

void ExcitationController::set_schedule(int i, ExcitationSchedule schedule) {
  if (i >= 0 && static_cast<size_t>(i) < schedules_.size())
    schedules_[static_cast<size_t>(i)] = std::move(schedule);
}

std::vector<double> ExcitationController::values_at(double t) const {
  std::vector<double> v;
  v.reserve(schedules_.size());
  for (const auto& s : schedules_) v.push_back(std::clamp(s.at_time(t), 0.0, 1.0));
  return v;
}

}  // namespace vibwalk
