#include "fitting_frame.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace jetridge::detail {

void fitting_frame(std::span<const double> points, FitFrame kind, double frame[9]) {
  const std::size_t n = points.size() / 3;
  const double* p = points.data();
  // Mean and covariance by plain sums (Eigen's rank updates do not inline).
  double mx = 0, my = 0, mz = 0;
  for (std::size_t i = 0; i < n; ++i) mx += p[3 * i], my += p[3 * i + 1], mz += p[3 * i + 2];
  const double inv_n = 1.0 / static_cast<double>(n);
  mx *= inv_n, my *= inv_n, mz *= inv_n;
  double cxx = 0, cxy = 0, cxz = 0, cyy = 0, cyz = 0, czz = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double x = p[3 * i] - mx, y = p[3 * i + 1] - my, z = p[3 * i + 2] - mz;
    cxx += x * x, cxy += x * y, cxz += x * z, cyy += y * y, cyz += y * z, czz += z * z;
  }
  Eigen::Matrix3d cov;
  cov << cxx, cxy, cxz, cxy, cyy, cyz, cxz, cyz, czz;
  // Closed form: only the direction of least variance matters and the fit is
  // exact in any frame whose z axis is not tangent, so its accuracy is ample.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(cov);
  Eigen::Vector3d e3 = eig.eigenvectors().col(0);  // smallest variance: the rough normal
  Eigen::Vector3d e1 = eig.eigenvectors().col(2);
  if (kind == FitFrame::axis) {
    int a = 0;
    e3.cwiseAbs().maxCoeff(&a);
    e3 = Eigen::Vector3d::Unit(a);
    e1 = Eigen::Vector3d::Unit((a + 1) % 3);
  }
  Eigen::Vector3d e2 = e3.cross(e1).normalized();
  e1 = e2.cross(e3).normalized();
  for (int k = 0; k < 3; ++k) {
    frame[k] = e1[k];
    frame[3 + k] = e2[k];
    frame[6 + k] = e3[k];
  }
}

}  // namespace jetridge::detail
