// Fitting the osculating jet (thesis §4.3, §4.6.2): fitting frame, pre-conditioned
// Vandermonde system, Householder least squares, conditioning, and the
// degree-lowering fallback on degenerate configurations.
#include <jetridge/jet_fitting.hpp>

#include "fitting_frame.hpp"
#include "least_squares.hpp"
#include "scaled_jet.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <utility>
#include <vector>

namespace jetridge {

struct JetFitter::Impl {
  JetOptions options;
  std::vector<double> M;      // [M' | z], n x padded_width(m) row-major, overwritten by [R | Q^T z]
  std::vector<double> local;  // the neighbourhood minus p, scaled by a power of 2
  explicit Impl(const JetOptions& o) : options(o) {}
  bool fit_scaled(std::span<const double> points, int degree, Jet& jet, int& e);
  void reserve(std::size_t n, int ld) {
    if (M.size() < n * ld) M.resize(n * ld);  // grows only: no allocation once warm
    if (local.size() < 3 * n) local.resize(3 * n);
  }
};

JetFitter::JetFitter(const JetOptions& options) : impl_(std::make_unique<Impl>(options)) {}
JetFitter::~JetFitter() = default;
JetFitter::JetFitter(JetFitter&&) noexcept = default;
JetFitter& JetFitter::operator=(JetFitter&&) noexcept = default;
const JetOptions& JetFitter::options() const { return impl_->options; }

namespace {

// Columns 0..m-1 of the rows from the scaled local coordinates (x, y) held in
// columns 1, 2: degree d from degree d-1, each monomial times x and the last
// also times y; the padding after the right-hand side (column m) is zeroed.
// Row by row: vectorizing across the rows (strided) costs more than it saves.
template <int D>
[[gnu::optimize("no-tree-vectorize")]] void fill_monomials_fixed(double* M, std::size_t n, double inv_h) {
  constexpr int m = jet_size(D), ld = detail::padded_width(m);
  for (std::size_t i = 0; i < n; ++i) {
    double* row = M + i * ld;
    const double x = row[1] * inv_h, y = row[2] * inv_h;
    row[0] = 1.0;
    row[1] = x;
    row[2] = y;
    for (int k = m + 1; k < ld; ++k) row[k] = 0;
#pragma GCC unroll 16
    for (int d = 2, col = 3; d <= D; col += d + 1, ++d) {
      const int prev = col - d;
#pragma GCC unroll 16
      for (int j = 0; j < d; ++j) row[col + j] = row[prev + j] * x;
      row[col + d] = row[prev + d - 1] * y;
    }
  }
}

template <int... D>
void fill_monomials(std::integer_sequence<int, D...>, double* M, std::size_t n, int degree, double inv_h) {
  ((degree == D + 1 ? (fill_monomials_fixed<D + 1>(M, n, inv_h), true) : false) || ...);
}
void fill_monomials(double* M, std::size_t n, int degree, double inv_h) {
  fill_monomials(std::make_integer_sequence<int, max_jet_degree>{}, M, n, degree, inv_h);
}

}  // namespace


// The fit in units of the neighbourhood (§4.3.3 normalizes the Vandermonde columns by h; this
// also normalizes the points): p_i - p scaled by 2^-e, 2^e <= max |p_i - p| < 2^(e+1), so that
// nothing over- or underflows whatever the model's units (a mesh scaled by 1e300 or 1e-300 fits
// as the same mesh at scale 1: powers of 2 scale every rounding exactly). `jet` holds the
// coefficients and h in those units (A'_{a,b} = A_{a,b} 2^(e (a + b - 1))).
bool JetFitter::Impl::fit_scaled(std::span<const double> points, int degree, Jet& jet, int& e) {
  Impl& w = *this;
  const std::size_t n = points.size() / 3;
  const int m = jet_size(degree);
  e = 0;
  jet.degree = degree;
  jet.condition = std::numeric_limits<double>::infinity();
  jet.sigma_min = 0;
  jet.h = 0;
  for (double& a : jet.coefficients) a = 0;
  for (int k = 0; k < 3; ++k) jet.origin[k] = points[k];
  if (degree < 1 || degree > max_jet_degree || n < static_cast<std::size_t>(m)) return false;
  const int ld = detail::padded_width(m);
  w.reserve(n, ld);

  const double* p = points.data();
  double extent = 0;
  bool finite = true;
  for (std::size_t i = 0; i < 3 * n; ++i) {
    const double d = std::abs(p[i] - p[i % 3]);
    finite &= std::isfinite(d);
    extent = std::max(extent, d);
  }
  if (!finite || !(extent > 0)) return false;
  e = std::ilogb(extent);
  double* q = w.local.data();
  if (e > -1000 && e < 1000) {
    const double scale = std::ldexp(1.0, -e);
    for (std::size_t i = 0; i < 3 * n; ++i) q[i] = (p[i] - p[i % 3]) * scale;
  } else {  // 2^-e itself would not be a normal double
    for (std::size_t i = 0; i < 3 * n; ++i) q[i] = std::ldexp(p[i] - p[i % 3], -e);
  }
  detail::fitting_frame(std::span<const double>(q, 3 * n), w.options.frame, jet.frame);
  double* M = w.M.data();

  // Local coordinates (x, y, z) in rows 0, 1 and m of the system, and the
  // pre-conditioning scale h = mean ||(x_i, y_i)||.
  const double* E = jet.frame;
  double h = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double* d = q + 3 * i;
    double* row = M + i * ld;
    row[1] = E[0] * d[0] + E[1] * d[1] + E[2] * d[2];
    row[2] = E[3] * d[0] + E[4] * d[1] + E[5] * d[2];
    row[m] = E[6] * d[0] + E[7] * d[1] + E[8] * d[2];
    h += std::sqrt(row[1] * row[1] + row[2] * row[2]);
  }
  h /= static_cast<double>(n);
  jet.h = h;
  if (!(h > 0) || !std::isfinite(h)) return false;

