// Exact umbilics (thesis §7.3.2): S_u = {A - D, B, C} solved by subresultants, counted
// exactly, isolated in certified boxes and classified 1-/3-ridge (Prop. 6). The method and
// its certificates are described in polysurf_umbilics.hpp.
#include <jetridge/polysurf_roots.hpp>
#include <jetridge/polysurf_umbilics.hpp>

#include "polysurf/budget.hpp"
#include "polysurf/centred_form.hpp"
#include "polysurf/elimination.hpp"
#include "polysurf/subresultants.hpp"

#include <arb.h>
#include <arb_fmpz_poly.h>

#include <algorithm>
#include <array>
#include <chrono>
#include <cstdlib>
#include <memory>
#include <optional>

namespace jetridge::polysurf {

namespace {

using namespace detail;

using Clock = std::chrono::steady_clock;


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
  // Near a point where p's large coefficients cancel the naive enclosure is far too wide.
  return centred_sign(p, box);
}

std::optional<Elimination> detail::umbilic_elimination(const ZPoly& T, const ZPoly& B, const ZPoly& C, std::string& why) {
  // x = u + t v (a generic linear change separates the solutions and the points at infinity).
  std::optional<Elimination> elim;
  const std::array<std::array<const char*, 3>, 3> names = {{{"A-D", "B", "C"}, {"A-D", "C", "B"}, {"B", "C", "A-D"}}};
  const auto try_all = [&](const ZPoly& t0, const ZPoly& b0, const ZPoly& c0, const std::vector<int>& y_vars,
                           bool reduce) {
    const std::array<std::array<const ZPoly*, 3>, 3> triples = {{{&t0, &b0, &c0}, {&t0, &c0, &b0}, {&b0, &c0, &t0}}};
    for (int y_var : y_vars)
      for (std::size_t i = 0; i < triples.size() && !elim; ++i)
        elim = eliminate(*triples[i][0], *triples[i][1], *triples[i][2], names[i][0], names[i][1], names[i][2], y_var,
                         why, reduce);
  };
  try_all(T, B, C, {var_v, var_u}, false);
  // In sheared coordinates the polynomials have equal degrees in y (their total degrees) and
  // constant leading coefficients: reduced to unequal degrees, the same common zeros.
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
    try_all(shear(T), shear(B), shear(C), {var_v}, true);
    if (elim) {
      elim->shear = t;
      elim->method += " (in coordinates x = u " + std::string(t > 0 ? "+ " : "- ") + std::to_string(std::labs(t)) +
                      " v, y = v)";
    }
  }
  return elim;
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

  // Steps 1-3: the first pair and variable in generic position; then sheared coordinates.
  step("umbilics: subresultants");
  std::string why;
  std::optional<Elimination> elim = umbilic_elimination(T, w.B, w.C, why);
  if (!elim)
    throw UmbilicError("the umbilic system A - D = B = C = 0 is not in generic position for elimination, even after "
                       "shears (" + why.substr(0, why.size() >= 2 ? why.size() - 2 : 0) + ")");
  const auto shared = std::make_shared<const Elimination>(std::move(*elim));  // kept by Umbilic::refine
  const Elimination& e = *shared;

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
  // Precision of the discriminant signs on the boxes (the boxes' ends are long rationals).
  const slong prec =
      128 + 2 * std::max(std::labs(fmpz_poly_max_bits(e.s10.get())), std::labs(fmpz_poly_max_bits(e.s11.get())));
  // (u, v) from x and y: u = x - t y, v = y; or u = y, v = x.
  const auto box_of = [x_is_u, t](const RootBox& r) {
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
    const auto xp = std::make_shared<RootBox>(e, r, x_sides);
    RootBox& x = *xp;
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
        const Rational half = options.width / Rational(2);  // then rounded outward to its grid
        const bool small = box.u1 - box.u0 <= half && box.v1 - box.v0 <= half;
        if (at[0] == Place::inside && at[1] == Place::inside && small && unique(box)) break;
      }
      if ((round & 7) == 7) poll();
      if (x.x_exact()) {
        if (x.y_known() && t == 0) break;  // a point: nothing left to refine
        if (x.y_known()) {
          if (at[0] != Place::undecided && at[1] != Place::undecided) break;
          throw std::logic_error("umbilics: undecided exact point in sheared coordinates");
        }
        throw std::logic_error("umbilics: no enclosure of v at an exact root");
      }
      x.tighten();
    }
    if (at[0] != Place::inside || at[1] != Place::inside) continue;
    ++out.in_domain;

    // Prop. 6 / Thm. 6: the sign of delta, refining the box until it is certain.
    Umbilic u;
    u.box = box;
    for (int round = 0; round < 40; ++round) {  // each a Newton step (or a halving)
      if (x.y_known()) {
        u.box = box_of(x);
        const int s = discriminant_sign(cubic_box, u.box, prec);
        if (s != 0) {
          u.ridges = s > 0 ? 3 : 1;
          break;
        }
      }
      if (x.x_exact()) break;
      x.tighten();
    }
    if (const Box r = rounded_box(u.box, grid_bits(options.width), e, x);
        place(r.u0, r.u1, dom.u0, dom.u1) == Place::inside && place(r.v0, r.v1, dom.v0, dom.v1) == Place::inside &&
        unique(r))
      u.box = r;  // short ends; the unrounded box only for a point within 2^-k of a side
    u.u_exact = u.box.u0 == u.box.u1;
    u.refine = box_refiner(shared, xp, box_of);
    out.umbilics.push_back(std::move(u));
  }
  std::sort(out.umbilics.begin(), out.umbilics.end(),
            [](const Umbilic& a, const Umbilic& b) { return a.box.u0 < b.box.u0; });
  out.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return out;
}

}  // namespace jetridge::polysurf
