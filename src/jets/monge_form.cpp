// The Monge form read off a fitted jet (thesis §3.2, §4.6.3).
//
// The jet z = J(x, y) = A00 + A10 x + A01 y + J2 + J3 + J4 + ... lives in the
// fitting frame. With N its unit normal at O = (0, 0, A00), and (D1, D2, N) a
// direct orthonormal frame, the surface near O is Z = g(X, Y) = g2 + g3 + g4,
// the root of F = J(x, y) - z with (x, y, z) = O + X D1 + Y D2 + Z N.
// Writing l = (x, y) restricted to Z = 0 (linear in X, Y) and Taylor-expanding
// in Z — Z is of order 2, so Z^2 only meets constants and Z^3 nothing below
// order 6 — the orders of F = 0 separate:
//   order 2:  s g2 + J2(l) = 0
//   order 3:  s g3 + J3(l) + g2 G1 = 0
//   order 4:  s g4 + J4(l) + g3 G1 + g2 G2 + 1/2 c g2^2 = 0
// with s = F_Z(0) = A10 Nx + A01 Ny - Nz, G1 = (N . grad J2)(l), G2 = (N . grad J3)(l),
// c = N^T Hess(J2) N. The principal directions come from g2 in any tangent
// frame, so the frame (D1, D2) is fixed first and the orders computed in it.
#include <jetridge/jet_fitting.hpp>

#include "scaled_jet.hpp"
#include "truncated_poly.hpp"

#include <algorithm>
#include <cmath>
#include <limits>

namespace jetridge {

using detail::Form;
using detail::LinearPowers;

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

void to_world(const double E[9], const double v[3], double out[3]) {
  // E's rows are the frame vectors in world coordinates: world = E^T v.
  for (int k = 0; k < 3; ++k) out[k] = E[k] * v[0] + E[3 + k] * v[1] + E[6 + k] * v[2];
}
void cross(const double a[3], const double b[3], double r[3]) {
  r[0] = a[1] * b[2] - a[2] * b[1];
  r[1] = a[2] * b[0] - a[0] * b[2];
  r[2] = a[0] * b[1] - a[1] * b[0];
}

// The degree-2 part g2 of the height over the tangent basis (T1, T2).
Form quadratic_height(const double* A, const double T1[3], const double T2[3], double s) {
  Form lx, ly;
  lx.c[0] = T1[0], lx.c[1] = T2[0];
  ly.c[0] = T1[1], ly.c[1] = T2[1];
  const LinearPowers pw(lx, ly, 2);
  Form g2 = detail::compose(A + 3, 2, pw);
  for (double& x : g2.c) x /= -s;
  return g2;
}

}  // namespace

void monge_from_jet(const Jet& jet, int monge_degree, const double* reference_normal, MongeForm& out) {
  detail::monge_from_scaled_jet(jet, 0, monge_degree, reference_normal, out);
}

