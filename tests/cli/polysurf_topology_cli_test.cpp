// `jetridge polysurf topology`: --help, bad input refused with one line on stderr, exit status
// 1 and no output file, the time limit's message and partial JSON, and the JSON / SVG / OBJ of
// a complete run (on a surface whose study points polysurf_study can compute).
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <sys/resource.h>
#include <sys/wait.h>
#include <unistd.h>

#include <algorithm>
#include <chrono>
#include <fcntl.h>
#include <filesystem>
#include <map>
#include <set>
#include <sstream>

#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::CliRun;
using testing::example;
using testing::run_cli;
using testing::shell_quoted;
using testing::TempDir;

int lines(const std::string& s) {
  int n = 0;
  for (char c : s) n += c == '\n';
  return n;
}

// Lines of stderr that are errors (progress lines of long steps start "jetridge polysurf:").
int error_lines(const std::string& s) {
  int n = 0;
  std::istringstream in(s);
  for (std::string line; std::getline(in, line);) n += line.rfind("jetridge: ", 0) == 0;
  return n;
}

TEST(cli_polysurf_topology, HelpExplains) {
  TempDir dir;
  const CliRun r = run_cli(dir, "polysurf topology --help");
  ASSERT_EQ(r.status, 0) << r.err;
  for (const char* word : {"--json", "--svg", "--obj", "--time-limit", "--memory", "--threads", "umbilic-3", "purple", "critical",
                           "border", "Sign_ridge", "complete"})
    EXPECT_NE(r.out.find(word), std::string::npos) << word;
}

TEST(cli_polysurf_topology, BadInputOneLineNoOutput) {
  TempDir dir;
  const std::string json = dir.path("g.json");
  const std::string bad_surface = dir.write("bad.surf", "domain 0 1 0 1\nheight u^2 +\n");
  const std::string flat = dir.write("flat.surf", "domain 0 1 0 1\nheight u + v\n");
  for (const std::string& args :
       {"polysurf topology " + shell_quoted(dir.path("missing.surf")) + " --json " + shell_quoted(json),
        "polysurf topology " + shell_quoted(bad_surface) + " --json " + shell_quoted(json),
        "polysurf topology " + shell_quoted(flat) + " --json " + shell_quoted(json),
        "polysurf topology " + shell_quoted(example("bezier44_height.surf")) + " --json " + shell_quoted(json) +
            " --threads -1",
        "polysurf topology " + shell_quoted(example("bezier44_height.surf")) + " --json " + shell_quoted(json) +
            " --time-limit -1"}) {
    const CliRun r = run_cli(dir, args);
    EXPECT_EQ(r.status, 1) << args;
    EXPECT_EQ(lines(r.err), 1) << args << "\n" << r.err;
    EXPECT_EQ(r.err.rfind("jetridge: ", 0), 0u) << r.err;
    EXPECT_FALSE(std::filesystem::exists(json)) << args;
  }
}

TEST(cli_polysurf_topology, TimeLimitStopsWithWhatWasCertified) {
  TempDir dir;
  const std::string json = dir.path("g.json"), svg = dir.path("g.svg");
  const CliRun r = run_cli(dir, "polysurf topology " + shell_quoted(example("bezier44_height.surf")) + " --json " +
                                    shell_quoted(json) + " --svg " + shell_quoted(svg) + " --time-limit 0.001");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("time limit of"), std::string::npos) << r.err;
  EXPECT_NE(r.err.find("reached before the study points"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::read_file(json));
  EXPECT_EQ(j.at("complete"), false);
  EXPECT_EQ(j.at("stopped_before"), "the study points");
  EXPECT_GT(j.at("seconds").at("ridge_curve").get<double>(), 0.0);
  EXPECT_FALSE(std::filesystem::exists(svg));  // only the JSON says what was certified
}

