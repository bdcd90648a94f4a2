#include "conditioning.hpp"

#include <jetridge/jet_fitting.hpp>

#include <Eigen/Dense>

#include <cmath>
#include <limits>

namespace jetridge::detail {

void singular_range(const double* qr, std::size_t n, int m, double& condition, double& sigma_min) {
  constexpr int cap = jet_size(max_jet_degree);
  using Small = Eigen::Matrix<double, Eigen::Dynamic, Eigen::Dynamic, Eigen::ColMajor, cap, cap>;
  Small R = Small::Zero(m, m);
  for (int j = 0; j < m; ++j)
    for (int i = 0; i <= j; ++i) R(i, j) = qr[j * n + i];
  // Eigenvalues of R^T R are the squared singular values; accurate while
  // kappa^2 is well above the rounding level, checked below.
  Small G(m, m);
  G.triangularView<Eigen::Lower>() = R.transpose() * R;
  Eigen::SelfAdjointEigenSolver<Small> eig(G, Eigen::EigenvaluesOnly);
  const double lmax = eig.eigenvalues()(m - 1), lmin = eig.eigenvalues()(0);
  double smax = std::sqrt(std::max(lmax, 0.0)), smin = std::sqrt(std::max(lmin, 0.0));
  if (!(lmin > 1e-9 * lmax)) {
    // Ill-conditioned: the Gram matrix cannot resolve sigma_min; use a one-sided-accurate SVD of R.
    Eigen::JacobiSVD<Small> svd(R);
    smax = svd.singularValues()(0);
    smin = svd.singularValues()(m - 1);
  }
  sigma_min = smin;
  condition = smin > 0 ? smax / smin : std::numeric_limits<double>::infinity();
}

}  // namespace jetridge::detail
