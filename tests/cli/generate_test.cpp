// `jetridge generate SURFACE -o OUT.off`: each surface's mesh read back, its
// parameters honoured, bad parameters refused in one line with no output.
#include <jetridge/io.hpp>
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

#include <sys/wait.h>

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <set>

#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::TempDir;
using testing::CliRun;
using testing::run_cli;

long euler(const TriMesh& m) {
  std::set<std::pair<index_t, index_t>> edges;
  for (std::size_t f = 0; f < m.num_faces(); ++f)
    for (int k = 0; k < 3; ++k) {
      const index_t a = m.triangles[3 * f + k], b = m.triangles[3 * f + (k + 1) % 3];
      edges.insert({std::min(a, b), std::max(a, b)});
    }
  return static_cast<long>(m.num_vertices()) - static_cast<long>(edges.size()) + static_cast<long>(m.num_faces());
}

// Largest |F| / |grad F| over the vertices (as read back from the OFF file).
double max_distance(const TriMesh& m, const ImplicitSurface& s) {
  double d = 0;
  for (std::size_t v = 0; v < m.num_vertices(); ++v) d = std::max(d, s.distance_estimate(&m.positions[3 * v]));
  return d;
}

void expect_refused(const TempDir& dir, const std::string& args, const std::string& word, const std::string& output) {
  const CliRun r = run_cli(dir, args);
  EXPECT_NE(r.status, 0) << args;
  // One line of ours ("jetridge: ..."), or CLI11's message and its "Run with --help" line.
  EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
  EXPECT_LT(r.err.size(), 200u) << r.err;
  EXPECT_NE(r.err.find(word), std::string::npos) << r.err;
  EXPECT_FALSE(std::filesystem::exists(output)) << args;
}

}  // namespace

