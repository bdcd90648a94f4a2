// Internal to polysurf: one variable eliminated from a bivariate system (the eliminant E in x,
// the other coordinate y = -s10(x) / s11(x) on its roots) and certified boxes around its real
// solutions (RootBox: exact bisection of E in local coordinates, y in Arb balls). Shared by the
// umbilics (umbilics.cpp) and the study points (study_points.cpp); moved from umbilics.cpp.
#pragma once

#include <jetridge/polysurf_roots.hpp>
#include <jetridge/polysurf_umbilics.hpp>

#include "polysurf/ball.hpp"
#include "polysurf/subresultants.hpp"

#include <arb.h>
#include <arb_fmpz_poly.h>
#include <arb_poly.h>

#include <algorithm>
#include <array>
#include <functional>
#include <memory>
#include <stdexcept>
#include <optional>
#include <string>
#include <vector>

namespace jetridge::polysurf::detail {

inline Rational lower_bound(const arb_t b, slong prec) {
  arf_t l;
  arf_init(l);
  arb_get_lbound_arf(l, b, prec);
  Rational r;
  arf_get_fmpq(r.get(), l);
  arf_clear(l);
  return r;
}

inline Rational upper_bound(const arb_t b, slong prec) {
  arf_t h;
  arf_init(h);
  arb_get_ubound_arf(h, b, prec);
  Rational r;
  arf_get_fmpq(r.get(), h);
  arf_clear(h);
  return r;
}

// p(x, y) = sum_j c_j(x) y^j on balls, Horner in y.
inline void evaluate(arb_t out, const YPoly& p, const arb_t x, const arb_t y, slong prec) {
  arb_zero(out);
  Ball c;
  for (std::size_t j = p.c.size(); j-- > 0;) {
    arb_mul(out, out, y, prec);
    arb_fmpz_poly_evaluate_arb(c.get(), p.c[j].get(), x, prec);
    arb_add(out, out, c.get(), prec);
  }
}

// A bivariate polynomial in (u, v) ready for evaluation on boxes.
struct BoxPoly {
  YPoly p;  // in v over Z[u]
  explicit BoxPoly(const ZPoly& q) : p(detail::to_ypoly(q, var_v)) {}
  void on(arb_t out, const Box& b, slong prec) const {
    Ball u, v;
    set_interval(u.get(), b.u0, b.u1, prec);
    set_interval(v.get(), b.v0, b.v1, prec);
    evaluate(out, p, u.get(), v.get(), prec);
  }
};

inline int sign_of(const arb_t x) {
  if (arb_is_positive(x)) return 1;
  if (arb_is_negative(x)) return -1;
  return 0;
}

inline int discriminant_sign(const std::array<BoxPoly, 4>& b, const Box& box, long precision) {
  for (slong prec = precision; prec <= 4 * precision; prec *= 4) {
    std::array<Ball, 4> c;
    for (int i = 0; i < 4; ++i) b[static_cast<std::size_t>(i)].on(c[static_cast<std::size_t>(i)].get(), box, prec);
    // 4 (b1^2 - b0 b2)(b2^2 - b1 b3) - (b0 b3 - b1 b2)^2
    Ball p, q, r, t;
    arb_sqr(p.get(), c[1].get(), prec);
    arb_submul(p.get(), c[0].get(), c[2].get(), prec);
    arb_sqr(q.get(), c[2].get(), prec);
    arb_submul(q.get(), c[1].get(), c[3].get(), prec);
    arb_mul(r.get(), c[0].get(), c[3].get(), prec);
    arb_submul(r.get(), c[1].get(), c[2].get(), prec);
    arb_mul(t.get(), p.get(), q.get(), prec);
    arb_mul_2exp_si(t.get(), t.get(), 2);
    arb_submul(t.get(), r.get(), r.get(), prec);
    const int s = sign_of(t.get());
    if (s != 0) return s;
  }
  return 0;
}

// Primitive, positive leading coefficient.
inline void normalize(XPoly& p) {
  if (p.is_zero()) return;
  fmpz_poly_primitive_part(p.get(), p.get());
  if (fmpz_sgn(fmpz_poly_lead(p.get())) < 0) fmpz_poly_neg(p.get(), p.get());
}

// Step 1-3 of the method for one pair (F, G), the third polynomial H and the eliminated y.
struct Elimination {
  int x_var = var_u, y_var = var_v;
  long shear = 0;  // x = u + shear v, y = v (x_var == var_u); 0 otherwise
  XPoly E;         // square-free; its roots are the x of the solutions, one each
  XPoly s10, s11;  // y = -s10(x) / s11(x) at the roots of E (s11 nonzero there)
  long resultant_degree = 0;
  std::string method;
};

inline const char* var_name(int var) { return var == var_u ? "u" : "v"; }

inline std::optional<Elimination> eliminate(const ZPoly& F0, const ZPoly& G0, const ZPoly& H, const char* nf, const char* ng,
                                     const char* nh, int y_var, std::string& why) {
  YPoly F = detail::to_ypoly(F0, y_var), G = detail::to_ypoly(G0, y_var);
  const char *pf = nf, *pg = ng;
  if (F.degree() < G.degree()) {
    std::swap(F, G);
    std::swap(pf, pg);
  }
  const std::string pair = std::string("(") + pf + ", " + pg + ") in " + var_name(y_var);
  if (G.degree() < 1 || F.degree() == G.degree()) {
    why += pair + ": degrees " + std::to_string(F.degree()) + ", " + std::to_string(G.degree()) + "; ";
    return std::nullopt;
  }
  XPoly g;
  fmpz_poly_gcd(g.get(), F.lead().get(), G.lead().get());
  if (g.degree() > 0) {
    why += pair + ": leading coefficients share a root; ";
    return std::nullopt;
  }
  const Subresultants sub = detail::subresultants(F, G);
  XPoly R = sub.sres(0);
  if (R.is_zero()) {
    why += pair + ": common factor; ";
    return std::nullopt;
  }
  Elimination e;
  e.x_var = y_var == var_u ? var_v : var_u;
  e.y_var = y_var;
  e.resultant_degree = R.degree();
  XPoly gamma;
  squarefree_part(gamma.get(), R.get());
  e.s11 = sub.sres(1);
  if (e.s11.is_zero() || gamma.degree() < 1) {
    why += pair + ": no first subresultant; ";
    return std::nullopt;
  }
  fmpz_poly_gcd(g.get(), gamma.get(), e.s11.get());
  if (g.degree() > 0) {
    why += pair + ": a fibre holds several common points or a tangency; ";
    return std::nullopt;
  }
  const YPoly& S1 = sub.S[1];
  e.s10 = S1.c[0];
  // H on the points: sres_1^deg H * H(x, -s10 / sres_1), Horner.
  const YPoly h = detail::to_ypoly(H, y_var);
  XPoly acc, pw(e.s11.get()), t, minus_s10;
  fmpz_poly_neg(minus_s10.get(), e.s10.get());
  if (!h.is_zero()) {
    acc = h.c.back();
    for (long j = h.degree() - 1; j >= 0; --j) {
      fmpz_poly_mul(acc.get(), acc.get(), minus_s10.get());
      fmpz_poly_mul(t.get(), h.c[static_cast<std::size_t>(j)].get(), pw.get());
      fmpz_poly_add(acc.get(), acc.get(), t.get());
      if (j > 0) fmpz_poly_mul(pw.get(), pw.get(), e.s11.get());
    }
  }
  if (acc.is_zero())
    e.E = gamma;
  else
    fmpz_poly_gcd(e.E.get(), gamma.get(), acc.get());
  normalize(e.E);
  e.method = std::string("eliminating ") + var_name(y_var) + " from (" + pf + ", " + pg + ") by subresultants, then " +
             nh + " on their common points";
  return e;
}

enum class Place { inside, outside, undecided };

inline Place place(const Rational& a, const Rational& b, const Rational& lo, const Rational& hi) {
  if (lo <= a && b <= hi) return Place::inside;
  if (b < lo || a > hi) return Place::outside;
  return Place::undecided;
}

// One real root x0 of the eliminant E and its point (x0, y0), y0 = -s10(x0) / s11(x0),
// enclosed ever more tightly: x exactly (a rational root) or in an isolating interval of E,
// bisected with exact signs; y by the centred form of s10 and s11 at a point of the interval.
//
// Everything exact stays at the size of E's coefficients: the signs of E at the dyadic midpoints
// are decided in balls at a precision that grows with the depth (exact arithmetic only when the
// balls cannot tell), and the Taylor expansions n(c + s), d(c + s) are computed in balls, so their
// coefficients are the derivatives at c and their enclosures on the interval are sharp however
// much s10's and s11's large coefficients cancel. (Exact local coordinates D^N p(lo + w t) grow by
// deg p bits per bisection: at depth 100 on a degree-2000 eliminant they take megabytes.)
inline std::vector<const Rational*> x_sides_ptrs(const std::vector<Rational>& v) {
  std::vector<const Rational*> p;
  for (const Rational& r : v) p.push_back(&r);
  return p;
}

// The exact sign of p at the rational t: balls at prec, 4 prec, then exact arithmetic.
inline int sign_at_adaptive(const XPoly& p, const Rational& t, slong prec) {
  for (slong q = prec; q <= 4 * prec; q *= 4) {
    Ball T, y;
    arb_set_fmpq(T.get(), t.get(), q);
    arb_fmpz_poly_evaluate_arb(y.get(), p.get(), T.get(), q);
    if (arb_is_positive(y.get())) return 1;
    if (arb_is_negative(y.get())) return -1;
  }
  return sign_at(p.get(), t);
}

class RootBox {
 public:
  // x_sides: domain sides that are values of x (the coordinate is x itself), else empty.
  RootBox(const Elimination& e, const RealRoot& r, std::vector<Rational> x_sides, slong prec) : e_(e), prec_(prec) {
    root_ = r;
    slong bits = 0;
    for (const XPoly* q : {&e.E, &e.s10, &e.s11}) bits = std::max(bits, std::labs(fmpz_poly_max_bits(q->get())));
    bits_ = bits;
    // A domain side that is the root makes it exact (bisection would never reach it).
    for (const Rational* side : x_sides_ptrs(x_sides))
      if (!root_.exact() && root_.lo <= *side && *side <= root_.hi && sign_at(e.E.get(), *side) == 0) {
        root_.lo = root_.hi = *side;
        root_.sign_right_of_lo = 0;
      }
    if (root_.exact()) {
      set_exact_y();
      return;
    }
    update_y();
  }
  RootBox(const RootBox&) = delete;
  RootBox& operator=(const RootBox&) = delete;
  ~RootBox() { clear_expansion(); }

