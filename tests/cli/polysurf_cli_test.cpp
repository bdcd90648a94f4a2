// `jetridge polysurf curve|turning`: outputs readable back as polynomials, the stats JSON,
// and bad input refused with one line on stderr and no output file.
#include <jetridge/polysurf.hpp>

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

// The one-line output file read back through the surface parser (degree cap lifted).
polysurf::QPoly read_back(const std::string& path) {
  polysurf::ParseOptions o;
  o.max_degree = 1000;
  std::string text = testing::read_file(path);
  EXPECT_EQ(text.find('\n'), text.size() - 1) << "not one line";
  return polysurf::parse_surface("domain 0 1 0 1\nheight " + text, path, o).z;
}

TEST(cli_polysurf, CurveOfTheThesisSurface) {
  TempDir dir;
  const std::string p = dir.path("P.txt"), stats = dir.path("stats.json");
  const CliRun r = run_cli(dir, "polysurf curve " + shell_quoted(example("bezier44.surf")) + " -o " + shell_quoted(p) + " --stats " + shell_quoted(stats));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("1907 terms"), std::string::npos) << r.out;

  const polysurf::RidgeCurve ref = polysurf::ridge_curve(polysurf::read_surface_file(example("bezier44_height.surf")));
  EXPECT_EQ(read_back(p), polysurf::QPoly(ref.P));

  const nlohmann::json j = nlohmann::json::parse(testing::read_file(stats));
  EXPECT_EQ(j.at("terms"), 1907);
  EXPECT_EQ(j.at("total_degree"), 84);
  EXPECT_EQ(j.at("degree_u"), 43);
  EXPECT_EQ(j.at("degree_v"), 43);
  EXPECT_EQ(j.at("max_coeff_digits"), ref.P.max_coeff_digits());
  EXPECT_GT(j.at("seconds").get<double>(), 0.0);
  EXPECT_EQ(j.at("kind"), "bezier");
  EXPECT_EQ(j.at("self_check"), "exact");
}

TEST(cli_polysurf, TurningAndStdout) {
  TempDir dir;
  const std::string surf = dir.write("s.surf", "domain -1 1 -1 1\nheight u^3/3 + u*v^2 - v^3/5 + u^2/2 + 0.3*v^2\n");
  const std::string qtxt = dir.path("Q.txt"), stats = dir.path("q.json");
  const CliRun r = run_cli(dir, "polysurf turning " + shell_quoted(surf) + " -o " + shell_quoted(qtxt) + " --stats " + shell_quoted(stats));
  ASSERT_EQ(r.status, 0) << r.err;
  const polysurf::RidgeCurve rc = polysurf::ridge_curve(polysurf::read_surface_file(surf));
  const polysurf::TurningCurve t = polysurf::turning_curve(rc);
  EXPECT_EQ(read_back(qtxt), polysurf::QPoly(t.Q));
  const nlohmann::json j = nlohmann::json::parse(testing::read_file(stats));
  EXPECT_EQ(j.at("polynomial"), "Q");
  EXPECT_EQ(j.at("terms"), t.Q.terms());
  EXPECT_EQ(j.at("total_degree"), t.Q.total_degree());

  const CliRun s = run_cli(dir, "polysurf curve " + shell_quoted(surf) + " -o - --check modular");
  ASSERT_EQ(s.status, 0) << s.err;
  EXPECT_EQ(s.out, rc.P.str() + "\n");
  EXPECT_NE(s.err.find("P: "), std::string::npos);  // the summary goes to stderr then
}

struct Bad {
  const char* name;
  const char* text;
  const char* word;
};

class cli_polysurf_bad : public ::testing::TestWithParam<Bad> {};

TEST_P(cli_polysurf_bad, OneLineAndNoOutput) {
  const Bad& b = GetParam();
  TempDir dir;
  const std::string surf = dir.write("bad.surf", b.text);
  for (const char* sub : {"curve", "turning"}) {
    const CliRun r = run_cli(dir, std::string("polysurf ") + sub + " " + shell_quoted(surf) + " -o " + shell_quoted(dir.path("OUT.txt")) +
                               " --stats " + shell_quoted(dir.path("OUT.json")));
    EXPECT_EQ(r.status, 1);
    ASSERT_FALSE(r.err.empty());
    EXPECT_EQ(r.err.find('\n'), r.err.size() - 1) << "not one line: " << r.err;
    EXPECT_EQ(r.err.rfind("jetridge: " + surf + ":", 0), 0u) << r.err;
    EXPECT_NE(r.err.find(b.word), std::string::npos) << r.err;
    for (const auto& name : dir.entries()) EXPECT_EQ(name, "bad.surf");
  }
}

const Bad bads[] = {
    {"Syntax", "domain 0 1 0 1\nheight 2u + v\n", ":2:9: missing '*'"},
    {"EmptyDomain", "domain 0 0 0 1\nheight u*v\n", ":1:10: empty domain"},
    {"HugeDegree", "domain 0 1 0 1\nheight (u*v)^16\n", "maximum total degree"},
    {"Degenerate", "domain 0 1 0 1\nx u + v\ny u + v\nz (u + v)^3\n", "det I"},
    {"VanishingP", "domain 0 1 0 1\nheight u^2 + v^2\n", "vanishes identically"},
};

INSTANTIATE_TEST_SUITE_P(Catalogue, cli_polysurf_bad, ::testing::ValuesIn(bads),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(cli_polysurf, MissingFile) {
  TempDir dir;
  const CliRun r = run_cli(dir, "polysurf curve " + shell_quoted(dir.path("none.surf")) + " -o " + shell_quoted(dir.path("P.txt")));
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("cannot read"), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path("P.txt")));
}

}  // namespace
}  // namespace jetridge
