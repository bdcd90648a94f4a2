// Measured convergence orders against Theorem 12 (thesis §4.7.1, Figs. 4.7, 4.9, 4.11).
//
// Exponential surface f, approximation, degrees 1..5. Slopes are least-squares
// fits of log(average error) against log(h) over h = 2^-2 .. 2^-6: none of
// these errors is near the floating-point floor (the smallest, the degree-5
// normal at h = 2^-6, is ~1e-9, well above 1e-11), so the whole range is used,
// except for degree 5 whose 3-ring neighbourhood does not fit in the 4x4-cell
// grid of h = 2^-2 (that run has no sample vertex): 2^-3 .. 2^-6 there.
//
// Sample points: every run averages over 1000 vertices of the central square
// [-1/4, 1/4]^2 with whole neighbourhoods, drawn from as many independently
// perturbed grids as needed. With the vertices of a single grid instead, the
// coarse h runs average over 1 to 9 vertices and the slopes swing by +-0.5
// (e.g. 1.7 for k_min at n = 4): a single random configuration decides the
// first point of the line.
//
// What remains is pre-asymptotic: at h = 2^-2 two rings span the whole domain,
// so the first step of the line is flatter (e.g. k_min, n = 4: local slopes
// 2.2, 2.8, 2.9, 3.0 from coarse to fine with the PCA frame); the slopes over
// 2^-3 .. 2^-6 are within 0.12 of n - k + 1 (both frames).
#include <jetridge/study.hpp>

#include <gtest/gtest.h>

#include <cmath>

namespace {

using jetridge::ConvergenceSlope;
using jetridge::ConvergenceSpec;
using jetridge::FitFrame;
using jetridge::FitScheme;
using jetridge::StudyQuantity;

std::vector<ConvergenceSlope> measured_orders(FitFrame frame) {
  ConvergenceSpec spec;
  spec.surfaces = {"exp"};
  spec.schemes = {FitScheme::approximation};
  spec.degree_min = 1;
  spec.degree_max = 5;
  spec.h_exponent_min = 2;
  spec.h_exponent_max = 6;
  spec.fixed_h_runs = false;
  spec.samples = 1000;
  spec.frame = frame;
  const auto rows = jetridge::run_convergence_study(spec);
  EXPECT_EQ(rows.size(), 25u);
  return jetridge::convergence_slopes(rows, spec.h_exponent_min, spec.h_exponent_max);
}

void check_orders(const std::vector<ConvergenceSlope>& slopes) {
  int checked = 0;
  for (const ConvergenceSlope& s : slopes) {
    const int k = s.quantity == StudyQuantity::normal ? 1 : 2;
    ASSERT_EQ(s.expected, s.degree - k + 1);
    // Degree 5 needs 3 rings: no sample vertex at h = 2^-2.
    EXPECT_EQ(s.num_h, s.degree <= 4 ? 5 : 4) << "degree " << s.degree;
    EXPECT_NEAR(s.slope, s.expected, 0.3) << jetridge::quantity_name(s.quantity) << ", degree " << s.degree;
    ++checked;
  }
  EXPECT_EQ(checked, 5 + 2 * 4);  // normal for n = 1..5, k_min and k_max for n = 2..5
}

}  // namespace

TEST(ConvergenceOrders, ApproximationPcaFrameMatchesTheorem12) { check_orders(measured_orders(FitFrame::pca)); }

// The thesis's own fitting frame (the world axis nearest the rough normal, §4.6.2).
TEST(ConvergenceOrders, ApproximationAxisFrameMatchesTheorem12) { check_orders(measured_orders(FitFrame::axis)); }

TEST(ConvergenceOrders, ErrorsDecreaseWithDegreeAtFixedH) {
  // Fig. 4.19: at h = 2^-5 on f, each degree divides every error by more than 5 (measured: 10 to 30).
  ConvergenceSpec spec;
  spec.surfaces = {"exp"};
  spec.schemes = {FitScheme::approximation};
  spec.degree_min = 2;
  spec.degree_max = 6;
  spec.h_exponent_min = spec.h_exponent_max = 5;
  spec.fixed_h_runs = false;
  spec.samples = 300;
  const auto rows = jetridge::run_convergence_study(spec);
  ASSERT_EQ(rows.size(), 5u);
  for (std::size_t i = 1; i < rows.size(); ++i) {
    EXPECT_LT(rows[i].err_normal_avg, 0.2 * rows[i - 1].err_normal_avg) << rows[i].degree;
    EXPECT_LT(rows[i].err_kmax_avg, 0.2 * rows[i - 1].err_kmax_avg) << rows[i].degree;
    EXPECT_LT(rows[i].err_kmin_avg, 0.2 * rows[i - 1].err_kmin_avg) << rows[i].degree;
  }
}