  bool x_exact() const { return root_.exact(); }
  const Rational& x_lo() const { return root_.lo; }
  const Rational& x_hi() const { return root_.hi; }
  const Rational& y_lo() const { return y_lo_; }
  const Rational& y_hi() const { return y_hi_; }
  bool y_known() const { return y_known_; }
  const RealRoot& global_root() const { return root_; }

  // Halves the x-interval (exact sign of E at the midpoint), then the y-enclosure.
  void bisect() {
    if (root_.exact()) return;
    const Rational m = (root_.lo + root_.hi) / Rational(2);
    ++depth_;
    const int s = sign_at_adaptive(e_.E, m, 64 + bits_ + 2 * depth_);
    if (s == 0) {
      root_.lo = root_.hi = m;
      root_.sign_right_of_lo = 0;
      set_exact_y();
      return;
    }
    if (s == root_.sign_right_of_lo) root_.lo = m;
    else root_.hi = m;
    update_y();
  }

 private:
  void set_exact_y() {  // s11 does not vanish at a root of E
    Rational n, d;
    fmpz_poly_evaluate_fmpq(n.get(), e_.s10.get(), root_.lo.get());
    fmpz_poly_evaluate_fmpq(d.get(), e_.s11.get(), root_.lo.get());
    y_lo_ = y_hi_ = -(n / d);
    y_known_ = true;
  }
  void clear_expansion() {
    if (!expanded_) return;
    arb_poly_clear(n_);
    arb_poly_clear(d_);
    expanded_ = false;
  }
  // n(c + s), d(c + s) at the interval's midpoint c, in balls at precision q.
  void expand(slong q) {
    clear_expansion();
    arb_poly_init(n_);
    arb_poly_init(d_);
    expanded_ = true;
    c_ = (root_.lo + root_.hi) / Rational(2);
    w_ = root_.hi - root_.lo;
    q_ = q;
    Ball c;
    arb_set_fmpq(c.get(), c_.get(), q);
    arb_poly_set_fmpz_poly(n_, e_.s10.get(), q);
    arb_poly_set_fmpz_poly(d_, e_.s11.get(), q);
    arb_poly_taylor_shift(n_, n_, c.get(), q);
    arb_poly_taylor_shift(d_, d_, c.get(), q);
  }
  bool enclose_y() {
    Ball S, n, d, y;
    set_interval(S.get(), root_.lo - c_, root_.hi - c_, q_);
    arb_poly_evaluate(n.get(), n_, S.get(), q_);
    arb_poly_evaluate(d.get(), d_, S.get(), q_);
    if (arb_contains_zero(d.get())) return false;
    arb_div(y.get(), n.get(), d.get(), q_);
    arb_neg(y.get(), y.get());
    if (!arb_is_finite(y.get())) return false;
    y_lo_ = lower_bound(y.get(), q_);
    y_hi_ = upper_bound(y.get(), q_);
    return true;
  }
  void update_y() {
    // The expansion at c stays valid on every later (narrower) interval, and sharp while the
    // terms d_j (x - c)^j do not cancel much; a new one (re-centred) only when it no longer
    // decides and the interval is far narrower than the one it was made for. (An expansion is a
    // Taylor shift of a degree-3000 polynomial at thousands of bits: seconds.)
    if (!expanded_) expand(std::max<slong>(prec_, 64 + bits_ + 2 * depth_));
    for (;;) {
      y_known_ = enclose_y();
      if (y_known_) return;
      if ((root_.hi - root_.lo) * Rational(1L << 30) < w_) {
        expand(std::max<slong>(prec_, 64 + bits_ + 2 * depth_));
        y_known_ = enclose_y();
        if (y_known_) return;
      }
      // Undecided: the interval is too wide (d has a root near x0: bisect on), or d(c) is
      // not certified nonzero at this precision (more bits, at the same centre).
      Ball d0;
      arb_poly_get_coeff_arb(d0.get(), d_, 0);
      if (!arb_contains_zero(d0.get()) || q_ > (1L << 18)) return;
      expand(2 * q_);
    }
  }