namespace {

// The Monge form in the jet's own units (origin excepted, which is in world units).
void monge_in_jet_units(const Jet& jet, int e, int monge_degree, const double* reference_normal, MongeForm& out) {
  const double nan = std::numeric_limits<double>::quiet_NaN();
  const double* A = jet.coefficients;  // by degree: A[0]; A[1..2]; A[3..5]; A[6..9]; A[10..14]
  const int deg = std::clamp(std::min(monge_degree, jet.degree), 1, 4);

  // Unit normal (-A10, -A01, 1)/|.| in the fitting frame, oriented by the reference.
  double N[3] = {-A[1], -A[2], 1.0};
  const double len = std::sqrt(N[0] * N[0] + N[1] * N[1] + 1.0);
  for (double& x : N) x /= len;
  double nw[3];
  to_world(jet.frame, N, nw);
  if (reference_normal && nw[0] * reference_normal[0] + nw[1] * reference_normal[1] + nw[2] * reference_normal[2] < 0)
    for (int k = 0; k < 3; ++k) N[k] = -N[k], nw[k] = -nw[k];
  for (int k = 0; k < 3; ++k) {
    out.n[k] = nw[k];
    out.origin[k] = jet.origin[k] + jet.frame[6 + k] * std::ldexp(A[0], e);
  }
  out.k1 = out.k2 = out.P1 = out.P2 = nan;
  for (double& x : out.b) x = nan;
  for (double& x : out.c) x = nan;
  for (int k = 0; k < 3; ++k) out.d1[k] = out.d2[k] = nan;
  if (deg < 2) return;

  const double s = A[1] * N[0] + A[2] * N[1] - N[2];  // F_Z at O, = -1/len * orientation

  // Any direct tangent frame (T1, T2, N) gives g2, whose eigenvectors are the principal directions.
  double T1[3] = {1, 0, 0}, T2[3];
  if (std::abs(N[0]) > 0.9) T1[0] = 0, T1[1] = 1;
  const double dp = T1[0] * N[0] + T1[1] * N[1];
  for (int k = 0; k < 3; ++k) T1[k] -= dp * N[k];
  const double l1 = std::sqrt(T1[0] * T1[0] + T1[1] * T1[1] + T1[2] * T1[2]);
  for (double& x : T1) x /= l1;
  cross(N, T1, T2);
  const Form q = quadratic_height(A, T1, T2, s);  // g2 = q0 X^2 + q1 XY + q2 Y^2
  // The angle theta = atan2(q1, q0 - q2) / 2 by half-angle formulas (no
  // trigonometric calls), each branch taking the well-conditioned root.
  double cs = 1, sn = 0;
  {
    const double a = q.c[0] - q.c[2], b = q.c[1], r = std::sqrt(a * a + b * b);
    if (r > 0) {
      if (a >= 0) {
        cs = std::sqrt(0.5 * (1 + a / r));
        sn = b / (2 * r * cs);
      } else {
        sn = std::copysign(std::sqrt(0.5 * (1 - a / r)), b);
        cs = b / (2 * r * sn);
      }
    }
  }
  double D1[3], D2[3], d1w[3];
  for (int k = 0; k < 3; ++k) D1[k] = cs * T1[k] + sn * T2[k];
  to_world(jet.frame, D1, d1w);
  // Sign convention: the largest component of d1 is positive (the other choice flips b0..b3).
  int big = 0;
  for (int k = 1; k < 3; ++k)
    if (std::abs(d1w[k]) > std::abs(d1w[big])) big = k;
  if (d1w[big] < 0)
    for (double& x : D1) x = -x;
  cross(N, D1, D2);
  to_world(jet.frame, D1, out.d1);
  to_world(jet.frame, D2, out.d2);

  // The orders of g in the principal frame.
  Form lx, ly;
  lx.c[0] = D1[0], lx.c[1] = D2[0];
  ly.c[0] = D1[1], ly.c[1] = D2[1];
  const LinearPowers pw(lx, ly, deg);
  const double inv_s = -1.0 / s;
  Form g2 = detail::compose(A + 3, 2, pw);
  for (double& x : g2.c) x *= inv_s;
  out.k1 = 2 * g2.c[0];
  out.k2 = 2 * g2.c[2];
  if (out.k1 < out.k2) std::swap(out.k1, out.k2);  // rounding when k1 ~ k2
  if (deg < 3) return;

  // G1 = (N . grad J2)(l): grad J2 = (2A20 x + A11 y, A11 x + 2A02 y).
  const double G1x = N[0] * 2 * A[3] + N[1] * A[4], G1y = N[0] * A[4] + N[1] * 2 * A[5];
  Form G1;
  G1.c[0] = G1x * lx.c[0] + G1y * ly.c[0];
  G1.c[1] = G1x * lx.c[1] + G1y * ly.c[1];
  Form g3 = detail::compose(A + 6, 3, pw);
  detail::axpy(1.0, detail::mul(g2, 2, G1, 1), 3, g3);
  for (double& x : g3.c) x *= inv_s;
  out.b[0] = 6 * g3.c[0];
  out.b[1] = 2 * g3.c[1];
  out.b[2] = 2 * g3.c[2];
  out.b[3] = 6 * g3.c[3];
  if (deg < 4) return;

  // G2 = (N . grad J3)(l) as a quadratic form in (x, y), then composed with l.
  const double* a3 = A + 6;  // A30, A21, A12, A03
  const double G2xy[3] = {3 * a3[0] * N[0] + a3[1] * N[1], 2 * a3[1] * N[0] + 2 * a3[2] * N[1],
                          a3[2] * N[0] + 3 * a3[3] * N[1]};
  const Form G2 = detail::compose(G2xy, 2, pw);
  const double c = 2 * (A[3] * N[0] * N[0] + A[4] * N[0] * N[1] + A[5] * N[1] * N[1]);
  Form g4 = detail::compose(A + 10, 4, pw);
  detail::axpy(1.0, detail::mul(g3, 3, G1, 1), 4, g4);
  detail::axpy(1.0, detail::mul(g2, 2, G2, 2), 4, g4);
  detail::axpy(0.5 * c, detail::mul(g2, 2, g2, 2), 4, g4);
  for (double& x : g4.c) x *= inv_s;
  out.c[0] = 24 * g4.c[0];
  out.c[1] = 6 * g4.c[1];
  out.c[2] = 4 * g4.c[2];
  out.c[3] = 6 * g4.c[3];
  out.c[4] = 24 * g4.c[4];
  out.P1 = monge_P1(out);
  out.P2 = monge_P2(out);
}

}  // namespace

void detail::monge_from_scaled_jet(const Jet& jet, int e, int monge_degree, const double* reference_normal,
                                   MongeForm& out) {
  monge_in_jet_units(jet, e, monge_degree, reference_normal, out);
  if (e == 0) return;
  // A length L in jet units is L 2^e in the world: curvatures scale by 2^-e, b by 2^-2e, c by 2^-3e.
  out.k1 = std::ldexp(out.k1, -e);
  out.k2 = std::ldexp(out.k2, -e);
  for (double& x : out.b) x = std::ldexp(x, -2 * e);
  for (double& x : out.c) x = std::ldexp(x, -3 * e);
  out.P1 = std::ldexp(out.P1, -4 * e);
  out.P2 = std::ldexp(out.P2, -4 * e);
}

}  // namespace jetridge
