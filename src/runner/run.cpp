#include "vibwalk/runner/run.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <filesystem>
#include <iostream>
#include <limits>
#include <map>
#include <memory>
#include <set>
#include <stdexcept>

#include "measures_json.hpp"
#include "progress.hpp"
#include "run_limits.hpp"
#include "summary.hpp"
#include "vibwalk/runner/output_dir.hpp"
#include "vibwalk/runner/output_files.hpp"
#include "vibwalk/runner/plots.hpp"
#include "vibwalk/setup/run.hpp"
#include "vibwalk/sim/sample_observer.hpp"
#include "walking_json.hpp"
#include "xml_reader.hpp"

namespace vibwalk::runner {

const char* to_string(RunEnd e) {
  switch (e) {
    case RunEnd::finished:
      return "finished";
    case RunEnd::interrupted:
      return "interrupted";
    case RunEnd::diverged:
      return "diverged";
    case RunEnd::failed:
      return "failed";
    case RunEnd::fell:
      return "fell";
  }
  return "?";
}

const char* to_string(FrameCamera c) {
  switch (c) {
    case FrameCamera::front:
      return "front";
    case FrameCamera::side:
      return "side";
    case FrameCamera::top:
      return "top";
    case FrameCamera::follow:
      return "follow";
  }
  return "front";
}

std::optional<FrameCamera> frame_camera_from_string(const std::string& s) {
  for (FrameCamera c :
       {FrameCamera::front, FrameCamera::side, FrameCamera::top, FrameCamera::follow})
    if (s == to_string(c)) return c;
  return std::nullopt;
}

namespace {

/// The largest |z| of the platform's prescribed motion over the run (at most 20001 samples
/// of the substep grid): the scale of the frames' platform bar.
double platform_peak(const setup::RunSetup& setup) {
  const long n = std::min<long>(setup.total_steps, 20000);
  double peak = 0;
  for (long i = 0; i <= n; ++i) {
    const double t = n > 0 ? setup.duration() * static_cast<double>(i) / n : 0.0;
    const double z = setup.options.platform_motion.at(t).z;
    if (std::isfinite(z)) peak = std::max(peak, std::fabs(z));
  }
  return peak;
}

/// Writes every recorded sample to the channel files.
class FileWriter : public SampleObserver {
 public:
  explicit FileWriter(OutputFiles& files) : files_(files) {}
  void on_sample(const Sample& s) override { ok_ = files_.write_row(s.row) && ok_; }
  bool ok() const { return ok_; }

 private:
  OutputFiles& files_;
  bool ok_ = true;
};

/// Without an output folder: the channels' min, max and final value for the summary.
class StatsKeeper : public SampleObserver {
 public:
  explicit StatsKeeper(size_t channels) : stats_(channels) {}
  void on_sample(const Sample& s) override { add_to_stats(stats_, s.row, rows_++); }
  long rows() const { return rows_; }
  const std::vector<ChannelStats>& stats() const { return stats_; }

