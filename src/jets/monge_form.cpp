// The Monge form read off a fitted jet (thesis §3.2, §4.6.3).
//
// The jet z = J(x, y) lives in the fitting frame. With N its unit normal at
// the origin point O = (0, 0, A00) and (T1, T2, N) a direct orthonormal frame,
// the surface near O is Z = g(X, Y), the solution of
//   F(X, Y, Z) = J(x, y) - z = 0,  (x, y, z) = O + X T1 + Y T2 + Z N.
// g is found degree by degree with the fixed-slope iteration g <- g - F / F_Z(0),
// each step exact to one more order; then g is rotated onto the principal
// directions and the Monge coefficients read off (eq. 3.1–3.2).
#include <jetridge/jet_fitting.hpp>

#include "truncated_poly.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jetridge {

using detail::mono;
using detail::mul;
using detail::Poly4;

void set_nan(MongeForm& m) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  for (int k = 0; k < 3; ++k) m.origin[k] = m.d1[k] = m.d2[k] = m.n[k] = nan;
  m.k1 = m.k2 = m.P1 = m.P2 = m.condition = m.sigma_min = nan;
  for (double& x : m.b) x = nan;
  for (double& x : m.c) x = nan;
  m.degree = 0;
  m.flags = 0;
}

namespace {

// g(X, Y) with Z = g solving F = 0, truncated at degree deg (2..4).
void solve_height(const double* A, int jet_degree, const double T1[3], const double T2[3], const double N[3],
                  int deg, Poly4& g) {
  const double slope = A[1] * N[0] + A[2] * N[1] - N[2];  // F_Z at the origin
  for (double& x : g.c) x = 0;
  Poly4 xp, yp, xpow[5], ypow[5], term;
  const int top = std::min(jet_degree, deg);
  for (int iter = 0; iter < deg - 1; ++iter) {
    for (int k = 0; k < detail::poly_size; ++k) {
      xp.c[k] = N[0] * g.c[k];
      yp.c[k] = N[1] * g.c[k];
    }
    xp.c[1] += T1[0], xp.c[2] += T2[0];
    yp.c[1] += T1[1], yp.c[2] += T2[1];
    xpow[1] = xp;
    ypow[1] = yp;
    for (int i = 2; i <= top; ++i) {
      mul(xpow[i - 1], i - 1, xp, 1, deg, xpow[i]);
      mul(ypow[i - 1], i - 1, yp, 1, deg, ypow[i]);
    }
    // F = J(x, y) - z, without the constant A00 - O_z = 0.
    Poly4 F;
    for (int k = 0; k < detail::poly_size; ++k) F.c[k] = A[1] * xp.c[k] + A[2] * yp.c[k] - N[2] * g.c[k];
    F.c[1] -= T1[2], F.c[2] -= T2[2];
    for (int d = 2; d <= top; ++d)
      for (int j = 0; j <= d; ++j) {
        const double a = A[mono(d - j, j)];
        if (a == 0) continue;
        const int i = d - j;
        const Poly4* prod;
        if (j == 0) prod = &xpow[i];
        else if (i == 0) prod = &ypow[j];
        else {
          mul(xpow[i], i, ypow[j], j, deg, term);
          prod = &term;
        }
        for (int k = mono(d, 0); k < detail::poly_size; ++k) F.c[k] += a * prod->c[k];
      }
    // Orders 0 and 1 of g vanish by construction of the frame.
    for (int k = 3; k < detail::poly_size; ++k) g.c[k] -= F.c[k] / slope;
  }
}

// h(X', Y') = g(c X' - s Y', s X' + c Y'), degrees 2..deg.
void rotate(const Poly4& g, double c, double s, int deg, Poly4& h) {
  Poly4 X, Y, xpow[5], ypow[5], term;
  X.c[1] = c, X.c[2] = -s;
  Y.c[1] = s, Y.c[2] = c;
  xpow[0].c[0] = ypow[0].c[0] = 1;
  for (int i = 1; i <= deg; ++i) {
    mul(xpow[i - 1], i - 1, X, 1, deg, xpow[i]);
    mul(ypow[i - 1], i - 1, Y, 1, deg, ypow[i]);
  }
  for (double& x : h.c) x = 0;
  for (int d = 2; d <= deg; ++d)
    for (int j = 0; j <= d; ++j) {
      const double a = g.c[mono(d - j, j)];
      if (a == 0) continue;
      mul(xpow[d - j], d - j, ypow[j], j, deg, term);
      for (int k = mono(d, 0); k < mono(d + 1, 0); ++k) h.c[k] += a * term.c[k];
    }
}

void to_world(const double E[9], const double v[3], double out[3]) {
  // E's rows are the frame vectors in world coordinates: world = E^T v.
  for (int k = 0; k < 3; ++k) out[k] = E[k] * v[0] + E[3 + k] * v[1] + E[6 + k] * v[2];
}

}  // namespace