TEST(CliGenerate, EllipsoidWithAxesAndFrequency) {
  TempDir dir;
  const std::string out = dir.path("e.off");
  const CliRun r = run_cli(dir, "generate ellipsoid --axes 2 1.5 1 --frequency 10 -o '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NE(r.out.find("1002 vertices, 2000 faces"), std::string::npos) << r.out;
  const TriMesh m = read_mesh(out);
  ASSERT_EQ(m.num_vertices(), 1002u);
  EXPECT_EQ(euler(m), 2);
  EXPECT_GT(signed_volume(view(m)), 0);
  EXPECT_LT(max_distance(m, Ellipsoid(2, 1.5, 1)), 1e-6);  // on the asked ellipsoid
  EXPECT_GT(max_distance(m, Ellipsoid()), 0.1);            // and not the default ellipsoid
  // The default: about 10k vertices (frequency 32).
  const CliRun d = run_cli(dir, "generate ellipsoid -o '" + out + "'");
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_EQ(read_mesh(out).num_vertices(), 10242u);
  const CliRun v = run_cli(dir, "generate ellipsoid --vertices 2000 -o '" + out + "'");
  ASSERT_EQ(v.status, 0) << v.err;
  EXPECT_EQ(read_mesh(out).num_vertices(), 1962u);  // frequency 14
}

TEST(CliGenerate, TorusGridAndRadii) {
  TempDir dir;
  const std::string out = dir.path("t.off");
  const CliRun r = run_cli(dir, "generate torus -R 2 -r 0.5 --around 60 --tube 20 -o '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const TriMesh m = read_mesh(out);
  EXPECT_EQ(m.num_vertices(), 1200u);
  EXPECT_EQ(m.num_faces(), 2400u);
  EXPECT_EQ(euler(m), 0);
  EXPECT_GT(signed_volume(view(m)), 0);
  // The quartic's gradient is ~8 R^2 r on the surface: distances, not residuals.
  EXPECT_LT(max_distance(m, Torus(2, 0.5)), 1e-6);
  const CliRun d = run_cli(dir, "generate torus --vertices 5000 -o '" + out + "'");
  ASSERT_EQ(d.status, 0) << d.err;
  EXPECT_NEAR(static_cast<double>(read_mesh(out).num_vertices()), 5000, 100);
}

TEST(CliGenerate, BlendIsClosedAndReproducible) {
  TempDir dir;
  const std::string a = dir.path("a.off"), b = dir.path("b.off");
  const CliRun r = run_cli(dir, "generate blend --vertices 3000 -o '" + a + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  ASSERT_EQ(run_cli(dir, "generate blend --vertices 3000 -o '" + b + "'").status, 0);
  EXPECT_EQ(testing::read_file(a), testing::read_file(b));  // same seed, same file
  const TriMesh m = read_mesh(a);
  EXPECT_NEAR(static_cast<double>(m.num_vertices()), 3000, 450);
  EXPECT_EQ(euler(m), 2);
  EXPECT_TRUE(diagnose(view(m)).closed());
  EXPECT_GT(signed_volume(view(m)), 0);
  EXPECT_LT(max_distance(m, EllipsoidBlend()), 1e-6);
  // Explicit criteria: a coarser radius bound gives fewer vertices.
  ASSERT_EQ(run_cli(dir, "generate blend --radius 0.03 --angle 25 -o '" + b + "'").status, 0);
  EXPECT_LT(read_mesh(b).num_vertices(), m.num_vertices() / 2);
}

TEST(CliGenerate, HeightFieldsStillWork) {
  TempDir dir;
  const std::string out = dir.path("z.off");
  const CliRun r = run_cli(dir, "generate bezier -n 10 -o '" + out + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_EQ(read_mesh(out).num_vertices(), 121u);
  ASSERT_EQ(run_cli(dir, "generate poly -n 4 --perturb 0.5 --seed 3 -o '" + out + "'").status, 0);
  EXPECT_EQ(read_mesh(out).num_vertices(), 25u);
}

TEST(CliGenerate, BadParametersAreRefusedWithoutOutput) {
  TempDir dir;
  const std::string out = dir.path("x.off");
  const std::string o = " -o '" + out + "'";
  expect_refused(dir, "generate torus --around 10 --tube 7" + o, "even", out);
  expect_refused(dir, "generate torus --around 10" + o, "--tube", out);
  expect_refused(dir, "generate torus -R 1 -r 2" + o, "r < R", out);
  expect_refused(dir, "generate ellipsoid --axes 1 0 1" + o, "axes", out);
  expect_refused(dir, "generate ellipsoid --axes 1 2" + o, "axes", out);
  expect_refused(dir, "generate blend --angle 45" + o, "angle", out);
  expect_refused(dir, "generate sphere" + o, "subcommand", out);
  const std::string ply = dir.path("x.ply");
  expect_refused(dir, "generate ellipsoid -o '" + ply + "'", ".off", ply);
  expect_refused(dir, "generate ellipsoid", "--output", out);
  EXPECT_TRUE(dir.entries().empty());
}

TEST(CliGenerate, HelpExplainsParametersAndDefaults) {
  TempDir dir;
  for (const std::string surface : {"ellipsoid", "torus", "blend", "bezier"}) {
    const CliRun r = run_cli(dir, "generate " + surface + " --help");
    EXPECT_EQ(r.status, 0);
    EXPECT_NE(r.out.find("--output"), std::string::npos) << surface;
  }
  const CliRun e = run_cli(dir, "generate ellipsoid --help");
  EXPECT_NE(e.out.find("[1,0.8,0.6]"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("=10242"), std::string::npos) << e.out;
  EXPECT_NE(e.out.find("umbilics"), std::string::npos) << e.out;
  const CliRun t = run_cli(dir, "generate torus --help");
  EXPECT_NE(t.out.find("=0.4"), std::string::npos) << t.out;
  const CliRun b = run_cli(dir, "generate blend --help");
  EXPECT_NE(b.out.find("=40000"), std::string::npos) << b.out;
  EXPECT_NE(b.out.find("0.15^2"), std::string::npos) << b.out;  // the equation itself
  EXPECT_NE(b.out.find("Surface_mesher"), std::string::npos) << b.out;
}

}  // namespace jetridge