  // M'(i, (a,b)) = (x_i/h)^a (y_i/h)^b, monomials by degree then decreasing power of x (eq. 4.8).
  fill_monomials(M, n, degree, 1.0 / h);
  double y[jet_size(max_jet_degree)];
  if (!detail::least_squares_with_conditioning(M, n, m, ld, y, jet.condition, jet.sigma_min)) return false;
  // A = D Y, D = diag(h^(a+b)).
  double scale = 1.0;
  const double inv_h = 1.0 / h;
  for (int d = 0, col = 0; d <= degree; ++d, scale *= inv_h)
    for (int j = 0; j <= d; ++j, ++col) jet.coefficients[col] = y[col] * scale;
  for (int k = 0; k < m; ++k)
    if (!std::isfinite(jet.coefficients[k])) return false;
  return jet.condition <= w.options.max_condition;
}

bool JetFitter::fit_jet(std::span<const double> points, int degree, Jet& jet) {
  int e = 0;
  const bool ok = impl_->fit_scaled(points, degree, jet, e);
  // Back to world units, where a coefficient may not be representable (then the fit fails).
  jet.h = std::ldexp(jet.h, e);
  bool finite = true;
  for (int d = 0, col = 0; d <= jet.degree && d <= max_jet_degree; ++d)
    for (int j = 0; j <= d; ++j, ++col) {
      jet.coefficients[col] = std::ldexp(jet.coefficients[col], e * (1 - d));
      finite &= std::isfinite(jet.coefficients[col]);
    }
  return ok && finite;
}

void JetFitter::fit(std::span<const double> points, const double* reference_normal, MongeForm& out) {
  const JetOptions& o = impl_->options;
  const std::size_t n = points.size() / 3;
  const bool interpolate = o.scheme == FitScheme::interpolation;
  std::uint32_t flags = 0;
  Jet jet;
  int e = 0;  // the jet is in units of 2^e (fit_scaled)
  int degree = std::clamp(o.degree, 1, max_jet_degree);
  // Largest degree the number of points allows.
  while (degree > 0 && static_cast<std::size_t>(jet_size(degree)) > n) --degree, flags |= monge_flag::degree_lowered;
  bool ok = false;
  for (; degree >= 1; --degree) {
    // Interpolation keeps exactly N_d points: the nearest ones, which come first.
    const std::size_t use = interpolate ? static_cast<std::size_t>(jet_size(degree)) : n;
    if (impl_->fit_scaled(points.first(3 * use), degree, jet, e)) {
      ok = true;
      break;
    }
    flags |= monge_flag::degree_lowered;
  }
  if (!ok) {
    set_nan(out);
    out.flags = flags | monge_flag::failed;
    out.condition = jet.condition;
    out.sigma_min = jet.sigma_min;
    return;
  }
  detail::monge_from_scaled_jet(jet, e, o.monge_degree, reference_normal, out);
  out.degree = degree;
  out.condition = jet.condition;
  out.sigma_min = jet.sigma_min;
  if (jet.condition > 1e-2 * o.max_condition) flags |= monge_flag::ill_conditioned;
  if (!reference_normal) flags |= monge_flag::unoriented;
  out.flags = flags;
}

}  // namespace jetridge
