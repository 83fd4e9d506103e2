#include "measures_json.hpp"

#include <cmath>
#include <complex>
#include <cstdio>

namespace vibwalk::runner {

namespace {
using J = nlohmann::ordered_json;

J value(double v, const char* unit) {
  return J{{"value", v}, {"unit", unit}};
}

double phase_deg(const std::complex<double>& h) {
  return std::arg(h) * 180 / M_PI;
}

J transfer_bin(const measures::TransferBin& b) {
  return J{{"frequency", b.frequency},
           {"magnitude", std::abs(b.h)},
           {"phase_deg", phase_deg(b.h)},
           {"coherence", b.coherence}};
}

J transfer(const std::vector<measures::TransferBin>& bins) {
  J f = J::array(), m = J::array(), p = J::array(), c = J::array();
  for (const auto& b : bins) {
    f.push_back(b.frequency);
    m.push_back(std::abs(b.h));
    p.push_back(phase_deg(b.h));
    c.push_back(b.coherence);
  }
  return J{{"frequency", f}, {"magnitude", m}, {"phase_deg", p}, {"coherence", c}};
}

J signal(const measures::SignalSummary& s, const char* unit) {
  return J{{"unit", unit}, {"mean", s.mean}, {"rms", s.rms},  {"std", s.std},
           {"min", s.min}, {"max", s.max},   {"peak", s.peak}};
}
}  // namespace

nlohmann::ordered_json measures_json(const measures::StandingSummary& s) {
  J j;
  j["definitions"] = "docs/posture-control.md \"Measures\"";
  // Units of the values written as bare numbers below (every other value carries its own).
  j["units"] = {{"transmissibility", "-"},
                {"response.frequency", "Hz"},
                {"response.displacement_ratio", "-"},
                {"response.acceleration_ratio", "-"},
                {"response.displacement_phase_deg", "deg"},
                {"feet.contact_fraction", "-"},
                {"transfer.frequency", "Hz"},
                {"transfer.magnitude", "-"},
                {"transfer.phase_deg", "deg"},
                {"transfer.coherence", "-"},
                {"activation_rms", "-"},
                {"samples", "-"}};
  j["duration"] = {{"value", s.duration}, {"unit", "s"}};
  j["span"] = {{"start", s.span_start},
               {"end", s.span_end},
               {"unit", "s"},
               {"standing",
                "after the transient; if fallen, up to the last time before fall_time that the "
                "XcoM was inside the base of support and the COM above fall.standing_com_ratio "
                "of its height"}};
  j["samples"] = s.samples;
  j["com_height"] = {{"value", s.com_height}, {"unit", "m"}};
  j["pendulum_length"] = {{"value", s.pendulum_length}, {"unit", "m"}, {"from", s.pendulum_from}};
  j["frame_acceleration_peak"] = value(s.frame_acceleration_peak, "g");
  j["transfer"] = {
      {"rate", value(s.transfer_rate, "Hz")},
      {"segment",
       value(s.transfer_rate > 0 ? static_cast<double>(s.transfer_segment) / s.transfer_rate : 0.0,
             "s")},
      {"segments", s.transfer_segments},
      {"input", "platform_az"},
      {"anti_alias", "4th-order Butterworth low-pass at 0.4 x rate on every substep"}};
  J segs = J::array();
  for (const auto& g : s.segments) {
    J resp = J::array();
    for (const auto& r : g.response)
      resp.push_back({{"frequency", r.frequency},
                      {"displacement_ratio", r.displacement_ratio},
                      {"acceleration_ratio", r.acceleration_ratio},
                      {"displacement_phase_deg", r.displacement_phase_deg}});
    segs.push_back({{"name", g.name},
                    {"z", signal(g.z, "m")},
                    {"z_relative", signal(g.z_relative, "m")},
                    {"acc_z", signal(g.acc_z, "m/s^2")},
                    {"transmissibility", g.transmissibility},
                    {"response", resp},
                    {"transfer", transfer(g.transfer)},
                    {"transfer_at_drive", transfer_bin(g.transfer_at_drive)}});
  }
  j["segments"] = segs;
  j["platform_z"] = signal(s.platform_z, "m");
  j["platform_az"] = signal(s.platform_az, "m/s^2");
  j["com_z_relative"] = signal(s.com_z_relative, "m");
  j["com_excursion"] = {{"value", s.com_excursion}, {"unit", "m"}};
  j["xcom_z"] = signal(s.xcom_z, "m");
  j["margin_of_stability"] = signal(s.margin_of_stability, "m");
  J feet = J::object();
  const char* names[2] = {"L", "R"};
  for (int k = 0; k < 2; ++k) {
    const auto& f = s.feet[static_cast<size_t>(k)];
    feet[names[k]] = {{"grf_x", signal(f.grf_x, "N")},
                      {"grf_y", signal(f.grf_y, "N")},
                      {"grf_z", signal(f.grf_z, "N")},
                      {"cop_x", signal(f.cop_x, "m")},
                      {"cop_z", signal(f.cop_z, "m")},
                      {"contact_fraction", f.contact_fraction},
                      {"slip_max", value(f.slip_max, "m")},
                      {"slide_max", value(f.slide_max, "m")},
                      {"unloaded_time", value(f.unloaded_time, "s")}};
  }
  j["feet"] = feet;
  j["slipped"] = s.slipped;
  j["slid"] = s.slid;
  J am = J::array();
  for (const auto& a : s.apparent_mass)
    am.push_back({{"frequency", {{"value", a.frequency}, {"unit", "Hz"}}},
                  {"magnitude", {{"value", a.magnitude}, {"unit", "kg"}}},
                  {"normalized", {{"value", a.normalized}, {"unit", "-"}}},
                  {"phase", {{"value", a.phase_deg}, {"unit", "deg"}}}});
  j["apparent_mass"] = am;
  j["frontal_mode"] = {{"fitted", s.frontal_mode.fitted},
                       {"natural_frequency", value(s.frontal_mode.natural_frequency, "Hz")},
                       {"damping_ratio", value(s.frontal_mode.damping_ratio, "-")},
                       {"model", "M/m = (k + i c w) / (k - m w^2 + i c w)"}};
  J act = J::object();
  for (size_t i = 0; i < s.muscle_names.size() && i < s.activation_rms.size(); ++i)
    act[s.muscle_names[i]] = s.activation_rms[i];
  j["activation_rms"] = act;
  j["fell"] = s.fell;
  j["fall_time"] = {{"value", s.fall_time}, {"unit", "s"}};
  j["fall_reason"] = s.fall_reason;
  if (!s.missing_segments.empty()) {
    j["not_measured"] = s.missing_segments;
    j["note"] =
        "the model has no segment named as listed in not_measured: those segments' "
        "motion is not measured";
  }
  return j;
}

std::vector<std::string> measures_caption(const measures::StandingSummary& s) {
  char buf[256];
  std::vector<std::string> lines;
  // mm: the sway and the margins are millimetres to centimetres.
  std::snprintf(buf, sizeof buf,
                "measures over %.2f-%.2f s: COM excursion (z, relative to the platform) %.1f mm; "
                "margin of stability min %.1f mm; platform z peak %.1f mm, a_z peak %.3f g",
                s.span_start, s.span_end, 1e3 * s.com_excursion, 1e3 * s.margin_of_stability.min,
                1e3 * s.platform_z.peak, s.frame_acceleration_peak);
  lines.push_back(buf);
  std::string t = "transmissibility (RMS a_z / platform's):";
  for (const auto& g : s.segments) {
    std::snprintf(buf, sizeof buf, " %s %.2f", g.name.c_str(), g.transmissibility);
    t += buf;
  }
  if (!s.segments.empty()) lines.push_back(t);
  if (s.fell) {
    std::snprintf(buf, sizeof buf, "fell at t = %.3f s: ", s.fall_time);
    lines.push_back(buf + s.fall_reason);
  } else {
    lines.push_back("did not fall");
  }
  return lines;
}

}  // namespace vibwalk::runner