// Stopped inside the study points (S_c takes minutes on this surface): the systems done are in
// GRAPH.json with their counts, the others marked not computed.
TEST(cli_polysurf_topology, TimeLimitInsideTheStudyPoints) {
  TempDir dir;
  const std::string json = dir.path("g.json");
  const CliRun r = run_cli(dir, "polysurf topology " + shell_quoted(example("bezier44_height.surf")) + " --json " +
                                    shell_quoted(json) + " --time-limit 5");
  EXPECT_EQ(r.status, 1);
  EXPECT_NE(r.err.find("time limit of"), std::string::npos) << r.err;
  const nlohmann::json j = nlohmann::json::parse(testing::read_file(json));
  EXPECT_EQ(j.at("complete"), false);
  EXPECT_EQ(j.at("stopped").at("reason"), "time limit");
  EXPECT_EQ(j.at("stopped_before").get<std::string>().rfind("S_", 0), 0u) << j.at("stopped_before");  // inside S_p or S_c
  const auto& sys = j.at("systems");
  EXPECT_EQ(sys.at("S_u").at("computed"), true);  // the umbilics take under a second
  EXPECT_EQ(sys.at("S_u").at("complex"), 160);
  EXPECT_EQ(sys.at("S_c").at("computed"), false);
}

// A small parametric surface whose purple points' special fibres (several points on a fibre,
// solved in number fields) take minutes and, before the limits were checked inside them,
// gigabytes: the time and memory limits are honoured inside that stage.
const char* const kSpecialFibresSurface =
    "domain -1 1 -1 1\nx u + 0.1*v^2\ny v + u^2/4\nz u*v + 0.2*u^3 + 0.1*v^3\n";

// The CLI run directly (no shell), with its wall time and peak resident size (wait4's rusage
// of the child alone).
struct Measured {
  int status = -1;
  std::string err;
  double seconds = 0;
  double peak_bytes = 0;
};
Measured run_measured(const TempDir& dir, std::vector<std::string> args) {
  const std::string err = dir.path("measured-stderr.txt");
  args.insert(args.begin(), JETRIDGE_CLI);
  std::vector<char*> argv;
  for (std::string& a : args) argv.push_back(a.data());
  argv.push_back(nullptr);
  const auto start = std::chrono::steady_clock::now();
  const pid_t pid = fork();
  if (pid == 0) {
    const int fd = open(err.c_str(), O_WRONLY | O_CREAT | O_TRUNC, 0644), null = open("/dev/null", O_WRONLY);
    dup2(fd, 2);
    dup2(null, 1);
    execv(argv[0], argv.data());
    _exit(127);
  }
  Measured m;
  int status = 0;
  struct rusage ru {};
  wait4(pid, &status, 0, &ru);
  m.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - start).count();
  m.status = WIFEXITED(status) ? WEXITSTATUS(status) : -1;
  m.peak_bytes = static_cast<double>(ru.ru_maxrss) * 1024;
  m.err = testing::read_file(err);
  return m;
}

void expect_partial_with_umbilics(const nlohmann::json& j, const std::string& reason) {
  EXPECT_EQ(j.at("complete"), false);
  EXPECT_EQ(j.at("stopped").at("reason"), reason);
  EXPECT_FALSE(j.at("stopped").at("stage").get<std::string>().empty());
  const auto& su = j.at("systems").at("S_u");
  ASSERT_EQ(su.at("computed"), true);  // the umbilics take milliseconds here: kept, with their boxes
  EXPECT_EQ(su.at("points").size(), su.at("in_domain").get<std::size_t>());
  for (const auto& p : su.at("points")) {
    EXPECT_LE(p.at("box").at("u")[0].get<double>(), p.at("box").at("u")[1].get<double>());
    EXPECT_TRUE(p.at("kind") == 1 || p.at("kind") == 3) << p;
  }
  const auto& missing = j.at("missing");
  EXPECT_NE(std::find(missing.begin(), missing.end(), "graph"), missing.end()) << missing;
  EXPECT_NE(std::find(missing.begin(), missing.end(), "S_c"), missing.end()) << missing;
  EXPECT_EQ(j.count("vertices"), 0u);
}

