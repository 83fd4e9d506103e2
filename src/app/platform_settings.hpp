// The "Platform" panel's state; the session turns it into platform.* keys (overrides).
#pragma once

#include <string>

namespace vibwalk::app {

/// sine: the panel's amplitude, frequency and phase; csv: rows time,z from a file;
/// scenario: the motion the opened scenario describes (e.g. a sum of sines).
enum class Waveform { sine, csv, scenario };

struct PlatformSettings {
  bool on = false;
  Waveform waveform = Waveform::sine;
  double amplitude_mm = 20;       ///< [mm] (shown in mm, SI inside)
  double frequency_hz = 1.5;      ///< [Hz]
  double phase_deg = 0;           ///< [deg]
  double roll_amplitude_deg = 0;  ///< [deg] roll about +X, same frequency
  double roll_phase_deg = 0;      ///< [deg]
  std::string csv_path;           ///< waveform csv: rows time,z [s, m]

  bool operator==(const PlatformSettings& o) const;
  bool operator!=(const PlatformSettings& o) const { return !(*this == o); }
};

}  // namespace vibwalk::app
