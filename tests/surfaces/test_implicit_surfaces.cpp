// The implicit test surfaces (ellipsoid, torus, blend of two ellipsoids): exact
// derivatives, curvatures against independent closed forms, umbilics.
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <numbers>
#include <random>

using namespace jetridge;

namespace {

double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

// A point of the ellipsoid from two angles.
std::array<double, 3> ellipsoid_point(const Ellipsoid& e, double theta, double phi) {
  return {e.a * std::sin(theta) * std::cos(phi), e.b * std::sin(theta) * std::sin(phi), e.c * std::cos(theta)};
}

// Checks that (d1, d2, n) is a direct orthonormal frame.
void expect_direct_frame(const ExactQuantities& q) {
  EXPECT_NEAR(dot(q.d1, q.d1), 1, 1e-12);
  EXPECT_NEAR(dot(q.d2, q.d2), 1, 1e-12);
  EXPECT_NEAR(dot(q.n, q.n), 1, 1e-12);
  EXPECT_NEAR(dot(q.d1, q.n), 0, 1e-12);
  EXPECT_NEAR(dot(q.d1, q.d2), 0, 1e-12);
  const double c[3] = {q.d1[1] * q.d2[2] - q.d1[2] * q.d2[1], q.d1[2] * q.d2[0] - q.d1[0] * q.d2[2],
                       q.d1[0] * q.d2[1] - q.d1[1] * q.d2[0]};
  EXPECT_NEAR(dot(c, q.n), 1, 1e-12);
}

}  // namespace

TEST(Ellipsoid, CurvaturesAtTheVerticesOfTheAxes) {
  const Ellipsoid e;  // 1, 0.8, 0.6
  // At (a, 0, 0) the normal sections are ellipses with radii of curvature b^2/a and c^2/a.
  const double px[3] = {1, 0, 0};
  ExactQuantities q = e.exact_quantities(px);
  EXPECT_NEAR(q.k1, -1 / 0.64, 1e-12);
  EXPECT_NEAR(q.k2, -1 / 0.36, 1e-12);
  EXPECT_NEAR(q.n[0], 1, 1e-15);
  EXPECT_NEAR(std::abs(q.d1[1]), 1, 1e-12);  // the flatter direction is y
  const double pz[3] = {0, 0, -0.6};
  q = e.exact_quantities(pz);
  EXPECT_NEAR(q.k1, -0.6, 1e-12);  // -c / a^2
  EXPECT_NEAR(q.k2, -0.6 / 0.64, 1e-12);
  EXPECT_NEAR(q.n[2], -1, 1e-15);
  EXPECT_NEAR(std::abs(q.d1[0]), 1, 1e-12);
}

TEST(Ellipsoid, GaussAndMeanCurvatureClosedForms) {
  const Ellipsoid e(1.3, 0.7, 0.45);
  const double a2 = e.a * e.a, b2 = e.b * e.b, c2 = e.c * e.c;
  std::mt19937_64 rng(3);
  std::uniform_real_distribution<double> U(0, 1);
  for (int i = 0; i < 200; ++i) {
    const auto p = ellipsoid_point(e, std::acos(1 - 2 * U(rng)), 2 * std::numbers::pi * U(rng));
    const double x = p[0], y = p[1], z = p[2];
    const double s = x * x / (a2 * a2) + y * y / (b2 * b2) + z * z / (c2 * c2);
    const double K = 1 / (a2 * b2 * c2 * s * s);
    const double H = (x * x + y * y + z * z - a2 - b2 - c2) / (2 * a2 * b2 * c2 * std::pow(s, 1.5));  // mean, < 0
    const ExactQuantities q = e.exact_quantities(p.data());
    EXPECT_NEAR(q.k1 * q.k2, K, 1e-10 * K);
    EXPECT_NEAR((q.k1 + q.k2) / 2, H, 1e-10 * std::abs(H));
    EXPECT_GE(q.k1, q.k2);
    EXPECT_LT(q.k1, 0);  // outward normal: both curvatures negative
    expect_direct_frame(q);
    // The normal is the outward gradient direction.
    const double g[3] = {x / a2, y / b2, z / c2};
    EXPECT_NEAR(dot(q.n, g) / std::sqrt(dot(g, g)), 1, 1e-12);
  }
}

