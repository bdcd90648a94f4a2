// The picture and viewer options of the CLI: --color, --range, --up, marker filters, the
// coloured PLY, `jetridge view`; refusals before any work, no file left behind.
#include <gtest/gtest.h>

#include <algorithm>
#include <filesystem>

#include "cli/cli_run.hpp"

namespace jetridge::testing {
namespace {

class PictureViewCli : public ::testing::Test {
 protected:
  void SetUp() override {
    mesh = shell_quoted(dir.path("g.off"));
    ASSERT_EQ(run_cli(dir, "generate bezier -n 40 -o " + mesh).status, 0);
  }
  TempDir dir;
  std::string mesh;
  std::string at(const char* name) { return shell_quoted(dir.path(name)); }
  bool exists(const char* name) { return std::filesystem::exists(dir.path(name)); }
};

TEST_F(PictureViewCli, ColouredPicturesPlyAndPage) {
  CliRun r = run_cli(dir, "curvature " + mesh + " -o " + at("q.ply") + " --color gauss --png " + at("k.png") + " -q");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(exists("k.png"));
  const std::string ply = read_file(dir.path("q.ply"));
  EXPECT_NE(ply.find("property float quality\nproperty uchar red\n"), std::string::npos);
  r = run_cli(dir, "ridges " + mesh + " --report " + at("r.json") + " --png " + at("r.png") +
                       " --color shape-index --range -1,1 --up y --umbilics lines --no-turning --no-purple -q");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_TRUE(exists("r.png"));
  r = run_cli(dir, "curvature " + mesh + " -o " + at("q.csv") + " -q");
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_cli(dir, "view " + mesh + " --ridges " + at("r.json") + " --curvature " + at("q.csv") + " -o " + at("v.html"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("ridge lines"), std::string::npos);
  const std::string html = read_file(dir.path("v.html"));
  EXPECT_NE(html.find("id=\"jr-segments\""), std::string::npos);
  EXPECT_NE(html.find("id=\"jr-k1\""), std::string::npos);
  // Without --curvature the jets are fitted; --no-jets leaves them out.
  r = run_cli(dir, "view " + mesh + " --no-jets -o " + at("bare.html") + " -q");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_file(dir.path("bare.html")).find("id=\"jr-k1\""), std::string::npos);
}

TEST_F(PictureViewCli, Refusals) {
  for (const std::string& args : {
           "ridges " + mesh + " --png " + at("a.png") + " --color k3",
           "ridges " + mesh + " --png " + at("a.png") + " --color k1 --range 2,1",
           "ridges " + mesh + " --png " + at("a.png") + " --range -1,1",
           "ridges " + mesh + " --png " + at("a.png") + " --up w",
           "ridges " + mesh + " --png " + at("a.png") + " --umbilics some",
           "ridges " + mesh + " --report " + at("a.json") + " --color k1",  // --color needs --png
           "curvature " + mesh + " -o " + at("a.csv") + " --up y",         // --up needs --png
           "view " + mesh + " -o " + at("a.txt"),
           "view " + mesh + " --curvature " + at("missing.csv") + " -o " + at("a.html"),
           "view " + mesh + " --ridges " + at("g.off") + " -o " + at("a.html"),
       }) {
    const CliRun r = run_cli(dir, args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_FALSE(r.err.empty()) << args;
    EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n') <= 2, true) << r.err;
  }
  for (const char* f : {"a.png", "a.json", "a.csv", "a.txt", "a.html"}) EXPECT_FALSE(exists(f)) << f;
}

// A polynomial surface's page with its certified graph; the graph must be of that surface.
TEST_F(PictureViewCli, SurfaceWithItsCertifiedGraph) {
  dir.write("s.surf", "domain -1 1 -1 1\nheight u^3 + 2*u*v^2 - v^3 + u^2*v + u*v\n");
  dir.write("t.surf", "domain 0 1 0 1\nheight u^3 + 2*u*v^2 - v^3 + u^2*v + u*v\n");
  CliRun r = run_cli(dir, "polysurf topology " + at("s.surf") + " --json " + at("g.json"));
  ASSERT_EQ(r.status, 0) << r.err;
  r = run_cli(dir, "view " + at("s.surf") + " --topology " + at("g.json") + " --grid 30 -o " + at("s.html"));
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("900 vertices"), std::string::npos) << r.out;
  EXPECT_NE(r.out.find("certified graph of 147 vertices"), std::string::npos) << r.out;
  const std::string html = read_file(dir.path("s.html"));
  EXPECT_NE(html.find("\"graph_edges\""), std::string::npos);
  for (const std::string& args : {
           "view " + mesh + " --topology " + at("g.json") + " -o " + at("a.html"),            // not a .surf
           "view " + at("t.surf") + " --topology " + at("g.json") + " -o " + at("a.html"),    // another domain
           "view " + at("s.surf") + " --topology " + at("s.surf") + " -o " + at("a.html"),    // not JSON
           "view " + at("s.surf") + " --grid 1 -o " + at("a.html"),
       }) {
    r = run_cli(dir, args);
    EXPECT_NE(r.status, 0) << args;
    EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 2) << args << ": " << r.err;
  }
  EXPECT_FALSE(exists("a.html"));
}

}  // namespace
}  // namespace jetridge::testing
