// vibwalk-run: the headless runner. See docs/cli.md.
#include <cstdio>
#include <cstring>
#include <iostream>
#include <string>

#include "list_keys.hpp"
#include "run_command.hpp"
#include "snapshot_model.hpp"
#include "vibwalk/model/describe.hpp"
#include "vibwalk/model/loader.hpp"
#include "vibwalk/setup/key_specs.hpp"

namespace {

constexpr const char* kUsage =
    "usage: vibwalk-run SCENARIO.xml --out DIR [--set KEY=VALUE]... [--snapshot T]...\n"
    "                   [--video FPS] [--camera front|side|top|follow] [--snapshot-stamp]\n"
    "                   [--csv-units header|row] [--plots png|svg|none] [--stop-after T]\n"
    "       vibwalk-run --list-keys SCENARIO.xml|MODEL.xml [PATTERN]\n"
    "       vibwalk-run --key-table\n"
    "       vibwalk-run --describe MODEL.xml\n"
    "       vibwalk-run --snapshot-model MODEL.xml --out DIR\n"
    "       vibwalk-run --help\n"
    "\n"
    "  SCENARIO.xml --out DIR\n"
    "                        run the scenario; write DIR/channels.csv, DIR/channels.sto,\n"
    "                        DIR/summary.json (exit 0; 2 bad input, nothing written;\n"
    "                        3 stopped by the divergence guard;\n"
    "                        129/130/131/143 ended by SIGHUP/INT/QUIT/TERM)\n"
    "  --set KEY=VALUE       override a scenario or model value (SI units, angles in deg),\n"
    "                        e.g. platform.amplitude=0.01, solver=velocity_integration,\n"
    "                        muscle.VAS_L.f_max=5000, joint.*.stiffness=800\n"
    "  --snapshot T          also write DIR/snapshot_<T>.png at simulated time T [s]\n"
    "  --video FPS           write DIR/frames/frame_000000.png... and DIR/video.mp4 (ffmpeg),\n"
    "                        each frame stamped with the time and the platform's displacement\n"
    "  --camera front|side|top|follow\n"
    "                        the camera of snapshots and video frames (default front;\n"
    "                        follow: a three-quarter view tracking the centre of mass)\n"
    "  --snapshot-stamp      the time stamp and platform bar on snapshots too\n"
    "  --csv-units header|row\n"
    "                        units in channels.csv: \"com.x [m]\" names, or a second\n"
    "                        line of units (default none: names only)\n"
    "  --plots png|svg|none  DIR/plots.png (default) or plots.svg: the run's key channels\n"
    "                        drawn by gnuplot (a warning when gnuplot is missing)\n"
    "  --stop-after T        stop as if interrupted at simulated time T [s] (for tests)\n"
    "  --list-keys FILE [PATTERN]\n"
    "                        print every --set key of a scenario or model file (those\n"
    "                        matching PATTERN, e.g. 'platform.*') with value and unit;\n"
    "                        keys the controller never reads are marked (inactive: ...)\n"
    "  --key-table           print the key table (unit, range, default, meaning) as the\n"
    "                        markdown of docs/scenario-format.md\n"
    "  --describe MODEL.xml  print the resolved model as JSON on stdout (exit 0);\n"
    "                        on any error: messages on stderr, nothing on stdout, exit 2\n"
    "  --snapshot-model MODEL.xml --out DIR\n"
    "                        write DIR/model.json and PNGs of the standing pose\n"
    "                        (DIR/standing_front.png, DIR/standing_side.png, 1280x720)\n";

int describe(const std::string& path) {
  vibwalk::Diagnostics diag;
  const auto model = vibwalk::load_model(path, diag);
  std::cerr << diag.format();
  if (!model) return 2;
  std::cout << vibwalk::describe_json(*model);
  return 0;
}

}  // namespace

int main(int argc, char** argv) {
  if (argc >= 2 && (std::strcmp(argv[1], "--help") == 0 || std::strcmp(argv[1], "-h") == 0)) {
    std::cout << kUsage;
    return 0;
  }
  if (argc == 3 && std::strcmp(argv[1], "--describe") == 0) return describe(argv[2]);
  if (argc == 5 && std::strcmp(argv[1], "--snapshot-model") == 0 &&
      std::strcmp(argv[3], "--out") == 0)
    return vibwalk::cli::snapshot_model(argv[2], argv[4]);
  if (argc == 2 && std::strcmp(argv[1], "--key-table") == 0) {
    std::cout << vibwalk::setup::key_table_markdown();
    return 0;
  }
  if ((argc == 3 || argc == 4) && std::strcmp(argv[1], "--list-keys") == 0)
    return vibwalk::cli::list_keys(argv[2], argc == 4 ? argv[3] : nullptr);
  if (argc >= 2 && argv[1][0] != '-') return vibwalk::cli::run_command(argc, argv, 1);
  std::cerr << "vibwalk-run: error: unknown arguments\n" << kUsage;
  return 2;
}
