// generate under a memory limit: a mesh too large for it is refused up front with one line
// saying how much it needs, instead of a bare std::bad_alloc.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

TEST(cli_memory, GenerateTooLargeForTheLimitIsRefused) {
  testing::TempDir dir;
  const std::string out = dir.path("m.off");
  for (const std::string what : {"torus --vertices 100000000", "torus --vertices 20000000", "bezier -n 19999",
                                 "ellipsoid --vertices 100000000", "blend --vertices 1000000"}) {
    // 1 GB of address space.
    const testing::CliRun r = testing::run_cli(
        dir, "--version >/dev/null && bash -c \"ulimit -v 1000000; exec '" + std::string(JETRIDGE_CLI) +
                 "' generate " + what + " -o " + testing::shell_quoted(out) + "\"");
    EXPECT_EQ(r.status, 1) << what << ": " << r.err;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
    EXPECT_NE(r.err.find("GB of memory, more than the"), std::string::npos) << what << ": " << r.err;
    EXPECT_FALSE(std::filesystem::exists(out));
  }
}

}  // namespace
}  // namespace jetridge
