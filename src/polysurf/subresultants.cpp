// Subresultants in y over Z[x] (Lazard's and Ducos' formulation): from a regular
// subresultant A = S_d (principal coefficient s) and the next nonzero one B = S_(d-1) of
// degree e, the gap S_(d-2) .. S_(e+1) is zero, S_e = (lc(B) / s)^(d-1-e) B (Lazard), and
// S_(e-1) = prem(A, B) / (s^(d-e) lc(A)) up to sign (Ducos). Every division is exact.
#include "polysurf/subresultants.hpp"

#include "polysurf/budget.hpp"

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <stdexcept>
#include <string>

namespace jetridge::polysurf::detail {

namespace {

void power(XPoly& out, const XPoly& a, long n) { fmpz_poly_pow(out.get(), a.get(), static_cast<ulong>(n)); }

YPoly times(const YPoly& a, const XPoly& c) {
  YPoly r = a;
  for (XPoly& x : r.c) fmpz_poly_mul(x.get(), x.get(), c.get());
  r.normalize();
  return r;
}

YPoly divided_exactly(const YPoly& a, const XPoly& c) {
  YPoly r = a;
  XPoly quotient;
  for (XPoly& x : r.c) {
    if (x.is_zero()) continue;
    if (!fmpz_poly_divides(quotient.get(), x.get(), c.get()))
      throw std::logic_error("subresultants: a division that must be exact is not");
    x = std::move(quotient);
  }
  return r;
}

}  // namespace

void YPoly::normalize() {
  while (!c.empty() && c.back().is_zero()) c.pop_back();
}

YPoly to_ypoly(const ZPoly& p, int y_var) {
  YPoly r;
  if (p.is_zero()) return r;
  r.c.resize(static_cast<std::size_t>((y_var == var_u ? p.degree_u() : p.degree_v()) + 1));
  for (long t = 0; t < p.terms(); ++t) {
    const unsigned long ey = y_var == var_u ? p.exp_u(t) : p.exp_v(t);
    const unsigned long ex = y_var == var_u ? p.exp_v(t) : p.exp_u(t);
    fmpz_poly_set_coeff_fmpz(r.c[ey].get(), static_cast<slong>(ex), p.coeff(t));
  }
  r.normalize();
  return r;
}

YPoly pseudo_remainder(const YPoly& A, const YPoly& B) {
  if (B.is_zero()) throw std::invalid_argument("pseudo_remainder: zero divisor");
  const long db = B.degree();
  long missing = A.degree() - db + 1;  // factors lc(B) still owed
  if (missing <= 0) return A;
  YPoly R = A;
  XPoly t;
  while (!R.is_zero() && R.degree() >= db) {
    poll();
    const long k = R.degree() - db;
    const XPoly top = R.lead();
    for (XPoly& x : R.c) fmpz_poly_mul(x.get(), x.get(), B.lead().get());
    for (long j = 0; j <= db; ++j) {
      fmpz_poly_mul(t.get(), top.get(), B.c[static_cast<std::size_t>(j)].get());
      fmpz_poly_sub(R.c[static_cast<std::size_t>(j + k)].get(), R.c[static_cast<std::size_t>(j + k)].get(), t.get());
    }
    R.normalize();
    --missing;
  }
  if (missing > 0 && !R.is_zero()) {
    power(t, B.lead(), missing);
    R = times(R, t);
  }
  return R;
}

XPoly Subresultants::sres(long j) const {
  if (j < 0 || j >= static_cast<long>(S.size())) return XPoly();
  const YPoly& s = S[static_cast<std::size_t>(j)];
  return s.degree() == j ? s.lead() : XPoly();
}

Subresultants subresultants(const YPoly& P, const YPoly& Q) {
  const long p = P.degree(), q = Q.degree();
  if (q < 1 || p <= q) throw std::invalid_argument("subresultants: need deg P > deg Q >= 1");
  {
    // The memory of the sequence: S_j has degree <= (q - j) deg_x P + (p - j) deg_x Q in x and
    // coefficients of <= (q - j) bits(P) + (p - j) bits(Q) + log2(terms) bits; the pseudo-
    // remainders before their exact divisions are about twice that.
    const auto size = [](const YPoly& A, double& deg, double& bits) {
      deg = bits = 0;
      for (const XPoly& c : A.c) {
        deg = std::max(deg, static_cast<double>(c.degree()));
        bits = std::max(bits, static_cast<double>(std::labs(fmpz_poly_max_bits(c.get()))));
      }
      bits += std::log2(static_cast<double>(A.c.size()) * (deg + 1) + 1);
    };
    double dP, bP, dQ, bQ;
    size(P, dP, bP);
    size(Q, dQ, bQ);
    double need = 0;
    for (long j = 0; j <= q; ++j)
      need += (j + 1.0) * ((q - j) * dP + (p - j) * dQ + 1) * (((q - j) * bP + (p - j) * bQ) / 8.0 + 16.0);
    reserve(3 * need, "the exact subresultants (degrees " + std::to_string(p) + ", " + std::to_string(q) + ")");
  }
  Subresultants out;
  out.S.resize(static_cast<std::size_t>(q + 1));
  XPoly s, t;
  power(t, Q.lead(), p - q - 1);
  out.S[static_cast<std::size_t>(q)] = times(Q, t);  // S_q = lc(Q)^(p-q-1) Q
  power(s, Q.lead(), p - q);                         // its principal coefficient
  YPoly A = Q;
  YPoly B = pseudo_remainder(P, Q);  // S_(q-1) up to sign
  while (!B.is_zero()) {
    const long d = A.degree(), e = B.degree();
    out.S[static_cast<std::size_t>(d - 1)] = B;
    YPoly C = B;
    if (d - 1 > e) {  // a gap: S_e is similar to S_(d-1)
      XPoly num, den;
      power(num, B.lead(), d - 1 - e);
      power(den, s, d - 1 - e);
      C = divided_exactly(times(B, num), den);
      out.S[static_cast<std::size_t>(e)] = C;
    }
    if (e == 0) break;
    XPoly den;
    power(den, s, d - e);
    fmpz_poly_mul(den.get(), den.get(), A.lead().get());
    YPoly next = divided_exactly(pseudo_remainder(A, B), den);
    A = std::move(C);
    s = A.lead();
    B = std::move(next);
  }
  return out;
}

}  // namespace jetridge::polysurf::detail