TEST(Ellipsoid, FourUmbilicsInClosedForm) {
  const Ellipsoid e;
  const auto u = e.umbilics();
  ASSERT_EQ(u.size(), 4u);
  for (const auto& p : u) {
    // x = +-sqrt(0.36/0.64) = +-0.75, z = +-0.6 sqrt(0.28/0.64), y = 0.
    EXPECT_NEAR(std::abs(p[0]), 0.75, 1e-15);
    EXPECT_EQ(p[1], 0);
    EXPECT_NEAR(std::abs(p[2]), 0.6 * std::sqrt(0.4375), 1e-15);
    EXPECT_NEAR(e.value(p.data()), 0, 1e-15);
    const ExactQuantities q = e.exact_quantities(p.data());
    EXPECT_NEAR(q.k1, q.k2, 1e-12);
    // The umbilical curvature is -a c / b^3 (k^2 = K = 1 / (a^2 b^2 c^2 (x^2/a^4 + z^2/c^4)^2) there).
    EXPECT_NEAR(q.k1, -e.a * e.c / (e.b * e.b * e.b), 1e-12);
  }
  // All four distinct (one per sign pattern).
  for (std::size_t i = 0; i < 4; ++i)
    for (std::size_t j = i + 1; j < 4; ++j) EXPECT_NE(u[i], u[j]);
  // Anywhere else the curvatures differ: k1 - k2 vanishes only at those points.
  std::mt19937_64 rng(11);
  std::uniform_real_distribution<double> U(0, 1);
  for (int i = 0; i < 2000; ++i) {
    const auto p = ellipsoid_point(e, std::acos(1 - 2 * U(rng)), 2 * std::numbers::pi * U(rng));
    double nearest = 1e9;
    for (const auto& v : u) nearest = std::min(nearest, std::hypot(p[0] - v[0], p[1] - v[1], p[2] - v[2]));
    const ExactQuantities q = e.exact_quantities(p.data());
    if (nearest > 0.05) {
      EXPECT_GT(q.k1 - q.k2, 1e-3) << p[0] << " " << p[1] << " " << p[2];
    }
  }
}

TEST(Ellipsoid, UmbilicsForAnyAxisOrderAndSpheroids) {
  // Longest axis along y, shortest along x: the umbilics are in the xy-plane.
  const Ellipsoid e(0.6, 1.0, 0.8);
  const auto u = e.umbilics();
  ASSERT_EQ(u.size(), 4u);
  for (const auto& p : u) {
    EXPECT_NEAR(std::abs(p[1]), 0.75, 1e-15);
    EXPECT_NEAR(std::abs(p[0]), 0.6 * std::sqrt(0.4375), 1e-15);
    EXPECT_EQ(p[2], 0);
    const ExactQuantities q = e.exact_quantities(p.data());
    EXPECT_NEAR(q.k1, q.k2, 1e-12);
  }
  // Oblate spheroid: the two poles on the short axis.
  const auto oblate = Ellipsoid(1, 1, 0.5).umbilics();
  ASSERT_EQ(oblate.size(), 2u);
  EXPECT_NEAR(std::abs(oblate[0][2]), 0.5, 1e-15);
  EXPECT_NEAR(oblate[0][2], -oblate[1][2], 1e-15);
  // Prolate: the two ends of the long axis.
  const auto prolate = Ellipsoid(0.5, 2, 0.5).umbilics();
  ASSERT_EQ(prolate.size(), 2u);
  EXPECT_NEAR(std::abs(prolate[0][1]), 2, 1e-15);
  EXPECT_THROW(Ellipsoid(1, 1, 1).umbilics(), std::invalid_argument);
  EXPECT_THROW(Ellipsoid(1, 0, 1), std::invalid_argument);
}

