// Running the jetridge CLI from a test: both streams captured, the exit status decoded.
#pragma once

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>
#include <string>

#include "io/temp_dir.hpp"

namespace jetridge::testing {

struct CliRun {
  int status = -1;  // the exit status, -1 if the process did not exit normally
  std::string out, err;
};

// The CLI under test: the build's, or $JETRIDGE_TEST_CLI (to check that a test fails on another build).
inline std::string cli_path() {
  const char* other = std::getenv("JETRIDGE_TEST_CLI");
  return other && *other ? other : JETRIDGE_CLI;
}

// Runs the CLI with `args` (paths already quoted) in a shell.
inline CliRun run_cli(const TempDir& dir, const std::string& args) {
  const std::string out = dir.path("stdout.txt"), err = dir.path("stderr.txt");
  const std::string command = "'" + cli_path() + "' " + args + " >'" + out + "' 2>'" + err + "'";
  const int status = std::system(command.c_str());
  CliRun r;
  r.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  r.out = read_file(out);
  r.err = read_file(err);
  std::filesystem::remove(out);
  std::filesystem::remove(err);
  return r;
}

inline std::string shell_quoted(const std::string& s) { return "'" + s + "'"; }

// A file of examples/ in the source tree.
inline std::string example(const char* name) { return std::string(JETRIDGE_SOURCE_DIR) + "/examples/" + name; }

}  // namespace jetridge::testing
