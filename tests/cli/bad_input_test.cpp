// The CLI on bad input: `jetridge curvature BAD -o OUT.csv` exits non-zero,
// prints exactly one line "jetridge: <path>: <problem>" on stderr, and
// leaves no OUT.csv.
#include <gtest/gtest.h>

#include <sys/wait.h>

#include <chrono>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <sstream>

#include "io/bad_inputs.hpp"
#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::BadInput;
using testing::TempDir;
using testing::CliRun;
using testing::shell_quoted;
using testing::run_cli;

class cli_bad_input : public ::testing::TestWithParam<BadInput> {};

TEST_P(cli_bad_input, FailsWithOneLineAndNoOutput) {
  const BadInput& bad = GetParam();
  TempDir dir;
  const std::string input = dir.path(bad.filename);
  if (bad.kind == BadInput::directory) std::filesystem::create_directory(input);
  if (bad.kind == BadInput::file) dir.write(bad.filename, bad.bytes);
  const std::string output = dir.path("OUT.csv");

  const CliRun r = run_cli(dir, "curvature " + shell_quoted(input) + " -o " + shell_quoted(output));
  EXPECT_NE(r.status, 0);
  ASSERT_FALSE(r.err.empty());
  EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not exactly one line: " << r.err;
  EXPECT_EQ(r.err.rfind("jetridge: " + input + ": ", 0), 0u) << r.err;
  EXPECT_GT(r.err.size(), std::string("jetridge: " + input + ": \n").size()) << r.err;
  EXPECT_NE(r.err.find(bad.word), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(output));
  // Nothing else was left next to the output either (no temporary).
  for (const auto& name : dir.entries()) EXPECT_EQ(name, bad.filename);
}

INSTANTIATE_TEST_SUITE_P(Catalogue, cli_bad_input, ::testing::ValuesIn(testing::bad_inputs()),
                         [](const auto& info) { return info.param.name; });

// A 7x7 grid on the paraboloid z = (x^2 + y^2) / 2, plus one vertex in no face.
std::string grid_with_isolated_vertex() {
  const int n = 7;
  std::ostringstream off;
  off << "OFF\n" << n * n + 1 << ' ' << 2 * (n - 1) * (n - 1) << " 0\n";
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const double x = 0.1 * (i - 3), y = 0.1 * (j - 3);
      off << x << ' ' << y << ' ' << 0.5 * (x * x + y * y) << '\n';
    }
  off << "0 0 5\n";  // the isolated vertex, index n * n
  for (int j = 0; j + 1 < n; ++j)
    for (int i = 0; i + 1 < n; ++i) {
      const int a = j * n + i, b = a + 1, c = a + n, d = c + 1;
      off << "3 " << a << ' ' << b << ' ' << d << "\n3 " << a << ' ' << d << ' ' << c << '\n';
    }
  return off.str();
}

std::vector<std::vector<std::string>> csv_rows(const std::string& text) {
  std::vector<std::vector<std::string>> rows;
  std::istringstream lines(text);
  for (std::string line; std::getline(lines, line);) {
    std::vector<std::string> cells;
    std::istringstream cols(line);
    for (std::string cell; std::getline(cols, cell, ',');) cells.push_back(cell);
    rows.push_back(cells);
  }
  return rows;
}

TEST(cli_bad_input, IsolatedVertexRefusedWithoutLenient) {
  TempDir dir;
  const std::string input = dir.write("grid.off", grid_with_isolated_vertex());
  const CliRun r = run_cli(dir, "curvature " + shell_quoted(input) + " -o " + shell_quoted(dir.path("OUT.csv")));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("isolated"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("vertex 49"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path("OUT.csv")));
}

TEST(cli_bad_input, LenientAcceptsIsolatedVertexAndFlagsIt) {
  TempDir dir;
  const std::string input = dir.write("grid.off", grid_with_isolated_vertex());
  const std::string output = dir.path("OUT.csv");
  const CliRun r = run_cli(dir, "curvature " + shell_quoted(input) + " -o " + shell_quoted(output) + " --lenient --quiet");
  ASSERT_EQ(r.status, 0) << r.err;
  const auto rows = csv_rows(testing::read_file(output));
  ASSERT_EQ(rows.size(), 1u + 50u);
  ASSERT_EQ(rows[0].back(), "flags");
  constexpr unsigned long isolated = 1u << 4;
  const auto& last = rows.back();  // the isolated vertex, in input order
  ASSERT_EQ(last.size(), 27u);
  EXPECT_EQ(last[2], "5");
  EXPECT_NE(std::stoul(last[26]) & isolated, 0u) << "flags " << last[26];
  EXPECT_EQ(last[6], "nan");  // no curvature without a neighbourhood
  // The centre vertex of the grid is an ordinary one: not flagged isolated,
  // and its curvature is the paraboloid's (|k| = 1 at the apex).
  const auto& centre = rows[1 + 24];
  EXPECT_EQ(std::stoul(centre[26]) & isolated, 0u);
  EXPECT_NEAR(std::fabs(std::stod(centre[6])), 1.0, 0.05);
}

}  // namespace
}  // namespace jetridge

namespace jetridge {
namespace {

// PLY versions that made OpenMesh's reader spin forever: refused at once by
// curvature and ridges (run under timeout(1), so that a regression fails
// instead of hanging the suite; the bound is a hang detector, not a timing).
TEST(cli_bad_input, PlyVersionsEndAtOnceWithOneLine) {
  for (const std::string version : {std::string("x"), std::string("1e999"), std::string("/1.0"),
                                    std::string("1\0.0", 4), std::string("nan")}) {
    TempDir dir;
    const std::string input = dir.write("v.ply", testing::ply_version(version) + "0 0 0\n1 0 0\n0 1 0\n");
    for (const char* command : {"curvature", "ridges"}) {
      const std::string out = std::string(command) == "ridges" ? "OUT.vtk" : "OUT.csv";
      const auto start = std::chrono::steady_clock::now();
      const CliRun r = testing::run_cli(dir, std::string("--version >/dev/null && timeout 20 '") + JETRIDGE_CLI + "' " +
                                                 command + " " + shell_quoted(input) + " -o " +
                                                 shell_quoted(dir.path(out)));
      const double seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
      EXPECT_EQ(r.status, 1) << command << " on version '" << version << "': " << r.err;
      EXPECT_LT(seconds, 5.0) << command << " on version '" << version << "'";
      EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << r.err;
      EXPECT_NE(r.err.find("version"), std::string::npos) << r.err;
      EXPECT_FALSE(std::filesystem::exists(dir.path(out)));
    }
  }
}

}  // namespace
}  // namespace jetridge
