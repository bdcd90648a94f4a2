// The least-squares kernel (bidiagonalization, extreme singular values)
// against Eigen's JacobiSVD and column-pivoted Householder QR.
#include "jets/least_squares.hpp"

#include <jetridge/jet_fitting.hpp>

#include <Eigen/Dense>
#include <gtest/gtest.h>

#include <cmath>
#include <random>
#include <utility>
#include <vector>

using namespace jetridge;
using Eigen::MatrixXd;
using Eigen::VectorXd;

namespace {

struct Result {
  bool ok = false;
  VectorXd y;
  double condition = 0, sigma_min = 0;
};

// Runs the kernel on [M | z] in its padded row-major layout.
Result solve(const MatrixXd& M, const VectorXd& z) {
  const int n = static_cast<int>(M.rows()), m = static_cast<int>(M.cols()), ld = detail::padded_width(m);
  std::vector<double> A(static_cast<std::size_t>(n) * ld, 0.0);
  for (int i = 0; i < n; ++i) {
    for (int k = 0; k < m; ++k) A[i * ld + k] = M(i, k);
    A[i * ld + m] = z(i);
  }
  Result r;
  r.y.resize(m);
  r.ok = detail::least_squares_with_conditioning(A.data(), n, m, ld, r.y.data(), r.condition, r.sigma_min);
  return r;
}

MatrixXd random_orthonormal(int rows, int cols, std::mt19937_64& g) {
  std::normal_distribution<double> N01;
  MatrixXd X(rows, cols);
  for (int i = 0; i < rows; ++i)
    for (int k = 0; k < cols; ++k) X(i, k) = N01(g);
  Eigen::HouseholderQR<MatrixXd> qr(X);
  return qr.householderQ() * MatrixXd::Identity(rows, cols);
}

// U diag(s) V^T with U n x m and V m x m random orthonormal.
MatrixXd with_singular_values(int n, const VectorXd& s, std::mt19937_64& g) {
  const int m = static_cast<int>(s.size());
  return random_orthonormal(n, m, g) * s.asDiagonal() * random_orthonormal(m, m, g).transpose();
}

// The scaled Vandermonde matrix M' of the jets (eq. 4.8), h = mean ||(x, y)||.
MatrixXd vandermonde(const std::vector<std::array<double, 2>>& p, int degree) {
  const int n = static_cast<int>(p.size()), m = jet_size(degree);
  double h = 0;
  for (const auto& q : p) h += std::hypot(q[0], q[1]);
  h /= n;
  MatrixXd M(n, m);
  for (int i = 0; i < n; ++i)
    for (int d = 0, c = 0; d <= degree; ++d)
      for (int j = 0; j <= d; ++j, ++c) M(i, c) = std::pow(p[i][0] / h, d - j) * std::pow(p[i][1] / h, j);
  return M;
}

// Checks sigma_max, sigma_min, kappa against JacobiSVD and the solution against
// column-pivoted QR, to the accuracy the perturbation theory of least squares allows.
void check(const MatrixXd& M, const VectorXd& z, const std::string& what) {
  SCOPED_TRACE(what);
  const Result r = solve(M, z);
  ASSERT_TRUE(r.ok);
  const Eigen::JacobiSVD<MatrixXd> svd(M);
  const VectorXd& s = svd.singularValues();
  const double smax = s(0), smin = s(s.size() - 1), kappa = smax / smin;
  EXPECT_NEAR(r.sigma_min, smin, 1e-6 * smin);
  EXPECT_NEAR(r.condition * r.sigma_min, smax, 1e-6 * smax);
  EXPECT_NEAR(r.condition, kappa, 1e-6 * kappa);
  const VectorXd ref = M.colPivHouseholderQr().solve(z);
  const double res = (M * ref - z).norm();
  const double eps = std::numeric_limits<double>::epsilon();
  const double m = static_cast<double>(M.cols());
  // Wedin: |dx| / |x| <~ eps (kappa + kappa^2 |r| / (|A| |x|)), for either solver.
  const double bound = 20 * m * eps * (kappa + kappa * kappa * res / (smax * ref.norm()));
  EXPECT_LE((r.y - ref).norm(), bound * ref.norm() + 1e-300);
  EXPECT_LE((M * r.y - z).norm(), res * (1 + 1e-8) + 20 * m * eps * smax * ref.norm());
}

}  // namespace

TEST(LeastSquares, RandomMatricesOfEveryJetSize) {
  std::mt19937_64 g(17);
  std::normal_distribution<double> N01;
  for (int degree = 1; degree <= 9; ++degree) {
    const int m = jet_size(degree);
    for (int n : {m, m + 1, m + 4, 2 * m}) {
      for (int trial = 0; trial < 4; ++trial) {
        MatrixXd M(n, m);
        for (int i = 0; i < n; ++i)
          for (int k = 0; k < m; ++k) M(i, k) = N01(g);
        VectorXd z(n);
        for (int i = 0; i < n; ++i) z(i) = N01(g);
        check(M, z, "gaussian degree " + std::to_string(degree) + " n " + std::to_string(n));
      }
    }
  }
}

