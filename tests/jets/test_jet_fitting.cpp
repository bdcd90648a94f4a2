// The jet fit and the Monge form against exact polynomial surfaces.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/jet_fitting.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

using namespace jetridge;

namespace {

struct Monge {  // an exact Monge patch: k1, k2, b0..b3, c0..c4
  double k1, k2, b[4], c[5];
  double z(double x, double y) const {
    return 0.5 * (k1 * x * x + k2 * y * y) +
           (b[0] * x * x * x + 3 * b[1] * x * x * y + 3 * b[2] * x * y * y + b[3] * y * y * y) / 6 +
           (c[0] * x * x * x * x + 4 * c[1] * x * x * x * y + 6 * c[2] * x * x * y * y + 4 * c[3] * x * y * y * y +
            c[4] * y * y * y * y) / 24;
  }
};
const Monge kPatch{0.9, -0.4, {0.3, -0.7, 0.25, 1.1}, {0.5, -0.2, 0.8, 0.15, -0.6}};

// Rotation from unit quaternion-ish angles.
void rotation(double ax, double ay, double az, double R[9]) {
  const double cx = std::cos(ax), sx = std::sin(ax), cy = std::cos(ay), sy = std::sin(ay), cz = std::cos(az),
               sz = std::sin(az);
  const double Rx[9] = {1, 0, 0, 0, cx, -sx, 0, sx, cx}, Ry[9] = {cy, 0, sy, 0, 1, 0, -sy, 0, cy},
               Rz[9] = {cz, -sz, 0, sz, cz, 0, 0, 0, 1};
  double T[9];
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      T[3 * i + j] = 0;
      for (int k = 0; k < 3; ++k) T[3 * i + j] += Ry[3 * i + k] * Rx[3 * k + j];
    }
  for (int i = 0; i < 3; ++i)
    for (int j = 0; j < 3; ++j) {
      R[3 * i + j] = 0;
      for (int k = 0; k < 3; ++k) R[3 * i + j] += Rz[3 * i + k] * T[3 * k + j];
    }
}

// Samples of the patch at p = origin (first) and n-1 points in a disk of radius r,
// mapped by x -> s R x + t.
std::vector<double> sample(const Monge& m, int n, double r, const double R[9], const double t[3], double s,
                           std::uint64_t seed = 7) {
  std::mt19937_64 g(seed);
  std::uniform_real_distribution<double> U(-1, 1);
  std::vector<double> pts;
  for (int i = 0; i < n; ++i) {
    double x = 0, y = 0;
    if (i > 0) do {
        x = U(g), y = U(g);
      } while (x * x + y * y > 1);
    x *= r, y *= r;
    const double q[3] = {x, y, m.z(x, y)};
    for (int k = 0; k < 3; ++k) pts.push_back(s * (R[3 * k] * q[0] + R[3 * k + 1] * q[1] + R[3 * k + 2] * q[2]) + t[k]);
  }
  return pts;
}

double dot(const double* a, const double* b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }

}  // namespace

TEST(JetFit, RecoversPolynomialCoefficientsOfEveryDegree) {
  std::mt19937_64 g(3);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int n = 1; n <= 9; ++n)
    for (FitScheme scheme : {FitScheme::approximation, FitScheme::interpolation}) {
      const int m = jet_size(n);
      std::vector<double> coef(m);
      for (double& c : coef) c = U(g);
      coef[0] = 0;  // the surface goes through p = origin
      coef[1] *= 0.1, coef[2] *= 0.1;  // nearly horizontal: the nearest world axis to the normal is z
      const int N = scheme == FitScheme::interpolation ? m : 2 * m;
      std::vector<double> pts = {0, 0, 0};
      for (int i = 1; i < N; ++i) {
        const double x = 0.3 * U(g), y = 0.3 * U(g);
        double z = 0;
        int k = 0;
        for (int d = 0; d <= n; ++d)
          for (int j = 0; j <= d; ++j, ++k) z += coef[k] * std::pow(x, d - j) * std::pow(y, j);
        pts.insert(pts.end(), {x, y, z});
      }
      JetOptions o;
      o.degree = n;
      o.scheme = scheme;
      o.frame = FitFrame::axis;  // world frame: the fitted coefficients are the polynomial's
      JetFitter fitter(o);
      Jet jet;
      ASSERT_TRUE(fitter.fit_jet(pts, n, jet)) << "degree " << n << " cond " << jet.condition;
      ASSERT_EQ(jet.frame[8], 1.0);
      // To 1e-10 in the pre-conditioned unknowns A_ij h^(i+j) that the solver sees; for
      // degrees up to 5 also to 1e-10 absolutely.
      for (int d = 0, k = 0; d <= n; ++d)
        for (int j = 0; j <= d; ++j, ++k) {
          const double tol = n <= 5 ? 1e-10 : 1e-10 / std::pow(jet.h, d);
          EXPECT_NEAR(jet.coefficients[k], coef[k], tol) << "degree " << n << " k " << k;
        }
      EXPECT_GT(jet.condition, 1.0);
      EXPECT_GT(jet.sigma_min, 0.0);
    }
}