void monge_from_jet(const Jet& jet, int monge_degree, const double* reference_normal, MongeForm& out) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double* A = jet.coefficients;
  const int deg = std::clamp(std::min(monge_degree, jet.degree), 1, detail::poly_max_degree);

  // Unit normal (-A10, -A01, 1)/|.| in the fitting frame, oriented by the reference.
  double N[3] = {-A[1], -A[2], 1.0};
  const double len = std::sqrt(N[0] * N[0] + N[1] * N[1] + 1.0);
  for (double& x : N) x /= len;
  double nw[3];
  to_world(jet.frame, N, nw);
  if (reference_normal && nw[0] * reference_normal[0] + nw[1] * reference_normal[1] + nw[2] * reference_normal[2] < 0) {
    for (int k = 0; k < 3; ++k) N[k] = -N[k], nw[k] = -nw[k];
  }
  for (int k = 0; k < 3; ++k) {
    out.n[k] = nw[k];
    out.origin[k] = jet.origin[k] + jet.frame[6 + k] * A[0];
  }
  out.k1 = out.k2 = out.P1 = out.P2 = nan;
  for (double& x : out.b) x = nan;
  for (double& x : out.c) x = nan;
  for (int k = 0; k < 3; ++k) out.d1[k] = out.d2[k] = nan;
  if (deg < 2) return;

  // A tangent frame (T1, T2, N), direct.
  double T1[3] = {1, 0, 0};
  if (std::abs(N[0]) > 0.9) T1[0] = 0, T1[1] = 1;
  const double dp = T1[0] * N[0] + T1[1] * N[1];
  for (int k = 0; k < 3; ++k) T1[k] -= dp * N[k];
  const double l1 = std::sqrt(T1[0] * T1[0] + T1[1] * T1[1] + T1[2] * T1[2]);
  for (double& x : T1) x /= l1;
  const double T2[3] = {N[1] * T1[2] - N[2] * T1[1], N[2] * T1[0] - N[0] * T1[2], N[0] * T1[1] - N[1] * T1[0]};

  Poly4 g;
  solve_height(A, jet.degree, T1, T2, N, deg, g);

  // Principal frame: the quadratic part is 1/2 (a X^2 + 2 b XY + c Y^2).
  const double a = 2 * g.c[mono(2, 0)], b = g.c[mono(1, 1)], c = 2 * g.c[mono(0, 2)];
  const double theta = 0.5 * std::atan2(2 * b, a - c);
  double cs = std::cos(theta), sn = std::sin(theta);
  double D1[3], d1w[3];
  for (int k = 0; k < 3; ++k) D1[k] = cs * T1[k] + sn * T2[k];
  to_world(jet.frame, D1, d1w);
  // Sign convention: the largest component of d1 is positive (rotating by pi flips b0..b3).
  int big = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(d1w[k]) > std::abs(d1w[big])) big = k;
  if (d1w[big] < 0) cs = -cs, sn = -sn;
  Poly4 h;
  rotate(g, cs, sn, deg, h);
  for (int k = 0; k < 3; ++k) D1[k] = cs * T1[k] + sn * T2[k];
  const double D2[3] = {N[1] * D1[2] - N[2] * D1[1], N[2] * D1[0] - N[0] * D1[2], N[0] * D1[1] - N[1] * D1[0]};
  to_world(jet.frame, D1, out.d1);
  to_world(jet.frame, D2, out.d2);

  out.k1 = 2 * h.c[mono(2, 0)];
  out.k2 = 2 * h.c[mono(0, 2)];
  if (deg >= 3) {
    out.b[0] = 6 * h.c[mono(3, 0)];
    out.b[1] = 2 * h.c[mono(2, 1)];
    out.b[2] = 2 * h.c[mono(1, 2)];
    out.b[3] = 6 * h.c[mono(0, 3)];
  }
  if (deg >= 4) {
    out.c[0] = 24 * h.c[mono(4, 0)];
    out.c[1] = 6 * h.c[mono(3, 1)];
    out.c[2] = 4 * h.c[mono(2, 2)];
    out.c[3] = 6 * h.c[mono(1, 3)];
    out.c[4] = 24 * h.c[mono(0, 4)];
    out.P1 = monge_P1(out);
    out.P2 = monge_P2(out);
  }
}

}  // namespace jetridge