TEST(cli_polysurf_topology, TimeLimitHonouredInsideTheFibreSolving) {
  TempDir dir;
  const std::string surf = dir.write("fibres.surf", kSpecialFibresSurface), json = dir.path("g.json");
  const Measured m = run_measured(dir, {"polysurf", "topology", surf, "--json", json, "--time-limit", "5"});
  EXPECT_EQ(m.status, 1) << m.err;
  EXPECT_LT(m.seconds, 6.0) << m.err;  // the bound: the limit plus at most one second
  EXPECT_EQ(lines(m.err.substr(m.err.rfind("jetridge: "))), 1) << m.err;
  EXPECT_NE(m.err.find("time limit of 5 s reached during S_p"), std::string::npos) << m.err;
  expect_partial_with_umbilics(nlohmann::json::parse(testing::read_file(json)), "time limit");
}

TEST(cli_polysurf_topology, MemoryLimitRespected) {
  // 96 MiB: the fibre solving's subresultants need more; refused before they start, or stopped
  // when the resident size passes the limit, never far beyond it.
  TempDir dir;
  const std::string surf = dir.write("fibres.surf", kSpecialFibresSurface), json = dir.path("g.json");
  const double limit = 96.0 * 1024 * 1024;
  const Measured m = run_measured(dir, {"polysurf", "topology", surf, "--json", json, "--memory", "96M"});
  EXPECT_EQ(m.status, 1) << m.err;
  EXPECT_NE(m.err.find("memory limit of 101 MB"), std::string::npos) << m.err;
  EXPECT_LE(m.peak_bytes, 1.05 * limit) << m.err;
  expect_partial_with_umbilics(nlohmann::json::parse(testing::read_file(json)), "memory limit");
  // Bad values: one line, nothing written.
  std::filesystem::remove(json);
  for (const char* bad : {"0", "-1G", "12Q", "1G5", "10M", "nan"}) {
    const CliRun r = run_cli(dir, "polysurf topology " + shell_quoted(surf) + " --json " + shell_quoted(json) +
                                      " --memory " + shell_quoted(bad));
    EXPECT_EQ(r.status, 1) << bad;
    EXPECT_EQ(lines(r.err), 1) << r.err;
    EXPECT_NE(r.err.find("--memory must be a size"), std::string::npos) << r.err;
    EXPECT_FALSE(std::filesystem::exists(json));
  }
}

nlohmann::json run_topology_json(const TempDir& dir, const std::string& surface_text, CliRun* run = nullptr) {
  const std::string surf = dir.write("s.surf", surface_text), json = dir.path("g.json");
  std::filesystem::remove(json);
  const CliRun r = run_cli(dir, "polysurf topology " + shell_quoted(surf) + " --json " + shell_quoted(json));
  if (run) *run = r;
  if (r.status != 0) return nlohmann::json();
  return nlohmann::json::parse(testing::read_file(json));
}

int edges_of_color(const nlohmann::json& j, const std::string& color) {
  int n = 0;
  for (const auto& e : j.at("edges")) n += e.at("color") == color;
  return n;
}

