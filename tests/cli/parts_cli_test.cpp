// `--parts K`: the per-vertex files and the ridge polylines of 7 and 64 parts are
// byte for byte those of one part (cmp on the files), for curvature and ridges.
#include <gtest/gtest.h>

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
