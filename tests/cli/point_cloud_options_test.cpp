// Options that make sense only for meshes are refused on point clouds, in one line.
#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <algorithm>
#include <cstdlib>
#include <unistd.h>
#include <filesystem>
#include <fstream>
#include <string>

namespace {
std::string slurp(const std::string& p) {
  std::ifstream in(p);
  return {std::istreambuf_iterator<char>(in), {}};
}
}  // namespace

TEST(cli_point_cloud, RingsAreRefusedNeighborsAreUsed) {
  namespace fs = std::filesystem;
  const fs::path dir = fs::temp_directory_path() / ("jetridge_pc_" + std::to_string(::getpid()));
  fs::create_directories(dir);
  const std::string xyz = (dir / "p.xyz").string(), out = (dir / "o.csv").string(), err = (dir / "err.txt").string();
  {
    std::ofstream f(xyz);
    for (int j = 0; j < 20; ++j)
      for (int i = 0; i < 20; ++i) {
        const double x = 0.05 * i, y = 0.05 * j;
        f << x << ' ' << y << ' ' << 0.5 * (x * x + y * y) << '\n';
      }
  }
  const std::string cli = JETRIDGE_CLI;
  int rc = std::system((cli + " curvature " + xyz + " -o " + out + " --rings 2 -q 2> " + err).c_str());
  EXPECT_NE(rc, 0);
  EXPECT_FALSE(fs::exists(out));
  const std::string msg = slurp(err);
  EXPECT_NE(msg.find("--rings needs a mesh"), std::string::npos) << msg;
  EXPECT_EQ(std::count(msg.begin(), msg.end(), '\n'), 1);

  rc = std::system((cli + " curvature " + xyz + " -o " + out + " --neighbors 20 -q 2> " + err).c_str());
  EXPECT_EQ(rc, 0) << slurp(err);
  ASSERT_TRUE(fs::exists(out));
  // Paraboloid z = (x^2 + y^2)/2 at the origin side: k1 = k2 = 1 at (0, 0) up to the fit's error.
  std::ifstream csv(out);
  std::string header, first;
  std::getline(csv, header);
  std::getline(csv, first);
  double v[8];
  std::sscanf(first.c_str(), "%lf,%lf,%lf,%lf,%lf,%lf,%lf,%lf", &v[0], &v[1], &v[2], &v[3], &v[4], &v[5], &v[6], &v[7]);
  EXPECT_NEAR(std::abs(v[6]), 1.0, 1e-2);
  EXPECT_NEAR(std::abs(v[7]), 1.0, 1e-2);
  fs::remove_all(dir);
}
