// Fitting the osculating jet (thesis §4.3, §4.6.2): fitting frame, pre-conditioned
// Vandermonde system, Householder least squares, conditioning, and the
// degree-lowering fallback on degenerate configurations.
#include <jetridge/jet_fitting.hpp>

#include "conditioning.hpp"
#include "fitting_frame.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <vector>

namespace jetridge {

struct JetFitter::Impl {
  JetOptions options;
  std::vector<double> M;    // N x m, column-major, overwritten by the QR factors
  std::vector<double> rhs;  // N, overwritten by Q^T z
  std::vector<double> xy;   // 2N local abscissae
  explicit Impl(const JetOptions& o) : options(o) {}

  void reserve(std::size_t n, int m) {
    if (M.size() < n * m) M.resize(n * m);
    if (rhs.size() < n) rhs.resize(n);
    if (xy.size() < 2 * n) xy.resize(2 * n);
  }
};

JetFitter::JetFitter(const JetOptions& options) : impl_(std::make_unique<Impl>(options)) {}
JetFitter::~JetFitter() = default;
JetFitter::JetFitter(JetFitter&&) noexcept = default;
JetFitter& JetFitter::operator=(JetFitter&&) noexcept = default;
const JetOptions& JetFitter::options() const { return impl_->options; }

namespace {

// In-place Householder QR of the n x m column-major matrix A, applied to b too;
// then back substitution R y = (Q^T b)[0..m). Returns false on an exactly zero pivot.
bool householder_solve(double* A, std::size_t n, int m, double* b, double* y) {
  for (int j = 0; j < m; ++j) {
    double* col = A + j * n;
    double norm2 = 0;
    for (std::size_t i = j; i < n; ++i) norm2 += col[i] * col[i];
    if (norm2 == 0) return false;
    const double norm = std::sqrt(norm2);
    const double alpha = col[j] > 0 ? -norm : norm;
    const double v0 = col[j] - alpha;
    // v = (v0, col[j+1..n)); beta = 2 / v.v, with v.v = norm2 - col[j]^2 + v0^2.
    const double beta = 2.0 / (norm2 - col[j] * col[j] + v0 * v0);
    col[j] = v0;
    for (int k = j + 1; k < m; ++k) {
      double* ck = A + k * n;
      double s = 0;
      for (std::size_t i = j; i < n; ++i) s += col[i] * ck[i];
      s *= beta;
      for (std::size_t i = j; i < n; ++i) ck[i] -= s * col[i];
    }
    double s = 0;
    for (std::size_t i = j; i < n; ++i) s += col[i] * b[i];
    s *= beta;
    for (std::size_t i = j; i < n; ++i) b[i] -= s * col[i];
    col[j] = alpha;  // R(j, j); the rest of v is not needed again
  }
  for (int j = m - 1; j >= 0; --j) {
    double s = b[j];
    for (int k = j + 1; k < m; ++k) s -= A[k * n + j] * y[k];
    y[j] = s / A[j * n + j];
  }
  return true;
}

}  // namespace

bool JetFitter::fit_jet(std::span<const double> points, int degree, Jet& jet) {
  Impl& w = *impl_;
  const std::size_t n = points.size() / 3;
  const int m = jet_size(degree);
  jet.degree = degree;
  jet.condition = std::numeric_limits<double>::infinity();
  jet.sigma_min = 0;
  for (double& a : jet.coefficients) a = 0;
  for (int k = 0; k < 3; ++k) jet.origin[k] = points[k];
  if (degree < 1 || degree > max_jet_degree || n < static_cast<std::size_t>(m)) return false;

  detail::fitting_frame(points, w.options.frame, jet.frame);
  w.reserve(n, m);

  // Local coordinates and the pre-conditioning scale h = mean ||(x_i, y_i)||.
  const double* E = jet.frame;
  const double* p = points.data();
  double h = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double d[3] = {p[3 * i] - p[0], p[3 * i + 1] - p[1], p[3 * i + 2] - p[2]};
    const double x = E[0] * d[0] + E[1] * d[1] + E[2] * d[2];
    const double y = E[3] * d[0] + E[4] * d[1] + E[5] * d[2];
    w.xy[2 * i] = x;
    w.xy[2 * i + 1] = y;
    w.rhs[i] = E[6] * d[0] + E[7] * d[1] + E[8] * d[2];
    h += std::sqrt(x * x + y * y);
  }
  h /= static_cast<double>(n);
  jet.h = h;
  if (!(h > 0) || !std::isfinite(h)) return false;

  // M'(i, (a,b)) = (x_i/h)^a (y_i/h)^b, monomials by degree then decreasing power of x.
  double* M = w.M.data();
  for (std::size_t i = 0; i < n; ++i) {
    const double x = w.xy[2 * i] / h, y = w.xy[2 * i + 1] / h;
    M[i] = 1.0;
    int col = 1;
    for (int d = 1; d <= degree; ++d) {
      // Row of degree d from the row of degree d-1: multiply by x, and the last by y.
      const int prev = col - d;
      for (int j = 0; j < d; ++j) M[(col + j) * n + i] = M[(prev + j) * n + i] * x;
      M[(col + d) * n + i] = M[(prev + d - 1) * n + i] * y;
      col += d + 1;
    }
  }
  double y[jet_size(max_jet_degree)];
  if (!householder_solve(M, n, m, w.rhs.data(), y)) return false;

  detail::singular_range(M, n, m, jet.condition, jet.sigma_min);
  // A = D Y, D = diag(h^(a+b)).
  double scale = 1.0;
  int col = 0;
  for (int d = 0; d <= degree; ++d) {
    for (int j = 0; j <= d; ++j, ++col) jet.coefficients[col] = y[col] / scale;
    scale *= h;
  }
  for (int k = 0; k < m; ++k)
    if (!std::isfinite(jet.coefficients[k])) return false;
  return jet.condition <= w.options.max_condition;
}

void JetFitter::fit(std::span<const double> points, const double* reference_normal, MongeForm& out) {
  const JetOptions& o = impl_->options;
  const std::size_t n = points.size() / 3;
  const bool interpolate = o.scheme == FitScheme::interpolation;
  std::uint32_t flags = 0;
  Jet jet;
  int degree = std::clamp(o.degree, 1, max_jet_degree);
  // Largest degree the number of points allows.
  while (degree > 0 && static_cast<std::size_t>(jet_size(degree)) > n) --degree, flags |= monge_flag::degree_lowered;
  bool ok = false;
  for (; degree >= 1; --degree) {
    // Interpolation keeps exactly N_d points: the nearest ones, which come first.
    const std::size_t use = interpolate ? static_cast<std::size_t>(jet_size(degree)) : n;
    if (fit_jet(points.first(3 * use), degree, jet)) {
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
  monge_from_jet(jet, o.monge_degree, reference_normal, out);
  out.degree = degree;
  out.condition = jet.condition;
  out.sigma_min = jet.sigma_min;
  if (jet.condition > 1e-2 * o.max_condition) flags |= monge_flag::ill_conditioned;
  if (!reference_normal) flags |= monge_flag::unoriented;
  out.flags = flags;
}

}  // namespace jetridge