TEST(cli_polysurf_topology, OtherFibresWhenTheNaturalProjectionIsNotGeneric) {
  // No pair of A - D, B, C and no pair of a, a', b, b' is generic in u (equal degrees), and
  // the purple point at the origin has a branch along its fibre v = 0, so its box cannot be
  // regularized: the graph is computed in the fibres u = const, in the surface's own (u, v).
  TempDir dir;
  CliRun r;
  const nlohmann::json j = run_topology_json(dir, "domain -1 1 -1 1\nx u\ny v + 0.1*u^2\nz 0.5*u^2 + 0.3*v^2 + 0.2*u*v^2\n", &r);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(j.at("complete"), true);
  EXPECT_EQ(j.at("fibres"), "u = const");
  EXPECT_NE(j.at("fibres_choice").get<std::string>().find("did not regularize"), std::string::npos);
  const auto& c = j.at("counts");
  EXPECT_EQ(c.at("umbilic-1"), 1);
  EXPECT_EQ(c.at("umbilic-3"), 0);
  EXPECT_EQ(c.at("purple"), 1);
  EXPECT_EQ(c.at("critical"), 2);
  EXPECT_EQ(c.at("border"), 6);
  EXPECT_EQ(c.at("edges"), 34);
  EXPECT_EQ(c.at("components"), 2);
  EXPECT_TRUE(j.at("degree_violations").empty());
  // The purple point is at the origin in (u, v).
  bool purple_at_origin = false;
  for (const auto& x : j.at("vertices"))
    if (x.at("kind") == "purple")
      purple_at_origin = x.at("box").at("u")[0] <= 0.0 && x.at("box").at("u")[1] >= 0.0 &&
                         x.at("box").at("v")[0] <= 0.0 && x.at("box").at("v")[1] >= 0.0;
  EXPECT_TRUE(purple_at_origin);
  // The same surface written with u and v exchanged is computed in its fibres v = const: the
  // same graph transposed, blue and red exchanged (the normal is reversed).
  const nlohmann::json t = run_topology_json(dir, "domain -1 1 -1 1\nx v\ny u + 0.1*v^2\nz 0.5*v^2 + 0.3*u^2 + 0.2*v*u^2\n", &r);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(t.at("fibres"), "v = const");
  EXPECT_EQ(t.at("counts"), j.at("counts"));
  EXPECT_EQ(edges_of_color(t, "blue"), edges_of_color(j, "red"));
  EXPECT_EQ(edges_of_color(t, "red"), edges_of_color(j, "blue"));
  ASSERT_EQ(t.at("vertices").size(), j.at("vertices").size());
  for (std::size_t i = 0; i < j.at("vertices").size(); ++i) {
    EXPECT_EQ(t.at("vertices")[i].at("u"), j.at("vertices")[i].at("v"));
    EXPECT_EQ(t.at("vertices")[i].at("v"), j.at("vertices")[i].at("u"));
  }
}

TEST(cli_polysurf_topology, CurveAlongFibresOutsideTheDomain) {
  // P contains the lines 2u + 5 = 0 and 7v - 50 = 0 (where x_u = 0 and y_v = 0), a fibre in each
  // direction, outside D: there the study systems vanish on the whole fibre (refused in both
  // directions before). They hold no point of D, so the systems are solved on the other fibres.
  TempDir dir;
  CliRun r;
  const nlohmann::json j =
      run_topology_json(dir, "domain 0.05 1 0.05 1\nx u + 0.2*u^2\ny v - 0.07*v^2\nz u^2 + 0.7*v^2 + 0.3*u^3\n", &r);
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(j.at("complete"), true);
  EXPECT_EQ(j.at("fibres"), "v = const");
  const auto& c = j.at("counts");
  EXPECT_EQ(c.at("umbilic-1").get<int>() + c.at("umbilic-3").get<int>(), 0);
  EXPECT_EQ(c.at("purple"), 0);
  EXPECT_EQ(c.at("critical"), 1);
  EXPECT_EQ(c.at("border"), 4);
  EXPECT_EQ(c.at("edges"), 6);
  EXPECT_EQ(c.at("components"), 2);
  EXPECT_TRUE(j.at("degree_violations").empty());
}

TEST(cli_polysurf_topology, StudyPointOnTheDomainsSideIsNamed) {
  // The umbilic of this surface is exactly on the side v = 0 of [0, 1]^2 (B vanishes on v = 0):
  // a point of the domain's boundary, named with its side and what to do, not a logic error.
  TempDir dir;
  CliRun r;
  run_topology_json(dir, "domain 0 1 0 1\nx u\ny v - 0.07*v^2\nz u^2 + 0.7*v^2 + 0.3*u^3\n", &r);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(error_lines(r.err), 1) << r.err;
  for (const char* word : {"umbilic-1 point near (0.413", "on the side v = 0 of the domain", "choose a domain"})
    EXPECT_NE(r.err.find(word), std::string::npos) << word << ": " << r.err;
  EXPECT_EQ(r.err.find("with the fibres u = const"), std::string::npos) << r.err;  // no other fibres tried
}

