// `jetridge ridges -o A --report B --png C`: all outputs or none. The third output is made to
// fail as on a full disk (a file size limit of 128 kB: the picture is larger, the others are
// not): neither A nor B appears, and no temporary is left.
#include <gtest/gtest.h>

#include <filesystem>

#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::CliRun;
using testing::run_cli;
using testing::shell_quoted;
using testing::TempDir;

TEST(cli_output_set, FailingPictureLeavesNoPolylinesNorReport) {
  TempDir dir;
  const std::string mesh = dir.path("e.off");
  ASSERT_EQ(run_cli(dir, "generate ellipsoid --vertices 2562 -o " + shell_quoted(mesh)).status, 0);
  const std::string a = dir.path("A.vtk"), b = dir.path("B.json"), c = dir.path("C.png");
  const std::string outputs = " -o " + shell_quoted(a) + " --report " + shell_quoted(b) + " --png " + shell_quoted(c) +
                              " --size 1600x1600 --quiet";
  // Writes beyond 128 kB fail with EFBIG (SIGXFSZ ignored, as a full disk fails with ENOSPC).
  const CliRun r = run_cli(dir, "--version >/dev/null && bash -c \"trap '' XFSZ; ulimit -f 128; exec '" +
                                    std::string(JETRIDGE_CLI) + "' ridges " + shell_quoted(mesh) + outputs + "\"");
  EXPECT_EQ(r.status, 1) << r.err;
  EXPECT_NE(r.err.find("cannot write " + c), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(a));
  EXPECT_FALSE(std::filesystem::exists(b));
  EXPECT_FALSE(std::filesystem::exists(c));
  for (const auto& name : dir.entries()) EXPECT_EQ(name.find(".tmp-"), std::string::npos) << name;
  // Without the limit all three appear, the picture larger than the limit.
  const CliRun ok = run_cli(dir, "ridges " + shell_quoted(mesh) + outputs);
  ASSERT_EQ(ok.status, 0) << ok.err;
  EXPECT_GT(std::filesystem::file_size(c), 128u << 10);
  EXPECT_LT(std::filesystem::file_size(a), 128u << 10);
  EXPECT_LT(std::filesystem::file_size(b), 128u << 10);
}

}  // namespace
}  // namespace jetridge
