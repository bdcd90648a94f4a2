// jetridge/study.hpp — the convergence study of thesis §4.7.1 (Figs. 4.6–4.23).
//
// Height fields f (exp) and g (poly) over [-0.5, 0.5]^2, sampled on randomly
// perturbed triangulated grids of step h; jets of degree n fitted by
// interpolation and approximation at sample vertices and compared with the
// exact normal and principal curvatures. Theorem 12 predicts errors
// O(h^(n-k+1)) for a k-th order quantity: n for the normal, n-1 for k1, k2.
#pragma once

#include <jetridge/jet_fitting.hpp>

#include <cstdint>
#include <functional>
#include <iosfwd>
#include <limits>
#include <span>
#include <string>
#include <vector>

namespace jetridge {

struct ConvergenceSpec {
  std::vector<std::string> surfaces{"exp", "poly"};  // HeightField::from_name names
  std::vector<FitScheme> schemes{FitScheme::interpolation, FitScheme::approximation};
  int degree_min = 1, degree_max = 9;
  int h_exponent_min = 2, h_exponent_max = 6;  // the sweep h = 2^-e
  // Also run the fixed-h studies of Figs. 4.12–4.23: h = 2^-5 for exp, 2^-7 for poly.
  bool fixed_h_runs = true;
  FitFrame frame = FitFrame::pca;
  // Sample vertices per run: a seeded random subset of the central vertices
  // (see convergence.cpp) of as many independently perturbed grids as needed,
  // so that every (h, degree) averages over the same number of fits. 0: the
  // central vertices of a single grid (few, or one, for coarse h).
  int samples = 1000;
  double perturbation = 0.9;
  std::uint64_t seed = 1;
  int threads = 0;  // 0: all cores
  // Called before each run with a description and (run index, number of runs).
  std::function<void(const std::string&, std::size_t, std::size_t)> progress;
};

// The fixed-h exponent of Figs. 4.12–4.23 for a surface (5 for exp, 7 for poly).
int fixed_h_exponent(const std::string& surface);

constexpr double kNaN = std::numeric_limits<double>::quiet_NaN();

// One (surface, scheme, degree, h) run. Errors: sin of the angle between the
// normals, relative errors |k^ - k| / |k| of k_min = k2 and k_max = k1; averages and
// maxima over the sample vertices. A run the grid is too coarse for has samples == 0
// and every number NaN.
struct ConvergenceRow {
  std::string surface;
  FitScheme scheme = FitScheme::approximation;
  int degree = 0;
  int h_exponent = 0;
  double h = 0;
  std::size_t samples = 0;  // sample vertices with a fit at the nominal degree
  double points = kNaN;     // mean number of points per fit
  double err_normal_avg = kNaN, err_normal_max = kNaN;
  double err_kmin_avg = kNaN, err_kmin_max = kNaN;
  double err_kmax_avg = kNaN, err_kmax_max = kNaN;
  double cond_avg = kNaN, sigma_min_avg = kNaN;
  bool valid() const { return samples > 0; }
};

std::vector<ConvergenceRow> run_convergence_study(const ConvergenceSpec& spec);

// CSV with the header
// surface,scheme,degree,h,points,err_normal_avg,err_normal_max,err_kmin_avg,err_kmin_max,
// err_kmax_avg,err_kmax_max,cond_avg,sigma_min_avg   (NaN written as "nan").
void write_convergence_csv(std::ostream& out, std::span<const ConvergenceRow> rows);

const char* scheme_name(FitScheme scheme);  // "interp" | "approx"

enum class StudyQuantity { normal, kmin, kmax };
const char* quantity_name(StudyQuantity q);  // "normal" | "kmin" | "kmax"

// Least-squares slope of log(error) against log(h) for one (surface, scheme,
// quantity, degree), over the sweep rows whose error is at least `noise_floor`
// (below it, floating-point noise and not the truncation error is measured).
struct ConvergenceSlope {
  std::string surface;
  FitScheme scheme = FitScheme::approximation;
  StudyQuantity quantity = StudyQuantity::normal;
  int degree = 0;
  int expected = 0;        // Theorem 12: n - k + 1
  double slope = kNaN;     // of the average error
  double slope_max = kNaN; // of the maximum error
  int num_h = 0;           // sweep values used (NaN slope below 2)
  double h_min = kNaN, h_max = kNaN;
};
constexpr double kDefaultNoiseFloor = 1e-11;
std::vector<ConvergenceSlope> convergence_slopes(std::span<const ConvergenceRow> rows, int h_exponent_min,
                                                 int h_exponent_max, double noise_floor = kDefaultNoiseFloor);
double least_squares_slope(std::span<const double> x, std::span<const double> y);
void write_slopes_csv(std::ostream& out, std::span<const ConvergenceSlope> slopes);

// SVG figures in the manner of Figs. 4.6–4.23 into `dir` (created if needed),
// the error-vs-h ones over the sweep h = 2^-h_exponent_min .. 2^-h_exponent_max;
// returns the files written. Figures whose data is absent from `rows` are skipped.
std::vector<std::string> write_convergence_plots(std::span<const ConvergenceRow> rows,
                                                 std::span<const ConvergenceSlope> slopes, const std::string& dir,
                                                 int h_exponent_min, int h_exponent_max);

}  // namespace jetridge
