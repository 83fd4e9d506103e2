#include "vibwalk/sim/platform_motion.hpp"

#include <algorithm>
#include <cerrno>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <sstream>

#include "vibwalk/io/input_file.hpp"

namespace vibwalk {

namespace {

constexpr double kTwoPi = 2.0 * M_PI;
constexpr double kDeg = M_PI / 180.0;

void add_sines(const std::vector<Sine>& sines, double t, double& x, double& v, double& a) {
  for (const Sine& s : sines) {
    const double w = kTwoPi * s.frequency;
    const double arg = w * t + s.phase_deg * kDeg;
    x += s.amplitude * std::sin(arg);
    v += s.amplitude * w * std::cos(arg);
    a -= s.amplitude * w * w * std::sin(arg);
  }
}

std::string trim(const std::string& s) {
  const size_t b = s.find_first_not_of(" \t\r");
  if (b == std::string::npos) return "";
  const size_t e = s.find_last_not_of(" \t\r");
  return s.substr(b, e - b + 1);
}

bool parse_number(const std::string& text, double& out) {
  const std::string s = trim(text);
  if (s.empty()) return false;
  char* end = nullptr;
  errno = 0;
  out = std::strtod(s.c_str(), &end);
  return errno == 0 && end == s.c_str() + s.size() && std::isfinite(out);
}

}  // namespace

PlatformMotion PlatformMotion::sine(double amplitude, double frequency, double phase_deg) {
  return sines({Sine{amplitude, frequency, phase_deg}});
}

PlatformMotion PlatformMotion::sines(std::vector<Sine> z) {
  PlatformMotion m;
  m.z_ = std::move(z);
  return m;
}

PlatformMotion PlatformMotion::series(std::vector<double> t, std::vector<double> z) {
  PlatformMotion m;
  m.t_ = std::move(t);
  m.zs_ = std::move(z);
  const size_t n = m.t_.size();
  m.slope_.assign(n, 0.0);
  for (size_t i = 0; i < n; ++i) {
    const size_t a = i == 0 ? 0 : i - 1, b = i + 1 == n ? n - 1 : i + 1;
    if (b > a) m.slope_[i] = (m.zs_[b] - m.zs_[a]) / (m.t_[b] - m.t_[a]);
  }
  return m;
}

std::optional<PlatformMotion> PlatformMotion::from_csv(const std::string& path,
                                                       std::string* error) {
  io::InputError e;
  const auto text = io::read_input_file(path, "platform motion file", &e);
  if (!text) {
    if (error)
      *error = path + (e.line > 0 ? ":" + std::to_string(e.line) : "") + ": error: " + e.message;
    return std::nullopt;
  }
  return from_csv_text(*text, path, error);
}

std::optional<PlatformMotion> PlatformMotion::from_csv_text(const std::string& text,
                                                            const std::string& path,
                                                            std::string* error) {
  auto fail = [&](int line, const std::string& msg) -> std::optional<PlatformMotion> {
    if (error) *error = path + (line > 0 ? ":" + std::to_string(line) : "") + ": error: " + msg;
    return std::nullopt;
  };
  std::vector<double> t, z;
  std::istringstream in(text);
  std::string raw;
  int line = 0;
  bool first = true;
  while (std::getline(in, raw)) {
    ++line;
    const std::string s = trim(raw);
    if (s.empty() || s[0] == '#') continue;
    std::vector<std::string> cols;
    std::stringstream cs(s);
    std::string col;
    while (std::getline(cs, col, ',')) cols.push_back(trim(col));
    if (s.back() == ',') cols.push_back("");
    if (first) {
      first = false;
      if (cols.size() == 2 && cols[0] == "time" && cols[1] == "z") continue;
    }
    if (cols.size() != 2)
      return fail(line, "expected 2 columns (time,z), found " + std::to_string(cols.size()));
    double tv = 0, zv = 0;
    if (!parse_number(cols[0], tv)) return fail(line, "time is not a number: '" + cols[0] + "'");
    if (!parse_number(cols[1], zv)) return fail(line, "z is not a number: '" + cols[1] + "'");
    if (!t.empty() && !(tv > t.back()))
      return fail(line, "time " + cols[0] + " is not after the previous row's time");
    t.push_back(tv);
    z.push_back(zv);
  }
  if (t.size() < 2) return fail(0, "platform motion needs at least two rows of time,z");
  return series(std::move(t), std::move(z));
}

PlatformMotion& PlatformMotion::with_roll(std::vector<Sine> roll_deg) {
  roll_ = std::move(roll_deg);
  return *this;
}

PlatformMotion& PlatformMotion::with_ramp(double seconds) {
  ramp_ = seconds > 0 ? seconds : 0;
  return *this;
}

namespace {
/// x(t) e(t) with e the ramp's envelope: value, first and second derivative by the product
/// rule (e, e1, e2 are the envelope and its derivatives in t).
void fade(double& x, double& v, double& a, double e, double e1, double e2) {
  const double x0 = x, v0 = v;
  x = e * x0;
  v = e1 * x0 + e * v0;
  a = e2 * x0 + 2 * e1 * v0 + e * a;
}
}  // namespace

PlatformState PlatformMotion::at(double t) const {
  PlatformState s = unramped(t);
  if (ramp_ > 0 && t < ramp_) {
    const double u = std::max(0.0, t / ramp_);
    const double u2 = u * u, u3 = u2 * u;
    const double e = u3 * (10 - 15 * u + 6 * u2);
    const double e1 = 30 * u2 * (1 - u) * (1 - u) / ramp_;
    const double e2 = 60 * u * (1 - u) * (1 - 2 * u) / (ramp_ * ramp_);
    fade(s.z, s.vz, s.az, e, e1, e2);
    fade(s.roll, s.roll_rate, s.roll_acc, e, e1, e2);
  }
  return s;
}

PlatformState PlatformMotion::unramped(double t) const {
  PlatformState s;
  add_sines(z_, t, s.z, s.vz, s.az);
  if (!t_.empty()) {
    if (t <= t_.front()) {
      s.z += zs_.front();
    } else if (t >= t_.back()) {
      s.z += zs_.back();
    } else {
      const size_t i =
          static_cast<size_t>(std::upper_bound(t_.begin(), t_.end(), t) - t_.begin()) - 1;
      const double dt = t_[i + 1] - t_[i];
      const double u = (t - t_[i]) / dt;
      const double p0 = zs_[i], p1 = zs_[i + 1];
      const double m0 = slope_[i] * dt, m1 = slope_[i + 1] * dt;
      // Cubic Hermite basis and its derivatives in u.
      const double u2 = u * u, u3 = u2 * u;
      s.z += (2 * u3 - 3 * u2 + 1) * p0 + (u3 - 2 * u2 + u) * m0 + (-2 * u3 + 3 * u2) * p1 +
             (u3 - u2) * m1;
      s.vz += ((6 * u2 - 6 * u) * p0 + (3 * u2 - 4 * u + 1) * m0 + (-6 * u2 + 6 * u) * p1 +
               (3 * u2 - 2 * u) * m1) /
              dt;
      s.az += ((12 * u - 6) * p0 + (6 * u - 4) * m0 + (-12 * u + 6) * p1 + (6 * u - 2) * m1) /
              (dt * dt);
    }
  }
  double r = 0, rv = 0, ra = 0;
  add_sines(roll_, t, r, rv, ra);
  s.roll = r * kDeg;
  s.roll_rate = rv * kDeg;
  s.roll_acc = ra * kDeg;
  return s;
}

}  // namespace vibwalk
