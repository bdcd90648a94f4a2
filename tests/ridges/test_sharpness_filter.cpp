// The sharpness filter of §5.5 against the strength filter, on the situation
// of Fig. 5.16: on a cylinder every point is a ridge point (the principal
// curvature is constant along its line), so crest lines appear there, as long
// and as strong as real ones; their sharpness (|k''| along the line) is ~0.
// One mesh, two components: a cylinder of radius 0.25 and a rounded ridge
// z = -sqrt(x^2 + e^2), whose crest x = 0 has |k| = 1/e and k'' = 3/e^3.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/ridges.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace jetridge;

namespace {

// z = g(x) over [x0, x1] x [0, 2] on a jittered grid, shifted by dy in y.
void add_extrusion(TriMesh& m, double (*g)(double), double x0, double x1, double dy, int nx, int ny, unsigned seed) {
  std::mt19937 rng(seed);
  std::uniform_real_distribution<double> U(-0.3, 0.3);
  const index_t base = static_cast<index_t>(m.num_vertices());
  const double hx = (x1 - x0) / nx, hy = 2.0 / ny;
  for (int j = 0; j <= ny; ++j)
    for (int i = 0; i <= nx; ++i) {
      const double x = x0 + (i + (i > 0 && i < nx ? U(rng) : 0)) * hx;
      const double y = (j + (j > 0 && j < ny ? U(rng) : 0)) * hy;
      m.positions.insert(m.positions.end(), {x, y + dy, g(x)});
    }
  auto id = [&](int i, int j) { return base + j * (nx + 1) + i; };
  for (int j = 0; j < ny; ++j)
    for (int i = 0; i < nx; ++i) {
      m.triangles.insert(m.triangles.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1)});
      m.triangles.insert(m.triangles.end(), {id(i, j), id(i + 1, j + 1), id(i, j + 1)});
    }
}

double cylinder(double x) { return -std::sqrt(0.25 * 0.25 - x * x); }
double sharp_ridge(double x) { return -std::sqrt(x * x + 0.1 * 0.1); }
double soft_ridge(double x) { return -std::sqrt(x * x + 0.8 * 0.8); }

// Which component a line is on: 0 cylinder (y in [0, 2]), 1 sharp ridge, 2 soft ridge.
int component(const RidgeLine& l) { return l.points[1] < 2.5 ? 0 : l.points[1] < 5.5 ? 1 : 2; }

}  // namespace

TEST(SharpnessFilter, RemovesTheCrestsOfACylinderThatTheStrengthFilterKeeps) {
  // Two real crests, sharp (e = 0.1: |k| = 10, k'' = 3000) and soft (e = 0.8:
  // |k| = 1.25, k'' = 5.9), and a cylinder of radius 0.25 (|k| = 4, k'' = 0).
  TriMesh m;
  add_extrusion(m, cylinder, -0.2, 0.2, 0.0, 40, 100, 1);
  add_extrusion(m, sharp_ridge, -0.5, 0.5, 3.0, 100, 100, 2);
  add_extrusion(m, soft_ridge, -1.0, 1.0, 6.0, 100, 100, 3);
  const std::vector<MongeForm> monge = estimate_mesh(m, EstimateOptions{});
  RidgeOptions crest;
  crest.crest = true;
  const RidgeReport all = extract_ridges(view(m), monge, crest);
  double strength[3] = {0, 0, 0}, sharpness[3] = {0, 0, 0};
  for (const RidgeLine& l : all.lines) {
    const int c = component(l);
    if (c > 0 && l.length > 1.5) {  // the real crests run along x = 0
      for (std::size_t i = 0; i < l.num_points(); ++i) EXPECT_LT(std::abs(l.points[3 * i]), 0.02) << c;
    }
    if (c > 0 && l.length < 1.5) continue;
    strength[c] = std::max(strength[c], l.strength);
    sharpness[c] = std::max(sharpness[c], l.sharpness);
  }
  std::printf("strongest crest per component (cylinder, sharp, soft): strength %.3g %.3g %.3g, sharpness %.3g %.3g %.3g\n",
              strength[0], strength[1], strength[2], sharpness[0], sharpness[1], sharpness[2]);
  EXPECT_NEAR(strength[1], 2 / 0.1, 0.1 * 20);
  EXPECT_NEAR(strength[2], 2 / 0.8, 0.1 * 2.5);
  // The cylinder's spurious crests are stronger than the soft real one...
  ASSERT_GT(strength[0], strength[2]);
  // ...so a strength threshold that keeps both real crests keeps some of them;
  RidgeOptions by_strength = crest;
  by_strength.filter = RidgeFilter::strength;
  by_strength.threshold = 0.9 * strength[2];
  int kept[3] = {0, 0, 0};
  for (const RidgeLine& l : extract_ridges(view(m), monge, by_strength).lines) ++kept[component(l)];
  EXPECT_GT(kept[0], 0);
  EXPECT_GT(kept[1], 0);
  EXPECT_GT(kept[2], 0);
  // a sharpness threshold that keeps both real crests keeps none of them.
  RidgeOptions by_sharpness = crest;
  by_sharpness.filter = RidgeFilter::sharpness;
  by_sharpness.threshold = 0.5 * sharpness[2];
  int left[3] = {0, 0, 0};
  for (const RidgeLine& l : extract_ridges(view(m), monge, by_sharpness).lines) ++left[component(l)];
  EXPECT_EQ(left[0], 0);
  EXPECT_GT(left[1], 0);
  EXPECT_GT(left[2], 0);
}