 private:
  std::vector<ChannelStats> stats_;
  long rows_ = 0;
};

}  // namespace

std::shared_ptr<const setup::RunSetup> prepare_run(const RunRequest& request, Diagnostics& diag) {
  if (!check_request_text(request, diag)) return nullptr;
  setup::SetupRequest sr;
  sr.path = request.scenario_path;
  for (const std::string& a : request.sets) {
    std::string problem;
    if (const auto o = setup::parse_assignment(a, &problem))
      sr.overrides.push_back(*o);
    else
      diag.error("--set", 0, problem);
  }
  if (diag.has_errors()) return nullptr;
  sr.snapshot_times = request.snapshot_times;
  auto setup = setup::compile(sr, diag);
  if (setup && request.video_fps > 0)
    if (const std::string p = check_video_fps(request.video_fps, setup->substep); !p.empty()) {
      diag.error("--video", 0, p);
      return nullptr;
    }
  return setup;
}

RunResult execute_run(std::shared_ptr<const setup::RunSetup> setup, const RunRequest& request,
                      const RunHooks& hooks) {
  RunResult r;
  std::unique_ptr<setup::Run> run;
  try {
    run = std::make_unique<setup::Run>(setup);
  } catch (const setup::BuildError& e) {
    r.exit_code = kExitBadInput;
    r.end = RunEnd::failed;
    r.message = e.what();
    return r;
  }
  Simulation* sim = &run->simulation();
  const MuscleSet& muscles = run->muscles();
  const RecordChannels& channels = run->channels();

  const std::string dir = request.out_dir;
  const bool write = !dir.empty();  // else nothing is written (Python's out=None)
  OutputLock lock;                  // held until summary.json is written
  std::string error;
  if (write && !prepare_output_dir(dir, lock, &error)) {
    r.exit_code = kExitBadInput;
    r.end = RunEnd::failed;
    r.message = error;
    return r;
  }
  OutputFiles files;
  ChannelFileOptions file_options;
  file_options.csv_units = request.csv_units;
  file_options.sto_name = storage_name(setup->scenario.name);
  if (write && !files.open(dir, channels.selected(), &error, file_options)) {
    r.exit_code = kExitFailed;
    r.end = RunEnd::failed;
    r.message = error;
    return r;
  }
  FileWriter writer(files);
  StatsKeeper kept(channels.selected().size());
  run->add_observer(write ? static_cast<SampleObserver*>(&writer) : &kept);
  for (SampleObserver* o : hooks.observers) run->add_observer(o);
  std::vector<std::string> warnings = setup->warnings;
  std::vector<std::string> snapshots_written;

  // Frames: snapshots at the substep nearest each time; video frame k at substep
  // round(k / (fps h)).
  const double h = setup->substep;
  std::vector<std::pair<long, double>> snaps;
  for (double t : setup->snapshot_times) snaps.emplace_back(std::lround(t / h), t);
  size_t next_snap = 0;
  FrameRenderer* renderer = hooks.renderer;
  bool video = request.video_fps > 0;
  long next_frame = 0;
  bool renderer_failed = false;
  auto frame_warning = [&](const std::string& what) {
    warnings.push_back(what);
    if (hooks.progress) *hooks.progress << "vibwalk-run: warning: " << what << "\n";
  };
  if (!write) {  // no folder, no frames: nothing to warn about
    snaps.clear();
    video = false;
  } else if ((!snaps.empty() || video) && !renderer) {
    frame_warning("no off-screen renderer: snapshots and video frames are not written");
    snaps.clear();
    video = false;
  }
  if (video) {
    if (!renderer->begin_video(dir + "/frames", request.video_fps, &error)) {
      frame_warning("video: " + error);
      video = false;
    }
  }
  const double peak = (!snaps.empty() || video) ? platform_peak(*setup) : 0.0;
  auto frames_due = [&](long step) {
    FrameContext ctx{
        sim->model(), sim->state(), muscles.records(), request.camera, request.stamp_snapshots,
        peak};
    while (next_snap < snaps.size() && snaps[next_snap].first <= step) {
      const std::string name = setup::snapshot_name(snaps[next_snap].second);
      if (!renderer_failed) {
        if (renderer->snapshot(ctx, dir + "/" + name, &error)) {
          snapshots_written.push_back(name);
        } else {
          frame_warning("snapshot " + name + ": " + error);
          renderer_failed = true;
        }
      }
      ++next_snap;
    }
    ctx.stamp = true;  // video frames always carry the stamp
    if (video && !renderer_failed) {
      const double per_frame = 1.0 / (request.video_fps * h);
      // Bounded: at most one frame per substep (check_video_fps), and the stop flag.
      while (std::lround(static_cast<double>(next_frame) * per_frame) <= step &&
             !(hooks.should_stop && hooks.should_stop())) {
        if (!renderer->video_frame(ctx, &error)) {
          frame_warning("video frame: " + error);
          video = false;
          break;
        }
        ++next_frame;
      }
    }
  };

  Progress progress(hooks.progress, hooks.progress_is_terminal, setup->duration());
  // A sample with a non-finite value is never written: the run stops as the guard would.
  auto non_finite_stop = [&] {
    r.end = RunEnd::diverged;
    r.message = "stopped by the divergence guard at t = " + xml::format_number(sim->time()) +
                " s: channel " + run->non_finite() + " is not finite";
  };
  run->begin();
  const bool first_row = run->non_finite().empty();
  if (first_row)
    frames_due(0);
  else
    non_finite_stop();
  for (long step = 1; first_row && step <= setup->total_steps; ++step) {
    if ((hooks.should_stop && hooks.should_stop()) ||
        (hooks.stop_at >= 0 && sim->time() >= hooks.stop_at - 0.5 * h)) {
      r.end = RunEnd::interrupted;
      r.message = "interrupted at t = " + xml::format_number(sim->time()) + " s";
      break;
    }
    try {
      if (!run->step()) {
        if (!run->non_finite().empty()) {
          non_finite_stop();
          break;
        }
        r.end = RunEnd::diverged;
        r.message = "stopped by the divergence guard at " + sim->stop_message();
        break;
      }
    } catch (const std::exception& e) {
      r.end = RunEnd::failed;
      r.message = "t = " + xml::format_number(sim->time()) + " s: " + e.what();
      break;
    }
    frames_due(step);
    progress.update(sim->time());
    if (run->fell() && setup->scenario.fall.stop) {
      r.end = RunEnd::fell;
      r.message = run->fall_message();
      break;
    }
  }
  r.wall = progress.wall();
  progress.clear();
  r.steps = sim->steps();
  r.simulated = sim->time();
  r.rows = write ? files.rows() : kept.rows();
  if (write && !writer.ok() && r.end == RunEnd::finished) {
    r.end = RunEnd::failed;
    r.message = dir + ": error: writing the channel files failed";
  }
  if (write && !files.finish(&error)) {
    r.end = RunEnd::failed;
    r.message = error;
  }

  nlohmann::ordered_json outputs;
  outputs["csv"] = write ? nlohmann::ordered_json("channels.csv") : nlohmann::ordered_json();
  outputs["sto"] = write ? nlohmann::ordered_json("channels.sto") : nlohmann::ordered_json();
  outputs["snapshots"] = snapshots_written;
  if (write && request.video_fps > 0 && renderer && !renderer_failed) {
    bool written = false;
    const std::string what = renderer->end_video(dir + "/video.mp4", &written);
    outputs["frames"] = "frames";
    outputs["video"] = written ? nlohmann::ordered_json("video.mp4") : nlohmann::ordered_json();
    outputs["video_message"] = what;
    // On stderr too (docs/cli.md): without ffmpeg the frames are all a run leaves.
    if (!written) frame_warning("video: " + what);
  }

  switch (r.end) {
    case RunEnd::finished:
      r.exit_code = kExitOk;
      break;
    case RunEnd::interrupted:
      r.exit_code = hooks.interrupt_exit_code ? hooks.interrupt_exit_code() : kExitInterrupted;
      break;
    case RunEnd::diverged:
      r.exit_code = kExitDiverged;
      break;
    case RunEnd::failed:
      r.exit_code = kExitFailed;
      break;
    case RunEnd::fell:
      r.exit_code = kExitFell;
      break;
  }
  nlohmann::ordered_json measures_out;
  double steps_until = std::numeric_limits<double>::infinity();
  if (run->measures()) {
    const measures::StandingSummary s = run->measures()->summary();
    measures_out = measures_json(s);
    // A fall's stumbling steps stay out of measures.walking: the steps up to the standing
    // span's end, where the XcoM was last inside the base of support (walking_measures.hpp).
    if (s.fell) steps_until = s.span_end;
  }
  // measures.walking once the body has taken a step (heel strikes of both feet).
  if (run->walking_measures()) {
    if (run->walking_measures()->summary().steps > 0)
      measures_out["walking"] = walking_json(run->walking_measures()->summary(steps_until));
  }
  if (write && request.plots != PlotFormat::none) {
    // Drawn from the channels.csv just written (none when writing it failed).
    PlotResult p;
    std::error_code ec;
    if (std::filesystem::is_regular_file(dir + "/channels.csv", ec)) {
      PlotRequest pr;
      pr.dir = dir;
      pr.format = request.plots;
      pr.channels = channels.selected();
      pr.csv_units = request.csv_units;
      char line[160];
      std::snprintf(line, sizeof line, ": %s, %.3f s simulated", to_string(r.end), r.simulated);
      pr.title = (setup->scenario.name.empty() ? std::string("run") : setup->scenario.name) + " (" +
                 std::filesystem::path(setup->scenario.path).filename().string() + ")" + line;
      if (run->measures()) pr.caption = measures_caption(run->measures()->summary());
      p = write_plots(pr);
    } else {
      p.message = "no channels.csv to plot";
    }
    outputs["plots"] = p.written ? nlohmann::ordered_json(p.file) : nlohmann::ordered_json();
    outputs["plots_message"] = p.message;
    outputs["plots_seconds"] = p.seconds;
    if (!p.written) frame_warning("plots: " + p.message);
  }
  if (run->fell()) r.fall_time = run->measures()->summary_fall_time();
  std::vector<std::pair<std::string, std::string>> inputs;
  for (const std::string& f : setup->input_files) inputs.emplace_back(f, fnv1a64_file(f));
  SummaryInput in{*setup,
                  inputs,
                  request,
                  r,
                  channels.selected(),
                  write ? files.stats() : kept.stats(),
                  warnings,
                  outputs,
                  run->measures() ? &measures_out : nullptr};
  r.summary = summary_json(in);
  if (write && !write_file_atomically(dir + "/summary.json", r.summary, &error)) {
    r.end = RunEnd::failed;
    r.exit_code = kExitFailed;
    r.message = error;
  }
  return r;
}

RunOutcome run_request(const RunRequest& request, const RunHooks& hooks) {
  RunOutcome out;
  Diagnostics diag;
  auto setup = prepare_run(request, diag);
  out.messages = diag.format();
  if (!setup) {
    out.exit_code = kExitBadInput;
    return out;
  }
  try {
    out.result = execute_run(setup, request, hooks);
  } catch (const std::exception& e) {
    // Last defence: a value no check caught made a constructor throw (std::invalid_argument
    // from the muscle or controller set-up: bad input). Nothing half-written stays: the
    // .part files are removed as they unwind.
    const bool bad_input = dynamic_cast<const std::invalid_argument*>(&e) != nullptr;
    out.messages += request.scenario_path + ": error: " + e.what() + "\n";
    out.exit_code = bad_input ? kExitBadInput : kExitFailed;
    out.result.reset();
    return out;
  }
  out.exit_code = out.result->exit_code;
  if (out.exit_code == kExitBadInput) {
    out.messages += out.result->message + "\n";
    out.result.reset();
  }
  return out;
}

std::string final_line(const RunRequest& request, const RunResult& r) {
  char line[256];
  std::snprintf(line, sizeof line,
                "%.3f s simulated in %.2f s (real-time factor %.3g), %ld steps, %ld rows",
                r.simulated, r.wall, r.wall > 0 ? r.simulated / r.wall : 0.0, r.steps, r.rows);
  std::string s = std::string("vibwalk-run: ") + to_string(r.end) + ": " + line;
  if (!r.message.empty()) s += "; " + r.message;
  return s + " -> " + request.out_dir + "\n";
}

int run_scenario(const RunRequest& request, const RunHooks& hooks, std::ostream& err) {
  const RunOutcome out = run_request(request, hooks);
  err << out.messages;
  if (out.result) err << final_line(request, *out.result);
  return out.exit_code;
}

}  // namespace vibwalk::runner