TEST(JetFit, ConditionNumberMatchesDefinitionOnAKnownSystem) {
  // Degree 1 on the points (0,0), (h,0), (0,h): M' = [[1,0,0],[1,1/c,0],[1,0,1/c]]
  // with c = mean ||(x,y)|| / h = 2/3; its singular values are checked independently.
  const double h = 0.01;
  std::vector<double> pts = {0, 0, 0, h, 0, 0, 0, h, 0};
  JetOptions o;
  o.degree = 1;
  o.frame = FitFrame::axis;
  JetFitter fitter(o);
  Jet jet;
  ASSERT_TRUE(fitter.fit_jet(pts, 1, jet));
  // M' = [[1,0,0],[1,1.5,0],[1,0,1.5]]: M'^T M' = [[3,1.5,1.5],[1.5,2.25,0],[1.5,0,2.25]],
  // eigenvalues 2.25 and the roots of l^2 - 5.25 l + 2.25 = 0.
  const double disc = std::sqrt(5.25 * 5.25 - 4 * 2.25);
  const double lmax = (5.25 + disc) / 2, lmin = (5.25 - disc) / 2;
  EXPECT_NEAR(jet.sigma_min, std::sqrt(lmin), 1e-12);
  EXPECT_NEAR(jet.condition, std::sqrt(lmax / lmin), 1e-8);  // iterative: a few digits suffice
  EXPECT_NEAR(jet.h, 2.0 * h / 3.0, 1e-15);
}

TEST(MongeForm, RecoversExactMongeCoefficients) {
  // In its Monge frame the patch is a degree-4 polynomial graph: the degree-4 jet is exact.
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, t0[3] = {0, 0, 0};
  const std::vector<double> pts = sample(kPatch, 40, 0.2, I, t0, 1.0);
  const double up[3] = {0, 0, 1};
  JetOptions o;
  o.frame = FitFrame::axis;
  JetFitter fitter(o);
  MongeForm f;
  fitter.fit(pts, up, f);
  EXPECT_EQ(f.degree, 4);
  EXPECT_EQ(f.flags, 0u);
  EXPECT_NEAR(f.n[2], 1.0, 1e-14);
  EXPECT_NEAR(f.d1[0], 1.0, 1e-12);  // d1 = +x by the sign convention
  EXPECT_NEAR(f.k1, kPatch.k1, 1e-10);
  EXPECT_NEAR(f.k2, kPatch.k2, 1e-10);
  for (int i = 0; i < 4; ++i) EXPECT_NEAR(f.b[i], kPatch.b[i], 1e-9) << i;
  for (int i = 0; i < 5; ++i) EXPECT_NEAR(f.c[i], kPatch.c[i], 1e-8) << i;
  const double P1 = 3 * kPatch.b[1] * kPatch.b[1] + (kPatch.k1 - kPatch.k2) * (kPatch.c[0] - 3 * std::pow(kPatch.k1, 3));
  const double P2 = 3 * kPatch.b[2] * kPatch.b[2] + (kPatch.k2 - kPatch.k1) * (kPatch.c[4] - 3 * std::pow(kPatch.k2, 3));
  EXPECT_NEAR(f.P1, P1, 1e-8);
  EXPECT_NEAR(f.P2, P2, 1e-8);

  // A tilted fitting frame (PCA) sees a non-polynomial height function: the
  // Monge form is then exact up to the fitting error, small at this scale.
  o.frame = FitFrame::pca;
  JetFitter pca(o);
  pca.fit(pts, up, f);
  EXPECT_NEAR(f.k1, kPatch.k1, 1e-4);
  EXPECT_NEAR(f.c[2], kPatch.c[2], 1e-2);
}

