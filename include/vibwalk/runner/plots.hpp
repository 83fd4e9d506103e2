// DIR/plots.png (or plots.svg): one page of a run's key channels, drawn by gnuplot from the
// channels.csv the run wrote (docs/cli.md "Plots"). The script, with the plotted columns
// inline, is kept as DIR/plots.gp: `cd DIR && gnuplot plots.gp` draws the page again.
#pragma once

#include <string>
#include <vector>

#include "vibwalk/runner/output_files.hpp"
#include "vibwalk/sim/channels.hpp"

namespace vibwalk::runner {

enum class PlotFormat { none, png, svg };
const char* to_string(PlotFormat f);

struct PlotRequest {
  std::string dir;  ///< the run's folder (channels.csv is in it)
  PlotFormat format = PlotFormat::png;
  std::vector<Channel> channels;  ///< the columns of channels.csv, in order
  CsvUnits csv_units = CsvUnits::none;
  std::string title;                 ///< the page's title line
  std::vector<std::string> caption;  ///< lines under the panels (the measures)
  /// Where to look for gnuplot (a PATH-like list); empty: the environment's PATH.
  std::string search_path;
};

struct PlotResult {
  bool written = false;
  std::string file;     ///< "plots.png" when written
  std::string message;  ///< what happened (gnuplot missing, failed, written)
  double seconds = 0;   ///< wall time of gnuplot
};

/// The channels the page draws (time first), among those recorded; empty: nothing to draw.
std::vector<std::string> plotted_channels(const PlotRequest& request);
/// The plotted columns of channels.csv's text `csv` (its header as --csv-units wrote it),
/// as CSV with a header of plain names. "" and `error` when a row has the wrong width.
std::string plot_data(const PlotRequest& request, const std::string& csv, std::string* error);
/// The gnuplot script with `data` (plot_data) inline, so that it redraws on its own. Panels
/// whose channels were not recorded are left out; "" when none of them was.
std::string plot_script(const PlotRequest& request, const std::string& data = "");
/// Writes DIR/plots.gp and runs gnuplot in DIR into plots.<ext>.part, renamed when gnuplot
/// succeeded. Never throws; a missing gnuplot is a message, not an error.
PlotResult write_plots(const PlotRequest& request);

}  // namespace vibwalk::runner