TEST(cli_polysurf_topology, NonReducedRidgeCurveIsRefused) {
  // A (2,1) Bezier patch (a ruled surface): P = (17u - 9)^2 (a quartic in u) Q, the line
  // u = 9/17 doubled: a curve of singular points of P (§7.3.1), named with the factor. It was
  // refused as "(P, P_u): a common factor", then "vanishes on a whole fibre" in the fibres u = const.
  TempDir dir;
  CliRun r;
  run_topology_json(dir, "bezier 2 1\n0 0 0\n0.5 0 0.3\n1 0 0\n0 1 0.2\n0.5 1 -0.4\n1 1 0.1\n", &r);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(error_lines(r.err), 1) << r.err;
  for (const char* word : {"not reduced", "(17*u - 9)^2", "lines u = const through D", "§7.3.1", "perturb"})
    EXPECT_NE(r.err.find(word), std::string::npos) << word << ": " << r.err;
  EXPECT_EQ(r.err.find("common factor"), std::string::npos) << r.err;
}

TEST(cli_polysurf_topology, OnlyPropertiesOfTheSurfaceAreRefused) {
  // Each refusal names the property of §7.3.1, the place (in the surface's (u, v)) and what to do.
  TempDir dir;
  CliRun r;
  // Mirror-symmetric: the ridge line v = 0 lies along a fibre (removed by the fibres u = const),
  // and the umbilic at the origin has a Monge cubic u^3 with delta(P3) = 0.
  run_topology_json(dir, "domain -1 1 -1 1\nheight 0.5*u^2 + 0.5*v^2 + u^3\n", &r);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(error_lines(r.err), 1) << r.err;
  for (const char* word : {"umbilic near (0.000000, 0.000000)", "delta(P3)", "§7.3.1", "perturb"})
    EXPECT_NE(r.err.find(word), std::string::npos) << word << ": " << r.err;
  // The monkey saddle: two ridges of one colour cross away from the umbilic (a singular point
  // of P that is neither an umbilic nor a purple point).
  run_topology_json(dir, "domain -1 1 -1 1\nheight u^3 - 3*u*v^2\n", &r);
  EXPECT_EQ(r.status, 1);
  EXPECT_EQ(error_lines(r.err), 1) << r.err;
  for (const char* word : {"critical point near", "P_v is not certified nonzero", "§7.3.1", "perturb"})
    EXPECT_NE(r.err.find(word), std::string::npos) << word << ": " << r.err;
  EXPECT_EQ(r.err.find("not normal"), std::string::npos) << r.err;
}

TEST(cli_polysurf_topology, UnclassifiedUmbilicsAreNotCountedAsOneRidge) {
  TempDir dir;
  const std::string surf = dir.write("d0.surf", "domain -1 1 -1 1\nheight 0.5*u^2 + 0.5*v^2 + u^3\n");
  const CliRun r = run_cli(dir, "polysurf umbilics " + shell_quoted(surf) + " --json " + shell_quoted(dir.path("u.json")));
  ASSERT_EQ(r.status, 0) << r.err;
  // Two umbilics in D: (0, 0) with delta(P3) = 0 (u^3) and one 1-ridge.
  EXPECT_NE(r.out.find("2 in the domain (0 3-ridge, 1 1-ridge, 1 unclassified"), std::string::npos) << r.out;
}

