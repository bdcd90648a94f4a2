// Internal to polysurf: bivariate integer polynomials seen as polynomials in one variable y
// with coefficients in Z[x] (dense fmpz_poly in x), and their subresultant sequence in y
// (Lazard's and Ducos' formulation of the subresultant algorithm). Used to eliminate a
// variable from the umbilic system exactly (umbilics.cpp).
#pragma once

#include <jetridge/polysurf_poly.hpp>

#include <flint/fmpz_poly.h>

#include <vector>

namespace jetridge::polysurf::detail {

// RAII fmpz_poly (a polynomial in x).
class XPoly {
 public:
  XPoly() { fmpz_poly_init(p_); }
  explicit XPoly(const fmpz_poly_t p) {
    fmpz_poly_init(p_);
    fmpz_poly_set(p_, p);
  }
  XPoly(const XPoly& o) : XPoly(o.p_) {}
  XPoly(XPoly&& o) noexcept {
    fmpz_poly_init(p_);
    fmpz_poly_swap(p_, o.p_);
  }
  XPoly& operator=(const XPoly& o) {
    fmpz_poly_set(p_, o.p_);
    return *this;
  }
  XPoly& operator=(XPoly&& o) noexcept {
    fmpz_poly_swap(p_, o.p_);
    return *this;
  }
  ~XPoly() { fmpz_poly_clear(p_); }
  fmpz_poly_struct* get() { return p_; }
  const fmpz_poly_struct* get() const { return p_; }
  bool is_zero() const { return fmpz_poly_is_zero(p_); }
  long degree() const { return fmpz_poly_degree(p_); }

 private:
  fmpz_poly_t p_;
};

// sum_j c[j](x) y^j, c.back() != 0 (empty for the zero polynomial).
struct YPoly {
  std::vector<XPoly> c;
  long degree() const { return static_cast<long>(c.size()) - 1; }  // -1 for zero
  bool is_zero() const { return c.empty(); }
  const XPoly& lead() const { return c.back(); }
  void normalize();  // drops zero leading coefficients
};

// p as a polynomial in y = variable `y_var` (var_u or var_v) over Z[x], x the other variable.
YPoly to_ypoly(const ZPoly& p, int y_var);

// The subresultants S_0 .. S_{q} of P and Q in y (deg P = p > deg Q = q >= 1):
// S[j] has degree <= j in y, S[j] is zero in a gap of the sequence, S[0] is the resultant
// (as a YPoly of degree <= 0) and sres(j) the principal subresultant coefficient (the
// coefficient of y^j in S_j). Up to signs, S_j is the determinant-defined subresultant; for
// x0 with lc(P)(x0) != 0 or lc(Q)(x0) != 0, gcd(P(x0, y), Q(x0, y)) is S_k(x0, y) for the
// least k with sres(k)(x0) != 0.
struct Subresultants {
  std::vector<YPoly> S;
  XPoly sres(long j) const;
};
Subresultants subresultants(const YPoly& P, const YPoly& Q);

// Pseudo-remainder: lc(B)^(deg A - deg B + 1) A mod B (deg A >= deg B >= 0, B != 0).
YPoly pseudo_remainder(const YPoly& A, const YPoly& B);

}  // namespace jetridge::polysurf::detail