TEST(MongeForm, InvariantUnderRigidMotions) {
  const double I[9] = {1, 0, 0, 0, 1, 0, 0, 0, 1}, t0[3] = {0, 0, 0}, up[3] = {0, 0, 1};
  JetFitter fitter;  // degree 4, approximation, PCA frame
  MongeForm ref;
  fitter.fit(sample(kPatch, 40, 0.2, I, t0, 1.0), up, ref);
  for (int trial = 0; trial < 6; ++trial) {
    double R[9];
    rotation(0.3 + trial, -0.7 * trial, 1.1 * trial, R);
    const double t[3] = {1.5 * trial, -2.0, 0.25 * trial};
    const double n_true[3] = {R[2], R[5], R[8]};
    MongeForm f;
    fitter.fit(sample(kPatch, 40, 0.2, R, t, 1.0), n_true, f);
    double Rn[3], Rd1[3];
    for (int k = 0; k < 3; ++k) {
      Rn[k] = R[3 * k] * ref.n[0] + R[3 * k + 1] * ref.n[1] + R[3 * k + 2] * ref.n[2];
      Rd1[k] = R[3 * k] * ref.d1[0] + R[3 * k + 1] * ref.d1[1] + R[3 * k + 2] * ref.d1[2];
    }
    EXPECT_NEAR(dot(f.n, Rn), 1.0, 1e-12);
    EXPECT_NEAR(std::abs(dot(f.d1, Rd1)), 1.0, 1e-12);
    const double sgn = dot(f.d1, Rd1) > 0 ? 1.0 : -1.0;  // odd coefficients follow d1's sign
    EXPECT_NEAR(f.k1, ref.k1, 1e-10);
    EXPECT_NEAR(f.k2, ref.k2, 1e-10);
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(f.b[i], sgn * ref.b[i], 1e-8) << i;
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(f.c[i], ref.c[i], 1e-6) << i;
    EXPECT_NEAR(f.condition, ref.condition, 1e-6 * ref.condition);
    // d1 has its largest component positive; (d1, d2, n) is a direct orthonormal frame.
    int big = 0;
    for (int k = 1; k < 3; ++k)
      if (std::abs(f.d1[k]) > std::abs(f.d1[big])) big = k;
    EXPECT_GT(f.d1[big], 0);
    const double cross[3] = {f.d1[1] * f.d2[2] - f.d1[2] * f.d2[1], f.d1[2] * f.d2[0] - f.d1[0] * f.d2[2],
                             f.d1[0] * f.d2[1] - f.d1[1] * f.d2[0]};
    EXPECT_NEAR(dot(cross, f.n), 1.0, 1e-12);
    EXPECT_NEAR(dot(f.d1, f.d2), 0.0, 1e-12);
    EXPECT_NEAR(dot(f.d1, f.n), 0.0, 1e-12);
    EXPECT_NEAR(dot(f.d1, f.d1), 1.0, 1e-12);
    EXPECT_GE(f.k1, f.k2);
    for (int k = 0; k < 3; ++k)
      EXPECT_NEAR(f.origin[k], t[k] + R[3 * k] * ref.origin[0] + R[3 * k + 1] * ref.origin[1] + R[3 * k + 2] * ref.origin[2], 1e-12);
  }
}

