// `jetridge ridges CLOUD`: a point cloud (XYZ with or without normals, PLY without faces)
// goes through the surface reconstruction; the outputs are those of a mesh plus what the
// reconstruction did. CGAL's sample clouds (kitten, oni, hippo) run and give a picture.
#include <jetridge/io.hpp>
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>

#include <algorithm>
#include <cstdio>
#include <filesystem>
#include <string>

#include "cli/cli_run.hpp"
#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

using testing::CliRun;
using testing::read_file;
using testing::run_cli;
using testing::shell_quoted;
using testing::TempDir;

std::string xyz_text(const PointCloud& c) {
  std::string s;
  char line[160];
  for (std::size_t i = 0; i < c.num_points(); ++i) {
    const double* p = &c.positions[3 * i];
    if (c.has_normals()) {
      const double* n = &c.normals[3 * i];
      std::snprintf(line, sizeof line, "%.17g %.17g %.17g %.17g %.17g %.17g\n", p[0], p[1], p[2], n[0], n[1], n[2]);
    } else {
      std::snprintf(line, sizeof line, "%.17g %.17g %.17g\n", p[0], p[1], p[2]);
    }
    s += line;
  }
  return s;
}

TEST(CliPointCloudRidges, EllipsoidCloudGivesFourUmbilicsAndTheSurfaceInTheReport) {
  TempDir dir;
  for (const bool normals : {false, true}) {
    const PointCloud cloud = sample_ellipsoid(Ellipsoid(1, 0.8, 0.6), 10000, 21, normals);
    const std::string in = dir.write(normals ? "en.xyz" : "e.xyz", xyz_text(cloud));
    const std::string report = dir.path("r.json"), png = dir.path("r.png"), vtk = dir.path("r.vtk");
    const CliRun r = run_cli(dir, "ridges " + shell_quoted(in) + " -o " + shell_quoted(vtk) + " --report " +
                                      shell_quoted(report) + " --png " + shell_quoted(png) + " --threads 2");
    ASSERT_EQ(r.status, 0) << r.err;
    EXPECT_NE(r.out.find("10000 points (cloud)"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("advancing front: 10000 points used"), std::string::npos) << r.out;
    EXPECT_NE(r.out.find("umbilics   4:"), std::string::npos) << r.out;
    const nlohmann::json j = nlohmann::json::parse(read_file(report));
    ASSERT_TRUE(j.contains("point_cloud_surface"));
    const auto& s = j["point_cloud_surface"];
    EXPECT_EQ(s["points"], 10000);
    EXPECT_EQ(s["points_used"], 10000);
    EXPECT_EQ(s["faces"], 2 * 10000 - 4);
    EXPECT_EQ(s["boundary_edges"], 0);
    EXPECT_EQ(s["closed_components"], 1);
    EXPECT_EQ(j["vertices"], 10000);
    EXPECT_EQ(j["umbilics"].size(), 4u);
    EXPECT_TRUE(j["timings_s"].contains("surface"));
    EXPECT_GT(std::filesystem::file_size(png), 1000u);
    EXPECT_GT(std::filesystem::file_size(vtk), 1000u);
  }
}

TEST(CliPointCloudRidges, RingsNeedAMeshAndAFlatCloudIsRefusedInOneLine) {
  TempDir dir;
  const std::string in = dir.write("e.xyz", xyz_text(sample_ellipsoid(Ellipsoid(1, 0.8, 0.6), 500, 1)));
  CliRun r = run_cli(dir, "ridges " + shell_quoted(in) + " --report " + shell_quoted(dir.path("r.json")) + " --rings 2");
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("--rings needs a mesh"), std::string::npos) << r.err;
  std::string flat;
  for (int i = 0; i < 20; ++i)
    for (int j = 0; j < 20; ++j) flat += std::to_string(0.05 * i) + " " + std::to_string(0.05 * j) + " 0\n";
  r = run_cli(dir, "ridges " + shell_quoted(dir.write("flat.xyz", flat)) + " --report " + shell_quoted(dir.path("r.json")));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("do not span 3D space"), std::string::npos) << r.err;
  EXPECT_EQ(std::count(r.err.begin(), r.err.end(), '\n'), 1) << r.err;
  EXPECT_FALSE(std::filesystem::exists(dir.path("r.json")));
}

TEST(CliPointCloudRidges, GenerateWritesTheSeededSampleExactly) {
  TempDir dir;
  const std::string out = dir.path("e.xyz");
  CliRun r = run_cli(dir, "generate ellipsoid --points 1000 --normals --seed 3 -o " + shell_quoted(out));
  ASSERT_EQ(r.status, 0) << r.err;
  const SurfaceSample s = read_surface(out);
  ASSERT_FALSE(s.is_mesh);
  const PointCloud c = sample_ellipsoid(Ellipsoid(1, 0.8, 0.6), 1000, 3, true);
  EXPECT_EQ(s.cloud.positions, c.positions);  // shortest round-trip decimals: the same doubles
  EXPECT_EQ(s.cloud.normals, c.normals);
  r = run_cli(dir, "generate bezier --points 500 -o " + shell_quoted(dir.path("b.xyz")));
  ASSERT_EQ(r.status, 0) << r.err;
  const SurfaceSample b = read_surface(dir.path("b.xyz"));
  EXPECT_EQ(b.cloud.num_points(), 500u);
  EXPECT_FALSE(b.cloud.has_normals());
  for (std::size_t i = 0; i < 500; ++i) {
    EXPECT_GE(b.cloud.positions[3 * i], 0.0);
    EXPECT_LE(b.cloud.positions[3 * i], 1.0);
  }
  r = run_cli(dir, "generate ellipsoid --points 100 -o " + shell_quoted(dir.path("e.off")));
  EXPECT_NE(r.status, 0);
  EXPECT_NE(r.err.find("*.xyz"), std::string::npos) << r.err;
}

// CGAL's sample point clouds, from Debian's libcgal-dev (skipped without it).
TEST(CliPointCloudRidges, CgalSampleCloudsRunAndGiveAPicture) {
  const std::string tarball = "/usr/share/doc/libcgal-dev/data.tar.gz";
  if (!std::filesystem::exists(tarball)) GTEST_SKIP() << tarball << " not installed";
  TempDir dir;
  const char* clouds[] = {"kitten.xyz", "oni.ply", "hippo1.ply"};
  std::string members;
  for (const char* c : clouds) members += " data/points_3/" + std::string(c);
  ASSERT_EQ(std::system(("tar -xzf " + tarball + " -C " + shell_quoted(dir.path("")) + members).c_str()), 0);
  for (const char* c : clouds) {
    const std::string in = dir.path("data/points_3/" + std::string(c)), png = dir.path(std::string(c) + ".png");
    const std::string report = dir.path(std::string(c) + ".json");
    const CliRun r = run_cli(dir, "ridges " + shell_quoted(in) + " --png " + shell_quoted(png) + " --report " +
                                      shell_quoted(report) + " --threads 2");
    ASSERT_EQ(r.status, 0) << c << ": " << r.err;
    std::printf("[ %s ]\n%s", c, r.out.c_str());
    EXPECT_GT(std::filesystem::file_size(png), 10000u) << c;
    const nlohmann::json j = nlohmann::json::parse(read_file(report));
    // Most points are on the surface, and there are ridge lines.
    EXPECT_GT(j["point_cloud_surface"]["points_used"].get<double>(), 0.95 * j["vertices"].get<double>()) << c;
    EXPECT_GT(j["ridge_lines"].size(), 10u) << c;
  }
}

}  // namespace
}  // namespace jetridge
