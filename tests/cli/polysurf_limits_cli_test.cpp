// --time-limit of the polysurf commands: a finite number of seconds in (0, 1e7], anything else
// (nan, inf, negative, 0, 1e308, a word) refused before any work with one line and no output;
// curve and turning stop where they are when the limit passes.
#include <gtest/gtest.h>

#include <chrono>
#include <filesystem>

#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::CliRun;
using testing::example;
using testing::run_cli;
using testing::shell_quoted;
using testing::TempDir;

int lines(const std::string& s) { return static_cast<int>(std::count(s.begin(), s.end(), '\n')); }

TEST(cli_polysurf_limits, AbsurdTimeLimitsAreRefused) {
  TempDir dir;
  const std::string surface = dir.write("s.surf", "domain 0 1 0 1\nheight u^3 + 2*u*v^2 - v^3 + u^2*v + u*v\n");
  const std::string out = dir.path("out.txt"), json = dir.path("g.json");
  const std::string commands[] = {"polysurf curve " + shell_quoted(surface) + " -o " + shell_quoted(out),
                                  "polysurf turning " + shell_quoted(surface) + " -o " + shell_quoted(out),
                                  "polysurf topology " + shell_quoted(surface) + " --json " + shell_quoted(json)};
  for (const std::string& command : commands)
    for (const char* limit : {"nan", "inf", "-inf", "-1", "0", "1e308", "1e7x", "ten"}) {
      const CliRun r = run_cli(dir, command + " --time-limit=" + limit);
      EXPECT_EQ(r.status, 1) << command << " --time-limit " << limit << ": " << r.err;
      EXPECT_EQ(lines(r.err), 1) << r.err;
      EXPECT_NE(r.err.find("--time-limit: '" + std::string(limit) + "' is not a number in (0, 1e+07] seconds"),
                std::string::npos)
          << r.err;
      EXPECT_FALSE(std::filesystem::exists(out));
      EXPECT_FALSE(std::filesystem::exists(json));
    }
}

// P of a degree-20 height and Q of the (4,4) patch take seconds; with a limit of 0.3 s the
// command ends soon after it (the clock is watched every 0.1 s), exit 1, one line, nothing written.
TEST(cli_polysurf_limits, CurveStopsAtTheTimeLimit) {
  TempDir dir;
  const std::string out = dir.path("P.txt"), stats = dir.path("stats.json");
  const std::string degree20 = dir.write(
      "d20.surf", "domain 0 1 0 1\nheight u^11*v^9 + 3*u^12 - 2*v^13*u + u^7*v^8 - 7*u^3*v^2 + v^12*u^3 + u*v\n");
  for (const std::string& run : {"curve " + shell_quoted(degree20), "turning " + shell_quoted(example("bezier44.surf"))}) {
    const auto start = std::chrono::steady_clock::now();
    const CliRun r = run_cli(dir, "polysurf " + run + " -o " + shell_quoted(out) + " --stats " + shell_quoted(stats) +
                                      " --time-limit 0.3");
    const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
    EXPECT_EQ(r.status, 1) << r.err;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("jetridge: time limit of 0.3 s reached during "), std::string::npos) << r.err;
    EXPECT_LT(seconds, 10.0);  // a hang detector, not a timing
    EXPECT_FALSE(std::filesystem::exists(out));
    EXPECT_FALSE(std::filesystem::exists(stats));
    for (const auto& name : dir.entries()) EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
  }
}

TEST(cli_polysurf_limits, GenerousTimeLimitChangesNothing) {
  TempDir dir;
  const std::string surface = dir.write("s.surf", "domain 0 1 0 1\nheight u^3 + 2*u*v^2 - v^3 + u^2*v + u*v\n");
  const std::string a = dir.path("a.txt"), b = dir.path("b.txt");
  ASSERT_EQ(run_cli(dir, "polysurf curve " + shell_quoted(surface) + " -o " + shell_quoted(a)).status, 0);
  const CliRun r = run_cli(dir, "polysurf curve " + shell_quoted(surface) + " -o " + shell_quoted(b) + " --time-limit 1e7");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(testing::read_file(a), testing::read_file(b));
}

}  // namespace
}  // namespace jetridge
