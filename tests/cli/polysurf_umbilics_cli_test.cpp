// `jetridge polysurf umbilics`: the JSON of the thesis's surface, and bad input refused with
// one line on stderr, exit status 1 and no output file.
#include <jetridge/polysurf_umbilics.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <sys/wait.h>

#include <cstdlib>
#include <filesystem>

#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::TempDir;
using testing::CliRun;
using testing::example;
using testing::shell_quoted;
using testing::run_cli;

TEST(cli_polysurf_umbilics, ThesisSurfaceJson) {
  TempDir dir;
  const std::string json = dir.path("umb.json");
  const CliRun r = run_cli(dir, "polysurf umbilics " + shell_quoted(example("bezier44.surf")) + " --json " + shell_quoted(json) + " --width 1e-8");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("160 complex"), std::string::npos) << r.out;
  const nlohmann::json j = nlohmann::json::parse(testing::read_file(json));
  EXPECT_EQ(j.at("complex"), 160);
  EXPECT_EQ(j.at("real"), 16);
  EXPECT_EQ(j.at("in_domain"), 8);
  EXPECT_GT(j.at("seconds").get<double>(), 0.0);
  ASSERT_EQ(j.at("umbilics").size(), 8u);
  int three = 0;
  for (const nlohmann::json& m : j.at("umbilics")) {
    const double u0 = m.at("u_box")[0], u1 = m.at("u_box")[1], v0 = m.at("v_box")[0], v1 = m.at("v_box")[1];
    EXPECT_LE(u0, m.at("u").get<double>());
    EXPECT_LE(m.at("u").get<double>(), u1);
    EXPECT_LE(v0, m.at("v").get<double>());
    EXPECT_LE(m.at("v").get<double>(), v1);
    EXPECT_LE(u1 - u0, 1.1e-8);
    EXPECT_LE(v1 - v0, 1.1e-8);
    // The decimal ends enclose the exact rational box.
    const auto lo = polysurf::Rational::parse(m.at("u_box_exact")[0].get<std::string>());
    const auto hi = polysurf::Rational::parse(m.at("v_box_exact")[1].get<std::string>());
    ASSERT_TRUE(lo && hi);
    EXPECT_LE(u0, lo->to_double());
    EXPECT_GE(v1, hi->to_double());
    const int ridges = m.at("ridges");
    EXPECT_TRUE(ridges == 1 || ridges == 3);
    three += ridges == 3;
  }
  EXPECT_EQ(three, 3);
}

TEST(cli_polysurf_umbilics, BadInputOneLineNoOutput) {
  struct Bad {
    const char* text;  // nullptr: a missing file
    const char* extra;
    const char* word;
  };
  for (const Bad& b : {Bad{"domain 0 1 0 1\nheight 2u + v\n", "", ":2:9: missing '*'"},
                       Bad{nullptr, "", "cannot read"},
                       Bad{"domain 0 1 0 1\nheight u*v^2 + u^3\n", "--width 0", "--width"},
                       Bad{"domain 0 1 0 1\nheight u*v^2 + u^3\n", "--width abc", "--width"},
                       Bad{"domain 0 1 0 1\nheight 3*u - v\n", "", "every point is an umbilic"},
                       Bad{"domain 0 1 0 1\nx u + v\ny u + v\nz (u + v)^3\n", "", "det I"}}) {
    TempDir dir;
    const std::string surf = b.text ? dir.write("bad.surf", b.text) : dir.path("none.surf");
    const CliRun r =
        run_cli(dir, "polysurf umbilics " + shell_quoted(surf) + " --json " + shell_quoted(dir.path("OUT.json")) + " " + b.extra);
    EXPECT_EQ(r.status, 1) << b.word;
    ASSERT_FALSE(r.err.empty()) << b.word;
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    EXPECT_EQ(r.err.rfind("jetridge: ", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(b.word), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(dir.path("OUT.json"))) << b.word;
  }
}

TEST(cli_polysurf_umbilics, Help) {
  TempDir dir;
  const CliRun r = run_cli(dir, "polysurf umbilics --help");
  EXPECT_EQ(r.status, 0);
  EXPECT_NE(r.out.find("--width"), std::string::npos);
  EXPECT_NE(r.out.find("exactly one umbilic"), std::string::npos);
}

}  // namespace
}  // namespace jetridge
