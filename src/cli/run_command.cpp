#include "run_command.hpp"

#include <unistd.h>

#include <csignal>
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "vibwalk/frames/offscreen_frames.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/runner/run.hpp"
#include "xml_reader.hpp"

namespace vibwalk::cli {

namespace {

volatile std::sig_atomic_t g_signal = 0;

extern "C" void on_signal(int sig) {
  g_signal = sig;
}

bool parse_seconds(const char* text, double& out) {
  const auto v = xml::parse_number(text);
  if (!v) return false;
  out = *v;
  return true;
}

int usage_error(const std::string& message) {
  std::cerr << "vibwalk-run: error: " << message << "\n(vibwalk-run --help for usage)\n";
  return runner::kExitBadInput;
}

}  // namespace

int run_command(int argc, char** argv, int first) {
  runner::RunRequest request;
  request.scenario_path = argv[first];
  double stop_at = -1;
  request.plots = runner::PlotFormat::png;  // a page of plots by default (docs/cli.md)
  for (int i = first + 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--out" && has_value) {
      request.out_dir = argv[++i];
    } else if (a == "--set" && has_value) {
      const std::string kv = argv[++i];
      // `--set platform.amplitude 0.01`: say what is expected instead of calling 0.01 an
      // unknown argument.
      if (kv.find('=') == std::string::npos && i + 1 < argc && argv[i + 1][0] != '-')
        return usage_error("--set expects KEY=VALUE, got '" + kv + "' '" + argv[i + 1] +
                           "': write --set " + kv + "=" + argv[i + 1]);
      request.sets.push_back(kv);
    } else if (a == "--snapshot" && has_value) {
      double t = 0;
      if (!parse_seconds(argv[++i], t))
        return usage_error("--snapshot needs a time [s], got '" + std::string(argv[i]) + "'");
      request.snapshot_times.push_back(t);
    } else if (a == "--video" && has_value) {
      double fps = 0;
      if (!parse_seconds(argv[++i], fps) || !(fps > 0))
        return usage_error("--video needs a frame rate > 0 [1/s], got '" + std::string(argv[i]) +
                           "'");
      request.video_fps = fps;
    } else if (a == "--csv-units" && has_value) {
      const std::string v = argv[++i];
      if (v == "header")
        request.csv_units = runner::CsvUnits::header;
      else if (v == "row")
        request.csv_units = runner::CsvUnits::row;
      else if (v == "none")
        request.csv_units = runner::CsvUnits::none;
      else
        return usage_error("--csv-units must be header, row or none, got '" + v + "'");
    } else if (a == "--plots" && has_value) {
      const std::string v = argv[++i];
      if (v == "png")
        request.plots = runner::PlotFormat::png;
      else if (v == "svg")
        request.plots = runner::PlotFormat::svg;
      else if (v == "none")
        request.plots = runner::PlotFormat::none;
      else
        return usage_error("--plots must be png, svg or none, got '" + v + "'");
    } else if (a == "--camera" && has_value) {
      const std::string v = argv[++i];
      if (const auto c = runner::frame_camera_from_string(v))
        request.camera = *c;
      else
        return usage_error("--camera must be front, side, top or follow, got '" + v + "'");
    } else if (a == "--snapshot-stamp") {
      request.stamp_snapshots = true;
    } else if (a == "--stop-after" && has_value) {
      if (!parse_seconds(argv[++i], stop_at) || stop_at < 0)
        return usage_error("--stop-after needs a time >= 0 [s], got '" + std::string(argv[i]) +
                           "'");
    } else if (a == "--out" || a == "--set" || a == "--snapshot" || a == "--video" ||
               a == "--stop-after" || a == "--csv-units" || a == "--plots" || a == "--camera") {
      return usage_error(a + " needs a value");
    } else {
      return usage_error("unknown argument '" + a + "'");
    }
  }
  if (request.out_dir.empty()) return usage_error("a run needs --out DIR");

  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  // SIGINT, SIGTERM, SIGHUP and SIGQUIT end the run the same way: consistent files,
  // complete: false, exit 128 + the signal (130, 143, 129, 131).
  for (int sig : {SIGINT, SIGTERM, SIGHUP, SIGQUIT}) sigaction(sig, &sa, nullptr);
  // A file-size limit (ulimit -f) makes write() fail with EFBIG, reported like a full disk
  // (exit 1), instead of killing the run with SIGXFSZ.
  std::signal(SIGXFSZ, SIG_IGN);

  frames::OffscreenFrames frames;
  runner::RunHooks hooks;
  hooks.should_stop = [] { return g_signal != 0; };
  hooks.interrupt_exit_code = [] { return 128 + (g_signal != 0 ? int(g_signal) : SIGINT); };
  hooks.renderer = &frames;
  hooks.progress = &std::cerr;
  hooks.progress_is_terminal = isatty(fileno(stderr)) != 0;
  hooks.stop_at = stop_at;
  return runner::run_scenario(request, hooks, std::cerr);
}

}  // namespace vibwalk::cli
