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

// reduce_equal_degrees: a pair of equal degrees in y with constant leading coefficients (the usual
// case in sheared coordinates) becomes (lc(G) F - lc(F) G, G), the same common zeros.
inline std::optional<Elimination> eliminate(const ZPoly& F0, const ZPoly& G0, const ZPoly& H, const char* nf, const char* ng,
                                     const char* nh, int y_var, std::string& why, bool reduce_equal_degrees = false) {
  YPoly F = detail::to_ypoly(F0, y_var), G = detail::to_ypoly(G0, y_var);
  const char *pf = nf, *pg = ng;
  if (F.degree() < G.degree()) {
    std::swap(F, G);
    std::swap(pf, pg);
  }
  const std::string pair = std::string("(") + pf + ", " + pg + ") in " + var_name(y_var);
  // Equal degrees with constant leading coefficients (the usual case in sheared coordinates):
  // lc(G) F - lc(F) G has the same common zeros with G, and a lower degree.
  while (reduce_equal_degrees && G.degree() >= 1 && F.degree() == G.degree() && F.lead().degree() == 0 &&
         G.lead().degree() == 0) {
    const XPoly lf = F.lead(), lg = G.lead();
    for (std::size_t j = 0; j < F.c.size(); ++j) {
      XPoly a, b;
      fmpz_poly_scalar_mul_fmpz(a.get(), F.c[j].get(), lg.get()->coeffs);
      fmpz_poly_scalar_mul_fmpz(b.get(), G.c[j].get(), lf.get()->coeffs);
      fmpz_poly_sub(F.c[j].get(), a.get(), b.get());
    }
    F.normalize();
    if (F.degree() < G.degree()) {
      std::swap(F, G);
      std::swap(pf, pg);
    }
  }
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

// The umbilics' elimination (umbilics.cpp): the first pair of {T = A - D, B, C} and variable
// that pass eliminate()'s checks, else the same in sheared coordinates x = u + t v, y = v
// (Elimination::shear); nullopt with the reasons in `why` when none does.
std::optional<Elimination> umbilic_elimination(const ZPoly& T, const ZPoly& B, const ZPoly& C, std::string& why);

enum class Place { inside, outside, undecided };

inline Place place(const Rational& a, const Rational& b, const Rational& lo, const Rational& hi) {
  if (lo <= a && b <= hi) return Place::inside;
  if (b < lo || a > hi) return Place::outside;
  return Place::undecided;
}

// One real root x0 of the eliminant E and its point (x0, y0), y0 = -s10(x0) / s11(x0),
// enclosed ever more tightly: x exactly (a rational root) or in an isolating interval of E; y by
// s10 and s11 evaluated on that interval in balls.
//
// E, s10 and s11 have large coefficients that cancel at x0 (degree 3000 and 9000-bit
// coefficients for S_c on the (4,4) surface, values thousands of bits smaller), so a ball
// evaluation on an interval of width w has a radius of about 2^(bits) w: y is known once w is
// far below |s11(x0)| / 2^(bits). The interval gets there by Newton steps, each certified by
// exact signs of E at the new ends (a sign change inside the isolating interval is the root),
// so its width squares at each step; a bisection when a step cannot be certified. The signs
// and values at points are computed in balls at a precision above the cancellation (exact
// arithmetic only when the balls cannot tell).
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

// floor(x 2^k) / 2^k, or ceil(x 2^k) / 2^k when up.
inline Rational on_grid(const Rational& x, slong k, bool up) {
  Integer n, p2(1);
  fmpz_mul_2exp(n.get(), x.num(), static_cast<flint_bitcnt_t>(k));
  if (up) fmpz_cdiv_q(n.get(), n.get(), x.den());
  else fmpz_fdiv_q(n.get(), n.get(), x.den());
  fmpz_mul_2exp(p2.get(), p2.get(), static_cast<flint_bitcnt_t>(k));
  return Rational::from_fmpz(n.get()) / Rational::from_fmpz(p2.get());
}

// Halves an isolating interval of a root of E at its midpoint: the exact sign there (balls
// first, at a precision above E's coefficients and the midpoint's bits).
inline void halve_root(const XPoly& E, slong bits, RealRoot& r) {
  const Rational m = (r.lo + r.hi) / Rational(2);
  const int s = sign_at_adaptive(E, m, 64 + bits + 2 * static_cast<slong>(fmpz_bits(m.den())));
  if (s == 0) {
    r.lo = r.hi = m;
    r.sign_right_of_lo = 0;
  } else if (s == r.sign_right_of_lo) {
    r.lo = m;
  } else {
    r.hi = m;
  }
}

// -log2 of a positive rational, rounded down (0 for >= 1).
inline slong bits_below(const Rational& w) {
  if (w.sign() <= 0) return 0;
  return std::max<slong>(0, static_cast<slong>(fmpz_bits(w.den())) - static_cast<slong>(fmpz_bits(w.num())));
}

class RootBox {
 public:
  // x_sides: domain sides that are values of x (the coordinate is x itself), else empty.
  RootBox(const Elimination& e, const RealRoot& r, std::vector<Rational> x_sides) : e_(e) {
    root_ = r;
    isolating_ = r;
    for (const XPoly* q : {&e.E, &e.s10, &e.s11})
      bits_ = std::max<slong>(bits_, std::labs(fmpz_poly_max_bits(q->get())));
    fmpz_poly_derivative(dE_.get(), e.E.get());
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

  bool x_exact() const { return root_.exact(); }
  const Rational& x_lo() const { return root_.lo; }
  const Rational& x_hi() const { return root_.hi; }
  const Rational& y_lo() const { return y_lo_; }
  const Rational& y_hi() const { return y_hi_; }
  bool y_known() const { return y_known_; }
  const RealRoot& global_root() const { return root_; }
  const RealRoot& isolating() const { return isolating_; }  // as given: no other root of E in it

  // Narrows the x-interval (a certified Newton step, else a halving), then the y-enclosure.
  void tighten() {
    if (root_.exact()) return;
    if (!newton_step()) halve();
    if (root_.exact()) set_exact_y();
    else update_y();
  }

 private:
  slong sign_prec(const Rational& t) const { return 64 + bits_ + 2 * static_cast<slong>(fmpz_bits(t.den())); }
  void set_exact(const Rational& t) {
    root_.lo = root_.hi = t;
    root_.sign_right_of_lo = 0;
  }
  void halve() { halve_root(e_.E, bits_, root_); }
  // One Newton step from the midpoint (an error of about C w^2 for a width w), kept as the
  // interval x~ -+ 2^-k where E's exact signs at its ends show the root between them. The gain
  // k - kw (kw: the width's bits) is adaptive: it doubles after a success, halves after a
  // failure (C is unknown; the gain settles near kw - log2 C, quadratic convergence).
  bool newton_step() {
    const Rational w = root_.hi - root_.lo;
    const slong kw = bits_below(w);
    if (kw < 4) return false;  // too wide for Newton from the midpoint to be reliable
    const Rational m = (root_.lo + root_.hi) / Rational(2);
    slong gain = std::clamp<slong>(gain_, 2, std::min<slong>(kw, 4096));
    const slong q = 64 + bits_ + 2 * (kw + gain);
    Ball M, f, df, x;
    arb_set_fmpq(M.get(), m.get(), q);
    arb_fmpz_poly_evaluate_arb(f.get(), e_.E.get(), M.get(), q);
    arb_fmpz_poly_evaluate_arb(df.get(), dE_.get(), M.get(), q);
    if (arb_contains_zero(df.get())) return false;
    arb_div(x.get(), f.get(), df.get(), q);
    arb_sub(x.get(), M.get(), x.get(), q);
    if (!arb_is_finite(x.get())) return false;
    for (; gain >= 2; gain /= 2) {
      const slong k = kw + gain;
      Rational one_k(1);
      fmpz_mul_2exp(fmpq_denref(one_k.get()), fmpq_denref(one_k.get()), static_cast<flint_bitcnt_t>(k));
      Rational mid;
      arf_get_fmpq(mid.get(), arb_midref(x.get()));
      const Rational c = on_grid(mid, k + 2, false);
      const Rational lo = c - one_k, hi = c + one_k;
      if (lo <= root_.lo || hi >= root_.hi) continue;
      const int slo = sign_at_adaptive(e_.E, lo, sign_prec(lo));
      if (slo == 0) return set_exact(lo), true;
      if (slo != root_.sign_right_of_lo) continue;  // the root is left of lo
      const int shi = sign_at_adaptive(e_.E, hi, sign_prec(hi));
      if (shi == 0) return set_exact(hi), true;
      if (shi == slo) continue;  // the root is right of hi
      root_.lo = lo;
      root_.hi = hi;
      gain_ = 2 * gain;
      return true;
    }
    gain_ = 2;
    return false;
  }
  void set_exact_y() {  // s11 does not vanish at a root of E
    Rational n, d;
    fmpz_poly_evaluate_fmpq(n.get(), e_.s10.get(), root_.lo.get());
    fmpz_poly_evaluate_fmpq(d.get(), e_.s11.get(), root_.lo.get());
    y_lo_ = y_hi_ = -(n / d);
    y_known_ = true;
  }
  void update_y() {
    // At least twice the coefficients' bits: measured on S_c of the (4,4) surface, the leaner
    // 64 + bits + (the width's bits) needs more steps before u encloses (boxes 10.4 s, not 8.8 s).
    const slong q = std::max<slong>(128 + 2 * bits_, 64 + bits_ + bits_below(root_.hi - root_.lo));
    Ball X, n, d, y;
    set_interval(X.get(), root_.lo, root_.hi, q);
    arb_fmpz_poly_evaluate_arb(d.get(), e_.s11.get(), X.get(), q);
    y_known_ = false;
    if (arb_contains_zero(d.get())) return;
    arb_fmpz_poly_evaluate_arb(n.get(), e_.s10.get(), X.get(), q);
    arb_div(y.get(), n.get(), d.get(), q);
    arb_neg(y.get(), y.get());
    if (!arb_is_finite(y.get())) return;
    y_lo_ = lower_bound(y.get(), q);
    y_hi_ = upper_bound(y.get(), q);
    y_known_ = true;
  }

  const Elimination& e_;
  slong bits_ = 0, gain_ = 8;
  XPoly dE_;
  RealRoot root_;  // exact, or an isolating interval
  RealRoot isolating_;
  Rational y_lo_, y_hi_;
  bool y_known_ = true;
};

// The box b of the solution of x's root, rounded outward to the grid 2^-k: the Newton steps
// leave intervals far narrower than asked and the ball bounds have thousands of bits, and the
// boxes' sides become exact fibres later (topology). The x-range is kept in the isolating
// interval, so the box still holds exactly one solution. Sheared coordinates: b itself.
inline Box rounded_box(const Box& b, slong k, const Elimination& e, const RootBox& x) {
  if (e.shear != 0) return b;
  Box r{on_grid(b.u0, k, false), on_grid(b.u1, k, true), on_grid(b.v0, k, false), on_grid(b.v1, k, true)};
  const RealRoot& iso = x.isolating();
  Rational& lo = e.x_var == var_v ? r.v0 : r.u0;
  Rational& hi = e.x_var == var_v ? r.v1 : r.u1;
  if (x.x_exact()) {
    lo = hi = x.x_lo();
  } else {
    lo = std::max(lo, iso.lo);
    hi = std::min(hi, iso.hi);
  }
  return r;
}

// The grid for boxes at most `width` wide: 2^-k < width / 4, so a box of width / 2 rounded
// outward stays within width.
inline slong grid_bits(const Rational& width) { return bits_below(width) + 3; }

// A solution's box refined on demand (Umbilic::refine, StudyPoint::refine): tightens the shared
// RootBox until box_of(x) is at most `width` wide in u and v, or x is exact, or the Arb
// enclosure of y stops shrinking (a bounded number of steps: then the best box). Every
// box returned holds the solution (the RootBox's invariant); the elimination is kept alive.
inline std::function<Box(const Rational&)> box_refiner(std::shared_ptr<const Elimination> e, std::shared_ptr<RootBox> x,
                                                      std::function<Box(const RootBox&)> box_of) {
  return [e = std::move(e), x = std::move(x), box_of = std::move(box_of)](const Rational& width) {
    const Rational half = width / Rational(2);
    for (int i = 0;; ++i) {
      if (x->y_known()) {
        Box b = box_of(*x);
        if ((b.u1 - b.u0 <= half && b.v1 - b.v0 <= half) || x->x_exact() || i >= 512)
          return rounded_box(b, grid_bits(width), *e, *x);
      } else if (x->x_exact() || i >= 512) {
        throw std::logic_error("box_refiner: no enclosure of the second coordinate");
      }
      x->tighten();
    }
  };
}

// The real roots of E outside [-1, 1]: the inverses of the roots of x^n E(1/x) in (-1, 1).
inline std::vector<RealRoot> real_roots_outside_unit(const XPoly& E) {
  std::vector<RealRoot> roots;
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
  return roots;
}

// All real roots of E, sorted: those in [-1, 1], and real_roots_outside_unit (Descartes on
// [-1, 1] twice is much faster than on a Cauchy-bound interval; the two are independent).
inline std::vector<RealRoot> all_real_roots(const XPoly& E) {
  std::vector<RealRoot> roots = real_roots(E.get(), Rational(-1), Rational(1));
  for (RealRoot& r : real_roots_outside_unit(E)) roots.push_back(std::move(r));
  std::sort(roots.begin(), roots.end(), [](const RealRoot& a, const RealRoot& b) { return a.lo < b.lo; });
  return roots;
}


}  // namespace jetridge::polysurf::detail
