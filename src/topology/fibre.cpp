// Exact restrictions of f to lines, their roots, and the Arb local polynomial (topology_detail.hpp).
#include "topology/topology_detail.hpp"

#include <flint/fmpq.h>

#include <stdexcept>
#include <string>

namespace jetridge::polysurf::topology {

void restrict_to(XPoly& out, const ZPoly& f, int var, const Rational& q) { f.restrict_to(out.get(), var, q); }

std::vector<RealRoot> fibre_roots(const ZPoly& f, int var, const Rational& q, const Rational& lo, const Rational& hi) {
  XPoly g;
  restrict_to(g, f, var, q);
  if (fmpz_poly_is_zero(g.get()))
    throw TopologyError(std::string("the curve contains the line ") + (var == var_v ? "v = " : "u = ") + q.str() +
                        " (not generic)");
  return real_roots(g.get(), lo, hi);
}

Rational dyadic_between(const Rational& lo, const Rational& hi) {
  // The smallest k with an integer m, lo < m / 2^k < hi; m = floor(lo 2^k) + 1.
  if (!(lo < hi)) throw std::logic_error("dyadic_between: empty interval");
  for (long k = 0;; ++k) {
    fmpz_t m, p;
    fmpz_init(m);
    fmpz_init(p);
    fmpz_one(p);
    fmpz_mul_2exp(p, p, static_cast<flint_bitcnt_t>(k));
    fmpz_mul(m, lo.num(), p);
    fmpz_fdiv_q(m, m, lo.den());
    fmpz_add_ui(m, m, 1);
    fmpq_t x;
    fmpq_init(x);
    fmpq_set_fmpz_frac(x, m, p);
    Rational r = Rational::from_fmpq(x);
    fmpq_clear(x);
    fmpz_clear(m);
    fmpz_clear(p);
    if (r < hi) return r;
  }
}

LocalPoly::LocalPoly(const ZPoly& f, const Rational& cu, const Rational& cv, slong prec, slong eval_prec)
    : cu_(cu), cv_(cv), prec_(eval_prec) {
  const long du = f.degree_u(), dv = f.degree_v();
  const long nu = du + 1, nv = dv + 1;
  // Shift in u for every power of v, then in v for every power of u.
  std::vector<arb_poly_struct> by_v(static_cast<std::size_t>(std::max(nv, 0L)));
  for (auto& p : by_v) arb_poly_init(&p);
  for (long i = 0; i < f.terms(); ++i) {
    arb_t c;
    arb_init(c);
    arb_set_fmpz(c, f.coeff(i));
    arb_poly_set_coeff_arb(&by_v[f.exp_v(i)], static_cast<slong>(f.exp_u(i)), c);
    arb_clear(c);
  }
  arb_t x;
  arb_init(x);
  arb_set_fmpq(x, cu.get(), prec);
  for (auto& p : by_v) arb_poly_taylor_shift(&p, &p, x, prec);
  arb_set_fmpq(x, cv.get(), prec);
  g_.resize(static_cast<std::size_t>(std::max(nu, 0L)));
  for (auto& p : g_) arb_poly_init(&p);
  arb_t c;
  arb_init(c);
  for (long j = 0; j < nv; ++j)
    for (long i = 0; i < nu; ++i) {
      arb_poly_get_coeff_arb(c, &by_v[j], i);
      if (!arb_is_zero(c)) arb_poly_set_coeff_arb(&g_[i], j, c);
    }
  for (auto& p : g_) {
    arb_poly_taylor_shift(&p, &p, x, prec);
    for (slong j = 0; j < arb_poly_length(&p); ++j) arb_set_round(p.coeffs + j, p.coeffs + j, eval_prec);
  }
  arb_clear(c);
  arb_clear(x);
  for (auto& p : by_v) arb_poly_clear(&p);
}

LocalPoly::~LocalPoly() {
  for (auto& p : g_) arb_poly_clear(&p);
}

void LocalPoly::derivative_u(LocalPoly& out) const {
  for (auto& p : out.g_) arb_poly_clear(&p);
  out.cu_ = cu_;
  out.cv_ = cv_;
  out.prec_ = prec_;
  out.g_.assign(g_.empty() ? 0 : g_.size() - 1, arb_poly_struct{});
  for (std::size_t i = 0; i < out.g_.size(); ++i) {
    arb_poly_init(&out.g_[i]);
    arb_poly_scalar_mul_2exp_si(&out.g_[i], &g_[i + 1], 0);
    arb_t k;
    arb_init(k);
    arb_set_ui(k, i + 1);
    arb_poly_scalar_mul(&out.g_[i], &out.g_[i], k, prec_);
    arb_clear(k);
  }
}

namespace {
// The ball of [lo - c, hi - c].
void offset_ball(arb_t out, const Rational& lo, const Rational& hi, const Rational& c, slong prec) {
  const Rational a = lo - c, b = hi - c;
  arb_set_fmpq(out, a.get(), prec);
  if (a == b) return;
  arb_t t;
  arb_init(t);
  arb_set_fmpq(t, b.get(), prec);
  arb_union(out, out, t, prec);
  arb_clear(t);
}
}  // namespace

bool LocalPoly::may_vanish(const Box& box) const {
  if (g_.empty()) return true;  // f == 0
  arb_t X, Y, acc, gi;
  arb_init(X);
  arb_init(Y);
  arb_init(acc);
  arb_init(gi);
  offset_ball(X, box.u0, box.u1, cu_, prec_);
  offset_ball(Y, box.v0, box.v1, cv_, prec_);
  arb_zero(acc);
  for (std::size_t i = g_.size(); i-- > 0;) {
    arb_mul(acc, acc, X, prec_);
    arb_poly_evaluate(gi, &g_[i], Y, prec_);
    arb_add(acc, acc, gi, prec_);
  }
  const bool z = arb_contains_zero(acc);
  arb_clear(X);
  arb_clear(Y);
  arb_clear(acc);
  arb_clear(gi);
  return z;
}

}  // namespace jetridge::polysurf::topology