TEST(LeastSquares, IllConditionedMatricesFromTheirSvd) {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> U01(0, 1);
  std::normal_distribution<double> N01;
  for (int degree = 1; degree <= 9; ++degree) {
    const int m = jet_size(degree);
    for (double kappa : {1e2, 1e4, 1e6, 1e8}) {
      // Log-uniform spectra between 1/kappa and 1, the extremes pinned; then
      // repeated and clustered extremes (Laguerre's hard cases).
      for (int kind = 0; kind < 5; ++kind) {
        VectorXd s(m);
        for (int k = 0; k < m; ++k) s(k) = std::pow(kappa, -U01(g));
        s(0) = 1;
        s(m - 1) = 1 / kappa;
        if (m >= 4 && kind == 1) s(1) = s(0), s(m - 2) = s(m - 1);                     // double
        if (m >= 6 && kind == 2) s(1) = s(2) = s(0), s(m - 2) = s(m - 3) = s(m - 1);  // triple
        if (m >= 4 && kind == 3) s(1) = s(0) * (1 - 1e-9), s(m - 2) = s(m - 1) * (1 + 1e-9);
        if (m >= 4 && kind == 4) s(1) = s(0) * (1 - 1e-3), s(m - 2) = s(m - 1) * (1 + 1e-3);
        const int n = m + 1 + static_cast<int>(U01(g) * m);
        const MatrixXd M = 3.0 * with_singular_values(n, s, g);
        VectorXd x(m), z;
        for (int k = 0; k < m; ++k) x(k) = N01(g);
        z = M * x;
        for (int i = 0; i < n; ++i) z(i) += 1e-6 * N01(g);
        check(M, z, "kappa " + std::to_string(kappa) + " kind " + std::to_string(kind) + " degree " +
                        std::to_string(degree));
      }
    }
  }
}

TEST(LeastSquares, VandermondeOfSymmetricAndRandomNeighbourhoods) {
  // Rings of 6r points: symmetric, with exactly double extreme singular values.
  std::vector<std::array<double, 2>> rings = {{0, 0}};
  for (int r = 1; r <= 5; ++r)
    for (int k = 0; k < 6 * r; ++k)
      rings.push_back({r * std::cos(M_PI * k / (3 * r)), r * std::sin(M_PI * k / (3 * r))});
  std::mt19937_64 g(9);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int degree = 1; degree <= 9; ++degree) {
    const int m = jet_size(degree);
    for (int n : {m, m + 3, 2 * m}) {
      if (n > static_cast<int>(rings.size())) continue;
      std::vector<std::array<double, 2>> disk = {{0, 0}};
      while (static_cast<int>(disk.size()) < n) {
        const double x = U(g), y = U(g);
        if (x * x + y * y < 1) disk.push_back({x, y});
      }
      const std::vector<std::array<double, 2>> ring(rings.begin(), rings.begin() + n);
      for (const std::vector<std::array<double, 2>>* pts : {&std::as_const(disk), &ring}) {
        const MatrixXd M = vandermonde(*pts, degree);
        const Eigen::JacobiSVD<MatrixXd> svd(M);
        const VectorXd& s = svd.singularValues();
        if (s(0) / s(s.size() - 1) > 1e8) continue;  // degenerate (a ring with too few points for the degree)
        VectorXd z(n);
        for (int i = 0; i < n; ++i) z(i) = std::sin((*pts)[i][0] + 2 * (*pts)[i][1]);
        check(M, z, std::string(pts == &disk ? "disk" : "rings") + " degree " + std::to_string(degree) + " n " +
                        std::to_string(n));
      }
    }
  }
}

TEST(LeastSquares, BidiagonalExtremesToHighRelativeAccuracy) {
  // Graded bidiagonals (entries over eight decades), against Jacobi's SVD of
  // the dense B in long double.
  std::mt19937_64 g(23);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int m : {1, 2, 3, 6, 15, 28, 55}) {
    for (int trial = 0; trial < 6; ++trial) {
      std::vector<double> d(m), e(m);
      for (int i = 0; i < m; ++i) {
        d[i] = std::pow(10.0, -4 * (U(g) + 1)) * (U(g) < 0 ? -1 : 1);
        e[i] = i + 1 < m ? std::pow(10.0, -4 * (U(g) + 1)) * U(g) : 0.0;
      }
      double smax, smin;
      detail::bidiagonal_singular_range(d.data(), e.data(), m, smax, smin);
      using MatL = Eigen::Matrix<long double, Eigen::Dynamic, Eigen::Dynamic>;
      MatL B = MatL::Zero(m, m);
      for (int i = 0; i < m; ++i) {
        B(i, i) = d[i];
        if (i + 1 < m) B(i, i + 1) = e[i];
      }
      const Eigen::JacobiSVD<MatL> svd(B);
      const long double rmax = svd.singularValues()(0), rmin = svd.singularValues()(m - 1);
      EXPECT_NEAR(smax, static_cast<double>(rmax), 1e-9 * static_cast<double>(rmax)) << "m " << m;
      // Jacobi on B in long double is accurate to ~1e-19 kappa relative.
      if (rmax / rmin < 1e10) {
        EXPECT_NEAR(smin, static_cast<double>(rmin), 1e-9 * static_cast<double>(rmin)) << "m " << m;
      }
    }
  }
}

