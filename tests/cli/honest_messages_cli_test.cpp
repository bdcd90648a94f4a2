// What a new user trips over: summaries that say when nothing usable came out (and fail when
// nothing at all could be computed), output formats checked against the file name, bounds in the
// option's own units, combinations that make no sense refused, reports that record what was used.
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <filesystem>
#include <string>

#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::CliRun;
using testing::example;
using testing::run_cli;
using testing::shell_quoted;
using testing::TempDir;

std::size_t lines(const std::string& s) { return static_cast<std::size_t>(std::count(s.begin(), s.end(), '\n')); }

// The longest run of digits: a bound printed in full (DBL_MAX) has 309.
std::size_t longest_digit_run(const std::string& s) {
  std::size_t run = 0, longest = 0;
  for (char c : s) run = std::isdigit(static_cast<unsigned char>(c)) ? run + 1 : 0, longest = std::max(longest, run);
  return longest;
}

// A small grid mesh of a curved height field (z = x^2 - y^2 / 2 + x^3 / 3).
std::string grid_mesh(const TempDir& dir, int n = 12) {
  std::string off = "OFF\n" + std::to_string((n + 1) * (n + 1)) + " " + std::to_string(2 * n * n) + " 0\n";
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = -0.5 + double(i) / n, y = -0.5 + double(j) / n;
      off += std::to_string(x) + " " + std::to_string(y) + " " + std::to_string(x * x - y * y / 2 + x * x * x / 3) + "\n";
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const int a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      off += "3 " + std::to_string(a) + " " + std::to_string(b) + " " + std::to_string(d) + "\n";
      off += "3 " + std::to_string(a) + " " + std::to_string(d) + " " + std::to_string(c) + "\n";
    }
  return dir.write("grid.off", off);
}

