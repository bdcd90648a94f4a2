// jetridge/polysurf_roots.hpp — certified real root isolation of univariate integer
// polynomials (thesis §7.5.2–7.5.3): the square-free part, then Descartes' rule of signs
// with Vincent–Collins–Akritas bisection on dyadic intervals [RZ03], exact on FLINT's
// fmpz_poly (Taylor shifts by 1, scalings by 2). No floating point.
//
// Typical use:
//   fmpz_poly_t f;  ...                       // any nonzero integer polynomial
//   std::vector<RealRoot> r = real_roots(f, Rational(0), Rational(1));   // roots in [0, 1]
//   refine_root(f, r[0], Rational(1, 1000000));                        // width <= 10^-6
#pragma once

#include <jetridge/polysurf_poly.hpp>

#include <flint/fmpz_poly.h>

#include <vector>

namespace jetridge::polysurf {

// One real root of f, each root of f in the searched interval exactly once:
//   exact():   the root is lo (== hi), rational;
//   otherwise: f has exactly one root in the open interval (lo, hi), a simple root of the
//              square-free part, and `sign_right_of_lo` is the sign (-1 or +1) of f's
//              square-free part on (lo, root) (so on (root, hi) it is the opposite).
// lo and hi are dyadic when the interval is [0, 1] (affine images of dyadics otherwise).
struct RealRoot {
  Rational lo, hi;
  int sign_right_of_lo = 0;  // 0 for an exact root
  bool exact() const { return lo == hi; }
};

// The square-free part of f (f / gcd(f, f')), primitive with a positive leading coefficient;
// f != 0. Constant for a constant f.
void squarefree_part(fmpz_poly_t out, const fmpz_poly_t f);

// The distinct real roots of f (f != 0) in the closed interval [lo, hi] (lo <= hi), sorted.
std::vector<RealRoot> real_roots(const fmpz_poly_t f, const Rational& lo, const Rational& hi);
// All distinct real roots of f (f != 0), in an interval bounding them (Cauchy's bound).
std::vector<RealRoot> real_roots(const fmpz_poly_t f);

// The roots in the closed interval [0, 1] of a square-free f of degree >= 1, sorted; the
// intervals are dyadic (c/2^k, (c+1)/2^k). The hot loop of the certified plot.
std::vector<RealRoot> real_roots_unit_interval_squarefree(const fmpz_poly_t f);

// Bisects a root's interval (f as passed to real_roots; its square-free part is taken) until
// it is at most `width` (> 0) wide or the root is found exactly at a midpoint.
void refine_root(const fmpz_poly_t f, RealRoot& root, const Rational& width);

// The engine of real_roots_unit_interval_squarefree with its scratch kept between calls
// (one per thread; no allocation once warm). Roots as dyadic numbers: the open interval
// (c / 2^k, (c + 1) / 2^k), or exactly c / 2^k.
struct DyadicRoot {
  Integer c;
  long k = 0;
  bool exact = false;
  int sign_right_of_lo = 0;  // as in RealRoot
};
class UnitIntervalIsolator {
 public:
  UnitIntervalIsolator() = default;
  ~UnitIntervalIsolator();
  UnitIntervalIsolator(const UnitIntervalIsolator&) = delete;
  UnitIntervalIsolator& operator=(const UnitIntervalIsolator&) = delete;
  // f square-free of degree >= 1; `out` is overwritten, sorted; returns the number of
  // Descartes tests (nodes of the bisection tree).
  long isolate(const fmpz_poly_t f, std::vector<DyadicRoot>& out);

 private:
  struct Node;
  Node& push();
  std::vector<Node*> nodes_;  // owned; the first `depth_` are the pending stack
  std::size_t depth_ = 0;
  fmpz_poly_struct* test_ = nullptr;  // scratch for the Descartes test
};

// Exact sign of f(p / q), q > 0, by homogeneous Horner in integers.
int sign_at(const fmpz_poly_t f, const fmpz_t p, const fmpz_t q);
int sign_at(const fmpz_poly_t f, const Rational& x);

// Number of sign changes in the coefficient sequence (zeros skipped): Descartes' bound.
long sign_variations(const fmpz* coeffs, long length);

}  // namespace jetridge::polysurf
