// One scenario run, headless: compile the scenario, its model and the overrides
// (model < scenario < --set) into a RunSetup, run it, stream the channels, write the
// summary, snapshots and video frames. `vibwalk-run SCENARIO.xml --out DIR` (docs/cli.md).
#pragma once

#include <functional>
#include <iosfwd>
#include <memory>
#include <optional>
#include <string>
#include <utility>
#include <vector>

#include "vibwalk/model/diagnostics.hpp"
#include "vibwalk/model/model.hpp"
#include "vibwalk/runner/output_files.hpp"
#include "vibwalk/runner/plots.hpp"
#include "vibwalk/setup/run_setup.hpp"
#include "vibwalk/sim/muscle_set.hpp"
#include "vibwalk/sim/sample_observer.hpp"
#include "vibwalk/sim/simulation.hpp"

namespace vibwalk::runner {

/// Exit codes of vibwalk-run.
constexpr int kExitOk = 0;
constexpr int kExitFailed = 1;         ///< outputs could not be written, or the run threw
constexpr int kExitBadInput = 2;       ///< bad scenario, model, --set or arguments
constexpr int kExitDiverged = 3;       ///< stopped by the divergence guard
constexpr int kExitFell = 4;           ///< the body fell (fall.stop, the default)
constexpr int kExitInterrupted = 130;  ///< SIGINT (128 + 2); SIGTERM gives 143

/// The camera of snapshots and video frames (--camera). front, side and top are framed on
/// the body (a video: on its first frame, then fixed); follow is a three-quarter view whose
/// target tracks the centre of mass, smoothed (docs/cli.md "Video frames").
enum class FrameCamera { front, side, top, follow };
const char* to_string(FrameCamera c);
std::optional<FrameCamera> frame_camera_from_string(const std::string& s);

struct RunRequest {
  std::string scenario_path;
  /// Empty: nothing is written (Python's `out=None`); the summary is only returned
  /// (RunResult::summary) and the samples go only to RunHooks::observers.
  std::string out_dir;
  std::vector<std::string> sets;        ///< "key=value", applied in order after the scenario
  std::vector<double> snapshot_times;   ///< [s], besides the scenario's
  double video_fps = 0;                 ///< > 0: frames (and video.mp4) at this rate
  CsvUnits csv_units = CsvUnits::none;  ///< --csv-units (the default CSV has none)
  /// DIR/plots.png or .svg (gnuplot). Off unless asked for: vibwalk-run asks for png by
  /// default; Python runs and optimizer evaluations, which come here too, do not pay for it.
  PlotFormat plots = PlotFormat::none;
  FrameCamera camera = FrameCamera::front;  ///< --camera (snapshots and video frames)
  /// --snapshot-stamp: the time stamp and platform bar on snapshots too (video frames always
  /// have them); off by default, so that snapshots stay as they were.
  bool stamp_snapshots = false;
};

/// What a frame shows (for snapshots and video frames).
struct FrameContext {
  const Model& model;
  const BodyState& state;
  const std::vector<MuscleRecord>& muscles;
  FrameCamera camera = FrameCamera::front;
  bool stamp = false;        ///< draw the time stamp and the platform bar
  double platform_peak = 0;  ///< [m] the largest |platform z| of the run (the bar's scale)
};

/// Draws frames. The runner library knows no GL; vibwalk-run gives an OSMesa one.
class FrameRenderer {
 public:
  virtual ~FrameRenderer() = default;
  virtual bool snapshot(const FrameContext& frame, const std::string& png_path,
                        std::string* error) = 0;
  virtual bool begin_video(const std::string& frames_dir, double fps, std::string* error) = 0;
  virtual bool video_frame(const FrameContext& frame, std::string* error) = 0;
  /// Encodes what was added (when possible); returns what happened, for the summary.
  virtual std::string end_video(const std::string& mp4_path, bool* written) = 0;
};

struct RunHooks {
  /// Polled before every substep; true stops the run as interrupted (SIGINT flag).
  std::function<bool()> should_stop;
  /// Exit code of an interrupted run (128 + signal).
  std::function<int()> interrupt_exit_code;
  FrameRenderer* renderer = nullptr;  ///< nullptr: snapshots and video are skipped (warning)
  std::ostream* progress = nullptr;   ///< progress and the final line (stderr)
  bool progress_is_terminal = false;  ///< live progress line (else one line at the end)
  /// For tests: behave as interrupted once the simulated time reaches it (< 0: never).
  double stop_at = -1;
  /// Get every recorded sample after the channel files do (not owned; Python's columns).
  std::vector<SampleObserver*> observers;
};

enum class RunEnd { finished, interrupted, diverged, failed, fell };
const char* to_string(RunEnd e);

/// Compiles the request's scenario and overrides (setup::compile); every problem goes to
/// `diag` (path:line: error: ...). Nothing is written until this succeeded.
std::shared_ptr<const setup::RunSetup> prepare_run(const RunRequest& request, Diagnostics& diag);

struct RunResult {
  int exit_code = kExitOk;
  RunEnd end = RunEnd::finished;
  std::string message;    ///< guard, fall or failure message
  double fall_time = -1;  ///< [s] first sample that fell (measures), -1: none
  long steps = 0, rows = 0;
  double simulated = 0, wall = 0;
  std::string summary;  ///< the summary.json text (also without an output folder)
};

/// Runs a compiled setup and writes DIR (created if needed).
RunResult execute_run(std::shared_ptr<const setup::RunSetup> setup, const RunRequest& request,
                      const RunHooks& hooks);

/// What a whole run came to, for every front end: vibwalk-run prints `messages` to stderr
/// and returns `exit_code`; Python raises InputError(messages) on kExitBadInput.
struct RunOutcome {
  int exit_code = kExitOk;
  /// The compile's diagnostics (warnings too), or the bad-input / failure message; each
  /// line ends in a newline.
  std::string messages;
  std::optional<RunResult> result;  ///< set once the run started (not for bad input)
};

/// prepare_run + execute_run, every exception turned into its exit code and message.
RunOutcome run_request(const RunRequest& request, const RunHooks& hooks);

/// The last line vibwalk-run prints: "vibwalk-run: finished: 10.000 s simulated in ...".
std::string final_line(const RunRequest& request, const RunResult& result);

/// run_request; messages and the final line to `err`. Returns the exit code.
int run_scenario(const RunRequest& request, const RunHooks& hooks, std::ostream& err);

}  // namespace vibwalk::runner
