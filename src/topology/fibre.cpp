// The roots of f on rational lines, and short dyadics (topology_detail.hpp).
#include "topology/topology_detail.hpp"

#include <flint/fmpq.h>

#include <stdexcept>
#include <string>

namespace jetridge::polysurf::topology {

std::vector<RealRoot> fibre_roots(const ZPoly& f, int var, const Rational& q, const Rational& lo, const Rational& hi) {
  XPoly g;
  f.restrict_to(g.get(), var, q);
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

}  // namespace jetridge::polysurf::topology
