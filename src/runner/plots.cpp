#include "vibwalk/runner/plots.hpp"

#include "vibwalk/io/program_path.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <cerrno>
#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <sstream>

namespace vibwalk::runner {

namespace fs = std::filesystem;

const char* to_string(PlotFormat f) {
  switch (f) {
    case PlotFormat::none:
      return "none";
    case PlotFormat::png:
      return "png";
    case PlotFormat::svg:
      return "svg";
  }
  return "?";
}

namespace {

/// A gnuplot single-quoted string (no escapes inside; a quote is doubled).
std::string quoted(const std::string& s) {
  std::string out = "'";
  for (char c : s) out += c == '\'' ? std::string("''") : std::string(1, c);
  return out + "'";
}

// Matplotlib's "tab10": ten categorical colours that stay apart on white and in grey print;
// one per muscle type (the default model has 8, with HAB and HAD 10), cycled beyond.
constexpr const char* kColours[] = {"#1f77b4", "#ff7f0e", "#2ca02c", "#d62728", "#9467bd",
                                    "#8c564b", "#e377c2", "#7f7f7f", "#bcbd22", "#17becf"};
constexpr size_t kColourCount = sizeof kColours / sizeof kColours[0];

struct Trace {
  std::string column;  ///< the header text of its CSV column
  std::string label;   ///< "" : no key entry
  double scale = 1;
  std::string colour;
  int dash = 1;     ///< gnuplot dash type: 1 solid, 2 dashed
  bool y2 = false;  ///< on the right-hand axis
};

struct Panel {
  std::string title, ylabel, y2label;
  std::vector<Trace> traces;
  bool key_outside = false;
  bool key = true;  ///< false: no key (the next panel's key names the same colours)
};

class Columns {
 public:
  explicit Columns(const PlotRequest& r) : r_(r) {}
  const Channel* find(const std::string& name) const {
    for (const Channel& c : r_.channels)
      if (c.name == name) return &c;
    return nullptr;
  }

