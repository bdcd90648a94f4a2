// The corpus of tests/polysurf_corpus/make_corpus.py (seeded: cubic and quartic height
// functions, parametric surfaces, bicubic Bezier patches, the hand-made surfaces of the
// topology's issues) through `jetridge polysurf topology`: every surface ends with a certified
// graph, a refusal naming a property of the surface from §7.3.1, or the time limit (CI keeps
// each run short; docs/topology.md lists the slow ones) — never a crash, an out-of-memory or
// a refusal for a reason the tool could remove. Each graph: no degree violation, its counts
// consistent, each vertex within a lit pixel (or a neighbour) of the certified plot at 512².
#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <set>
#include <string>

#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::CliRun;
using testing::run_cli;
using testing::shell_quoted;
using testing::TempDir;

std::string time_limit_for(const std::string& name) {
  // The bicubic patches' S_p alone takes minutes (a benchmark): a short limit in CI.
  if (name.rfind("bezier33", 0) == 0) return "3";
  const char* e = std::getenv("JETRIDGE_CORPUS_TIME_LIMIT");
  return e ? e : "10";
}

void check_graph_against_plot(const TempDir& dir, const std::string& surf, const nlohmann::json& g) {
  const std::string pj = dir.path("plot.json");
  const CliRun r = run_cli(dir, "polysurf plot " + shell_quoted(surf) + " -n 512 --json " + shell_quoted(pj));
  ASSERT_EQ(r.status, 0) << r.err;
  const nlohmann::json p = nlohmann::json::parse(testing::read_file(pj));
  const int n = 512;
  std::set<std::pair<int, int>> lit;
  for (const auto& px : p.at("lit")) lit.insert({px[0].get<int>(), px[1].get<int>()});
  const auto& d = g.at("domain");
  const auto num = [](const nlohmann::json& s) {  // "a/b" or "a"
    const std::string t = s.get<std::string>();
    const auto slash = t.find('/');
    return slash == std::string::npos ? std::stod(t) : std::stod(t.substr(0, slash)) / std::stod(t.substr(slash + 1));
  };
  const double u0 = num(d[0]), u1 = num(d[1]), v0 = num(d[2]), v1 = num(d[3]);
  for (const auto& x : g.at("vertices")) {
    const int i = std::clamp(static_cast<int>(std::floor((x.at("u").get<double>() - u0) / (u1 - u0) * n)), 0, n - 1);
    const int j = std::clamp(static_cast<int>(std::floor((x.at("v").get<double>() - v0) / (v1 - v0) * n)), 0, n - 1);
    bool near = false;
    for (int di = -1; di <= 1 && !near; ++di)
      for (int dj = -1; dj <= 1 && !near; ++dj) near = lit.count({i + di, j + dj}) > 0;
    EXPECT_TRUE(near) << surf << ": " << x.at("kind") << " vertex at (" << x.at("u") << ", " << x.at("v")
                      << ") outside the lit pixels";
  }
}

TEST(cli_polysurf_corpus, EverySurfaceGetsAGraphOrASurfaceProperty) {
  TempDir dir;
  const std::string corpus = dir.path("corpus");
  const std::string gen = std::string(JETRIDGE_SOURCE_DIR) + "/tests/polysurf_corpus/make_corpus.py";
  ASSERT_EQ(std::system(("/usr/bin/python3 " + shell_quoted(gen) + " " + shell_quoted(corpus)).c_str()), 0);
  std::vector<std::filesystem::path> files;
  for (const auto& e : std::filesystem::directory_iterator(corpus)) files.push_back(e.path());
  std::sort(files.begin(), files.end());
  ASSERT_GE(files.size(), 30u);
  int graphs = 0, refused = 0, limited = 0, on_boundary = 0;
  for (const auto& f : files) {
    const std::string name = f.stem().string(), json = dir.path(name + ".json");
    const CliRun r = run_cli(dir, "polysurf topology " + shell_quoted(f.string()) + " --json " + shell_quoted(json) +
                                      " --time-limit " + time_limit_for(name));
    ASSERT_TRUE(r.status == 0 || r.status == 1) << name << ": status " << r.status << "\n" << r.err;
    EXPECT_EQ(r.err.find("out of memory"), std::string::npos) << name << ": " << r.err;
    if (r.status == 0) {
      ++graphs;
      const nlohmann::json g = nlohmann::json::parse(testing::read_file(json));
      EXPECT_EQ(g.at("complete"), true) << name;
      EXPECT_TRUE(g.at("degree_violations").empty()) << name << ": " << g.at("degree_violations");
      int kinds = 0;
      for (const char* k : {"umbilic-1", "umbilic-3", "purple", "critical", "border", "regular"})
        kinds += g.at("counts").at(k).get<int>();
      EXPECT_EQ(kinds, static_cast<int>(g.at("vertices").size())) << name;
      EXPECT_EQ(g.at("systems").at("S_u").at("in_domain").get<int>(),
                g.at("counts").at("umbilic-1").get<int>() + g.at("counts").at("umbilic-3").get<int>())
          << name;
      check_graph_against_plot(dir, f.string(), g);
      continue;
    }
    if (r.err.find("time limit of") != std::string::npos) {
      ++limited;
      const nlohmann::json g = nlohmann::json::parse(testing::read_file(json));
      EXPECT_EQ(g.at("complete"), false) << name;
      EXPECT_EQ(g.at("stopped").at("reason"), "time limit") << name;
      continue;
    }
    // A study point exactly on a side of the domain (parametric-3: its umbilic is on v = 0, where
    // B vanishes): a property of the surface with its domain, named with the side and what to do.
    if (r.err.find("the domain's boundary") != std::string::npos) {
      ++on_boundary;
      EXPECT_NE(r.err.find("choose a domain"), std::string::npos) << name << ": " << r.err;
      EXPECT_FALSE(std::filesystem::exists(json)) << name;
      continue;
    }
    ++refused;
    EXPECT_NE(r.err.find("§7.3.1"), std::string::npos) << name << ": a refusal that is not a property of the surface: "
                                                      << r.err;
    EXPECT_FALSE(std::filesystem::exists(json)) << name;
  }
  std::printf("corpus: %zu surfaces, %d graphs, %d refused (§7.3.1), %d with a study point on the domain's side, %d at "
              "the time limit\n",
              files.size(), graphs, refused, on_boundary, limited);
  EXPECT_GE(graphs, 10);  // the cubic height functions take about a second each
}

}  // namespace
}  // namespace jetridge