TEST(LeastSquares, SingularAndDegenerateSystems) {
  std::mt19937_64 g(3);
  std::normal_distribution<double> N01;
  const int m = 15, n = 19;
  MatrixXd M(n, m);
  for (int i = 0; i < n; ++i)
    for (int k = 0; k < m; ++k) M(i, k) = N01(g);
  VectorXd z = VectorXd::Ones(n);
  // An exactly zero column: no pivot, the solve fails.
  MatrixXd Z = M;
  Z.col(0).setZero();
  EXPECT_FALSE(solve(Z, z).ok);
  // Two equal columns: rank deficient, kappa enormous (or infinite).
  MatrixXd D = M;
  D.col(7) = D.col(3);
  const Result r = solve(D, z);
  EXPECT_TRUE(!r.ok || r.condition > 1e12);
  // A zero right-hand side: y = 0.
  const Result zero = solve(M, VectorXd::Zero(n));
  ASSERT_TRUE(zero.ok);
  EXPECT_EQ(zero.y.norm(), 0.0);
  // Square systems (interpolation) of every jet size, and the identity.
  for (int degree = 1; degree <= 9; ++degree) {
    const int k = jet_size(degree);
    const Result id = solve(MatrixXd::Identity(k, k), VectorXd::LinSpaced(k, 1, k));
    ASSERT_TRUE(id.ok);
    EXPECT_NEAR(id.condition, 1.0, 1e-10);
    EXPECT_NEAR(id.sigma_min, 1.0, 1e-10);
    EXPECT_LE((id.y - VectorXd::LinSpaced(k, 1, k)).norm(), 1e-13 * k);
  }
}

TEST(LeastSquares, DeterministicBitForBit) {
  std::mt19937_64 g(31);
  std::normal_distribution<double> N01;
  MatrixXd M(30, 15);
  for (int i = 0; i < 30; ++i)
    for (int k = 0; k < 15; ++k) M(i, k) = N01(g);
  const VectorXd z = VectorXd::Ones(30);
  const Result a = solve(M, z), b = solve(M, z);
  EXPECT_EQ(a.condition, b.condition);
  EXPECT_EQ(a.sigma_min, b.sigma_min);
  for (int k = 0; k < 15; ++k) EXPECT_EQ(a.y(k), b.y(k));
}

TEST(LeastSquares, FitJetConditionMatchesJacobiSvdOfItsSystem) {
  // In the axis frame of a nearly horizontal patch the local coordinates are
  // the world ones relative to p, so M' can be rebuilt here independently.
  std::mt19937_64 g(41);
  std::uniform_real_distribution<double> U(-1, 1);
  for (int degree = 1; degree <= 9; ++degree) {
    const int m = jet_size(degree);
    for (int n : {m, m + 5, 2 * m}) {
      std::vector<double> pts = {0, 0, 0};
      std::vector<std::array<double, 2>> xy = {{0, 0}};
      for (int i = 1; i < n; ++i) {
        const double x = 0.2 * U(g), y = 0.2 * U(g);
        pts.insert(pts.end(), {x, y, 0.1 * x + 0.05 * y + 0.5 * x * x - 0.3 * x * y + std::sin(3 * x) * y * y});
        xy.push_back({x, y});
      }
      JetOptions o;
      o.degree = degree;
      o.frame = FitFrame::axis;
      o.max_condition = 1e300;
      JetFitter fitter(o);
      Jet jet;
      fitter.fit_jet(pts, degree, jet);
      ASSERT_EQ(jet.frame[8], 1.0);
      const Eigen::JacobiSVD<MatrixXd> svd(vandermonde(xy, degree));
      const VectorXd& s = svd.singularValues();
      const double kappa = s(0) / s(m - 1);
      if (kappa > 1e8) continue;  // beyond the accuracy claimed (and rejected by default)
      SCOPED_TRACE("degree " + std::to_string(degree) + " n " + std::to_string(n));
      EXPECT_NEAR(jet.sigma_min, s(m - 1), 1e-6 * s(m - 1));
      EXPECT_NEAR(jet.condition, kappa, 1e-6 * kappa);
    }
  }
}
