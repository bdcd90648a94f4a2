#include "least_squares.hpp"

#include <jetridge/jet_fitting.hpp>

#include <algorithm>
#include <cmath>
#include <cstring>
#include <limits>
#include <utility>

namespace jetridge::detail {

namespace {

// The target's native vector of doubles (a divisor of the padded width 8):
// wider generic vectors are lowered through memory by GCC.
#if defined(__AVX512F__)
constexpr int W = 8;
#elif defined(__AVX__)
constexpr int W = 4;
#else
constexpr int W = 2;
#endif
typedef double vd __attribute__((vector_size(W * sizeof(double))));

inline vd load(const double* p) {
  vd r;
  std::memcpy(&r, p, sizeof r);
  return r;
}
inline void store(double* p, vd v) { std::memcpy(p, &v, sizeof v); }
// Sums of the lanes of two vectors, and of one (in the cheapest association
// order for each; fixed, so the results are reproducible).
typedef double v2 __attribute__((vector_size(2 * sizeof(double))));
typedef double v4 __attribute__((vector_size(4 * sizeof(double))));
inline v2 hsum2(vd a, vd b) {
#if defined(__AVX512F__)
  const v4 a4 = __builtin_shufflevector(a, a, 0, 1, 2, 3) + __builtin_shufflevector(a, a, 4, 5, 6, 7);
  const v4 b4 = __builtin_shufflevector(b, b, 0, 1, 2, 3) + __builtin_shufflevector(b, b, 4, 5, 6, 7);
  const v4 h = __builtin_shufflevector(a4, b4, 0, 4, 2, 6) + __builtin_shufflevector(a4, b4, 1, 5, 3, 7);
  return __builtin_shufflevector(h, h, 0, 1) + __builtin_shufflevector(h, h, 2, 3);
#elif defined(__AVX__)
  const v4 h = __builtin_shufflevector(a, b, 0, 4, 2, 6) + __builtin_shufflevector(a, b, 1, 5, 3, 7);
  return __builtin_shufflevector(h, h, 0, 1) + __builtin_shufflevector(h, h, 2, 3);
#else
  return __builtin_shufflevector(a, b, 0, 2) + __builtin_shufflevector(a, b, 1, 3);
#endif
}
inline double hsum(vd v) {
#if defined(__AVX512F__)
  const v4 a = __builtin_shufflevector(v, v, 0, 1, 2, 3) + __builtin_shufflevector(v, v, 4, 5, 6, 7);
  const v2 b = __builtin_shufflevector(a, a, 0, 1) + __builtin_shufflevector(a, a, 2, 3);
  return b[0] + b[1];
#elif defined(__AVX__)
  const v2 b = __builtin_shufflevector(v, v, 0, 1) + __builtin_shufflevector(v, v, 2, 3);
  return b[0] + b[1];
#else
  return v[0] + v[1];
#endif
}

// Column indices, for lane masks.
alignas(64) constexpr double kIota[64] = {0,  1,  2,  3,  4,  5,  6,  7,  8,  9,  10, 11, 12, 13, 14, 15,
                                          16, 17, 18, 19, 20, 21, 22, 23, 24, 25, 26, 27, 28, 29, 30, 31,
                                          32, 33, 34, 35, 36, 37, 38, 39, 40, 41, 42, 43, 44, 45, 46, 47,
                                          48, 49, 50, 51, 52, 53, 54, 55, 56, 57, 58, 59, 60, 61, 62, 63};

// Householder bidiagonalization of [M | z], one pass over the rows per column.
// Step j: the left reflector I - tl v v^T (v = column j from row j down, minus
// alpha e_j) makes column j (alpha, 0, ...); the right reflector I - t u u^T
// makes row j (..., alpha, beta, 0, ...) right of the diagonal. Both are
// applied to each row i > j in the same pass, which also accumulates, for step
// j+1, acc = sum_i A(i, j+1) A_i over the rows below j: then v^T A = acc -
// alpha' A_{j+1}, and acc(j+1) is the norm^2 of the column. Since row j after
// the left reflector is acc / alpha (H e_j = x / alpha), the right reflector
// is formed from acc too, without waiting for the left one (see bidiag_step).
// Only the NB vector blocks holding columns j+1..m (m: the right-hand side)
// are updated; the columns of the first block left of j+1 are exactly zero
// below row j and stay so (w(j) is set to exactly 1), and the blocks before
// are never read again. u is zero outside j+1..m-1, so the right-hand side
// only sees the left reflectors. Row j itself is not written back except its
// right-hand side entry (U^T z)_j; alpha and alpha beta go to d, e.
struct BidiagState {
  double norm2;  // |column j below row j-1|^2
  double* d;
  double* e;
  double* tr;
};

// Always inlined: called with constant j and m (small degrees), it folds the
// lane masks and lane indices.
template <int LD, int NB>
[[gnu::always_inline]] inline bool bidiag_step(double* A, std::size_t n, int m, int j, vd* acc, double* uj,
                                               BidiagState& st) {
  constexpr int NV = LD / W, K0 = NV - NB;
  double* rj = A + j * LD;
  const double x0 = rj[j];
  const double norm2 = st.norm2;
  if (!(norm2 > 0)) return false;
  const double alpha = x0 > 0 ? -std::sqrt(norm2) : std::sqrt(norm2);
  const double v0 = x0 - alpha;
  const double tl = -1.0 / (alpha * v0);  // 2 / v^T v
  st.d[j] = alpha;
  // Row j after the left reflector is acc / alpha (H e_j = x / alpha), so the
  // right reflector comes from acc directly, in parallel with the left one:
  // u = acc on columns j+1..m-1, gamma = -sign(acc_{j+1}) |u| = alpha beta,
  // u_{j+1} -= gamma, t = 2 / u^T u; beta = gamma / alpha is left for later.
  const vd jd = vd{} + static_cast<double>(j), j1 = jd + 1.0, md = vd{} + static_cast<double>(m);
  vd w[NB], u[NB];
  vd u2 = vd{};
  for (int k = 0; k < NB; ++k) {
    const vd idx = load(kIota + W * (K0 + k));
    u[k] = idx >= j1 && idx < md ? acc[K0 + k] : vd{};
    u2 += u[k] * u[k];
    w[k] = tl * (acc[K0 + k] - alpha * load(rj + W * (K0 + k)));
  }
  rj[m] -= v0 * w[(m / W) - K0][m % W];  // (Q^T z)_j
  if (j == m - 1) return true;  // the rows below only hold the residual
  for (int k = 0; k < NB; ++k) w[k] = load(kIota + W * (K0 + k)) == jd ? vd{} + 1.0 : w[k];
  const double a1 = acc[(j + 1) / W][(j + 1) % W];
  double t = 0, gamma = a1;
  if (j + 2 < m) {
    const double S = hsum(u2);
    gamma = S > 0 ? (a1 > 0 ? -std::sqrt(S) : std::sqrt(S)) : 0.0;
    if (S > 0) {
      t = -1.0 / (gamma * (a1 - gamma));
      for (int k = 0; k < NB; ++k) u[k] -= load(kIota + W * (K0 + k)) == j1 ? vd{} + gamma : vd{};
    }
  }
  st.e[j] = gamma;  // alpha e_j
  st.tr[j] = t;
  for (int k = 0; k < K0; ++k) store(uj + W * k, vd{});
  for (int k = 0; k < NB; ++k) store(uj + W * (K0 + k), u[k]);
  // The next column's entries c_i and the row combination sum_i c_i A_i,
  // whose entry `next` is the norm^2 of that column.
  const int next = j + 1;
  vd a[NB];
  for (int k = 0; k < NB; ++k) a[k] = vd{};
  if (t != 0) {
    // Rows two at a time (one reduction for both) when the registers allow.
    constexpr bool paired = NB <= (W == 8 ? 6 : 4);  // measured: a few spills still pay
    std::size_t i = j + 1;
    if constexpr (paired) {
      for (; i + 1 < n; i += 2) {
        double* ra = A + i * LD + W * K0;
        double* rb = ra + LD;
        const double va = ra[j - W * K0], vb = rb[j - W * K0];
        vd xa[NB], xb[NB];
        xa[0] = load(ra) - va * w[0];
        xb[0] = load(rb) - vb * w[0];
        vd sa = xa[0] * u[0], sb = xb[0] * u[0];
        for (int k = 1; k < NB; ++k) {
          xa[k] = load(ra + W * k) - va * w[k];
          xb[k] = load(rb + W * k) - vb * w[k];
          sa += xa[k] * u[k];
          sb += xb[k] * u[k];
        }
        const v2 f = t * hsum2(sa, sb);
        for (int k = 0; k < NB; ++k) {
          xa[k] -= f[0] * u[k];
          xb[k] -= f[1] * u[k];
          store(ra + W * k, xa[k]);
          store(rb + W * k, xb[k]);
        }
        const double ca = ra[next - W * K0], cb = rb[next - W * K0];
        for (int k = 0; k < NB; ++k) a[k] = (a[k] + ca * xa[k]) + cb * xb[k];
      }
    }
    for (; i < n; ++i) {
      double* row = A + i * LD + W * K0;
      const double vi = row[j - W * K0];
      vd x[NB];
      x[0] = load(row) - vi * w[0];
      vd s = x[0] * u[0];
      for (int k = 1; k < NB; ++k) {
        x[k] = load(row + W * k) - vi * w[k];
        s += x[k] * u[k];
      }
      const double f = t * hsum(s);
      for (int k = 0; k < NB; ++k) {
        x[k] -= f * u[k];
        store(row + W * k, x[k]);
      }
      const double c = row[next - W * K0];
      for (int k = 0; k < NB; ++k) a[k] += c * x[k];
    }
  } else {
    for (std::size_t i = j + 1; i < n; ++i) {
      double* row = A + i * LD + W * K0;
      const double vi = row[j - W * K0];
      vd x[NB];
      for (int k = 0; k < NB; ++k) {
        x[k] = load(row + W * k) - vi * w[k];
        store(row + W * k, x[k]);
      }
      const double c = row[next - W * K0];
      for (int k = 0; k < NB; ++k) a[k] += c * x[k];
    }
  }
  for (int k = 0; k < NB; ++k) acc[K0 + k] = a[k];
  st.norm2 = a[next / W - K0][next % W];
  return true;
}

template <int LD, int... NB>
[[gnu::always_inline]] inline bool bidiag_step_dispatch(std::integer_sequence<int, NB...>, int nb, double* A,
                                                        std::size_t n, int m, int j, vd* acc, double* uj,
                                                        BidiagState& st) {
  bool ok = false;
  ((nb == NB + 1 ? (ok = bidiag_step<LD, NB + 1>(A, n, m, j, acc, uj, st), true) : false) || ...);
  return ok;
}

// The steps unrolled at compile time: j and m constants.
template <int LD, int M, int... J>
bool bidiag_unrolled(std::integer_sequence<int, J...>, double* A, std::size_t n, vd* acc, double (*U)[LD],
                     BidiagState& st) {
  return (bidiag_step<LD, LD / W - (J + 1) / W>(A, n, M, J, acc, U[J], st) && ...);
}

// MC: the number of unknowns when known at compile time (the steps are then
// unrolled), else 0 and m_rt.
template <int LD, int MC>
bool bidiag_fixed(double* A, std::size_t n, int m_rt, double* y, double* d, double* e) {
  constexpr int NV = LD / W;
  const int m = MC ? MC : m_rt;
  alignas(64) double U[LD][LD];  // right reflector j in row j (zero outside j+1..m-1)
  double tr[LD];
  vd acc[NV];
  for (int k = 0; k < NV; ++k) acc[k] = vd{};
  double norm2 = 0;
  for (std::size_t i = 0; i < n; ++i) {
    const double* row = A + i * LD;
    const double x = row[0];
    norm2 += x * x;
    for (int k = 0; k < NV; ++k) acc[k] += x * load(row + W * k);
  }
  BidiagState st{norm2, d, e, tr};
  if constexpr (MC != 0) {
    if (!bidiag_unrolled<LD, MC>(std::make_integer_sequence<int, MC>{}, A, n, acc, U, st)) return false;
  } else {
    for (int j = 0; j < m; ++j) {
      const int nb = NV - (j + 1) / W;
      if (!bidiag_step_dispatch<LD>(std::make_integer_sequence<int, NV>{}, nb, A, n, m, j, acc, U[j], st))
        return false;
    }
  }
  // B y' = c, then y = V y' = U_0 (U_1 (... y')).
  double inv[LD];
  for (int k = 0; k < LD; ++k) inv[k] = k < m ? d[k] : 1.0;
  for (int k = 0; k < NV; ++k) store(inv + W * k, 1.0 / load(inv + W * k));
  for (int k = 0; k + 1 < m; ++k) e[k] *= inv[k];  // beta = gamma / alpha
  alignas(64) double yy[LD];
  for (int k = 0; k < NV; ++k) store(yy + W * k, vd{});
  yy[m - 1] = A[(m - 1) * LD + m] * inv[m - 1];
  for (int j = m - 2; j >= 0; --j) yy[j] = (A[j * LD + m] - e[j] * yy[j + 1]) * inv[j];
  vd yv[NV];
  for (int k = 0; k < NV; ++k) yv[k] = load(yy + W * k);
  for (int j = m - 3; j >= 0; --j) {
    if (tr[j] == 0) continue;
    vd s = vd{};
    for (int k = 0; k < NV; ++k) s += load(U[j] + W * k) * yv[k];
    const double f = tr[j] * hsum(s);
    for (int k = 0; k < NV; ++k) yv[k] -= f * load(U[j] + W * k);
  }
  for (int k = 0; k < NV; ++k) store(yy + W * k, yv[k]);
  for (int k = 0; k < m; ++k) y[k] = yy[k];
  return true;
}

// The stationary qd transform of B^T B - t I = L+ D+ L+^T from q = d^2,
// f = e^2 (Dhillon & Parlett; mixed relatively stable), differentiated twice
// in t, at four shifts t at once (one vector): the number of negative pivots
// D+ (eigenvalues below t), and G = p'/p = sum_k 1/(t - mu_k) and
// H = -(p'/p)' = sum_k 1/(t - mu_k)^2 for p(t) = det(B^T B - t I) = prod D+.
// Below or above the whole spectrum every term of G and H has one sign: no
// cancellation. One division per pivot (vectorized over the shifts).
typedef long long v4i __attribute__((vector_size(4 * sizeof(long long))));
inline v4 sqrt4(v4 x) {
  for (int l = 0; l < 4; ++l) x[l] = __builtin_sqrt(x[l]);
  return x;
}
struct QdEval {
  v4 G, H;
  v4i negative;
};
//
// The shift recurrence s+ = f s / D - t (D = q + s) is carried projectively,
// s = N / Z: P = q Z + N (= D Z), N+ = f N - t P, Z+ = P, which takes the
// division off the dependency chain (two FMAs per pivot instead of a
// division); N and Z are rescaled by a power of two every four pivots.
// MC: m at compile time (the loop is unrolled), else 0.
template <int MC>
[[gnu::always_inline]] inline QdEval qd_eval(const double* q, const double* f, int m_rt, v4 t) {
  const int m = MC ? MC : m_rt;
  v4 N = -t, Z = v4{} + 1.0, s1 = v4{} - 1.0, s2 = v4{}, G = v4{}, H = v4{};
  v4i negative = v4i{};
#pragma GCC unroll 16
  for (int i = 0; i < m; ++i) {
    const v4 P = q[i] * Z + N;
    const v4 r = Z / P;  // 1 / D
    const v4 g = s1 * r;
    G += g;
    H += g * g - s2 * r;
    negative -= r < v4{};  // true is -1
    if (i == m - 1) break;
    const v4 fr = f[i] * r, fqr = fr * q[i] * r;  // f/D, f q / D^2
    s2 = fqr * (s2 - 2.0 * s1 * s1 * r);
    s1 = fqr * s1 - 1.0;
    N = f[i] * N - t * P;
    Z = P;
    if ((i & 3) == 3) {  // |Z| to [1, 2): exact
      const v4i e = (__builtin_bit_cast(v4i, Z) >> 52) & 0x7ff;
      const v4 scale = __builtin_bit_cast(v4, (2046 - e) << 52);
      N *= scale;
      Z *= scale;
    }
  }
  return {G, H, negative};
}

// The extreme eigenvalues mu_min, mu_max of B^T B by Laguerre's iteration
// from below 0 <= mu_min and from above an upper bound, both sides in the
// lanes of one qd evaluation: monotone and globally convergent for
// real-rooted polynomials, cubically to a simple root. Since extreme singular
// values are often double (symmetric neighbourhoods), where Laguerre is only
// linear, each side also tries the step for a root of the multiplicity
// r ~ G^2/H the iterate suggests, kept if the pivot count shows it did not
// cross the root. With a_k = 1/|t - mu_k| (all of one sign beyond the
// spectrum), the distance to the nearest root lies between the Laguerre step
// d1 (the largest a_1 compatible with G and H) and |G|/H (as H <= a_1 |G|):
// iterating until that bracket is below tol relative bounds the error.
// A standard step that crosses the root (the count changed) can only do so
// through rounding, in G and H or in the cancellation of n H - G^2; the latter
// matters only when all the roots are within ~1e-8 (relative to their distance
// from t) of one another, so either way the step lands on the root to that
// accuracy and is returned.
template <int MC>
void extreme_eigenvalues(const double* q, const double* f, int m, double top, double& mu_min, double& mu_max) {
  constexpr double tol = 1e-9;
  const double n = m;
  // Lanes: 0, 1 from below 0 (standard, multiplicity step), 2, 3 from above `top`.
  const v4 dir = {1.0, 1.0, -1.0, -1.0}, one_r = {1.0, 0.0, 1.0, 0.0};
  const v4i beyond_count = {0, 0, m, m};  // negative pivots beyond the spectrum
  v4 good = {0.0, 0.0, top, top};
  const QdEval at = qd_eval<MC>(q, f, m, good);
  v4 G = at.G, H = at.H;  // at `good`, one pair of lanes per side
  double result[2] = {0.0, top};
  bool done[2] = {false, false};
  for (int it = 0; it < 64; ++it) {
    const v4 a = G < v4{} ? -G : G;
    v4 disc = n * H - G * G;
    disc = disc > v4{} ? disc : v4{};
    v4 r = G * G / H;  // multiplicity estimate, for lanes 1 and 3 (1 in lanes 0, 2)
    for (int l = 0; l < 4; ++l)
      r[l] = one_r[l] != 0 ? 1.0 : std::min(std::max(std::floor(r[l]), 2.0), std::max(n, 2.0));
    const v4 step = n / (a + sqrt4((n - r) / r * disc));
    const v4 t = good + dir * step;
    // The root is within [step, |G| / H] of good (lanes 0, 2).
    const v4 width = a / H - step;
    for (int s = 0; s < 2; ++s)
      if (!done[s] && !(width[2 * s] > tol * std::abs(t[2 * s]))) {
        done[s] = true;
        result[s] = std::isfinite(t[2 * s]) ? t[2 * s] : good[2 * s];
      }
    if (done[0] && done[1]) break;
    const QdEval e = qd_eval<MC>(q, f, m, t);
    const v4i beyond = (e.negative == beyond_count) & (e.G - e.G == v4{}) & (e.H - e.H == v4{});
    for (int s = 0; s < 2; ++s) {
      if (done[s]) continue;
      if (!beyond[2 * s]) {
        // The standard step never crosses in exact arithmetic: it is on the
        // root to within its rounding error.
        done[s] = true;
        result[s] = t[2 * s];
        continue;
      }
      const int l = beyond[2 * s + 1] ? 2 * s + 1 : 2 * s;
      good[2 * s] = good[2 * s + 1] = t[l];
      G[2 * s] = G[2 * s + 1] = e.G[l];
      H[2 * s] = H[2 * s + 1] = e.H[l];
    }
  }
  mu_min = result[0];
  mu_max = result[1];
}

template <int MC>
void singular_range_fixed(const double* d, const double* e, int m, double& sigma_max, double& sigma_min) {
  constexpr int cap = padded_width(jet_size(max_jet_degree));
  double q[cap], f[cap];
  double n1 = 0, ninf = 0;
  bool singular = false;
  for (int i = 0; i < m; ++i) {
    q[i] = d[i] * d[i];
    f[i] = i + 1 < m ? e[i] * e[i] : 0.0;
    const double left = i > 0 ? std::abs(e[i - 1]) : 0.0, right = i + 1 < m ? std::abs(e[i]) : 0.0;
    n1 = std::max(n1, std::abs(d[i]) + left);     // column sums
    ninf = std::max(ninf, std::abs(d[i]) + right);  // row sums
    singular |= d[i] == 0;
  }
  if (!(n1 > 0) || !std::isfinite(n1 * ninf)) {
    sigma_max = n1 > 0 ? std::numeric_limits<double>::infinity() : 0.0;
    sigma_min = 0;
    return;
  }
  // sigma_max^2 <= ||B||_1 ||B||_inf, strictly above once nudged.
  const double top = n1 * ninf * (1 + 0x1p-20);
  if (singular) {
    sigma_min = 0;
    sigma_max = std::sqrt(top);  // (not refined: the fit is rejected anyway)
    return;
  }
  double mu_min, mu_max;
  extreme_eigenvalues<MC>(q, f, m, top, mu_min, mu_max);
  sigma_min = std::sqrt(mu_min);
  sigma_max = std::sqrt(mu_max);
}

template <int LD, int MC>
bool least_squares_fixed(double* A, std::size_t n, int m, double* y, double& condition, double& sigma_min) {
  double d[LD], e[LD];
  if (!bidiag_fixed<LD, MC>(A, n, m, y, d, e)) return false;
  double smax;
  singular_range_fixed<MC>(d, e, m, smax, sigma_min);
  condition = sigma_min > 0 ? smax / sigma_min : std::numeric_limits<double>::infinity();
  return true;
}

// f.template operator()<LD, MC>() for the padded width of m: the jet sizes of
// degrees up to 4 with m at compile time (short passes: the per-step work
// matters), the others by width.
template <class F>
bool dispatch(int m, int ld, F&& f) {
  if (m < 1 || ld != padded_width(m) || ld > padded_width(jet_size(max_jet_degree))) return false;
  switch (m) {
    case jet_size(1): return f.template operator()<padded_width(jet_size(1)), jet_size(1)>();
    case jet_size(2): return f.template operator()<padded_width(jet_size(2)), jet_size(2)>();
    case jet_size(3): return f.template operator()<padded_width(jet_size(3)), jet_size(3)>();
    case jet_size(4): return f.template operator()<padded_width(jet_size(4)), jet_size(4)>();
    default: break;
  }
  switch (ld) {
    case 8: return f.template operator()<8, 0>();
    case 16: return f.template operator()<16, 0>();
    case 24: return f.template operator()<24, 0>();
    case 32: return f.template operator()<32, 0>();
    case 40: return f.template operator()<40, 0>();
    case 48: return f.template operator()<48, 0>();
    case 56: return f.template operator()<56, 0>();
    default: return false;
  }
}

}  // namespace

bool bidiagonal_least_squares(double* A, std::size_t n, int m, int ld, double* y, double* d, double* e) {
  if (m < 1 || n < static_cast<std::size_t>(m)) return false;
  return dispatch(m, ld, [&]<int LD, int MC>() { return bidiag_fixed<LD, MC>(A, n, m, y, d, e); });
}

void bidiagonal_singular_range(const double* d, const double* e, int m, double& sigma_max, double& sigma_min) {
  if (m < 1 || m > padded_width(jet_size(max_jet_degree))) {
    sigma_max = sigma_min = std::numeric_limits<double>::quiet_NaN();
    return;
  }
  singular_range_fixed<0>(d, e, m, sigma_max, sigma_min);
}

bool least_squares_with_conditioning(double* A, std::size_t n, int m, int ld, double* y, double& condition,
                                     double& sigma_min) {
  condition = std::numeric_limits<double>::infinity();
  sigma_min = 0;
  if (m < 1 || n < static_cast<std::size_t>(m)) return false;
  return dispatch(m, ld,
                  [&]<int LD, int MC>() { return least_squares_fixed<LD, MC>(A, n, m, y, condition, sigma_min); });
}

}  // namespace jetridge::detail