TEST(Torus, ImplicitCurvaturesMatchTheParametricOnes) {
  const Torus t(1.0, 0.4);
  for (int i = 0; i < 24; ++i)
    for (int j = 0; j < 24; ++j) {
      const double phi = 2 * std::numbers::pi * (i + 0.3) / 24, th = 2 * std::numbers::pi * (j + 0.1) / 24;
      const auto p = t.point(phi, th);
      EXPECT_NEAR(t.value(p.data()), 0, 1e-14);
      const ExactQuantities a = t.exact_quantities(p.data()), b = t.exact_quantities_at(phi, th);
      EXPECT_NEAR(a.k1, b.k1, 1e-12);
      EXPECT_NEAR(a.k2, b.k2, 1e-12);
      EXPECT_NEAR(b.k2, -2.5, 1e-15);
      EXPECT_NEAR(b.k1, -std::cos(th) / (1 + 0.4 * std::cos(th)), 1e-15);
      for (int k = 0; k < 3; ++k) {
        EXPECT_NEAR(a.n[k], b.n[k], 1e-12);
        EXPECT_NEAR(a.d1[k], b.d1[k], 1e-10);  // same sign rule on both sides
        EXPECT_NEAR(a.d2[k], b.d2[k], 1e-10);
      }
      expect_direct_frame(a);
      EXPECT_GT(a.k1 - a.k2, 1.0);  // no umbilics: k1 - k2 >= 1/r - 1/(R - r) > 0
    }
  EXPECT_THROW(Torus(1, 1), std::invalid_argument);
}

TEST(ImplicitSurface, DerivativesMatchFiniteDifferences) {
  const Ellipsoid e(1.1, 0.8, 0.5);
  const Torus t(1.0, 0.3);
  const EllipsoidBlend b;
  const ImplicitSurface* all[] = {&e, &t, &b};
  const double points[][3] = {{0.1, 0.05, 0.2}, {0.3, -0.2, 0.15}, {0.12, 0.2, -0.3}, {0.9, 0.3, 0.1}};
  const double h = 1e-5;
  for (const ImplicitSurface* s : all)
    for (const auto& p : points) {
      const ImplicitDerivatives d = s->derivatives(p);
      EXPECT_DOUBLE_EQ(d.f, s->value(p));
      static constexpr int pairs[6][2] = {{0, 0}, {0, 1}, {0, 2}, {1, 1}, {1, 2}, {2, 2}};
      for (int i = 0; i < 3; ++i) {
        double pp[3] = {p[0], p[1], p[2]}, pm[3] = {p[0], p[1], p[2]};
        pp[i] += h;
        pm[i] -= h;
        const ImplicitDerivatives dp = s->derivatives(pp), dm = s->derivatives(pm);
        const double scale = 1 + std::abs(d.grad[i]);
        EXPECT_NEAR((dp.f - dm.f) / (2 * h), d.grad[i], 1e-6 * scale);
        for (int k = 0; k < 6; ++k) {
          if (pairs[k][0] != i) continue;
          const int j = pairs[k][1];
          EXPECT_NEAR((dp.grad[j] - dm.grad[j]) / (2 * h), d.hess[k], 1e-5 * (1 + std::abs(d.hess[k])));
        }
      }
    }
}