// A complete run: the schema of GRAPH.json, and the SVG and OBJ consistent with it.
void check_outputs(const std::string& json, const std::string& svg, const std::string& obj) {
  const nlohmann::json j = nlohmann::json::parse(testing::read_file(json));
  EXPECT_EQ(j.at("complete"), true);
  const std::set<std::string> kinds = {"umbilic-1", "umbilic-3", "purple", "critical", "border", "regular"};
  const auto& vs = j.at("vertices");
  ASSERT_GT(vs.size(), 0u);
  for (const auto& x : vs) {
    EXPECT_TRUE(kinds.count(x.at("kind").get<std::string>())) << x;
    const double u = x.at("u"), v = x.at("v");
    EXPECT_LE(x.at("box").at("u")[0].get<double>(), u);
    EXPECT_GE(x.at("box").at("u")[1].get<double>(), u);
    EXPECT_LE(x.at("box").at("v")[0].get<double>(), v);
    EXPECT_GE(x.at("box").at("v")[1].get<double>(), v);
    EXPECT_EQ(x.at("box").at("u_exact").size(), 2u);
  }
  std::vector<int> degree(vs.size(), 0);
  for (const auto& e : j.at("edges")) {
    const int a = e.at("a"), b = e.at("b");
    ASSERT_TRUE(a >= 0 && a < static_cast<int>(vs.size()) && b >= 0 && b < static_cast<int>(vs.size()));
    ++degree[a];
    ++degree[b];
    const std::string c = e.at("color");
    EXPECT_TRUE(c == "blue" || c == "red") << c;
  }
  const std::map<std::string, int> expected = {{"umbilic-1", 2}, {"umbilic-3", 6}, {"purple", 4},
                                               {"critical", 2},  {"border", 1},    {"regular", 2}};
  for (std::size_t i = 0; i < vs.size(); ++i) EXPECT_EQ(degree[i], expected.at(vs[i].at("kind"))) << i;
  EXPECT_TRUE(j.at("degree_violations").empty());
  for (const char* s : {"S_u", "S_p", "S_c"})
    for (const char* f : {"complex", "real", "in_domain"}) EXPECT_TRUE(j.at("systems").at(s).contains(f)) << s << f;
  for (const char* s : {"ridge_curve", "S_u", "S_p", "S_c", "regularize", "study_fibres", "intermediate_fibres", "connect", "total"})
    EXPECT_TRUE(j.at("seconds").contains(s)) << s;
  const std::string picture = testing::read_file(svg);
  EXPECT_EQ(picture.rfind("<?xml", 0), 0u);
  EXPECT_NE(picture.find("<svg"), std::string::npos);
  EXPECT_NE(picture.find("</svg>"), std::string::npos);
  std::size_t line_tags = 0;
  for (std::size_t p = 0; (p = picture.find("<line ", p)) != std::string::npos; ++p) ++line_tags;
  EXPECT_EQ(line_tags, j.at("edges").size());
  std::istringstream o(testing::read_file(obj));
  std::size_t nv = 0, nl = 0;
  for (std::string l; std::getline(o, l);) {
    nv += l.rfind("v ", 0) == 0;
    nl += l.rfind("l ", 0) == 0;
  }
  EXPECT_EQ(nv, vs.size());
  EXPECT_EQ(nl, j.at("edges").size());
}

TEST(cli_polysurf_topology, SmallSurfaceOutputs) {
  TempDir dir;
  const std::string json = dir.path("g.json"), svg = dir.path("g.svg"), obj = dir.path("g.obj");
  const std::string surf = dir.write("small.surf", "domain -1 1 -1 1\nheight u^3 + 2*u*v^2 - v^3 + u^2*v + u*v\n");
  const CliRun r = run_cli(dir, "polysurf topology " + shell_quoted(surf) + " --json " + shell_quoted(json) + " --svg " +
                                    shell_quoted(svg) + " --obj " + shell_quoted(obj));
  ASSERT_EQ(r.status, 0) << r.err;
  check_outputs(json, svg, obj);
}

}  // namespace
}  // namespace jetridge
