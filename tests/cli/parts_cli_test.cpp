// `--parts K`: the per-vertex files and the ridge polylines of 7 and 64 parts are
// byte for byte those of one part (cmp on the files), for curvature and ridges.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::CliRun;
using testing::read_file;
using testing::run_cli;
using testing::shell_quoted;
using testing::TempDir;

TEST(CliParts, CurvatureAndRidgesFilesAreIdenticalForAnyNumberOfParts) {
  TempDir dir;
  const std::string bezier = dir.path("bezier.off"), ellipsoid = dir.path("ellipsoid.off");
  ASSERT_EQ(run_cli(dir, "generate bezier -n 100 -o " + shell_quoted(bezier)).status, 0);
  ASSERT_EQ(run_cli(dir, "generate ellipsoid --frequency 24 -o " + shell_quoted(ellipsoid)).status, 0);
  for (const std::string& mesh : {bezier, ellipsoid}) {
    std::string reference[3];
    for (const int parts : {1, 7, 64}) {
      const std::string p = " --parts " + std::to_string(parts);
      const std::string csv = dir.path("q" + std::to_string(parts) + ".csv");
      const std::string ply = dir.path("q" + std::to_string(parts) + ".ply");
      const std::string vtk = dir.path("r" + std::to_string(parts) + ".vtk");
      CliRun r = run_cli(dir, "curvature -q " + shell_quoted(mesh) + " -o " + shell_quoted(csv) + p);
      ASSERT_EQ(r.status, 0) << r.err;
      r = run_cli(dir, "curvature -q " + shell_quoted(mesh) + " -o " + shell_quoted(ply) + p);
      ASSERT_EQ(r.status, 0) << r.err;
      r = run_cli(dir, "ridges -q " + shell_quoted(mesh) + " -o " + shell_quoted(vtk) + p);
      ASSERT_EQ(r.status, 0) << r.err;
      const std::string files[3] = {read_file(csv), read_file(ply), read_file(vtk)};
      for (int i = 0; i < 3; ++i) {
        ASSERT_FALSE(files[i].empty());
        if (parts == 1) reference[i] = files[i];
        else EXPECT_TRUE(files[i] == reference[i]) << mesh << ", " << parts << " parts, output " << i;
      }
    }
  }
}

// generate ... -o big.ply streams binary PLY; curvature --memory reads it part by part
// into the CSV the in-memory run writes; bad input in this mode: one line, no output.
TEST(CliParts, OutOfCoreCurvatureWritesTheInMemoryCsv) {
  TempDir dir;
  const std::string ply = dir.path("b.ply");
  CliRun r = run_cli(dir, "generate bezier -n 100 -o " + shell_quoted(ply));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string whole = dir.path("whole.csv"), parts = dir.path("parts.csv");
  r = run_cli(dir, "curvature -q " + shell_quoted(ply) + " -o " + shell_quoted(whole) + " --radius off");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_cli(dir, "curvature " + shell_quoted(ply) + " -o " + shell_quoted(parts) + " --radius off --memory 2M");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("out of core"), std::string::npos) << r.out;
  EXPECT_TRUE(read_file(whole) == read_file(parts));
  const std::string bytes = read_file(ply);
  const std::string cut = dir.write("cut.ply", bytes.substr(0, bytes.size() - 100));
  const std::string out = dir.path("q.csv");
  for (const std::string& args : {shell_quoted(cut) + " -o " + shell_quoted(out) + " --memory 2M",
                                  shell_quoted(ply) + " -o " + shell_quoted(out) + " --memory 64k",
                                  shell_quoted(ply) + " -o " + shell_quoted(dir.path("q.ply")) + " --memory 2M",
                                  shell_quoted(ply) + " -o " + shell_quoted(out) + " --memory lots"}) {
    r = run_cli(dir, "curvature " + args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
    EXPECT_FALSE(std::filesystem::exists(dir.path("q.ply"))) << args;
  }
}

TEST(CliParts, RefusedOnPointCloudsAndOutOfRange) {
  TempDir dir;
  const std::string cloud = dir.write("c.xyz", "0 0 0\n1 0 0\n0 1 0\n1 1 0\n0.5 0.5 0.1\n");
  CliRun r = run_cli(dir, "curvature " + shell_quoted(cloud) + " -o " + shell_quoted(dir.path("q.csv")) + " --parts 4");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--parts needs a mesh"), std::string::npos) << r.err;
  r = run_cli(dir, "curvature " + shell_quoted(cloud) + " -o " + shell_quoted(dir.path("q.csv")) + " --parts 0");
  EXPECT_NE(r.status, 0);
  EXPECT_FALSE(std::filesystem::exists(dir.path("q.csv")));
}

}  // namespace
}  // namespace jetridge
