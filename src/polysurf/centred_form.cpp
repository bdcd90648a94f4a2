// See centred_form.hpp.
#include "polysurf/centred_form.hpp"

#include "polysurf/ball.hpp"

#include <algorithm>

namespace jetridge::polysurf::detail {

CentredForm::CentredForm(const ZPoly& p, const Box& box, slong prec, slong eval_prec)
    : cu_((box.u0 + box.u1) / Rational(2)), cv_((box.v0 + box.v1) / Rational(2)), prec_(eval_prec) {
  const long nu = p.degree_u() + 1, nv = p.degree_v() + 1;
  if (nu <= 0 || nv <= 0) return;
  // Shift in u for every power of v, then in v for every power of u.
  std::vector<arb_poly_struct> by_v(static_cast<std::size_t>(nv));
  for (auto& q : by_v) arb_poly_init(&q);
  Ball c, x;
  for (long i = 0; i < p.terms(); ++i) {
    arb_set_fmpz(c.get(), p.coeff(i));
    arb_poly_set_coeff_arb(&by_v[static_cast<std::size_t>(p.exp_v(i))], static_cast<slong>(p.exp_u(i)), c.get());
  }
  arb_set_fmpq(x.get(), cu_.get(), prec);
  for (auto& q : by_v) arb_poly_taylor_shift(&q, &q, x.get(), prec);
  g_.resize(static_cast<std::size_t>(nu));
  for (auto& q : g_) arb_poly_init(&q);
  for (long j = 0; j < nv; ++j)
    for (long i = 0; i < nu; ++i) {
      arb_poly_get_coeff_arb(c.get(), &by_v[static_cast<std::size_t>(j)], i);
      if (!arb_is_zero(c.get())) arb_poly_set_coeff_arb(&g_[static_cast<std::size_t>(i)], j, c.get());
    }
  arb_set_fmpq(x.get(), cv_.get(), prec);
  for (auto& q : g_) arb_poly_taylor_shift(&q, &q, x.get(), prec);
  if (eval_prec < prec)
    for (auto& q : g_)
      for (slong j = 0; j < arb_poly_length(&q); ++j) arb_set_round(q.coeffs + j, q.coeffs + j, eval_prec);
  for (auto& q : by_v) arb_poly_clear(&q);
}

CentredForm::~CentredForm() {
  for (auto& q : g_) arb_poly_clear(&q);
}

CentredForm CentredForm::derivative_u() const {
  CentredForm d(cu_, cv_, prec_);
  d.g_.resize(g_.empty() ? 0 : g_.size() - 1);
  Ball k;
  for (std::size_t i = 0; i < d.g_.size(); ++i) {
    arb_poly_init(&d.g_[i]);
    arb_set_ui(k.get(), i + 1);
    arb_poly_scalar_mul(&d.g_[i], &g_[i + 1], k.get(), prec_);
  }
  return d;
}

void CentredForm::on(arb_t out, const Box& b) const {
  Ball X, Y, t;
  const Rational du0 = b.u0 - cu_, du1 = b.u1 - cu_, dv0 = b.v0 - cv_, dv1 = b.v1 - cv_;
  set_interval(X.get(), du0, du1, prec_);
  set_interval(Y.get(), dv0, dv1, prec_);
  arb_zero(out);
  for (std::size_t i = g_.size(); i-- > 0;) {
    arb_mul(out, out, X.get(), prec_);
    arb_poly_evaluate(t.get(), &g_[i], Y.get(), prec_);
    arb_add(out, out, t.get(), prec_);
  }
}

bool CentredForm::may_vanish(const Box& b) const {
  Ball y;
  on(y.get(), b);
  return arb_contains_zero(y.get());
}

int centred_sign(const ZPoly& p, const Box& box) {
  slong bits = 0;
  for (long i = 0; i < p.terms(); ++i) bits = std::max<slong>(bits, static_cast<slong>(fmpz_bits(p.coeff(i))));
  for (slong prec = 2 * bits + 64, k = 0; k < 3; ++k, prec *= 2) {
    const CentredForm g(p, box, prec);
    Ball y;
    g.on(y.get(), box);
    if (arb_is_positive(y.get())) return 1;
    if (arb_is_negative(y.get())) return -1;
  }
  return 0;
}

}  // namespace jetridge::polysurf::detail