TEST(EllipsoidBlend, TheThesisConstantsAndBoundingBall) {
  const EllipsoidBlend b;
  EXPECT_EQ(b.alpha, 0.7);
  // Eq. 3.13-3.14 by hand at a few points.
  const auto F = [](double x, double y, double z) {
    return 1 - std::exp(-0.7 * (x * x / 0.0225 + y * y / 0.0625 + z * z / 0.1225 - 1)) -
           std::exp(-0.7 * ((x - 0.25) * (x - 0.25) / 0.01 + (y - 0.1) * (y - 0.1) / 0.04 +
                            (z - 0.1) * (z - 0.1) / 0.09 - 1));
  };
  const double pts[][3] = {{0, 0, 0}, {0.25, 0.1, 0.1}, {0.1, 0.2, 0.3}, {0.5, -0.1, 0.2}};
  for (const auto& p : pts) EXPECT_NEAR(b.value(p), F(p[0], p[1], p[2]), 1e-14);
  EXPECT_LT(b.value(pts[0]), 0);  // both centres inside
  EXPECT_LT(b.value(pts[1]), 0);
  double c[3], r;
  b.bounding_ball(c, r);
  EXPECT_LT(b.value(c), 0);
  EXPECT_GT(r, 0.5);
  EXPECT_LT(r, 1.0);
  // The sphere of the ball is outside (F > 0 all over it).
  std::mt19937_64 rng(5);
  std::normal_distribution<double> N;
  for (int i = 0; i < 2000; ++i) {
    double p[3] = {N(rng), N(rng), N(rng)};
    const double l = std::sqrt(dot(p, p));
    for (double& x : p) x *= r / l;
    for (int k = 0; k < 3; ++k) p[k] += c[k];
    EXPECT_GT(b.value(p), 0);
  }
}

TEST(ImplicitSurface, ProjectionLandsOnTheSurface) {
  const EllipsoidBlend b;
  std::mt19937_64 rng(9);
  std::uniform_real_distribution<double> U(-0.02, 0.02);
  // Points near the blend: the first ellipsoid's surface scaled slightly, pushed around.
  for (int i = 0; i < 100; ++i) {
    const double th = 0.03 * i, ph = 0.07 * i;
    double p[3] = {0.15 * std::sin(th) * std::cos(ph) + U(rng), 0.25 * std::sin(th) * std::sin(ph) + U(rng),
                   0.35 * std::cos(th) + U(rng)};
    const double before[3] = {p[0], p[1], p[2]};
    ASSERT_TRUE(b.project(p));
    EXPECT_LT(b.distance_estimate(p), 1e-14);
    EXPECT_LT(std::hypot(p[0] - before[0], p[1] - before[1], p[2] - before[2]), 0.1);
  }
}

TEST(FindUmbilics, EllipsoidMatchesTheClosedForm) {
  const Ellipsoid e;
  const std::vector<ImplicitUmbilic> u = find_umbilics(e, ellipsoid_mesh(e, 16, 0));
  ASSERT_EQ(u.size(), 4u);
  const auto exact = e.umbilics();
  for (const ImplicitUmbilic& x : u) {
    double nearest = 1e9;
    for (const auto& p : exact) nearest = std::min(nearest, std::hypot(x.position[0] - p[0], x.position[1] - p[1], x.position[2] - p[2]));
    EXPECT_LT(nearest, 1e-9);
    EXPECT_EQ(x.index, 0.5);  // lemons
    EXPECT_NEAR(x.k, -e.a * e.c / (e.b * e.b * e.b), 1e-9);
  }
}

TEST(FindUmbilics, TorusHasNone) {
  const Torus t;
  EXPECT_TRUE(find_umbilics(t, torus_mesh(t, 60, 24)).empty());
}

TEST(FindUmbilics, BlendHasSixPlusHalfAndTwoMinusHalf) {
  // The thesis's count for Fig. 3.16; the indices sum to the Euler characteristic 2.
  const EllipsoidBlend b;
  const std::vector<ImplicitUmbilic> u = find_umbilics(b, blend_mesh(b, blend_criteria(3000)));
  int plus = 0, minus = 0;
  for (const ImplicitUmbilic& x : u) {
    EXPECT_LT(b.distance_estimate(x.position.data()), 1e-13);
    const ExactQuantities q = b.exact_quantities(x.position.data());
    EXPECT_LT(q.k1 - q.k2, 1e-9 * std::abs(q.k1));
    (x.index > 0 ? plus : minus) += 1;
  }
  EXPECT_EQ(plus, 6);
  EXPECT_EQ(minus, 2);
}