TEST(MongeForm, FlippingTheReferenceNormalSwapsTheColours) {
  double R[9];
  rotation(0.2, 0.4, -0.3, R);
  const double t[3] = {0, 0, 0};
  const std::vector<double> pts = sample(kPatch, 40, 0.2, R, t, 1.0);
  const double up[3] = {R[2], R[5], R[8]}, down[3] = {-R[2], -R[5], -R[8]};
  JetFitter fitter;
  MongeForm a, b;
  fitter.fit(pts, up, a);
  fitter.fit(pts, down, b);
  EXPECT_NEAR(dot(a.n, b.n), -1.0, 1e-12);
  EXPECT_NEAR(b.k1, -a.k2, 1e-9);
  EXPECT_NEAR(b.k2, -a.k1, 1e-9);
  EXPECT_NEAR(std::abs(dot(a.d1, b.d2)), 1.0, 1e-9);
  EXPECT_NEAR(b.P1, a.P2, 1e-6);  // P1 of the flipped surface is P2 of the original
}

TEST(MongeForm, CurvatureScalesAsOneOverS) {
  double R[9];
  rotation(0.1, 0.2, 0.3, R);
  const double t[3] = {0.5, 0.5, 0.5};
  const double n_true[3] = {R[2], R[5], R[8]};
  JetFitter fitter;
  MongeForm a, b;
  fitter.fit(sample(kPatch, 40, 0.2, R, t, 1.0), n_true, a);
  for (double s : {1e-3, 0.37, 25.0, 1e4}) {
    fitter.fit(sample(kPatch, 40, 0.2, R, t, s), n_true, b);
    EXPECT_NEAR(b.k1 * s, a.k1, 1e-8 * std::abs(a.k1));
    EXPECT_NEAR(b.k2 * s, a.k2, 1e-8 * std::abs(a.k2));
    const double sg = dot(a.d1, b.d1) > 0 ? 1.0 : -1.0;
    for (int i = 0; i < 4; ++i) EXPECT_NEAR(b.b[i] * s * s, sg * a.b[i], 1e-7) << s;
    for (int i = 0; i < 5; ++i) EXPECT_NEAR(b.c[i] * s * s * s, a.c[i], 1e-5) << s;
    // kappa(M') is invariant under homothety (§4.3.3).
    EXPECT_NEAR(b.condition, a.condition, 1e-6 * a.condition);
  }
}

TEST(JetFit, DegenerateConfigurationsLowerTheDegreeAndFlag) {
  // Points on two lines through p: no conic-free quadratic fit (the "kite", §4.3.1),
  // but a plane still fits.
  std::vector<double> pts = {0, 0, 0};
  for (int i = 1; i <= 10; ++i) {
    const double s = 0.05 * i * (i % 2 ? 1 : -1);
    pts.insert(pts.end(), {s, 0, 0.1 * s * s});
    pts.insert(pts.end(), {0, s, 0.2 * s * s});
  }
  JetOptions o;
  o.degree = 4;
  JetFitter fitter(o);
  MongeForm f;
  const double up[3] = {0, 0, 1};
  fitter.fit(pts, up, f);
  EXPECT_TRUE(f.flags & monge_flag::degree_lowered);
  EXPECT_LT(f.degree, 4);
  EXPECT_GE(f.degree, 1);
  EXPECT_NEAR(f.n[2], 1.0, 1e-6);

  // Too few points for the degree: lowered to what they allow.
  std::vector<double> few = {0, 0, 0, 0.1, 0, 0.01, 0, 0.1, 0.02, -0.1, 0.05, 0.013, 0.03, -0.1, 0.011};
  fitter.fit(few, up, f);  // 5 points: degree 1 (N_2 = 6 > 5)
  EXPECT_EQ(f.degree, 1);
  EXPECT_TRUE(f.flags & monge_flag::degree_lowered);
  EXPECT_TRUE(std::isnan(f.k1));  // a plane has no curvature to report

  // Two points: nothing can be fitted, flagged, never fatal.
  fitter.fit(std::vector<double>{0, 0, 0, 1, 0, 0}, up, f);
  EXPECT_TRUE(f.flags & monge_flag::failed);
  EXPECT_TRUE(std::isnan(f.n[0]));
}
