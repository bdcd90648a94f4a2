// Exact quantities of the test height fields, checked against hand values,
// finite differences and the independent Gauss/mean curvature formulas.
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

#include <cmath>

using jetridge::exact_quantities;
using jetridge::HeightField;

namespace {

double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

const HeightField kAll[] = {{HeightField::Kind::exponential}, {HeightField::Kind::quadratic},
                            {HeightField::Kind::bezier44}};
const double kPoints[][2] = {{0.0, 0.0}, {0.3, -0.2}, {-0.4, 0.45}, {0.7, 0.6}, {0.25, 0.8}};

}  // namespace

TEST(HeightField, FromName) {
  EXPECT_EQ(HeightField::from_name("exp").kind, HeightField::Kind::exponential);
  EXPECT_EQ(HeightField::from_name("poly").kind, HeightField::Kind::quadratic);
  EXPECT_EQ(HeightField::from_name("bezier").kind, HeightField::Kind::bezier44);
  EXPECT_THROW(HeightField::from_name("sphere"), std::invalid_argument);
}

TEST(HeightField, HandValues) {
  EXPECT_DOUBLE_EQ(HeightField{HeightField::Kind::exponential}.value(0, 0), 0.1);
  EXPECT_DOUBLE_EQ(HeightField{HeightField::Kind::exponential}.value(0.5, 1.0), 0.1 * std::exp(1.0));
  EXPECT_DOUBLE_EQ(HeightField{HeightField::Kind::quadratic}.value(0.5, -0.5), 1.5);
  const HeightField b{HeightField::Kind::bezier44};
  // The Bézier patch vanishes on the edges u = 0 and v = 0; at (1,1) the
  // coefficients sum to 116-200+108-24-312+592-360+80+252-504+324-72-56+112-72+16 = 0.
  EXPECT_DOUBLE_EQ(b.value(0, 0.7), 0);
  EXPECT_DOUBLE_EQ(b.value(0.3, 0), 0);
  EXPECT_NEAR(b.value(1, 1), 0, 1e-12);
  // At (1/2, 1/2): the sum of c_ij / 2^(i+j) over the 16 terms is 5/64.
  EXPECT_NEAR(b.value(0.5, 0.5), 0.078125, 1e-12);
}

TEST(HeightField, DerivativesMatchFiniteDifferences) {
  const double e = 1e-4;
  for (const HeightField& f : kAll) {
    for (const auto& p : kPoints) {
      const double u = p[0], v = p[1];
      double d[6];
      f.derivatives(u, v, d);
      EXPECT_DOUBLE_EQ(d[0], f.value(u, v));
      const double fu = (f.value(u + e, v) - f.value(u - e, v)) / (2 * e);
      const double fv = (f.value(u, v + e) - f.value(u, v - e)) / (2 * e);
      const double fuu = (f.value(u + e, v) - 2 * d[0] + f.value(u - e, v)) / (e * e);
      const double fvv = (f.value(u, v + e) - 2 * d[0] + f.value(u, v - e)) / (e * e);
      const double fuv =
          (f.value(u + e, v + e) - f.value(u + e, v - e) - f.value(u - e, v + e) + f.value(u - e, v - e)) / (4 * e * e);
      const double scale = 1 + std::abs(d[3]) + std::abs(d[5]);
      EXPECT_NEAR(d[1], fu, 1e-6 * scale);
      EXPECT_NEAR(d[2], fv, 1e-6 * scale);
      EXPECT_NEAR(d[3], fuu, 1e-4 * scale);
      EXPECT_NEAR(d[4], fuv, 1e-4 * scale);
      EXPECT_NEAR(d[5], fvv, 1e-4 * scale);
    }
  }
}

TEST(ExactQuantities, QuadraticAtOrigin) {
  const auto q = exact_quantities(HeightField{HeightField::Kind::quadratic}, 0, 0);
  EXPECT_DOUBLE_EQ(q.k1, 8);
  EXPECT_DOUBLE_EQ(q.k2, 4);
  EXPECT_DOUBLE_EQ(q.n[2], 1);
  EXPECT_NEAR(std::abs(q.d1[0]), 1, 1e-15);  // k_max along u (h_uu = 8 > h_vv = 4)
  EXPECT_NEAR(std::abs(q.d2[1]), 1, 1e-15);
}

