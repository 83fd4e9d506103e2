// Running vibwalk-run from a test: exit code, stdout and stderr (VIBWALK_RUN is the
// program's path, set by CMake).
#pragma once

#include <gtest/gtest.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cstdlib>
#include <string>

#include "scenario_files.hpp"

namespace vibwalk::test {

struct CliResult {
  int code = -1;
  std::string out, err;
};

/// `prefix` goes before the program (e.g. "ulimit -f 100; "); /bin/sh runs the line.
inline CliResult run_cli(const std::string& args, const std::string& prefix = "") {
  const std::string dir = ::testing::TempDir();
  // Per test and process: ctest -j runs the tests of a file at the same time.
  const std::string tag =
      std::string(::testing::UnitTest::GetInstance()->current_test_info()->name()) + "_" +
      std::to_string(getpid());
  const std::string out = dir + "/run_cli_" + tag + ".out", err = dir + "/run_cli_" + tag + ".err";
  const std::string cmd = prefix + std::string(VIBWALK_RUN) + " " + args + " >" + out + " 2>" + err;
  const int status = std::system(cmd.c_str());
  CliResult r;
  r.code = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = slurp(out);
  r.err = slurp(err);
  return r;
}

/// A scenario file on the default model in a fresh folder named `name`.
inline std::string cli_scenario(const std::string& name, const std::string& simulation,
                                const std::string& body) {
  const std::string dir = temp_dir(name);
  return write_file(dir + "/s.xml", scenario_xml(simulation, body));
}

}  // namespace vibwalk::test
