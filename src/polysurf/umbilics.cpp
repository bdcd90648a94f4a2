// Exact umbilics (thesis §7.3.2): S_u = {A - D, B, C} solved by subresultants, counted
// exactly, isolated in certified boxes and classified 1-/3-ridge (Prop. 6). The method and
// its certificates are described in polysurf_umbilics.hpp.
#include <jetridge/polysurf_roots.hpp>
#include <jetridge/polysurf_umbilics.hpp>

#include "polysurf/subresultants.hpp"

#include <arb.h>
#include <arb_fmpz_poly.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <optional>

namespace jetridge::polysurf {

namespace {

using detail::Subresultants;
using detail::XPoly;
using detail::YPoly;
using Clock = std::chrono::steady_clock;

class Ball {
 public:
  Ball() { arb_init(b_); }
  ~Ball() { arb_clear(b_); }
  Ball(const Ball&) = delete;
  Ball& operator=(const Ball&) = delete;
  arb_ptr get() { return b_; }
  arb_srcptr get() const { return b_; }

 private:
  arb_t b_;
};

void set_interval(arb_t out, const Rational& lo, const Rational& hi, slong prec) {
  arb_set_fmpq(out, lo.get(), prec);
  if (lo == hi) return;
  Ball h;
  arb_set_fmpq(h.get(), hi.get(), prec);
  arb_union(out, out, h.get(), prec);
}

Rational lower_bound(const arb_t b, slong prec) {
  arf_t l;
  arf_init(l);
  arb_get_lbound_arf(l, b, prec);
  Rational r;
  arf_get_fmpq(r.get(), l);
  arf_clear(l);
  return r;
}

Rational upper_bound(const arb_t b, slong prec) {
  arf_t h;
  arf_init(h);
  arb_get_ubound_arf(h, b, prec);
  Rational r;
  arf_get_fmpq(r.get(), h);
  arf_clear(h);
  return r;
}

// p(x, y) = sum_j c_j(x) y^j on balls, Horner in y.
void evaluate(arb_t out, const YPoly& p, const arb_t x, const arb_t y, slong prec) {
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

int sign_of(const arb_t x) {
  if (arb_is_positive(x)) return 1;
  if (arb_is_negative(x)) return -1;
  return 0;
}

int discriminant_sign(const std::array<BoxPoly, 4>& b, const Box& box, long precision) {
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
void normalize(XPoly& p) {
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

const char* var_name(int var) { return var == var_u ? "u" : "v"; }

std::optional<Elimination> eliminate(const ZPoly& F0, const ZPoly& G0, const ZPoly& H, const char* nf, const char* ng,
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

Place place(const Rational& a, const Rational& b, const Rational& lo, const Rational& hi) {
  if (lo <= a && b <= hi) return Place::inside;
  if (b < lo || a > hi) return Place::outside;
  return Place::undecided;
}

// D^N p(lo + w t) as an integer polynomial in t (lo = A / D, w = W / D, N >= deg p). The
// eliminant and the parameterization have huge coefficients that cancel on [0, 1]; on a
// short interval, in t, the coefficients are the (scaled) derivatives and ball evaluation
// is sharp.
XPoly localize(const XPoly& p, const Rational& lo, const Rational& w, long N) {
  Integer D, A, W, t;
  fmpz_lcm(D.get(), lo.den(), w.den());
  fmpz_divexact(A.get(), D.get(), lo.den());
  fmpz_mul(A.get(), A.get(), lo.num());
  fmpz_divexact(W.get(), D.get(), w.den());
  fmpz_mul(W.get(), W.get(), w.num());
  XPoly F = p, lin, out;
  fmpz_one(t.get());
  for (long i = N; i >= 0; --i) {
    if (i <= F.degree()) fmpz_mul(F.get()->coeffs + i, F.get()->coeffs + i, t.get());
    fmpz_mul(t.get(), t.get(), D.get());
  }
  fmpz_poly_set_coeff_fmpz(lin.get(), 0, A.get());
  fmpz_poly_set_coeff_fmpz(lin.get(), 1, W.get());
  fmpz_poly_compose(out.get(), F.get(), lin.get());
  return out;
}

// One real root x0 of the eliminant E and its point (x0, y0), y0 = -s10(x0) / s11(x0),
// enclosed ever more tightly: x exactly (a rational root) or x = lo + w t with t in an
// isolating interval of the localized E, bisected with exact signs.
std::vector<const Rational*> x_sides_ptrs(const std::vector<Rational>& v) {
  std::vector<const Rational*> p;
  for (const Rational& r : v) p.push_back(&r);
  return p;
}

class RootBox {
 public:
  // x_sides: domain sides that are values of x (the coordinate is x itself), else empty.
  RootBox(const Elimination& e, const RealRoot& r, std::vector<Rational> x_sides, slong prec) : e_(e), prec_(prec) {
    root_ = r;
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
    // A few exact bisections in x, then local coordinates.
    const Rational two(2), start_width(1, 1 << 20);
    while (!root_.exact() && root_.hi - root_.lo > start_width) bisect_global(two);
    if (root_.exact()) {
      set_exact_y();
      return;
    }
    localize_here();
    update_y();
  }

  bool x_exact() const { return root_.exact(); }
  Rational x_lo() const { return root_.exact() ? root_.lo : lo_ + w_ * t_lo_; }
  Rational x_hi() const { return root_.exact() ? root_.hi : lo_ + w_ * t_hi_; }
  const Rational& y_lo() const { return y_lo_; }
  const Rational& y_hi() const { return y_hi_; }
  bool y_known() const { return y_known_; }
  const RealRoot& global_root() const { return root_; }

  // Halves the x-interval (exact sign of the localized E at the midpoint), then the y-enclosure.
  void bisect() {
    if (root_.exact()) return;
    const Rational m = (t_lo_ + t_hi_) / Rational(2);
    const int s = sign_at(E_.get(), m);
    if (s == 0) {
      root_.lo = root_.hi = lo_ + w_ * m;
      root_.sign_right_of_lo = 0;
      set_exact_y();
      return;
    }
    if (s == sign_right_) t_lo_ = m;
    else t_hi_ = m;
    if (++since_localized_ >= 48) {  // keep the local coordinates short
      root_.lo = x_lo();
      root_.hi = x_hi();
      localize_here();
    }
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
  void bisect_global(const Rational& two) {
    const Rational m = (root_.lo + root_.hi) / two;
    const int s = sign_at(e_.E.get(), m);
    if (s == 0) {
      root_.lo = root_.hi = m;
      root_.sign_right_of_lo = 0;
    } else if (s == root_.sign_right_of_lo) {
      root_.lo = m;
    } else {
      root_.hi = m;
    }
  }
  void localize_here() {
    lo_ = root_.lo;
    w_ = root_.hi - root_.lo;
    const long N = std::max(e_.s10.degree(), e_.s11.degree());
    E_ = localize(e_.E, lo_, w_, e_.E.degree());
    n_ = localize(e_.s10, lo_, w_, N);
    d_ = localize(e_.s11, lo_, w_, N);
    t_lo_ = Rational(0);
    t_hi_ = Rational(1);
    sign_right_ = root_.sign_right_of_lo;  // D^N > 0 and w > 0 keep the signs
    since_localized_ = 0;
  }
  void update_y() {
    Ball T, n, d, y;
    set_interval(T.get(), t_lo_, t_hi_, prec_);
    arb_fmpz_poly_evaluate_arb(n.get(), n_.get(), T.get(), prec_);
    arb_fmpz_poly_evaluate_arb(d.get(), d_.get(), T.get(), prec_);
    y_known_ = false;
    if (arb_contains_zero(d.get())) return;
    arb_div(y.get(), n.get(), d.get(), prec_);
    arb_neg(y.get(), y.get());
    if (!arb_is_finite(y.get())) return;
    y_lo_ = lower_bound(y.get(), prec_);
    y_hi_ = upper_bound(y.get(), prec_);
    y_known_ = true;
  }

  const Elimination& e_;
  slong prec_;
  RealRoot root_;  // global; exact, or the interval at the last localization
  Rational lo_, w_;
  XPoly E_, n_, d_;
  Rational t_lo_, t_hi_;
  int sign_right_ = 0, since_localized_ = 0;
  Rational y_lo_, y_hi_;
  bool y_known_ = true;
};

// All real roots of E: those in [-1, 1], and the inverses of the roots of x^n E(1/x) in (-1, 1)
// (Descartes on [-1, 1] twice is much faster than on a Cauchy-bound interval).
std::vector<RealRoot> all_real_roots(const XPoly& E) {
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
    // Keep 0 out of the interval (1 / x): bisect (the root is at least 1 / bound from 0).
    while (r.lo <= zero && zero <= r.hi) {
      const Rational m = (r.lo + r.hi) / two;
      const int s = sign_at(rev.get(), m);
      if (s == 0) {
        r.lo = r.hi = m;
        break;
      }
      if (s == r.sign_right_of_lo) r.lo = m;
      else r.hi = m;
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

}  // namespace

MongeCubicPolys monge_cubic_at_umbilics(const Surface& s) {
  Integer sigma(1), d;
  for (const QPoly* c : {&s.x, &s.y, &s.z}) {
    c->denominator(d.get());
    fmpz_lcm(sigma.get(), sigma.get(), d.get());
  }
  using Vec3 = std::array<ZPoly, 3>;
  const auto der = [](const Vec3& a, int var) {
    return Vec3{a[0].derivative(var), a[1].derivative(var), a[2].derivative(var)};
  };
  const auto dot = [](const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; };
  const Vec3 phi = {s.x.scaled_to_integer(sigma.get()), s.y.scaled_to_integer(sigma.get()),
                    s.z.scaled_to_integer(sigma.get())};
  const Vec3 pu = der(phi, var_u), pv = der(phi, var_v);
  const Vec3 puu = der(pu, var_u), puv = der(pu, var_v), pvv = der(pv, var_v);
  const Vec3 puuu = der(puu, var_u), puuv = der(puu, var_v), puvv = der(puv, var_v), pvvv = der(pvv, var_v);
  const Vec3 N = {pu[1] * pv[2] - pu[2] * pv[1], pu[2] * pv[0] - pu[0] * pv[2], pu[0] * pv[1] - pu[1] * pv[0]};
  const ZPoly e = dot(pu, pu), k = dot(puu, N);
  // The tangential part of the second derivatives shifts the cubic of the height over the
  // tangent plane by k |Jd|^2-terms: C(Jd) = sum <Phi_ijk, n> d^3 - 3 k sum <Phi_l, Phi_ij> d_l d_i d_j.
  MongeCubicPolys m;
  m.f0 = e * dot(puuu, N) - 3 * (k * dot(pu, puu));
  m.f1 = e * dot(puuv, N) - k * (2 * dot(pu, puv) + dot(pv, puu));
  m.f2 = e * dot(puvv, N) - k * (dot(pu, pvv) + 2 * dot(pv, puv));
  m.f3 = e * dot(pvvv, N) - 3 * (k * dot(pv, pvv));
  return m;
}

int cubic_discriminant_sign(const ZPoly& b0, const ZPoly& b1, const ZPoly& b2, const ZPoly& b3, const Box& box,
                            long precision) {
  const std::array<BoxPoly, 4> b = {BoxPoly(b0), BoxPoly(b1), BoxPoly(b2), BoxPoly(b3)};
  return discriminant_sign(b, box, precision);
}

std::pair<double, double> enclosing_doubles(const Rational& lo, const Rational& hi) {
  arf_t a;
  arf_init(a);
  arf_set_fmpq(a, lo.get(), 53, ARF_RND_FLOOR);
  const double l = arf_get_d(a, ARF_RND_FLOOR);
  arf_set_fmpq(a, hi.get(), 53, ARF_RND_CEIL);
  const double h = arf_get_d(a, ARF_RND_CEIL);
  arf_clear(a);
  return {l, h};
}

int box_sign(const ZPoly& p, const Box& box, long precision) {
  const BoxPoly b(p);
  for (slong prec = precision; prec <= 4 * precision; prec *= 4) {
    Ball x;
    b.on(x.get(), box, prec);
    if (const int s = sign_of(x.get())) return s;
  }
  return 0;
}

UmbilicSet umbilics(const Surface& surface, const UmbilicOptions& options) {
  const auto start = Clock::now();
  if (options.width.sign() <= 0) throw std::invalid_argument("umbilics: the box width must be positive");
  const auto step = [&](std::string_view name) {
    if (options.progress) options.progress(name);
  };
  step("umbilics: A - D, B, C");
  const Weingarten w = weingarten(surface);
  const ZPoly T = w.A_minus_D();
  if (T.is_zero() && w.B.is_zero() && w.C.is_zero())
    throw UmbilicError("every point is an umbilic (A - D, B and C vanish identically: a piece of a plane or sphere)");

  // Steps 1-3: the first pair and variable in generic position; then sheared coordinates
  // x = u + t v (a generic linear change separates the solutions and the points at infinity).
  step("umbilics: subresultants");
  std::optional<Elimination> elim;
  std::string why;
  const std::array<std::array<const char*, 3>, 3> names = {{{"A-D", "B", "C"}, {"A-D", "C", "B"}, {"B", "C", "A-D"}}};
  const auto try_all = [&](const ZPoly& t0, const ZPoly& b0, const ZPoly& c0, const std::vector<int>& y_vars) {
    const std::array<std::array<const ZPoly*, 3>, 3> triples = {{{&t0, &b0, &c0}, {&t0, &c0, &b0}, {&b0, &c0, &t0}}};
    for (int y_var : y_vars)
      for (std::size_t i = 0; i < triples.size() && !elim; ++i)
        elim = eliminate(*triples[i][0], *triples[i][1], *triples[i][2], names[i][0], names[i][1], names[i][2], y_var,
                         why);
  };
  try_all(T, w.B, w.C, {var_v, var_u});
  for (long t : {1L, -1L, 2L, -2L, 3L, -3L, 5L, -7L}) {
    if (elim) break;
    // F(x - t y, y): the polynomials in the sheared coordinates (x in slot u, y in slot v).
    ZPoly sub_u = ZPoly::u() - t * ZPoly::v(), sub_v = ZPoly::v();
    const auto shear = [&](const ZPoly& f) {
      ZPoly g;
      const fmpz_mpoly_struct* vals[2] = {sub_u.get(), sub_v.get()};
      fmpz_mpoly_compose_fmpz_mpoly(g.get(), f.get(), const_cast<fmpz_mpoly_struct* const*>(vals), zctx(), zctx());
      return g;
    };
    try_all(shear(T), shear(w.B), shear(w.C), {var_v});
    if (elim) {
      elim->shear = t;
      elim->method += " (in coordinates x = u " + std::string(t > 0 ? "+ " : "- ") + std::to_string(std::labs(t)) +
                      " v, y = v)";
    }
  }
  if (!elim)
    throw UmbilicError("the umbilic system A - D = B = C = 0 is not in generic position for elimination, even after "
                       "shears (" + why.substr(0, why.size() >= 2 ? why.size() - 2 : 0) + ")");
  const Elimination& e = *elim;

  UmbilicSet out;
  out.method = e.method;
  out.resultant_degree = e.resultant_degree;
  out.eliminant_degree = e.E.degree();
  out.complex_solutions = std::max<long>(0, e.E.degree());
  if (e.E.degree() < 1) {
    out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
    return out;
  }

  step("umbilics: real roots of the eliminant");
  const std::vector<RealRoot> roots = all_real_roots(e.E);
  out.real_solutions = static_cast<long>(roots.size());

  step("umbilics: certified boxes and 1-/3-ridge classification");
  const MongeCubicPolys cubic = monge_cubic_at_umbilics(surface);
  const std::array<BoxPoly, 4> cubic_box = {BoxPoly(cubic.f0), BoxPoly(cubic.f1), BoxPoly(cubic.f2),
                                            BoxPoly(cubic.f3)};
  const Domain& dom = surface.domain;
  const bool x_is_u = e.x_var == var_u;
  const long t = e.shear;
  // Working precision: enough for the coefficients of the localized parameterization.
  const slong prec =
      128 + 2 * std::max(std::labs(fmpz_poly_max_bits(e.s10.get())), std::labs(fmpz_poly_max_bits(e.s11.get())));
  // (u, v) from x and y: u = x - t y, v = y; or u = y, v = x.
  const auto box_of = [&](const RootBox& r) {
    if (!x_is_u) return Box{r.y_lo(), r.y_hi(), r.x_lo(), r.x_hi()};
    const Rational tr(t);
    Rational u0 = r.x_lo() - tr * (t > 0 ? r.y_hi() : r.y_lo()), u1 = r.x_hi() - tr * (t > 0 ? r.y_lo() : r.y_hi());
    return Box{u0, u1, r.y_lo(), r.y_hi()};
  };
  // The coordinate (u: 0, v: 1) as alpha x + beta y.
  const auto form = [&](int coord) -> std::pair<long, long> {
    if (!x_is_u) return coord == 0 ? std::make_pair(0L, 1L) : std::make_pair(1L, 0L);
    return coord == 0 ? std::make_pair(1L, -t) : std::make_pair(0L, 1L);
  };
  // The solution exactly on the side {coordinate = c}: alpha x s11 - beta s10 - c s11 has a
  // root of E in the x-interval.
  const auto on_side = [&](const RootBox& r, int coord, const Rational& c) {
    const auto [alpha, beta] = form(coord);
    XPoly lin, g, xs;
    fmpz_poly_shift_left(xs.get(), e.s11.get(), 1);
    fmpz_poly_scalar_mul_si(xs.get(), xs.get(), alpha);
    fmpz_poly_scalar_submul_fmpz(lin.get(), e.s11.get(), c.num());
    fmpz_poly_scalar_mul_fmpz(xs.get(), xs.get(), c.den());
    fmpz_poly_add(lin.get(), lin.get(), xs.get());
    XPoly bs;
    fmpz_poly_scalar_mul_si(bs.get(), e.s10.get(), beta);
    fmpz_poly_scalar_mul_fmpz(bs.get(), bs.get(), c.den());
    fmpz_poly_sub(lin.get(), lin.get(), bs.get());
    if (lin.is_zero()) return true;
    fmpz_poly_gcd(g.get(), e.E.get(), lin.get());
    return g.degree() > 0 && !real_roots(g.get(), r.x_lo(), r.x_hi()).empty();
  };
  // In sheared coordinates a box may meet other solutions' x: it holds one solution when E
  // has one root in x(box) = U + t V.
  const auto unique = [&](const Box& b) {
    if (t == 0) return true;
    const Rational tr(t);
    const Rational lo = b.u0 + tr * (t > 0 ? b.v0 : b.v1), hi = b.u1 + tr * (t > 0 ? b.v1 : b.v0);
    return real_roots(e.E.get(), lo, hi).size() == 1;
  };
  const std::array<std::array<Rational, 2>, 2> sides = {{{dom.u0, dom.u1}, {dom.v0, dom.v1}}};
  std::vector<Rational> x_sides;
  if (t == 0) x_sides = x_is_u ? std::vector<Rational>{dom.u0, dom.u1} : std::vector<Rational>{dom.v0, dom.v1};

  for (const RealRoot& r : roots) {
    RootBox x(e, r, x_sides, prec);
    std::array<Place, 2> at = {Place::undecided, Place::undecided};
    std::array<bool, 2> exact_side = {false, false};
    Box box;
    for (int round = 0;; ++round) {
      if (x.y_known()) {
        box = box_of(x);
        for (int c = 0; c < 2; ++c) {
          const Rational& a = c == 0 ? box.u0 : box.v0;
          const Rational& b = c == 0 ? box.u1 : box.v1;
          at[c] = exact_side[c] ? Place::inside : place(a, b, sides[c][0], sides[c][1]);
          if (at[c] == Place::undecided && round >= 8 && round % 8 == 0) {
            for (const Rational& sd : sides[c])
              if (a <= sd && sd <= b && on_side(x, c, sd)) exact_side[c] = true;
            if (exact_side[c]) at[c] = Place::inside;
          }
        }
        if (at[0] == Place::outside || at[1] == Place::outside) break;
        const bool small = box.u1 - box.u0 <= options.width && box.v1 - box.v0 <= options.width;
        if (at[0] == Place::inside && at[1] == Place::inside && small && unique(box)) break;
      }
      if (x.x_exact()) {
        if (x.y_known() && t == 0) break;  // a point: nothing left to refine
        if (x.y_known()) {
          if (at[0] != Place::undecided && at[1] != Place::undecided) break;
          throw std::logic_error("umbilics: undecided exact point in sheared coordinates");
        }
        throw std::logic_error("umbilics: no enclosure of v at an exact root");
      }
      x.bisect();
    }
    if (at[0] != Place::inside || at[1] != Place::inside) continue;
    ++out.in_domain;

    // Prop. 6 / Thm. 6: the sign of delta, refining the box until it is certain.
    Umbilic u;
    u.box = box;
    for (int round = 0; round < 400; ++round) {
      if (x.y_known()) {
        u.box = box_of(x);
        const int s = discriminant_sign(cubic_box, u.box, prec);
        if (s != 0) {
          u.ridges = s > 0 ? 3 : 1;
          break;
        }
      }
      if (x.x_exact()) break;
      for (int k = 0; k < 8; ++k) x.bisect();
    }
    u.u_exact = u.box.u0 == u.box.u1;
    out.umbilics.push_back(std::move(u));
  }
  std::sort(out.umbilics.begin(), out.umbilics.end(),
            [](const Umbilic& a, const Umbilic& b) { return a.box.u0 < b.box.u0; });
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

}  // namespace jetridge::polysurf