  const Elimination& e_;
  slong prec_, bits_ = 0, q_ = 0;
  long depth_ = 0;
  RealRoot root_;  // exact, or an isolating interval
  bool expanded_ = false;
  arb_poly_t n_, d_;
  Rational c_, w_;
  Rational y_lo_, y_hi_;
  bool y_known_ = true;
};

// A solution's box refined on demand (Umbilic::refine, StudyPoint::refine): bisects the shared
// RootBox until box_of(x) is at most `width` wide in u and v, or x is exact, or the Arb
// enclosure of y stops shrinking (a bounded number of bisections: then the best box). Every
// box returned holds the solution (the RootBox's invariant); the elimination is kept alive.
inline std::function<Box(const Rational&)> box_refiner(std::shared_ptr<const Elimination> e, std::shared_ptr<RootBox> x,
                                                      std::function<Box(const RootBox&)> box_of) {
  return [e = std::move(e), x = std::move(x), box_of = std::move(box_of)](const Rational& width) {
    for (int i = 0;; ++i) {
      if (x->y_known()) {
        Box b = box_of(*x);
        if ((b.u1 - b.u0 <= width && b.v1 - b.v0 <= width) || x->x_exact() || i >= 4096) return b;
      } else if (x->x_exact() || i >= 1 << 16) {
        throw std::logic_error("box_refiner: no enclosure of the second coordinate");
      }
      x->bisect();
    }
  };
}

// All real roots of E: those in [-1, 1], and the inverses of the roots of x^n E(1/x) in (-1, 1)
// (Descartes on [-1, 1] twice is much faster than on a Cauchy-bound interval).
inline std::vector<RealRoot> all_real_roots(const XPoly& E) {
  std::vector<RealRoot> roots = real_roots(E.get(), Rational(-1), Rational(1));
  XPoly rev;
  fmpz_poly_reverse(rev.get(), E.get(), E.degree() + 1);
  const Rational zero(0), two(2);
  for (RealRoot r : real_roots(rev.get(), Rational(-1), Rational(1))) {
    if (r.exact()) {
      if (r.lo == Rational(1) || r.lo == Rational(-1)) continue;  // already found
      const Rational x = Rational(1) / r.lo;
      roots.push_back({x, x, 0});
      continue;
    }
    // Keep 0 out of the interval (1 / x) without bisecting towards it (a root of rev near 0 is a
    // huge root of E: as many bisections as bits, each an exact sign at a longer dyadic): rev(0)
    // is E's leading coefficient c0 != 0, so every root has |x| > |c0| / (|c0| + max |c_j|) > b.
    if (r.lo <= zero && zero <= r.hi) {
      slong top = static_cast<slong>(fmpz_bits(rev.get()->coeffs));
      for (slong j = 1; j < rev.get()->length; ++j)
        top = std::max<slong>(top, static_cast<slong>(fmpz_bits(rev.get()->coeffs + j)));
      const slong e = top - static_cast<slong>(fmpz_bits(rev.get()->coeffs)) + 2;
      Integer p2;
      fmpz_one(p2.get());
      fmpz_mul_2exp(p2.get(), p2.get(), static_cast<flint_bitcnt_t>(e));
      const Rational b = Rational(1) / Rational::from_fmpz(p2.get());
      // The side of 0 the root is on, by exact signs of rev (square-free: it changes sign there).
      const bool right = r.lo == zero || (r.hi != zero && sign_at(rev.get(), r.lo) == fmpz_sgn(rev.get()->coeffs));
      if (right) r.lo = b;
      else r.hi = -b;
    }
    RealRoot x;
    x.lo = Rational(1) / r.hi;
    x.hi = r.exact() ? x.lo : Rational(1) / r.lo;
    x.sign_right_of_lo = r.exact() ? 0 : sign_at(E.get(), x.lo);
    roots.push_back(std::move(x));
  }
  std::sort(roots.begin(), roots.end(), [](const RealRoot& a, const RealRoot& b) { return a.lo < b.lo; });
  return roots;
}


}  // namespace jetridge::polysurf::detail
