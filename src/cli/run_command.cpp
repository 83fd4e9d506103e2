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
#include "vibwalk/setup/parameters.hpp"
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
  for (int i = first + 1; i < argc; ++i) {
    const std::string a = argv[i];
    const bool has_value = i + 1 < argc;
    if (a == "--out" && has_value) {
      request.out_dir = argv[++i];
    } else if (a == "--set" && has_value) {
      request.sets.push_back(argv[++i]);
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
    } else if (a == "--stop-after" && has_value) {
      if (!parse_seconds(argv[++i], stop_at) || stop_at < 0)
        return usage_error("--stop-after needs a time >= 0 [s], got '" + std::string(argv[i]) +
                           "'");
    } else if (a == "--out" || a == "--set" || a == "--snapshot" || a == "--video" ||
               a == "--stop-after") {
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

int list_keys(const char* scenario_path) {
  Diagnostics diag;
  runner::RunRequest request;
  request.scenario_path = scenario_path;
  auto run = runner::prepare_run(request, diag);
  std::cerr << diag.format();
  if (!run) return runner::kExitBadInput;
  Model model = *run->model;  // the table edits what it lists: a private copy
  setup::Scenario scenario = run->scenario;
  setup::ParameterTable table(model, scenario);
  for (const auto& p : table.all())
    std::cout << p.key << " = " << p.get() << (p.unit.empty() ? "" : " [" + p.unit + "]") << "\n";
  return 0;
}

}  // namespace vibwalk::cli