TEST(cli_honest, CurvatureOfUnfittableInputFailsAndSaysSo) {
  TempDir dir;
  const std::string same = dir.write("same.xyz", "1 2 3\n1 2 3\n1 2 3\n1 2 3\n1 2 3\n");
  const std::string out = dir.path("q.csv");
  const CliRun r = run_cli(dir, "curvature " + shell_quoted(same) + " -o " + shell_quoted(out));
  EXPECT_NE(r.status, 0) << r.out << r.err;
  EXPECT_EQ(r.out.find("inf"), std::string::npos) << r.out;  // not "k2 min inf, k1 max -inf"
  EXPECT_NE(r.out.find("no vertex has curvatures (5 failed"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("none of the 5 vertices could be fitted"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_FALSE(std::filesystem::exists(out));
  // A tetrahedron: 4 points per vertex, a plane (a normal) but no curvature anywhere.
  const std::string tetra = dir.write("t.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  const CliRun t = run_cli(dir, "curvature " + shell_quoted(tetra) + " -o " + shell_quoted(out));
  EXPECT_NE(t.status, 0) << t.out << t.err;
  EXPECT_EQ(t.out.find("inf"), std::string::npos) << t.out;
  EXPECT_NE(t.out.find("no vertex has curvatures (0 failed, 4 with a plane fit"), std::string::npos) << t.out;
  EXPECT_NE(t.err.find("no curvature at any of the 4 vertices"), std::string::npos) << t.err;
  EXPECT_FALSE(std::filesystem::exists(out));
}

// ridges refuses what curvature refuses: no vertex with curvatures, no ridges to trace (it used to
// write an empty ridge set and a report, exit 0). One check in the library for both.
TEST(cli_honest, RidgesOfUnfittableInputFailsAsCurvatureDoes) {
  TempDir dir;
  // A 5 x 5 grid with every third vertex moved by 1e308: centred, the neighbourhoods overflow.
  std::string off = "OFF\n25 32 0\n";
  for (int j = 0; j < 5; ++j)
    for (int i = 0; i < 5; ++i) {
      const double x = -1 + 0.5 * i, y = -1 + 0.5 * j;
      off += ((j * 5 + i) % 3 == 0 ? "1e308 " : std::to_string(x) + " ") + std::to_string(y) + " " +
             std::to_string(0.3 * x * x - 0.2 * y * y) + "\n";
    }
  for (int j = 0; j < 4; ++j)
    for (int i = 0; i < 4; ++i) {
      const int a = j * 5 + i;
      off += "3 " + std::to_string(a) + " " + std::to_string(a + 1) + " " + std::to_string(a + 6) + "\n";
      off += "3 " + std::to_string(a) + " " + std::to_string(a + 6) + " " + std::to_string(a + 5) + "\n";
    }
  const std::string huge = dir.write("huge.off", off);
  const std::string lines_out = dir.path("lines.vtk"), report = dir.path("report.json");
  const CliRun c = run_cli(dir, "curvature " + shell_quoted(huge) + " -o " + shell_quoted(dir.path("q.csv")) + " -q");
  EXPECT_NE(c.status, 0) << c.out << c.err;
  const CliRun r = run_cli(dir, "ridges " + shell_quoted(huge) + " -o " + shell_quoted(lines_out) + " --report " +
                                    shell_quoted(report) + " -q");
  EXPECT_NE(r.status, 0) << r.out << r.err;
  EXPECT_NE(r.err.find("none of the 25 vertices could be fitted"), std::string::npos) << r.err;
  EXPECT_EQ(r.err, c.err);  // word for word
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_FALSE(std::filesystem::exists(lines_out));
  EXPECT_FALSE(std::filesystem::exists(report));
  // A tetrahedron: a plane at every vertex, no curvature.
  const std::string tetra = dir.write("t.off", "OFF\n4 4 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n");
  const CliRun t = run_cli(dir, "ridges " + shell_quoted(tetra) + " --report " + shell_quoted(report) + " -q");
  EXPECT_NE(t.status, 0) << t.out << t.err;
  EXPECT_NE(t.err.find("no curvature at any of the 4 vertices"), std::string::npos) << t.err;
  EXPECT_FALSE(std::filesystem::exists(report));
}

TEST(cli_honest, CurvatureSummaryCountsTheFittedVertices) {
  TempDir dir;
  const std::string mesh = grid_mesh(dir);
  const CliRun r = run_cli(dir, "curvature " + shell_quoted(mesh) + " -o " + shell_quoted(dir.path("q.csv")));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("over 169 of 169 vertices"), std::string::npos) << r.out;
}

TEST(cli_honest, OutputFormatsCheckedAgainstTheFileName) {
  TempDir dir;
  const std::string surf = example("bezier44_height.surf");
  const std::string mesh = grid_mesh(dir);
  struct Case {
    std::string args, option;
  };
  const std::string jpg = shell_quoted(dir.path("x.jpg"));
  for (const Case& c : {Case{"polysurf plot " + shell_quoted(surf) + " -n 8 -o " + jpg, "--output"},
                        Case{"polysurf plot " + shell_quoted(surf) + " -n 8 --json " + shell_quoted(dir.path("p.txt")), "--json"},
                        Case{"polysurf curve " + shell_quoted(surf) + " -o " + shell_quoted(dir.path("P.json")), "--output"},
                        Case{"polysurf umbilics " + shell_quoted(surf) + " --json " + shell_quoted(dir.path("u.txt")), "--json"},
                        Case{"polysurf topology " + shell_quoted(surf) + " --json " + shell_quoted(dir.path("g.json")) +
                                 " --svg " + shell_quoted(dir.path("g.png")), "--svg"},
                        Case{"ridges " + shell_quoted(mesh) + " --png " + jpg, "--png"},
                        Case{"curvature " + shell_quoted(mesh) + " -o " + shell_quoted(dir.path("q.txt")), "--output"},
                        Case{"view " + shell_quoted(mesh) + " -o " + shell_quoted(dir.path("v.png")), "--output"},
                        Case{"study convergence -o " + shell_quoted(dir.path("s.json")), "--output"},
                        Case{"generate bezier -o " + shell_quoted(dir.path("b.stl")), "--output"}}) {
    const CliRun r = run_cli(dir, c.args);
    EXPECT_NE(r.status, 0) << c.args;
    EXPECT_EQ(lines(r.err), 1u) << c.args << "\n" << r.err;
    EXPECT_NE(r.err.find(c.option), std::string::npos) << r.err;
    EXPECT_NE(r.err.find("must end in"), std::string::npos) << r.err;
  }
  for (const std::string& name : dir.entries()) EXPECT_TRUE(name == "grid.off") << name << " left behind";
}

TEST(cli_honest, PixelSizeAndThresholdBoundsReadable) {
  TempDir dir;
  const std::string mesh = grid_mesh(dir);
  const CliRun p = run_cli(dir, "polysurf plot " + shell_quoted(example("bezier44_height.surf")) + " -n 8 --pixel-size -1 -o " +
                                    shell_quoted(dir.path("p.png")));
  EXPECT_NE(p.status, 0) << p.out;
  EXPECT_NE(p.err.find("--pixel-size"), std::string::npos) << p.err;
  EXPECT_NE(p.err.find("0..8192"), std::string::npos) << p.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path("p.png")));
  const CliRun t = run_cli(dir, "ridges " + shell_quoted(mesh) + " --report " + shell_quoted(dir.path("r.json")) +
                                    " --filter strength --threshold -1");
  EXPECT_NE(t.status, 0);
  EXPECT_EQ(lines(t.err), 1u) << t.err;
  EXPECT_LE(t.err.size(), 200u) << t.err;
  EXPECT_LE(longest_digit_run(t.err), 3u) << t.err;
  EXPECT_NE(t.err.find("[0, 1e+15]"), std::string::npos) << t.err;
}

TEST(cli_honest, UnclassifiedUmbilicNotCountedAsOneRidge) {
  TempDir dir;
  // The umbilic at the origin has the Monge cubic u^3: a triple root, delta(P3) = 0.
  const std::string surf = dir.write("u3.surf", "domain -1/2 1/2 -1/2 1/2\nheight u^2 + v^2 + u^3\n");
  const std::string json = dir.path("u.json");
  const CliRun r = run_cli(dir, "polysurf umbilics " + shell_quoted(surf) + " --json " + shell_quoted(json));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::read_file(json));
  int one = 0, three = 0, unclassified = 0;
  for (const nlohmann::json& m : j.at("umbilics")) {
    if (m.at("ridges").is_null()) ++unclassified;
    else (m.at("ridges") == 3 ? three : one) += 1;
  }
  ASSERT_GE(unclassified, 1);
  const std::string expected = "(" + std::to_string(three) + " 3-ridge, " + std::to_string(one) + " 1-ridge, " +
                               std::to_string(unclassified) + " unclassified";
  EXPECT_NE(r.out.find(expected), std::string::npos) << expected << "\n" << r.out;
}

