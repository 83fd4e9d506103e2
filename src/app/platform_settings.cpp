#include "platform_settings.hpp"

namespace vibwalk::app {

bool PlatformSettings::operator==(const PlatformSettings& o) const {
  return on == o.on && waveform == o.waveform && amplitude_mm == o.amplitude_mm &&
         frequency_hz == o.frequency_hz && phase_deg == o.phase_deg &&
         roll_amplitude_deg == o.roll_amplitude_deg && roll_phase_deg == o.roll_phase_deg &&
         csv_path == o.csv_path;
}

}  // namespace vibwalk::app
