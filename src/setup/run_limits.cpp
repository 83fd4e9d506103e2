#include "vibwalk/setup/run_limits.hpp"

#include <cmath>

#include "xml_reader.hpp"

namespace vibwalk::setup {

using xml::format_number;

std::string check_step_count(double duration, double substep) {
  const double steps = duration / substep;
  if (std::isfinite(steps) && steps <= kMaxSubsteps) return "";
  return "duration " + format_number(duration) + " s at a substep of " + format_number(substep) +
         " s is " + format_number(steps) + " substeps, more than a run can count (" +
         format_number(kMaxSubsteps) + ")";
}

std::string check_record_rate(double rate, double substep) {
  const double per_sample = 1.0 / (rate * substep);
  if (std::isfinite(per_sample) && per_sample <= kMaxSubsteps) return "";
  return "record rate " + format_number(rate) + " Hz is less than one sample in " +
         format_number(kMaxSubsteps) + " substeps";
}

}  // namespace vibwalk::setup
