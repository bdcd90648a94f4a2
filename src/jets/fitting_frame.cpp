#include "fitting_frame.hpp"

#include <Eigen/Dense>

#include <cmath>

namespace jetridge::detail {

void fitting_frame(std::span<const double> points, FitFrame kind, double frame[9]) {
  const std::size_t n = points.size() / 3;
  Eigen::Vector3d mean = Eigen::Vector3d::Zero();
  for (std::size_t i = 0; i < n; ++i) mean += Eigen::Vector3d(points[3 * i], points[3 * i + 1], points[3 * i + 2]);
  mean /= static_cast<double>(n);
  Eigen::Matrix3d cov = Eigen::Matrix3d::Zero();
  for (std::size_t i = 0; i < n; ++i) {
    const Eigen::Vector3d d = Eigen::Vector3d(points[3 * i], points[3 * i + 1], points[3 * i + 2]) - mean;
    cov.selfadjointView<Eigen::Lower>().rankUpdate(d);
  }
  // Closed form: only the direction of least variance matters and the fit is
  // exact in any frame whose z axis is not tangent, so its accuracy is ample.
  Eigen::SelfAdjointEigenSolver<Eigen::Matrix3d> eig;
  eig.computeDirect(cov.selfadjointView<Eigen::Lower>().toDenseMatrix());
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