TEST(cli_honest, InterpolationWithRingsRefusedWithTheReason) {
  TempDir dir;
  const std::string mesh = grid_mesh(dir);
  const CliRun r = run_cli(dir, "curvature " + shell_quoted(mesh) + " -o " + shell_quoted(dir.path("q.csv")) +
                                    " --degree 2 --fit interp --rings 2");
  EXPECT_NE(r.status, 0) << r.out;
  EXPECT_NE(r.err.find("exactly N_n = 6 points"), std::string::npos) << r.err;
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path("q.csv")));
  // Interpolation alone, and the number of points it uses, are fine.
  for (const char* ok : {" --fit interp", " --fit interp --neighbors 15", " --fit approx --rings 2"}) {
    const CliRun g = run_cli(dir, "curvature " + shell_quoted(mesh) + " -o " + shell_quoted(dir.path("q.csv")) + ok);
    EXPECT_EQ(g.status, 0) << ok << "\n" << g.err;
  }
  const CliRun k = run_cli(dir, "curvature " + shell_quoted(mesh) + " -o " + shell_quoted(dir.path("k.csv")) +
                                    " --fit interp --neighbors 20");
  EXPECT_NE(k.status, 0);
  EXPECT_NE(k.err.find("exactly N_n = 15 points"), std::string::npos) << k.err;
}

