// The fit does not depend on the model's units: the same mesh scaled by 1e±300, 1e±150 and 1
// gives the same normals and the same curvatures up to the scale factor (k scales by 1/s),
// with no vertex failed or lowered in degree. Before the neighbourhood was normalized, 1e300
// and 1e-300 failed every vertex (squares overflowed or vanished) and 1e-77 lowered the degree.
#include <jetridge/differential_quantities.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdio>
#include <random>

using namespace jetridge;

namespace {

// z = 0.3 sin(2x) cos(3y) + 0.2 x^2 on a perturbed (n+1)^2 grid of step h.
TriMesh wavy_grid(int n, double h) {
  TriMesh m;
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> U(0, 0.4);
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = (i - n / 2.0 + U(g)) * h, y = (j - n / 2.0 + U(g)) * h;
      m.positions.insert(m.positions.end(), {x, y, 0.3 * std::sin(2 * x) * std::cos(3 * y) + 0.2 * x * x});
    }
  auto id = [n](int i, int j) { return static_cast<index_t>(j * (n + 1) + i); };
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i)
      m.triangles.insert(m.triangles.end(), {id(i, j), id(i + 1, j), id(i + 1, j + 1), id(i, j), id(i + 1, j + 1), id(i, j + 1)});
  return m;
}

TEST(ScaleInvariance, CurvaturesScaleWithTheMesh) {
  const TriMesh base = wavy_grid(24, 0.05);
  EstimateOptions o;
  o.threads = 1;
  const std::vector<MongeForm> ref = estimate_mesh(base, o);
  double kmax = 0;
  for (const MongeForm& m : ref) {
    ASSERT_EQ(m.flags & monge_flag::failed, 0u);
    kmax = std::max({kmax, std::abs(m.k1), std::abs(m.k2)});
  }
  for (double s : {1e300, 1e-300, 1e150, 1e-150, 1e-77, 1.0}) {
    SCOPED_TRACE("scale " + std::to_string(std::log10(s)));
    TriMesh scaled = base;
    for (double& x : scaled.positions) x *= s;
    const std::vector<MongeForm> got = estimate_mesh(scaled, o);
    ASSERT_EQ(got.size(), ref.size());
    std::size_t failed = 0, lowered = 0, flipped = 0;
    for (std::size_t v = 0; v < ref.size(); ++v) {
      failed += (got[v].flags & monge_flag::failed) != 0;
      lowered += (got[v].flags & monge_flag::degree_lowered) != (ref[v].flags & monge_flag::degree_lowered);
      if (got[v].flags & monge_flag::failed) continue;
      EXPECT_EQ(got[v].degree, ref[v].degree) << "vertex " << v;
      // The orientation comes from the mesh's vertex normals, computed in the model's units
      // (unit_scale): no flips at any scale (checked below); the comparison is written up to the
      // normal's sign so that a flip shows as a count, not as hundreds of failures.
      const double dot = got[v].n[0] * ref[v].n[0] + got[v].n[1] * ref[v].n[1] + got[v].n[2] * ref[v].n[2];
      const double o = dot < 0 ? -1.0 : 1.0;
      flipped += dot < 0;
      // Rounding the scaled coordinates perturbs them by 1e-16 relative: curvatures agree to 1e-8 of the largest.
      EXPECT_NEAR(o * (dot < 0 ? got[v].k2 : got[v].k1) * s, ref[v].k1, 1e-8 * kmax) << "vertex " << v;
      EXPECT_NEAR(o * (dot < 0 ? got[v].k1 : got[v].k2) * s, ref[v].k2, 1e-8 * kmax) << "vertex " << v;
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(o * got[v].n[k], ref[v].n[k], 1e-8) << "vertex " << v;
        EXPECT_NEAR(got[v].origin[k] / s, ref[v].origin[k], 1e-8) << "vertex " << v;
      }
      // Third order: b scales by 1/s^2, representable down to 1e-150 and up to 1e150 here.
      if (std::abs(std::log10(s)) <= 150)
        for (int k = 0; k < 4; ++k) EXPECT_NEAR(got[v].b[k] * s * s, ref[v].b[k], 1e-6 * kmax) << "vertex " << v;
    }
    EXPECT_EQ(failed, 0u);
    EXPECT_EQ(lowered, 0u);
    // The same orientation at every scale (before the normals were computed in the model's units,
    // about half flipped at 1e+-300, where the edges' cross products overflowed or vanished).
    EXPECT_EQ(flipped, 0u);
    std::printf("scale 1e%+.0f: %zu of %zu normals flipped by the orientation\n", std::log10(s), flipped, ref.size());
  }
}

}  // namespace
