// The study measures of a run (issue 8, docs/posture-control.md "Measures") as JSON for
// summary.json's "measures" object, every value with its unit.
#pragma once

#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "vibwalk/sim/measures/standing_measures.hpp"

namespace vibwalk::runner {

nlohmann::ordered_json measures_json(const measures::StandingSummary& s);
/// Two or three lines of the study's values for the caption of plots.png: COM excursion,
/// margin of stability, platform peak, transmissibility per segment, fall.
std::vector<std::string> measures_caption(const measures::StandingSummary& s);

}  // namespace vibwalk::runner