TEST(cli_honest, DegenerateFaceIsNotANonManifoldEdge) {
  TempDir dir;
  const std::string off =
      dir.write("d.off", "OFF\n4 5 0\n0 0 0\n1 0 0\n0 1 0\n0 0 1\n3 0 2 1\n3 0 1 3\n3 1 2 3\n3 0 3 2\n3 0 1 1\n");
  const CliRun r = run_cli(dir, "curvature " + shell_quoted(off) + " -o " + shell_quoted(dir.path("q.csv")));
  EXPECT_NE(r.status, 0);
  EXPECT_EQ(lines(r.err), 1u) << r.err;
  EXPECT_NE(r.err.find("degenerate face"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("0 1 1"), std::string::npos) << r.err;
  EXPECT_EQ(r.err.find("non-manifold"), std::string::npos) << r.err;
}

TEST(cli_honest, PolysurfHelpNamesEverySubcommand) {
  TempDir dir;
  const CliRun r = run_cli(dir, "polysurf --help");
  ASSERT_EQ(r.status, 0);
  // The description (before the subcommand list) names them all.
  const std::string head = r.out.substr(0, r.out.find("Subcommands:"));
  for (const char* word : {"curve", "turning", "umbilics", "plot", "study", "topology"})
    EXPECT_NE(head.find(word), std::string::npos) << word << "\n" << head;
}

TEST(cli_honest, ReadmeListsEverySubcommand) {
  const std::string readme = testing::read_file(std::string(JETRIDGE_SOURCE_DIR) + "/README.md");
  for (const char* cmd : {"jetridge curvature", "jetridge ridges", "jetridge view", "jetridge generate",
                          "jetridge demo", "jetridge study convergence", "jetridge polysurf curve",
                          "jetridge polysurf turning", "jetridge polysurf umbilics", "jetridge polysurf plot",
                          "jetridge polysurf study", "jetridge polysurf topology", "docs/warnings.md"})
    EXPECT_NE(readme.find(cmd), std::string::npos) << cmd;
  // The README's examples are accepted: no --fit interp with --rings.
  EXPECT_EQ(readme.find("--fit interp --frame axis --rings"), std::string::npos);
}

TEST(cli_honest, DemoDoesWhatTheScriptSays) {
  TempDir dir;
  const std::string out = dir.path("demo");
  const CliRun r = run_cli(dir, "demo -n 40 --threads 1 -o " + shell_quoted(out));
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* f : {"bezier.off", "bezier-curvature.csv", "bezier-curvature.ply", "bezier-ridges.vtk",
                        "bezier-ridges.json", "bezier-ridges.png"})
    EXPECT_TRUE(std::filesystem::exists(out + "/" + f)) << f;
  const nlohmann::json j = nlohmann::json::parse(testing::read_file(out + "/bezier-ridges.json"));
  EXPECT_GT(j.at("ridge_lines").size(), 0u);
  EXPECT_NE(r.out.find("ridges "), std::string::npos) << r.out;
  // scripts/demo.sh runs exactly the demo command.
  const std::string script = testing::read_file(std::string(JETRIDGE_SOURCE_DIR) + "/scripts/demo.sh");
  EXPECT_NE(script.find("jetridge demo"), std::string::npos);
  EXPECT_EQ(script.find("jetridge ridges"), std::string::npos);
}

TEST(cli_honest, ReportsRecordTheThreadsUsed) {
  TempDir dir;
  const std::string mesh = grid_mesh(dir);
  const std::string json = dir.path("r.json");
  for (const char* t : {"0", "2"}) {
    const CliRun r = run_cli(dir, "ridges " + shell_quoted(mesh) + " -q --report " + shell_quoted(json) + " --threads " + t);
    ASSERT_EQ(r.status, 0) << r.err;
    const int used = nlohmann::json::parse(testing::read_file(json)).at("options").at("threads");
    if (std::string(t) == "0") EXPECT_GE(used, 1);
    else EXPECT_EQ(used, 2);
  }
  const std::string pj = dir.path("p.json");
  const CliRun p = run_cli(dir, "polysurf plot " + shell_quoted(example("bezier44_height.surf")) + " -n 8 --threads 0 --json " +
                                    shell_quoted(pj));
  ASSERT_EQ(p.status, 0) << p.err;
  EXPECT_GE(nlohmann::json::parse(testing::read_file(pj)).at("threads").get<int>(), 1);
}

TEST(cli_honest, OddCrossingsExplained) {
  TempDir dir;
  // A noisy torus fitted on the default rings: many triangles with 1 or 3 crossings.
  const std::string mesh = dir.path("t.off"), json = dir.path("r.json");
  ASSERT_EQ(run_cli(dir, "generate torus --vertices 2000 --noise 0.05 -o " + shell_quoted(mesh)).status, 0);
  const CliRun r = run_cli(dir, "ridges " + shell_quoted(mesh) + " --radius off --report " + shell_quoted(json));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::read_file(json));
  ASSERT_GT(j.at("odd_triangles").get<std::size_t>(), 0.005 * j.at("faces").get<double>());
  EXPECT_NE(r.out.find("no segment drawn"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("docs/warnings.md"), std::string::npos) << r.out;
  EXPECT_NE(r.err.find("warning [odd-crossings]: "), std::string::npos) << r.err;
  bool in_report = false;
  for (const std::string w : j.at("warnings")) in_report |= w.rfind("odd-crossings: ", 0) == 0;
  EXPECT_TRUE(in_report) << j.at("warnings").dump();
  // Every warning printed carries its id, which docs/warnings.md explains.
  const std::string doc = testing::read_file(std::string(JETRIDGE_SOURCE_DIR) + "/docs/warnings.md");
  std::size_t printed = 0;
  for (std::size_t at = r.err.find("warning ["); at != std::string::npos; at = r.err.find("warning [", at + 1), ++printed) {
    const std::string id = r.err.substr(at + 9, r.err.find(']', at) - at - 9);
    EXPECT_NE(doc.find("### `" + id + "`"), std::string::npos) << id;
  }
  EXPECT_EQ(printed, j.at("warnings").size()) << r.err;
}

}  // namespace
}  // namespace jetridge
