// The study points (thesis §7.3.2, §7.7.3): see polysurf_study.hpp and docs/topology.md.
#include <jetridge/polysurf_study.hpp>

#include "polysurf/bivariate_solve.hpp"
#include "polysurf/budget.hpp"
#include "polysurf/elimination.hpp"
#include "polysurf/fibres.hpp"

#include <flint/fmpq_poly.h>

#include <array>
#include <chrono>
#include <memory>
#include <optional>

namespace jetridge::polysurf {

namespace {

using namespace detail;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

XPoly gcd3(const XPoly& a, const XPoly& b, const XPoly& c) { return gcd(gcd(a, b), c); }

// P(c, v) * den(c)^deg_u P, an integer polynomial in v.
XPoly on_vertical_side(const ZPoly& P, const Rational& c) {
  const YPoly y = to_ypoly(P, var_u);  // coefficients of u^j, polynomials in v
  XPoly out, t;
  const long n = y.degree();
  Integer num_pow(1), den_pow, f;
  fmpz_pow_ui(den_pow.get(), c.den(), static_cast<ulong>(std::max(n, 0L)));
  for (long j = 0; j <= n; ++j) {
    fmpz_mul(f.get(), num_pow.get(), den_pow.get());
    fmpz_poly_scalar_mul_fmpz(t.get(), y.c[static_cast<std::size_t>(j)].get(), f.get());
    fmpz_poly_add(out.get(), out.get(), t.get());
    fmpz_mul(num_pow.get(), num_pow.get(), c.num());
    if (j < n) fmpz_divexact(den_pow.get(), den_pow.get(), c.den());
  }
  return out;
}

// The square-free polynomial in v whose roots are the v-coordinates of the solutions of an
// elimination: E itself when x = v; otherwise (x = u or x = u + t v, y = v = -s10(x) / s11(x))
// Res_x(E(x), s11(x) v + s10(x)), with s10, s11 reduced modulo E first.
XPoly umbilic_fibres(const Elimination& e) {
  if (e.x_var == var_v && e.shear == 0) return e.E;
  QX E, n, d;
  fmpq_poly_set_fmpz_poly(E.get(), e.E.get());
  fmpq_poly_set_fmpz_poly(n.get(), e.s10.get());
  fmpq_poly_set_fmpz_poly(d.get(), e.s11.get());
  fmpq_poly_rem(n.get(), n.get(), E.get());
  fmpq_poly_rem(d.get(), d.get(), E.get());
  // One common denominator for both (the point is their ratio).
  Integer den;
  fmpz_lcm(den.get(), fmpq_poly_denref(n.get()), fmpq_poly_denref(d.get()));
  XPoly nn, dd;
  const auto scaled = [&](const QX& q, XPoly& out) {
    Integer f;
    fmpz_divexact(f.get(), den.get(), fmpq_poly_denref(q.get()));
    fmpq_poly_get_numerator(out.get(), q.get());
    fmpz_poly_scalar_mul_fmpz(out.get(), out.get(), f.get());
  };
  scaled(n, nn);
  scaled(d, dd);
  // As polynomials in x over Z[v]: E (constant in v) and dd(x) v + nn(x).
  YPoly F, G;
  for (slong i = 0; i <= e.E.degree(); ++i) {
    XPoly c;
    fmpz_poly_set_coeff_fmpz(c.get(), 0, e.E.get()->coeffs + i);
    F.c.push_back(std::move(c));
  }
  const slong m = std::max(nn.degree(), dd.degree());
  for (slong i = 0; i <= m; ++i) {
    XPoly c;
    if (i <= nn.degree()) fmpz_poly_set_coeff_fmpz(c.get(), 0, nn.get()->coeffs + i);
    if (i <= dd.degree()) fmpz_poly_set_coeff_fmpz(c.get(), 1, dd.get()->coeffs + i);
    G.c.push_back(std::move(c));
  }
  G.normalize();
  XPoly out;
  if (G.degree() < 1) {  // v = -nn / dd is the same at every solution
    out = G.c.empty() ? XPoly() : G.c[0];
  } else {
    const Subresultants sub = subresultants(F, G);
    out = sub.sres(0);
  }
  if (out.is_zero() || out.degree() < 1) throw std::logic_error("study points: the umbilics' fibres");
  XPoly sq;
  squarefree_part(sq.get(), out.get());
  return sq;
}

// Certifies that F and G have no common zero in [u0, u1] x [v_lo, v_hi] (a thin strip): every
// piece of a bisection of [u0, u1] has F or G certified nonzero on it (balls). False if undecided.
bool no_common_zero_in_strip(const ZPoly& F, const ZPoly& G, const Domain& dom, const Rational& v_lo,
                             const Rational& v_hi) {
  const BoxPoly bf(F), bg(G);
  slong bits = 0;
  for (const ZPoly* p : {&F, &G})
    for (long i = 0; i < p->terms(); ++i) bits = std::max<slong>(bits, static_cast<slong>(fmpz_bits(p->coeff(i))));
  const slong prec = 2 * bits + 64;
  struct Piece {
    Rational a, b;
    int depth;
  };
  std::vector<Piece> stack = {{dom.u0, dom.u1, 0}};
  const Rational two(2);
  for (long nodes = 0; !stack.empty(); ++nodes) {
    if (nodes > 20000) return false;
    const Piece q = std::move(stack.back());
    stack.pop_back();
    const Box B{q.a, q.b, v_lo, v_hi};
    Ball y;
    bf.on(y.get(), B, prec);
    if (!arb_contains_zero(y.get())) continue;
    bg.on(y.get(), B, prec);
    if (!arb_contains_zero(y.get())) continue;
    if (q.depth >= 40) return false;
    const Rational m = (q.a + q.b) / two;
    stack.push_back({m, q.b, q.depth + 1});
    stack.push_back({q.a, m, q.depth + 1});
  }
  return true;
}

// Counts and certified boxes of a system's solutions (its pieces): every real root of every
// piece's polynomial in v isolated, the intervals made pairwise disjoint (the pieces are coprime
// factors of one square-free resultant), then each point boxed: u from the parameterization
// (RootBox) or from the fibre's roots over the number field (field pieces). The isolations (two
// per polynomial: [-1, 1] and outside), the gcds of the parameterizations and the points' boxes
// are independent: `threads` share them, and the result does not depend on their number.
void fill(StudySystem& out, const Pieces& pieces, const Domain& dom, const Rational& width, const ZPoly& F,
          const ZPoly& G, const std::function<int(RootBox&, Box&)>& kind, const std::function<int(Box&)>& field_kind,
          int threads) {
  out.complex_solutions = pieces.count();
  struct VRoot {
    const XPoly* poly;
    std::size_t piece;
    bool field;
    RealRoot r;
  };
  const std::size_t np = pieces.params.size(), nf = pieces.fields.size();
  // Tasks: 2 isolations per polynomial (params, then fields), then one gcd per param piece.
  std::vector<std::vector<RealRoot>> parts(2 * (np + nf));
  std::vector<std::shared_ptr<const Elimination>> elims(np);  // kept alive by StudyPoint::refine
  run_tasks(threads, parts.size() + np, [&](std::size_t t) {
    if (t < parts.size()) {
      const std::size_t i = t / 2;
      const XPoly& E = i < np ? pieces.params[i].E : pieces.fields[i - np].f;
      parts[t] = t % 2 == 0 ? real_roots(E.get(), Rational(-1), Rational(1)) : real_roots_outside_unit(E);
      return;
    }
    const ParamPiece& p = pieces.params[t - parts.size()];
    Elimination e;
    e.x_var = var_v;
    e.y_var = var_u;
    e.E = p.E;
    // s10 and s11 share a factor (of degree 385 for (P, P_u) on the (4,4) surface) whose roots
    // sit next to some roots of E (fibres near the points at infinity): u = -s10 / s11 there is
    // a 0/0 that takes hundreds of bisections to enclose. Dividing it out (it does not vanish on
    // E's roots, as s11 does not) leaves the same u.
    const XPoly g = gcd(p.n, p.d);
    e.s10 = g.degree() > 0 ? exact_quotient(p.n, g) : p.n;
    e.s11 = g.degree() > 0 ? exact_quotient(p.d, g) : p.d;
    elims[t - parts.size()] = std::make_shared<const Elimination>(std::move(e));
  });
  std::vector<VRoot> roots;
  for (std::size_t t = 0; t < parts.size(); ++t) {
    const std::size_t i = t / 2;
    const bool field = i >= np;
    const XPoly* poly = field ? &pieces.fields[i - np].f : &pieces.params[i].E;
    for (RealRoot& r : parts[t]) roots.push_back({poly, field ? i - np : i, field, std::move(r)});
  }
  const Rational two(2);
  const auto bisect = [&](VRoot& x) {
    if (!x.r.exact()) halve_root(*x.poly, std::labs(fmpz_poly_max_bits(x.poly->get())), x.r);
  };
  for (bool changed = true; changed;) {
    changed = false;
    std::sort(roots.begin(), roots.end(), [](const VRoot& a, const VRoot& b) { return a.r.lo < b.r.lo; });
    for (std::size_t i = 0; i < roots.size(); ++i)
      for (std::size_t j = i + 1; j < roots.size() && roots[j].r.lo <= roots[i].r.hi; ++j) {
        bisect(roots[i]);
        bisect(roots[j]);
        changed = true;
      }
  }
  const Rational half = width / two;  // then rounded outward to the grid of `width`
  // What each root gives, merged in the roots' order below.
  struct Found {
    long real = 0, in_domain = 0, on_sides = 0;
    std::vector<StudyPoint> points;
  };
  std::vector<Found> found(roots.size());
  run_tasks(threads, roots.size(), [&](std::size_t ri) {
    const VRoot& vr = roots[ri];
    Found& res = found[ri];
    poll();
    if (vr.field) {
      const FieldPiece& fp = pieces.fields[vr.piece];
      const std::vector<FieldPoint> pts = field_points_on_fibre(fp, vr.r, width, dom);
      res.real += static_cast<long>(pts.size());
      for (const FieldPoint& q : pts) {
        if (place(q.box.u0, q.box.u1, dom.u0, dom.u1) != Place::inside ||
            place(q.box.v0, q.box.v1, dom.v0, dom.v1) != Place::inside)
          continue;
        ++res.in_domain;
        StudyPoint sp;
        sp.box = q.box;
        sp.kind = field_kind ? field_kind(sp.box) : 0;
        res.points.push_back(std::move(sp));
      }
      return;
    }
    ++res.real;  // u = -n(v) / d(v) is real with v
    if (place(vr.r.lo, vr.r.hi, dom.v0, dom.v1) == Place::outside) return;
    const Elimination& e = *elims[vr.piece];
    // u = -s10 / s11 == c on the root: gcd(E, s10 + c s11) has a root in the v-interval. The gcd
    // (degree-1000 polynomials) is computed once per side; the interval test is cheap.
    std::array<std::optional<XPoly>, 2> side_gcd;
    const auto u_on_side = [&](const RootBox& r, int side) {
      const Rational& c = side == 0 ? dom.u0 : dom.u1;
      if (!side_gcd[side]) {
        XPoly lin, g;
        fmpz_poly_scalar_mul_fmpz(lin.get(), e.s10.get(), c.den());
        fmpz_poly_scalar_addmul_fmpz(lin.get(), e.s11.get(), c.num());
        if (lin.is_zero()) fmpz_poly_set(g.get(), e.E.get());
        else fmpz_poly_gcd(g.get(), e.E.get(), lin.get());
        side_gcd[side] = std::move(g);
      }
      const XPoly& g = *side_gcd[side];
      return g.degree() > 0 && !real_roots(g.get(), r.x_lo(), r.x_hi()).empty();
    };
    const auto xp = std::make_shared<RootBox>(e, vr.r, std::vector<Rational>{dom.v0, dom.v1});
    RootBox& x = *xp;
    Place pu = Place::undecided, pv = Place::undecided;
    bool u_exact_side = false;
    Box box;
    for (int round = 0;; ++round) {
      if (x.y_known()) {
        box = Box{x.y_lo(), x.y_hi(), x.x_lo(), x.x_hi()};
        pv = place(box.v0, box.v1, dom.v0, dom.v1);
        pu = u_exact_side ? Place::inside : place(box.u0, box.u1, dom.u0, dom.u1);
        if (pu == Place::undecided && round >= 8 && round % 8 == 0)
          for (int side = 0; side < 2; ++side) {
            const Rational& sd = side == 0 ? dom.u0 : dom.u1;
            if (box.u0 <= sd && sd <= box.u1 && u_on_side(x, side)) u_exact_side = true;
          }
        if (u_exact_side) pu = Place::inside;
        if (pu == Place::outside || pv == Place::outside) break;
        if (pu == Place::inside && pv == Place::inside && box.u1 - box.u0 <= half && box.v1 - box.v0 <= half) break;
      }
      if (x.x_exact()) {
        if (x.y_known()) break;
        throw std::logic_error("study points: no enclosure of u at an exact root");
      }
      if (round > 20000) throw std::logic_error("study points: a box could not be decided");
      if ((round & 7) == 7) poll();
      // u = -s10 / s11 still unknown: s10 and s11 nearly vanish together here (a cluster of their
      // roots next to this root of E, near a fibre with a point at infinity). Deciding it needs
      // the v-interval far below the cluster's size; first try to show that no common zero of
      // (F, G) lies over [u0, u1] in this thin strip, so the point is outside D.
      if (!x.y_known() && round > 0 && round % 48 == 0 && no_common_zero_in_strip(F, G, dom, x.x_lo(), x.x_hi())) {
        pu = Place::outside;
        break;
      }
      x.tighten();
    }
    if (pu != Place::inside || pv != Place::inside) return;
    if (u_exact_side || (box.u0 == box.u1 && (box.u0 == dom.u0 || box.u0 == dom.u1))) {
      // On a side u = u0, u1 of D: a border point of S_b (the thesis's D is open).
      ++res.on_sides;
      return;
    }
    ++res.in_domain;
    StudyPoint sp;
    sp.box = box;
    sp.kind = kind ? kind(x, sp.box) : 0;
    if (const Box r = rounded_box(sp.box, grid_bits(width), e, x);
        place(r.u0, r.u1, dom.u0, dom.u1) == Place::inside && place(r.v0, r.v1, dom.v0, dom.v1) == Place::inside)
      sp.box = r;  // short ends; the unrounded box only for a point within 2^-k of a side
    sp.refine = box_refiner(elims[vr.piece], xp, [](const RootBox& r) { return Box{r.y_lo(), r.y_hi(), r.x_lo(), r.x_hi()}; });
    res.points.push_back(std::move(sp));
  });
  for (Found& f : found) {
    out.real_solutions += f.real;
    out.in_domain += f.in_domain;
    out.on_sides += f.on_sides;
    for (StudyPoint& p : f.points) out.points.push_back(std::move(p));
  }
  std::sort(out.points.begin(), out.points.end(),
            [](const StudyPoint& a, const StudyPoint& b) { return a.box.v0 < b.box.v0; });
}

// A certified sign of p on the solution's box, refining the box (0 if never decided).
int refine_sign(const ZPoly& p, RootBox& x, Box& box) {
  for (int round = 0; round < 40; ++round) {  // each a Newton step (or a halving)
    if (x.y_known()) {
      box = Box{x.y_lo(), x.y_hi(), x.x_lo(), x.x_hi()};
      if (const int s = box_sign(p, box)) return s;
    }
    if (x.x_exact()) return 0;
    x.tighten();
  }
  return 0;
}

void study_points_into(const Surface& surface, const StudyOptions& options, StudyPoints& out, Budget& budget) {
  const auto step = [&](std::string_view name) { budget.step(name); };
  const auto check_deadline = [&](const char*) { budget.poll(); };
  const Domain& dom = surface.domain;
  // A system that vanishes on a whole fibre outside [v0, v1] (a line of P along a fibre beyond
  // D, e.g. where the parameterization folds) is solved on the other fibres only.
  const std::pair<Rational, Rational> v_range{dom.v0, dom.v1};
  const auto outside_note = [](const XPoly& f) -> std::string {
    if (f.is_zero()) return "";
    char* text = fmpz_poly_get_str_pretty(f.get(), "v");
    const std::string t(text);
    flint_free(text);
    return "; the system vanishes on the whole fibres " + t + " = 0 (none in D; not counted)";
  };
  auto t = Clock::now();
  step("ridge curve: P, a, b, a', b'");
  ComputeOptions co;
  co.check = SelfCheck::modular;
  const RidgeCurve r = ridge_curve(surface, co);
  out.ridge_seconds = since(t);

  // S_u: the umbilics module (counts, boxes, 1-/3-ridge), and the same solutions in the
  // study fibres (u eliminated) for the localizations below.
  t = Clock::now();
  step("S_u: umbilics");
  UmbilicOptions uo;
  uo.width = options.width;
  const UmbilicSet us = umbilics(surface, uo);
  const ZPoly T = r.w.A_minus_D();
  std::optional<Elimination> eu;
  std::string why;
  const std::array<std::array<const ZPoly*, 3>, 3> triples = {{{&T, &r.w.B, &r.w.C}, {&T, &r.w.C, &r.w.B},
                                                              {&r.w.B, &r.w.C, &T}}};
  const std::array<std::array<const char*, 3>, 3> names = {{{"A-D", "B", "C"}, {"A-D", "C", "B"}, {"B", "C", "A-D"}}};
  for (std::size_t i = 0; i < triples.size() && !eu; ++i)
    eu = eliminate(*triples[i][0], *triples[i][1], *triples[i][2], names[i][0], names[i][1], names[i][2], var_u, why);
  Pieces su;  // S_u for the localizations below
  std::string su_fibres;
  if (eu) {
    if (eu->E.degree() != us.complex_solutions)
      throw std::logic_error("study points: the umbilics in the study fibres disagree with the umbilics module");
    su.params.push_back({eu->E, eu->s10, eu->s11});
    su_fibres = eu->method;
  } else {
    // No pair is generic in u (equal degrees, shared roots at infinity, or several umbilics on
    // one fibre v = const): the umbilics' own elimination (v eliminated, or sheared) gives their
    // fibres instead, the square-free B_u(v) whose roots are the umbilics' v; the localizations
    // then remove exactly the points of S_p and S_c where A - D, B, C vanish on those fibres.
    std::string why2;
    const std::optional<Elimination> e = umbilic_elimination(T, r.w.B, r.w.C, why2);
    if (!e) throw StudyError("S_u in the study fibres: " + why + why2);
    su.fields.push_back({umbilic_fibres(*e), {}});
    su_fibres = "their fibres v = const from " + e->method;
  }
  out.S_u.complex_solutions = out.S_u.complex_before_localization = us.complex_solutions;
  out.S_u.real_solutions = us.real_solutions;
  out.S_u.in_domain = us.in_domain;
  for (const Umbilic& u : us.umbilics) out.S_u.points.push_back({u.box, u.ridges, u.refine});
  std::sort(out.S_u.points.begin(), out.S_u.points.end(),
            [](const StudyPoint& a, const StudyPoint& b) { return a.box.v0 < b.box.v0; });
  out.S_u.method = us.method + "; in the study fibres: " + su_fibres;
  out.S_u.seconds = since(t);
  out.S_u.computed = true;

  // S_p: pairs (a, a'), (a, b), (a, b'). On a fibre where (a, a') has one common point, the
  // others are imposed by coincidence with their own single points (or exactly on their special
  // fibres); the fibres special for (a, a') are solved in number fields. Minus the umbilics.
  const std::vector<const ZPoly*> umb_polys = {&T, &r.w.B, &r.w.C};
  const std::vector<const ZPoly*> purple_polys = {&r.a, &r.ap, &r.b, &r.bp};
  Pieces sp;
  {
    t = Clock::now();
    check_deadline("S_p");
    // The hub h paired with each of the other three; when a pair of one hub is unusable (a
    // common factor: the ridge curves of a symmetric surface share a component), the next hub.
    const std::array<const char*, 4> pnames = {"a", "a'", "b", "b'"};
    const std::array<const ZPoly*, 4> pp = {&r.a, &r.ap, &r.b, &r.bp};
    const std::array<std::array<int, 4>, 4> hubs = {{{0, 1, 2, 3}, {1, 3, 0, 2}, {2, 3, 0, 1}, {3, 2, 0, 1}}};
    std::optional<PairFibres> X, Y, Z;
    std::string pair_names, failures;
    for (const auto& h : hubs) {
      const auto pair = [&](int k) {
        const std::string name = std::string("(") + pnames[h[0]] + ", " + pnames[h[k]] + ")";
        step("S_p: subresultants of " + name);
        return decompose_pair(*pp[h[0]], *pp[h[k]], name, 1, options.threads);
      };
      try {
        X = pair(1);
        Y = pair(2);
        Z = pair(3);
        pair_names = X->name + ", " + Y->name + ", " + Z->name;
        break;
      } catch (const StudyError& e) {
        failures += std::string(e.what()) + "; ";
        X.reset();
      }
    }
    if (!X) throw StudyError("S_p: no pairs of a, a', b, b' usable: " + failures.substr(0, failures.size() - 2));
    check_deadline("S_p");
    step("S_p: gcds and special fibres");
    for (const ParamPiece& x : X->singles) {
      step("S_p: impose " + Y->name);
      ParamPiece p0 = impose(x, *Y, purple_polys);
      step("S_p: impose " + Z->name);
      ParamPiece p = impose(p0, *Z, purple_polys);
      step("S_p: imposed");
      if (p.E.degree() > 0) sp.params.push_back(std::move(p));
    }
    const XPoly B = gcd3(X->special, Y->Rs, Z->Rs);
    step("S_p: solve on fibres " + std::to_string(B.degree()));
    XPoly sp_outside;  // curve components of the system along fibres outside D (left out)
    sp.fields = solve_on_fibres(B, purple_polys, 400, &v_range, &sp_outside);
    step("S_p: remove umbilics");
    out.S_p.complex_before_localization = sp.count();
    remove_points(sp, su, umb_polys);
    long field_fibres = 0;
    for (const FieldPiece& f : sp.fields) field_fibres += f.f.degree();
    out.S_p.method = "u eliminated from " + pair_names + " by modular subresultants; common points by gcds in v; " +
                     std::to_string(B.degree()) + " special fibres of " + X->name + " solved in number fields (" +
                     std::to_string(field_fibres) + " hold solutions); umbilics removed by gcds" +
                     outside_note(sp_outside);
    step("S_p: real roots and boxes");
    const ZPoly Puu = r.P.du().du(), Puv = r.P.du().dv(), Pvv = r.P.dv().dv();
    const ZPoly deltaP2 = Puv * Puv - Puu * Pvv;
    fill(out.S_p, sp, dom, options.width, r.a, r.ap, [&](RootBox& x, Box& b) { return refine_sign(deltaP2, x, b); },
         [&](Box& b) { return box_sign(deltaP2, b); }, options.threads);
    out.S_p.seconds = since(t);
    out.S_p.computed = true;
  }

  // S_c: pair (P, P_u) (fibres R_1, and R_2 where the fibre gcd is a square: the umbilics),
  // special fibres in number fields; minus the umbilics and V(a, b, a', b').
  if (options.critical) {
    t = Clock::now();
    check_deadline("S_c");
    step("S_c: subresultants of (P, P_u)");
    const ZPoly Pu = r.P.du();
    const PairFibres C = decompose_pair(r.P, Pu, "(P, P_u)", 2, options.threads);
    check_deadline("S_c");
    step("S_c: gcds and special fibres");
    Pieces sc;
    sc.params = C.singles;
    XPoly sc_outside;
    sc.fields = solve_on_fibres(C.special, {&r.P, &Pu}, 400, &v_range, &sc_outside);
    out.S_c.complex_before_localization = sc.count();
    remove_points(sc, su, umb_polys);
    remove_points(sc, sp, purple_polys);
    out.S_c.method = "u eliminated from (P, P_u) by modular subresultants (fibres R_1, R_2), " +
                     std::to_string(C.special.degree()) +
                     " special fibres solved in number fields; umbilics and V(a, b, a', b') removed by gcds" +
                     outside_note(sc_outside);
    step("S_c: real roots and boxes");
    // §7.3.1: the real singular points of P are the umbilics and purple points only, so P_v != 0
    // at every other solution of (P, P_u): its sign is each critical point's kind (0: not generic).
    const ZPoly Pv = r.P.dv();
    fill(out.S_c, sc, dom, options.width, r.P, Pu, [&](RootBox& x, Box& b) { return refine_sign(Pv, x, b); },
         [&](Box& b) { return box_sign(Pv, b); }, options.threads);
    out.S_c.seconds = since(t);
    out.S_c.computed = true;
  }

  // S_b: P on the sides u = u0 and u = u1.
  t = Clock::now();
  step("S_b: border points");
  for (int side = 0; side < 2; ++side) {
    const Rational& c = side == 0 ? dom.u0 : dom.u1;
    const XPoly f = on_vertical_side(r.P, c);
    if (f.is_zero()) throw StudyError("S_b: P vanishes on the whole side u = " + c.str());
    XPoly g;
    squarefree_part(g.get(), f.get());
    if (g.degree() < 1) continue;
    out.S_b.complex_solutions += g.degree();
    out.S_b.real_solutions += static_cast<long>(all_real_roots(g).size());
    for (RealRoot root : real_roots(g.get(), dom.v0, dom.v1)) {
      if (!root.exact()) refine_root(g.get(), root, options.width);
      ++out.S_b.in_domain;
      out.S_b.points.push_back({Box{c, c, root.lo, root.hi}, side});
    }
  }
  std::sort(out.S_b.points.begin(), out.S_b.points.end(),
            [](const StudyPoint& a, const StudyPoint& b) { return a.box.v0 < b.box.v0; });
  out.S_b.method = "square-free part of P(u0, v) and P(u1, v), Descartes";
  out.S_b.seconds = since(t);
  out.S_b.computed = true;
}

}  // namespace

StudyPoints study_points(const Surface& surface, const StudyOptions& options) {
  if (options.width.sign() <= 0) throw std::invalid_argument("study points: the box width must be positive");
  install_throwing_allocators();
  StudyPoints out;
  Budget budget(options.deadline, options.memory_bytes, options.progress);
  const BudgetScope scope(&budget);
  try {
    study_points_into(surface, options, out, budget);
  } catch (const LimitReached& e) {
    out.stopped = e.what();
    out.stopped_stage = e.stage;
    out.stopped_by_memory = e.memory;
  }
  return out;
}

}  // namespace jetridge::polysurf
