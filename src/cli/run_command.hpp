// `vibwalk-run SCENARIO.xml --out DIR [--set key=value]... [--snapshot T]... [--video FPS]`
// (docs/cli.md).
#pragma once

namespace vibwalk::cli {

/// argv[first] is the scenario file. Returns the exit code.
int run_command(int argc, char** argv, int first);

}  // namespace vibwalk::cli
