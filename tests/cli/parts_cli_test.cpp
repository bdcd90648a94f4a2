// `--parts K`: the per-vertex files and the ridge polylines of 7 and 64 parts are
// byte for byte those of one part (cmp on the files), for curvature and ridges.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>
#include <string>

#include <nlohmann/json.hpp>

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

namespace jetridge {
namespace {

// The report without its timings (and the options' progress-free copy): what must agree.
nlohmann::json without_timings(const std::string& text) {
  nlohmann::json j = nlohmann::json::parse(text);
  j.erase("timings_s");
  return j;
}

// ridges BIG.ply --memory: the polylines cmp-identical and the same report as in
// memory, with a memory limit that cuts the grid into many parts; bad input in
// this mode: one line, no output.
TEST(CliParts, OutOfCoreRidgesWriteTheInMemoryFiles) {
  TempDir dir;
  const std::string ply = dir.path("b.ply");
  CliRun r = run_cli(dir, "generate bezier -n 150 -o " + shell_quoted(ply));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string vtk = dir.path("whole.vtk"), json = dir.path("whole.json");
  r = run_cli(dir, "ridges -q " + shell_quoted(ply) + " -o " + shell_quoted(vtk) + " --report " + shell_quoted(json));
  ASSERT_EQ(r.status, 0) << r.err;
  const std::string vtk2 = dir.path("parts.vtk"), json2 = dir.path("parts.json");
  r = run_cli(dir, "ridges " + shell_quoted(ply) + " -o " + shell_quoted(vtk2) + " --report " + shell_quoted(json2) +
                       " --memory 40M");
  ASSERT_EQ(r.status, 0) << r.err;
  const std::size_t at = r.out.find("out of core ");
  ASSERT_NE(at, std::string::npos) << r.out;
  EXPECT_GE(std::stoi(r.out.substr(at + 12)), 3) << r.out;  // parts (halos of up to 36 rings on this grid)
  EXPECT_TRUE(read_file(vtk) == read_file(vtk2));
  EXPECT_EQ(without_timings(read_file(json)), without_timings(read_file(json2)));
  EXPECT_FALSE(without_timings(read_file(json))["ridge_lines"].empty());
  EXPECT_FALSE(without_timings(read_file(json))["umbilics"].empty());

  const std::string bytes = read_file(ply);
  const std::string cut = dir.write("cut.ply", bytes.substr(0, bytes.size() - 100));
  const std::string out = dir.path("r.vtk"), rep = dir.path("r.json");
  const std::string outs = " -o " + shell_quoted(out) + " --report " + shell_quoted(rep);
  for (const std::string& args : {shell_quoted(cut) + outs + " --memory 40M",           // truncated
                                  shell_quoted(ply) + outs + " --memory 8M",            // no room for one part's halo
                                  shell_quoted(ply) + outs + " --memory 40M --png " + shell_quoted(dir.path("r.png")),
                                  shell_quoted(ply) + outs + " --memory 40M --umbilic-method regions"}) {
    r = run_cli(dir, "ridges -q " + args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
    EXPECT_FALSE(std::filesystem::exists(rep)) << args;
  }
}

}  // namespace
}  // namespace jetridge

namespace jetridge {
namespace {

using testing::cli_path;

// SIGTERM in the middle of an out-of-core run: the process dies of the signal and
// leaves nothing behind, neither its temporaries (sorted faces, Monge forms) nor
// a partial output.
TEST(CliParts, OutOfCoreLeavesNothingWhenKilled) {
  TempDir dir;
  const std::string ply = dir.path("b.ply"), tmp = dir.path("tmp");
  std::filesystem::create_directories(tmp);
  CliRun r = run_cli(dir, "generate bezier -n 700 -o " + shell_quoted(ply));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const std::string& args : {"curvature -q " + shell_quoted(ply) + " -o " + shell_quoted(dir.path("q.csv")) +
                                      " --radius off --memory 4M",
                                  "ridges -q " + shell_quoted(ply) + " -o " + shell_quoted(dir.path("r.vtk")) +
                                      " --report " + shell_quoted(dir.path("r.json")) + " --memory 64M"}) {
    const std::string status = dir.path("status.txt");
    const std::string command = "TMPDIR=" + shell_quoted(tmp) + " " + shell_quoted(cli_path()) + " " + args +
                                " >/dev/null 2>&1 & p=$!; sleep 1; kill -TERM $p; wait $p; echo $? >" +
                                shell_quoted(status);
    ASSERT_EQ(std::system(command.c_str()), 0);
    EXPECT_EQ(read_file(status), "143\n") << args << ": not killed during the run (finished first?)";
    std::filesystem::remove(status);
    for (const std::string& name : dir.entries()) EXPECT_TRUE(name == "b.ply" || name == "tmp") << args << ": " << name;
    EXPECT_TRUE(std::filesystem::is_empty(tmp)) << args;
  }
}

}  // namespace
}  // namespace jetridge
