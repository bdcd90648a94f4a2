// jetridge/jet_fitting.hpp — polynomial fitting of osculating jets (thesis §4.2–4.6).
//
// Given N points around p (p first), fit the degree-n jet of the height function
// z = J(x, y) in a fitting frame, by interpolation (N = N_n) or least squares
// (N > N_n), with the Vandermonde columns scaled by h^(i+j) (§4.3.3), then read
// the Monge form off the jet (monge_form.hpp).
#pragma once

#include <jetridge/monge_form.hpp>

#include <cstdint>
#include <memory>
#include <span>

namespace jetridge {

// Number of coefficients of a degree-n bivariate jet: N_n = (n+1)(n+2)/2.
constexpr int jet_size(int degree) { return (degree + 1) * (degree + 2) / 2; }
constexpr int max_jet_degree = 9;

enum class FitScheme { approximation, interpolation };
enum class FitFrame {
  pca,   // z axis = PCA normal of the neighbourhood (default)
  axis,  // z axis = the world axis nearest to the PCA normal (the thesis's choice, §4.6.2)
};

struct JetOptions {
  int degree = 4;        // n, 1..9
  int monge_degree = 4;  // M <= min(n, 4): order of the Monge coefficients wanted
  FitScheme scheme = FitScheme::approximation;
  FitFrame frame = FitFrame::pca;
  // A fit whose pre-conditioned Vandermonde matrix has kappa(M') above this is
  // degenerate (§4.3.3): the degree is lowered and the vertex flagged.
  double max_condition = 1e8;
};

// The monomials x^i y^j of a jet are ordered by total degree, then by
// decreasing power of x: 1, x, y, x^2, xy, y^2, x^3, ... (eq. 4.8).
struct Jet {
  int degree = 0;
  double coefficients[jet_size(max_jet_degree)] = {};  // A_{i,j} in the order above
  double origin[3] = {};  // world position of the frame origin (the point p)
  double frame[9] = {};   // fitting frame: rows are the world vectors e1, e2, e3 (z = e3)
  double h = 0;           // pre-conditioning scale: mean ||(x_i, y_i)||
  double condition = 0;   // kappa_2(M') = sigma_max / sigma_min
  double sigma_min = 0;   // least singular value of M'
};

// One fitter per thread: owns scratch space sized on first use, so fitting
// many vertices allocates nothing.
class JetFitter {
 public:
  explicit JetFitter(const JetOptions& options = {});
  ~JetFitter();
  JetFitter(JetFitter&&) noexcept;
  JetFitter& operator=(JetFitter&&) noexcept;

  const JetOptions& options() const;

  // Fits a jet of degree `degree` (<= options().degree) to the points, given as
  // world coordinates 3 per point with p = the first point. Returns false when
  // the system is too small or degenerate (kappa above max_condition); `jet`
  // still holds what was computed (condition, sigma_min).
  bool fit_jet(std::span<const double> points, int degree, Jet& jet);

  // The whole §4.6 algorithm at one point: fit, and on a degenerate or too small
  // system lower the degree (flag), down to 1; then the Monge form, oriented by
  // `reference_normal` when given (the normal is flipped to agree with it).
  // Entries the degree cannot give are NaN; on total failure everything is NaN
  // and flags has monge_flag::failed.
  void fit(std::span<const double> points, const double* reference_normal, MongeForm& out);

 private:
  struct Impl;
  std::unique_ptr<Impl> impl_;
};

// The Monge form (up to order min(monge_degree, 4)) of the surface z = J(x, y)
// at the point of the jet above the frame origin, in world coordinates.
void monge_from_jet(const Jet& jet, int monge_degree, const double* reference_normal, MongeForm& out);

}  // namespace jetridge
