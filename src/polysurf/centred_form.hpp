// Internal to polysurf: signs of a bivariate integer polynomial on small boxes without the
// cancellation of its large coefficients. The naive ball Horner on [u0,u1] x [v0,v1] returns a
// radius of about sum |c_ij| * width, far above |p| near a point where p's large coefficients
// cancel; the Taylor expansion at the box centre, g(x, y) = p(cu + x, cv + y), computed once in
// balls at a precision that covers the cancellation, has coefficients of the size of p's
// derivatives there, so its enclosure on the box is sharp (|p(c)| against |grad p| * width).
#pragma once

#include <jetridge/polysurf.hpp>
#include <jetridge/polysurf_poly.hpp>

#include <arb_poly.h>

#include <vector>

namespace jetridge::polysurf::detail {

class CentredForm {
 public:
  // The expansion at the centre of `box`, at `prec` bits.
  CentredForm(const ZPoly& p, const Box& box, slong prec) : CentredForm(p, box, prec, prec) {}
  // Computed at `prec` bits, then rounded to `eval_prec` < prec for the evaluations: the
  // shifted coefficients no longer cancel, so few bits suffice and keep them fast.
  CentredForm(const ZPoly& p, const Box& box, slong prec, slong eval_prec);
  ~CentredForm();
  CentredForm(const CentredForm&) = delete;
  CentredForm& operator=(const CentredForm&) = delete;
  CentredForm(CentredForm&&) = default;  // the moved-from one holds no polynomial
  // The partial derivative in u (in x), at the evaluation precision.
  CentredForm derivative_u() const;
  // p on a box inside the one given above (absolute coordinates).
  void on(arb_t out, const Box& b) const;
  // false when p is certified nonzero on b.
  bool may_vanish(const Box& b) const;

 private:
  CentredForm(const Rational& cu, const Rational& cv, slong prec) : cu_(cu), cv_(cv), prec_(prec) {}
  Rational cu_, cv_;
  slong prec_;
  std::vector<arb_poly_struct> g_;  // g_[i]: the coefficient of x^i, a polynomial in y
};

// The sign of p on the box (-1, +1), 0 when undecided: the centred form at precisions from
// 2 * (p's coefficient bits) + 64 up, four times.
int centred_sign(const ZPoly& p, const Box& box);

}  // namespace jetridge::polysurf::detail