TEST(ExactQuantities, MatchGaussAndMeanCurvatureFormulas) {
  for (const HeightField& f : kAll) {
    for (const auto& p : kPoints) {
      double d[6];
      f.derivatives(p[0], p[1], d);
      const double hu = d[1], hv = d[2], huu = d[3], huv = d[4], hvv = d[5];
      const double g = 1 + hu * hu + hv * hv;
      const double K = (huu * hvv - huv * huv) / (g * g);
      const double H = ((1 + hv * hv) * huu - 2 * hu * hv * huv + (1 + hu * hu) * hvv) / (2 * std::pow(g, 1.5));
      const double disc = std::sqrt(std::max(0.0, H * H - K));
      const auto q = exact_quantities(f, p[0], p[1]);
      const double scale = 1 + std::abs(H);
      EXPECT_NEAR(q.k1, H + disc, 1e-12 * scale) << p[0] << "," << p[1];
      EXPECT_NEAR(q.k2, H - disc, 1e-12 * scale);
      EXPECT_GE(q.k1, q.k2);
    }
  }
}

TEST(ExactQuantities, FrameIsOrthonormalTangentAndPrincipal) {
  for (const HeightField& f : kAll) {
    for (const auto& p : kPoints) {
      double d[6];
      f.derivatives(p[0], p[1], d);
      const auto q = exact_quantities(f, p[0], p[1]);
      const double Xu[3] = {1, 0, d[1]}, Xv[3] = {0, 1, d[2]};
      EXPECT_NEAR(dot(q.n, Xu), 0, 1e-14);
      EXPECT_NEAR(dot(q.n, Xv), 0, 1e-14);
      EXPECT_GT(q.n[2], 0);  // upward
      EXPECT_NEAR(dot(q.n, q.n), 1, 1e-14);
      EXPECT_NEAR(dot(q.d1, q.d1), 1, 1e-14);
      EXPECT_NEAR(dot(q.d2, q.d2), 1, 1e-14);
      EXPECT_NEAR(dot(q.d1, q.d2), 0, 1e-12);
      EXPECT_NEAR(dot(q.d1, q.n), 0, 1e-14);
      // Direct frame: d1 x d2 = n.
      const double c[3] = {q.d1[1] * q.d2[2] - q.d1[2] * q.d2[1], q.d1[2] * q.d2[0] - q.d1[0] * q.d2[2],
                           q.d1[0] * q.d2[1] - q.d1[1] * q.d2[0]};
      EXPECT_NEAR(dot(c, q.n), 1, 1e-12);
      // A tangent t = a X_u + b X_v has (a, b) = (t_x, t_y); its normal curvature II(t,t)/I(t,t).
      const double w = std::sqrt(1 + d[1] * d[1] + d[2] * d[2]);
      auto normal_curvature = [&](const double* t) {
        const double a = t[0], b = t[1];
        const double two = (d[3] * a * a + 2 * d[4] * a * b + d[5] * b * b) / w;
        const double one = (1 + d[1] * d[1]) * a * a + 2 * d[1] * d[2] * a * b + (1 + d[2] * d[2]) * b * b;
        return two / one;
      };
      const double scale = 1 + std::abs(q.k1) + std::abs(q.k2);
      EXPECT_NEAR(normal_curvature(q.d1), q.k1, 1e-12 * scale);
      EXPECT_NEAR(normal_curvature(q.d2), q.k2, 1e-12 * scale);
    }
  }
}

TEST(ExactQuantities, CurvatureSigns) {
  // Upward normal: g is convex, so both curvatures are positive everywhere; f has
  // K = -8 f^2 / (1 + |grad f|^2)^2 < 0 everywhere (h_uu h_vv - h_uv^2 = -8 f^2), so k2 < 0 < k1.
  for (const auto& p : kPoints) {
    const auto g = exact_quantities(HeightField{HeightField::Kind::quadratic}, p[0], p[1]);
    EXPECT_GT(g.k2, 0);
    const auto f = exact_quantities(HeightField{HeightField::Kind::exponential}, p[0], p[1]);
    EXPECT_LT(f.k2, 0);
    EXPECT_GT(f.k1, 0);
  }
}
