#include "least_squares.hpp"

#include <jetridge/jet_fitting.hpp>

#include <cmath>
#include <limits>

namespace jetridge::detail {

namespace {

constexpr int cap = padded_width(jet_size(max_jet_degree));

// The width LD is a compile-time constant so that every row operation is a
// fixed number of full vector instructions. Columns left of the current one
// are exactly zero in rows >= j, so updating whole rows is the same reflection.
template <int LD>
bool householder_fixed(double* A, std::size_t n, int m, double* y) {
  alignas(64) double w[LD];
  for (int j = 0; j < m; ++j) {
    double norm2 = 0;
    for (std::size_t i = j; i < n; ++i) norm2 += A[i * LD + j] * A[i * LD + j];
    if (norm2 == 0) return false;
    const double ajj = A[j * LD + j];
    const double alpha = ajj > 0 ? -std::sqrt(norm2) : std::sqrt(norm2);
    const double v0 = ajj - alpha;  // v = (v0, A[j+1.., j]); v.v = norm2 - ajj^2 + v0^2
    const double beta = 2.0 / (norm2 - ajj * ajj + v0 * v0);
    // w = beta v^T A[j.., :], then A[j.., :] -= v w.
    {
      const double* row = A + j * LD;
      for (int k = 0; k < LD; ++k) w[k] = v0 * row[k];
    }
    for (std::size_t i = j + 1; i < n; ++i) {
      const double vi = A[i * LD + j];
      const double* row = A + i * LD;
      for (int k = 0; k < LD; ++k) w[k] += vi * row[k];
    }
    for (int k = 0; k < LD; ++k) w[k] *= beta;
    {
      double* row = A + j * LD;
      for (int k = 0; k < LD; ++k) row[k] -= v0 * w[k];
      row[j] = alpha;
    }
    for (std::size_t i = j + 1; i < n; ++i) {
      double* row = A + i * LD;
      const double vi = row[j];
      for (int k = 0; k < LD; ++k) row[k] -= vi * w[k];
      row[j] = 0;
    }
  }
  for (int j = m - 1; j >= 0; --j) {
    const double* row = A + j * LD;
    double s = row[m];
    for (int k = j + 1; k < m; ++k) s -= row[k] * y[k];
    y[j] = s / row[j];
  }
  return true;
}

// C = A^T B (transpose = true) or A B, for m x m blocks of LD-wide row-major matrices.
template <int LD>
void gram(const double* A, const double* B, int m, bool transpose, double* C) {
  for (int i = 0; i < LD * LD; ++i) C[i] = 0;
  for (int i = 0; i < m; ++i)
    for (int r = 0; r < m; ++r) {
      const double a = transpose ? A[r * LD + i] : A[i * LD + r];
      if (a == 0) continue;
      const double* brow = B + r * LD;
      double* crow = C + i * LD;
      for (int k = 0; k < LD; ++k) crow[k] += a * brow[k];
    }
}

// Largest singular value of the m x m matrix T (row-major, width LD, zero
// outside m x m): power iteration on H = (G / tr G)^4, G = T^T T, whose
// eigenvalue ratios are those of G to the 4th power, so a few steps settle;
// then the Rayleigh quotient of G at the converged vector.
template <int LD>
double largest_singular_value(const double* T, int m) {
  constexpr int max_steps = 40;
  alignas(64) double G[LD * LD], G2[LD * LD], H[LD * LD], x[LD], y[LD];
  gram<LD>(T, T, m, true, G);
  double tr = 0;
  for (int i = 0; i < m; ++i) tr += G[i * LD + i];
  if (!(tr > 0) || !std::isfinite(tr)) return tr > 0 ? tr : 0.0;
  const double inv_tr = 1.0 / tr;
  for (int i = 0; i < LD * LD; ++i) G[i] *= inv_tr;
  gram<LD>(G, G, m, false, G2);
  gram<LD>(G2, G2, m, false, H);
  for (int i = 0; i < LD; ++i) x[i] = i < m ? 1.0 + 0.01 * i : 0.0;  // fixed start: reproducible
  double mu = 0;
  for (int step = 0; step < max_steps; ++step) {
    double nx = 0;
    for (int i = 0; i < LD; ++i) nx += x[i] * x[i];
    nx = 1.0 / std::sqrt(nx);
    for (int i = 0; i < LD; ++i) x[i] *= nx;
    for (int i = 0; i < m; ++i) {
      const double* row = H + i * LD;
      double s = 0;
      for (int k = 0; k < LD; ++k) s += row[k] * x[k];
      y[i] = s;
    }
    for (int i = m; i < LD; ++i) y[i] = 0;
    double ny = 0;
    for (int i = 0; i < LD; ++i) ny += y[i] * y[i];
    const double next = std::sqrt(ny);
    for (int i = 0; i < LD; ++i) x[i] = y[i];
    if (!(next > 0)) break;
    const bool settled = std::abs(next - mu) <= 1e-12 * next;
    mu = next;
    if (settled) break;
  }
  double nx = 0;
  for (int i = 0; i < LD; ++i) nx += x[i] * x[i];
  if (!(nx > 0)) return 0.0;
  double rho = 0;  // x^T G x / x^T x
  for (int i = 0; i < m; ++i) {
    const double* row = G + i * LD;
    double s = 0;
    for (int k = 0; k < LD; ++k) s += row[k] * x[k];
    rho += x[i] * s;
  }
  return std::sqrt(rho / nx * tr);
}

template <int LD>
void singular_range_fixed(const double* Rqr, int m, double& condition, double& sigma_min) {
  // R and R^-1 as clean m x m triangles, zero elsewhere (the QR buffer holds Q^T b in column m).
  alignas(64) double R[LD * LD], Ri[LD * LD];
  for (int i = 0; i < LD * LD; ++i) R[i] = Ri[i] = 0;
  for (int i = 0; i < m; ++i)
    for (int k = i; k < m; ++k) R[i * LD + k] = Rqr[i * LD + k];
  const double smax = largest_singular_value<LD>(R, m);
  // sigma_min(R) = 1 / sigma_max(R^-1); R^-1 by back substitution, column by column.
  for (int c = m - 1; c >= 0; --c) {
    Ri[c * LD + c] = 1.0 / R[c * LD + c];
    for (int i = c - 1; i >= 0; --i) {
      const double* row = R + i * LD;
      double s = 0;
      for (int k = i + 1; k <= c; ++k) s += row[k] * Ri[k * LD + c];
      Ri[i * LD + c] = -s / row[i];
    }
  }
  const double inv = largest_singular_value<LD>(Ri, m);
  sigma_min = inv > 0 && std::isfinite(inv) ? 1.0 / inv : 0.0;
  condition = sigma_min > 0 ? smax / sigma_min : std::numeric_limits<double>::infinity();
}

}  // namespace

bool householder_least_squares(double* A, std::size_t n, int m, int ld, double* y) {
  switch (ld) {
    case 8: return householder_fixed<8>(A, n, m, y);
    case 16: return householder_fixed<16>(A, n, m, y);
    case 24: return householder_fixed<24>(A, n, m, y);
    case 32: return householder_fixed<32>(A, n, m, y);
    case 40: return householder_fixed<40>(A, n, m, y);
    case 48: return householder_fixed<48>(A, n, m, y);
    case 56: return householder_fixed<56>(A, n, m, y);
    default: return false;
  }
}

void singular_range(const double* R, int m, int ld, double& condition, double& sigma_min) {
  switch (ld) {
    case 8: return singular_range_fixed<8>(R, m, condition, sigma_min);
    case 16: return singular_range_fixed<16>(R, m, condition, sigma_min);
    case 24: return singular_range_fixed<24>(R, m, condition, sigma_min);
    case 32: return singular_range_fixed<32>(R, m, condition, sigma_min);
    case 40: return singular_range_fixed<40>(R, m, condition, sigma_min);
    case 48: return singular_range_fixed<48>(R, m, condition, sigma_min);
    case 56: return singular_range_fixed<56>(R, m, condition, sigma_min);
    default: condition = std::numeric_limits<double>::infinity(), sigma_min = 0;
  }
}

}  // namespace jetridge::detail
