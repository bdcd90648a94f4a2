// `jetridge generate SURFACE --irregular --noise S`: the library's imperfect meshes from the CLI
// (tests/surfaces/test_imperfect_meshes.cpp checks them in depth), read back from the OFF file.
#include <jetridge/io.hpp>
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <filesystem>

#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::CliRun;
using testing::run_cli;
using testing::TempDir;

// RMS of |F| / |grad F| over the vertices, per mean edge.
double rms_distance_per_edge(const TriMesh& m, const ImplicitSurface& s) {
  double sum = 0;
  for (std::size_t v = 0; v < m.num_vertices(); ++v) sum += std::pow(s.distance_estimate(&m.positions[3 * v]), 2);
  return std::sqrt(sum / static_cast<double>(m.num_vertices())) / mean_edge_length(view(m));
}

}  // namespace

TEST(CliGenerateImperfect, NoiseOnTheGeodesicEllipsoidHasTheAskedSigma) {
  TempDir dir;
  const std::string clean = dir.path("e.off"), noisy = dir.path("n.off");
  ASSERT_EQ(run_cli(dir, "generate ellipsoid --vertices 4000 -o '" + clean + "'").status, 0);
  const CliRun r = run_cli(dir, "generate ellipsoid --vertices 4000 --noise 0.03 --noise-seed 5 -o '" + noisy + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const TriMesh a = read_mesh(clean), b = read_mesh(noisy);
  ASSERT_EQ(a.num_vertices(), b.num_vertices());
  EXPECT_EQ(a.triangles, b.triangles);
  EXPECT_LT(rms_distance_per_edge(a, Ellipsoid()), 1e-12);
  // 3962 draws: the sample deviation within 6 % (its own error is 1.1 %).
  EXPECT_NEAR(rms_distance_per_edge(b, Ellipsoid()) / 0.03, 1.0, 0.06);
}

TEST(CliGenerateImperfect, IrregularMeshesHaveAboutTheAskedCount) {
  TempDir dir;
  const std::string e = dir.path("e.off"), b = dir.path("b.off");
  CliRun r = run_cli(dir, "generate ellipsoid --irregular --vertices 3000 -o '" + e + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  const TriMesh m = read_mesh(e);
  EXPECT_NEAR(static_cast<double>(m.num_vertices()), 3000, 300);
  EXPECT_TRUE(diagnose(view(m)).closed());
  r = run_cli(dir, "generate bezier --irregular -n 59 --noise 0.01 -o '" + b + "'");
  ASSERT_EQ(r.status, 0) << r.err;
  EXPECT_NEAR(static_cast<double>(read_mesh(b).num_vertices()), 3600, 360);
}

TEST(CliGenerateImperfect, OptionsThatDoNotApplyAreRefused) {
  TempDir dir;
  const std::string out = dir.path("x.off");
  for (const std::string args : {"generate ellipsoid --irregular --frequency 10", "generate bezier --irregular --perturb 0.5",
                                 "generate blend --irregular --angle 20", "generate torus --noise -1"}) {
    const CliRun r = run_cli(dir, args + " -o '" + out + "'");
    EXPECT_NE(r.status, 0) << args;
    EXPECT_LE(std::count(r.err.begin(), r.err.end(), '\n'), 2) << r.err;
    EXPECT_FALSE(std::filesystem::exists(out)) << args;
  }
}

}  // namespace jetridge
