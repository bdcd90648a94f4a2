// Triangulated (perturbed) grids over height fields.
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

using jetridge::height_field_grid;
using jetridge::HeightField;

namespace {

// z of the cross product of a face's edges (twice the signed area seen from +z).
double face_normal_z(const jetridge::TriMesh& m, std::size_t f) {
  const double* p[3];
  for (int k = 0; k < 3; ++k) p[k] = &m.positions[3 * static_cast<std::size_t>(m.triangles[3 * f + k])];
  return (p[1][0] - p[0][0]) * (p[2][1] - p[0][1]) - (p[1][1] - p[0][1]) * (p[2][0] - p[0][0]);
}

}  // namespace

TEST(HeightFieldGrid, CountsAndRegularLayout) {
  const HeightField g{HeightField::Kind::quadratic};
  const auto m = height_field_grid(g, -0.5, 0.5, -1, 1, 4, 8);
  ASSERT_EQ(m.num_vertices(), 5u * 9u);
  ASSERT_EQ(m.num_faces(), 2u * 4u * 8u);
  // Row-major: vertex j*(nu+1)+i sits at (u0 + i hu, v0 + j hv).
  for (int j = 0; j <= 8; ++j)
    for (int i = 0; i <= 4; ++i) {
      const double* p = &m.positions[3 * (j * 5 + i)];
      EXPECT_DOUBLE_EQ(p[0], -0.5 + i * 0.25);
      EXPECT_DOUBLE_EQ(p[1], -1 + j * 0.25);
      EXPECT_DOUBLE_EQ(p[2], g.value(p[0], p[1]));
    }
  for (auto t : m.triangles) EXPECT_LT(static_cast<std::size_t>(t), m.num_vertices());
}

TEST(HeightFieldGrid, CounterClockwise) {
  // Each offset moves by at most p h, so twice a face's area is at least
  // h^2 ((1-p)^2 - p(1+p)) = h^2 (1 - 3p): guaranteed positive for p < 1/3.
  // (At the thesis's p = 0.9 about 1% of the faces fold over.)
  const HeightField f{HeightField::Kind::exponential};
  for (double perturbation : {0.0, 0.1, 0.33}) {
    const auto m = height_field_grid(f, -0.5, 0.5, -0.5, 0.5, 16, 16, perturbation, 7);
    for (std::size_t k = 0; k < m.num_faces(); ++k) EXPECT_GT(face_normal_z(m, k), 0) << perturbation;
  }
}

TEST(HeightFieldGrid, PerturbationWithinBoundsAndDeterministic) {
  const HeightField f{HeightField::Kind::exponential};
  const int n = 32;
  const double h = 1.0 / n, p = 0.9;
  const auto a = height_field_grid(f, -0.5, 0.5, -0.5, 0.5, n, n, p, 42);
  const auto b = height_field_grid(f, -0.5, 0.5, -0.5, 0.5, n, n, p, 42);
  const auto c = height_field_grid(f, -0.5, 0.5, -0.5, 0.5, n, n, p, 43);
  EXPECT_EQ(a.positions, b.positions);
  EXPECT_NE(a.positions, c.positions);
  double min_d = 1, max_d = 0, sum = 0;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double* q = &a.positions[3 * (j * (n + 1) + i)];
      for (int k = 0; k < 2; ++k) {
        const double delta = (q[k] - (-0.5 + (k == 0 ? i : j) * h)) / h;
        min_d = std::min(min_d, delta);
        max_d = std::max(max_d, delta);
        sum += delta;
      }
      EXPECT_DOUBLE_EQ(q[2], f.value(q[0], q[1]));
    }
  EXPECT_GE(min_d, -1e-9);
  EXPECT_LE(max_d, p + 1e-9);
  // Uniform on [0, 0.9]: the 2178 offsets spread over the range, mean near 0.45.
  EXPECT_LT(min_d, 0.05);
  EXPECT_GT(max_d, 0.85);
  EXPECT_NEAR(sum / (2.0 * (n + 1) * (n + 1)), 0.45, 0.03);
}

TEST(HeightFieldGrid, BezierHeights) {
  const HeightField b{HeightField::Kind::bezier44};
  const auto m = height_field_grid(b, 0, 1, 0, 1, 10, 10, 0.3, 5);
  for (std::size_t v = 0; v < m.num_vertices(); ++v) {
    const double* p = &m.positions[3 * v];
    EXPECT_DOUBLE_EQ(p[2], b.value(p[0], p[1]));
  }
  // Unperturbed corner (1,1) of the patch, whose height is 0 (coefficients sum to zero).
  const auto r = height_field_grid(b, 0, 1, 0, 1, 10, 10);
  EXPECT_NEAR(r.positions[3 * 120 + 2], 0, 1e-12);
  EXPECT_NEAR(r.positions[3 * 60 + 2], 0.078125, 1e-12);  // (0.5, 0.5), vertex 5*11+5
}