 private:
  const PlotRequest& r_;
};

/// A panel of named channels with one unit; metres shown as mm when `mm` (sway of a few
/// millimetres reads better in mm than as 0.00x m).
Panel simple_panel(const Columns& cols, const std::string& title,
                   const std::vector<std::string>& names, bool mm) {
  Panel p;
  p.title = title;
  std::string unit;
  size_t k = 0;
  for (const std::string& n : names) {
    const Channel* c = cols.find(n);
    if (!c) continue;
    Trace t;
    t.column = c->name;
    t.label = n;
    t.colour = kColours[k++ % kColourCount];
    if (mm && c->unit == "m") t.scale = 1000;
    p.traces.push_back(t);
    if (unit.empty()) unit = t.scale == 1000 ? "mm" : c->unit;
  }
  p.ylabel = unit.empty() ? "" : "[" + unit + "]";
  return p;
}

/// Forward position (left axis) and height (right axis) of the COM: centimetres of sway
/// beside a metre of height, each on its own scale.
Panel com_panel(const Columns& cols) {
  Panel p = simple_panel(cols, "centre of mass: forward position and height", {"com.x"}, false);
  if (const Channel* y = cols.find("com.y")) {
    Trace t;
    t.column = "com.y";
    t.label = "com.y (right axis)";
    t.colour = kColours[1];
    t.y2 = true;
    p.traces.push_back(t);
    p.y2label = y->unit.empty() ? "" : "[" + y->unit + "]";
  }
  return p;
}

bool has_force(const PlotRequest& r) {
  for (const Channel& c : r.channels)
    if (c.name.size() > 6 && c.name.compare(c.name.size() - 6, 6, ".force") == 0) return true;
  return false;
}

/// Every muscle's `quantity` channel: a colour per muscle type, _L solid, _R dashed.
Panel muscle_panel(const PlotRequest& r, const std::string& title, const std::string& quantity,
                   bool key) {
  Panel p;
  p.title = title + (key ? " (solid _L, dashed _R)" : " (colours: the force panel's key)");
  p.key = key;
  p.key_outside = true;
  std::vector<std::string> types;
  const std::string suffix = "." + quantity;
  std::string unit;
  for (const Channel& c : r.channels) {
    if (c.name.size() <= suffix.size() ||
        c.name.compare(c.name.size() - suffix.size(), suffix.size(), suffix) != 0)
      continue;
    const std::string muscle = c.name.substr(0, c.name.size() - suffix.size());
    const bool right = muscle.size() > 2 && muscle.compare(muscle.size() - 2, 2, "_R") == 0;
    const bool left = muscle.size() > 2 && muscle.compare(muscle.size() - 2, 2, "_L") == 0;
    const std::string type = left || right ? muscle.substr(0, muscle.size() - 2) : muscle;
    auto it = std::find(types.begin(), types.end(), type);
    const size_t index = static_cast<size_t>(it - types.begin());
    const bool first = it == types.end();
    if (first) types.push_back(type);
    Trace t;
    t.column = c.name;
    t.label = first && key ? type : "";
    t.colour = kColours[index % kColourCount];
    t.dash = right ? 2 : 1;
    p.traces.push_back(t);
    if (unit.empty()) unit = c.unit;
  }
  p.ylabel = unit.empty() ? "" : "[" + unit + "]";
  return p;
}

std::vector<Panel> make_panels(const PlotRequest& r) {
  const Columns cols(r);
  if (!cols.find("time")) return {};
  std::vector<Panel> panels = {
      simple_panel(cols, "mediolateral (Z): platform and centre of mass", {"platform.z", "com.z"},
                   true),
      com_panel(cols),
      simple_panel(cols, "vertical ground reaction", {"grf.L.y", "grf.R.y"}, false),
      simple_panel(cols, "lateral ground reaction", {"grf.L.z", "grf.R.z"}, false),
      // One key for both muscle panels, outside the right-hand one (a key inside would hide
      // the traces; one outside the left-hand panel has no room in the layout).
      muscle_panel(r, "activation", "activation", !has_force(r)),
      muscle_panel(r, "force", "force", true),
  };
  panels.erase(
      std::remove_if(panels.begin(), panels.end(), [](const Panel& p) { return p.traces.empty(); }),
      panels.end());
  return panels;
}

/// One line of text split at commas (the CSV holds no quoted cells).
std::vector<std::string> cells(const std::string& line) {
  std::vector<std::string> out;
  size_t start = 0;
  for (;;) {
    const size_t comma = line.find(',', start);
    out.push_back(
        line.substr(start, comma == std::string::npos ? std::string::npos : comma - start));
    if (comma == std::string::npos) return out;
    start = comma + 1;
  }
}

}  // namespace

std::vector<std::string> plotted_channels(const PlotRequest& r) {
  std::vector<std::string> names;
  const auto panels = make_panels(r);
  if (panels.empty()) return names;
  names.push_back("time");
  for (const Panel& p : panels)
    for (const Trace& t : p.traces) names.push_back(t.column);
  return names;
}

std::string plot_data(const PlotRequest& r, const std::string& csv, std::string* error) {
  const std::vector<std::string> names = plotted_channels(r);
  // Where each plotted channel is among the recorded ones (the CSV's columns, in order).
  std::vector<size_t> index;
  for (const std::string& n : names)
    for (size_t i = 0; i < r.channels.size(); ++i)
      if (r.channels[i].name == n) {
        index.push_back(i);
        break;
      }
  std::string out;
  for (size_t k = 0; k < names.size(); ++k) out += (k ? "," : "") + names[k];
  out += '\n';
  size_t pos = 0, line_no = 0;
  const size_t header_lines = r.csv_units == CsvUnits::row ? 2 : 1;  // names (and units)
  // Every k-th row, so that at most kMaxPlotRows reach gnuplot (its time grows with the
  // rows; a panel is about 700 px wide, so 4000 points are still ~6 per pixel column).
  constexpr size_t kMaxPlotRows = 4000;
  const size_t lines = static_cast<size_t>(std::count(csv.begin(), csv.end(), '\n'));
  const size_t rows = lines > header_lines ? lines - header_lines : 0;
  const size_t stride = rows > kMaxPlotRows ? (rows + kMaxPlotRows - 1) / kMaxPlotRows : 1;
  while (pos < csv.size()) {
    size_t end = csv.find('\n', pos);
    if (end == std::string::npos) end = csv.size();
    const std::string line = csv.substr(pos, end - pos);
    pos = end + 1;
    if (++line_no <= header_lines || line.empty()) continue;
    if ((line_no - header_lines - 1) % stride != 0 && pos < csv.size()) continue;  // last kept
    const std::vector<std::string> row = cells(line);
    if (row.size() != r.channels.size()) {
      if (error)
        *error = "channels.csv:" + std::to_string(line_no) + ": expected " +
                 std::to_string(r.channels.size()) + " columns, found " +
                 std::to_string(row.size());
      return "";
    }
    for (size_t k = 0; k < index.size(); ++k) out += (k ? "," : "") + row[index[k]];
    out += '\n';
  }
  return out;
}

std::string plot_script(const PlotRequest& r, const std::string& data) {
  const Columns cols(r);
  const Channel* time = cols.find("time");
  const std::vector<Panel> panels = make_panels(r);
  if (panels.empty()) return "";
  const size_t rows = (panels.size() + 1) / 2;
  // Room at the bottom for the caption: 2.2% of the page per line (11 pt on 1200 px).
  const double bottom = 0.05 + 0.022 * static_cast<double>(r.caption.size());
  std::ostringstream s;
  const bool svg = r.format == PlotFormat::svg;
  s << "# vibwalk: the run's key channels (docs/cli.md \"Plots\"). Redraw: gnuplot plots.gp\n"
    << "if (!exists(\"out\")) out = " << quoted(svg ? "plots.svg" : "plots.png") << "\n";
  // 1600 x 1200: six panels of about 700 x 330 px, readable at 100% on a laptop screen.
  if (svg)
    s << "set terminal svg size 1600,1200 font 'DejaVu Sans,11' noenhanced background '#ffffff'\n";
  else
    s << "set terminal pngcairo size 1600,1200 font 'DejaVu Sans,11' noenhanced\n";
  // The plotted columns inline (a datablock): gnuplot reads a file once per trace, and the
  // run's channels.csv has hundreds of columns (10 MB for 10 s of default.xml: 23 s).
  s << "$data << EOD\n" << data << "EOD\n";
  s << "set output out\n"
    << "set datafile separator comma\n"
    << "set datafile columnheaders\n"
    << "set grid\n"
    << "set xlabel " << quoted("time [" + time->unit + "]") << "\n"
    << "set multiplot layout " << rows << ",2 title " << quoted(r.title)
    << " font ',13' margins 0.06,0.90," << bottom << ",0.93 spacing 0.10,0.09\n";
  for (size_t i = 0; i < r.caption.size(); ++i)
    s << "set label " << 100 + i << " " << quoted(r.caption[i]) << " at screen 0.02, "
      << 0.015 + 0.022 * static_cast<double>(r.caption.size() - 1 - i) << " left\n";
  const std::string source = "$data";
  const std::string t = "(column('time'))";
  for (size_t k = 0; k < panels.size(); ++k) {
    const Panel& p = panels[k];
    s << "set title " << quoted(p.title) << "\n"
      << "set ylabel " << quoted(p.ylabel) << "\n"
      << (!p.key          ? "unset key\n"
          : p.key_outside ? "set key outside right top vertical font ',9'\n"
                          : "set key inside top right font ',10' opaque\n");
    if (p.y2label.empty())
      s << "unset y2tics\nset ytics mirror\nunset y2label\n";
    else
      s << "set ytics nomirror\nset y2tics\nset y2label " << quoted(p.y2label) << "\n";
    s << "plot ";
    for (size_t j = 0; j < p.traces.size(); ++j) {
      const Trace& tr = p.traces[j];
      char scale[32] = "";
      if (tr.scale != 1) std::snprintf(scale, sizeof scale, "*%g", tr.scale);
      s << (j ? ", \\\n     " : "") << source << " using " << t << ":(column(" << quoted(tr.column)
        << ")" << scale << ")" << (tr.y2 ? " axes x1y2" : "") << " with lines lw 1.5 dt " << tr.dash
        << " lc rgb " << quoted(tr.colour) << " "
        << (tr.label.empty() ? "notitle" : "title " + quoted(tr.label));
    }
    s << "\n";
    if (k == 0 && !r.caption.empty())
      for (size_t i = 0; i < r.caption.size(); ++i) s << "unset label " << 100 + i << "\n";
  }
  s << "unset multiplot\n";
  return s.str();
}

namespace {

std::string slurp(const std::string& path) {
  std::ifstream in(path, std::ios::binary);
  return std::string(std::istreambuf_iterator<char>(in), {});
}

}  // namespace

PlotResult write_plots(const PlotRequest& r) {
  PlotResult out;
  const std::string name = r.format == PlotFormat::svg ? "plots.svg" : "plots.png";
  std::string error;
  const std::string csv = slurp(r.dir + "/channels.csv");
  const std::string data = plot_data(r, csv, &error);
  if (data.empty() && !error.empty()) {
    out.message = error;
    return out;
  }
  const std::string script = plot_script(r, data);
  if (script.empty()) {
    out.message = "no plotted channel was recorded (time, com.*, platform.z, grf.*, muscles)";
    return out;
  }
  const char* env_path = std::getenv("PATH");
  const std::string path_list = !r.search_path.empty() ? r.search_path : env_path ? env_path : "";
  const std::string gnuplot = io::find_in_path("gnuplot", path_list);
  if (!write_file_atomically(r.dir + "/plots.gp", script, &error)) {
    out.message = error;
    return out;
  }
  if (gnuplot.empty()) {
    out.message = "gnuplot not found on PATH: " + name +
                  " not drawn (scripts/setup.sh installs gnuplot-nox; the script is plots.gp)";
    return out;
  }
  const std::string part = name + ".part", err_file = r.dir + "/plots.err.part";
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid < 0) {
    out.message = "cannot start gnuplot";
    return out;
  }
  if (pid == 0) {
    // The child: in DIR (the script's file names are relative to it), stdout and stderr to
    // a scratch file, nothing from the terminal.
    if (chdir(r.dir.c_str()) != 0) _exit(126);
    const int fd = ::open("plots.err.part", O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
    const int null = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
    if (fd < 0 || null < 0) _exit(126);
    dup2(null, 0);
    dup2(fd, 1);
    dup2(fd, 2);
    const std::string out_arg = "out='" + part + "'";
    execl(gnuplot.c_str(), "gnuplot", "-e", out_arg.c_str(), "plots.gp",
          static_cast<char*>(nullptr));
    _exit(127);
  }
  int status = 0;
  while (waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  std::string said = slurp(err_file);
  std::error_code ec;
  fs::remove(err_file, ec);
  while (!said.empty() && (said.back() == '\n' || said.back() == ' ')) said.pop_back();
  const fs::path made = fs::path(r.dir) / part;
  const bool ok = WIFEXITED(status) && WEXITSTATUS(status) == 0 && fs::is_regular_file(made, ec) &&
                  fs::file_size(made, ec) > 0;
  if (!ok) {
    fs::remove(made, ec);
    const int code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
    out.message = "gnuplot failed (exit status " + std::to_string(code) + ")" +
                  (said.empty() ? "" : ": " + said.substr(0, 400));
    return out;
  }
  fs::rename(made, fs::path(r.dir) / name, ec);
  if (ec) {
    out.message = name + ": cannot rename from .part: " + ec.message();
    return out;
  }
  out.written = true;
  out.file = name;
  char buf[64];
  std::snprintf(buf, sizeof buf, " by gnuplot in %.2f s", out.seconds);
  out.message = name + " drawn" + buf;
  return out;
}

}  // namespace vibwalk::runner
