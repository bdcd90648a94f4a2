// The study points (thesis §7.3.2, §7.7.3): see polysurf_study.hpp and docs/topology.md.
#include <jetridge/polysurf_study.hpp>

#include "polysurf/bivariate_solve.hpp"
#include "polysurf/elimination.hpp"

#include <flint/fmpq_poly.h>

#include <chrono>
#include <memory>

namespace jetridge::polysurf {

namespace {

using namespace detail;
using Clock = std::chrono::steady_clock;

double since(Clock::time_point t) { return std::chrono::duration<double>(Clock::now() - t).count(); }

// One pair (F, G) with u eliminated: on the roots of Phi = R* / gcd(R*, s11) exactly one common
// point, u = -s10(v) / s11(v); Gamma = gcd(R*, s11 L) holds the other fibres (L = gcd of the
// leading coefficients in u: where both vanish the subresultants do not specialize).
struct Pair {
  std::string name;
  XPoly Rs, s10, s11, Gamma, Phi;
};

Pair solve_pair(const ZPoly& F0, const ZPoly& G0, const std::string& name, int threads) {
  YPoly F = to_ypoly(F0, var_u), G = to_ypoly(G0, var_u);
  if (F.degree() < G.degree()) std::swap(F, G);
  if (F.degree() == G.degree() || G.degree() < 1)
    throw StudyError("pair " + name + ": degrees in u " + std::to_string(F.degree()) + ", " +
                     std::to_string(G.degree()) + " (need distinct, >= 1)");
  // Where both leading coefficients vanish the subresultants say nothing: such fibres join Gamma.
  const XPoly L = gcd(F.lead(), G.lead());
  std::vector<YPoly> S;
  try {
    S = modular_subresultants(F, G, 1, nullptr, threads);
  } catch (const NotNormal& e) {
    throw StudyError("pair " + name + ": " + e.what() + " (not handled yet)");
  }
  Pair p;
  p.name = name;
  if (S[0].is_zero()) throw StudyError("pair " + name + ": a common factor (not zero-dimensional)");
  squarefree_part(p.Rs.get(), S[0].c[0].get());
  if (S[1].degree() < 1) throw StudyError("pair " + name + ": no first subresultant");
  p.s10 = S[1].c[0];
  p.s11 = S[1].c[1];
  XPoly bad;
  fmpz_poly_mul(bad.get(), p.s11.get(), L.get());
  p.Gamma = gcd(p.Rs, bad);
  p.Phi = exact_quotient(p.Rs, p.Gamma);
  make_primitive(p.Phi);
  return p;
}

// s10 t11 - t10 s11: zero at v0 (a root of both Phi) iff the two pairs' points coincide.
XPoly cross(const XPoly& s10, const XPoly& s11, const XPoly& t10, const XPoly& t11) {
  XPoly a, b;
  fmpz_poly_mul(a.get(), s10.get(), t11.get());
  fmpz_poly_mul(b.get(), t10.get(), s11.get());
  fmpz_poly_sub(a.get(), a.get(), b.get());
  return a;
}

XPoly gcd3(const XPoly& a, const XPoly& b, const XPoly& c) { return gcd(gcd(a, b), c); }

// RAII fmpq_poly.
struct QX {
  fmpq_poly_t p;
  QX() { fmpq_poly_init(p); }
  ~QX() { fmpq_poly_clear(p); }
  QX(const QX&) = delete;
  QX& operator=(const QX&) = delete;
};

// The roots v0 of the square-free B (coprime to s11) at which the polynomials vanish at the
// point (u, v) = (-s10(v0) / s11(v0), v0): exact arithmetic in Q[v] / B (B of small degree).
XPoly vanishing_at_point(const XPoly& B, const XPoly& s10, const XPoly& s11, const std::vector<const ZPoly*>& polys) {
  QX b, n, d, g, sinv, t, rho, acc, c;
  fmpq_poly_set_fmpz_poly(b.p, B.get());
  fmpq_poly_set_fmpz_poly(n.p, s10.get());
  fmpq_poly_rem(n.p, n.p, b.p);
  fmpq_poly_set_fmpz_poly(d.p, s11.get());
  fmpq_poly_rem(d.p, d.p, b.p);
  fmpq_poly_xgcd(g.p, sinv.p, t.p, d.p, b.p);  // sinv d = 1 mod B
  if (fmpq_poly_degree(g.p) != 0) throw std::logic_error("study points: s11 not invertible on the fibres");
  fmpq_poly_mul(rho.p, n.p, sinv.p);
  fmpq_poly_neg(rho.p, rho.p);
  fmpq_poly_rem(rho.p, rho.p, b.p);
  XPoly out = B;
  for (const ZPoly* h : polys) {
    const YPoly y = to_ypoly(*h, var_u);
    fmpq_poly_zero(acc.p);
    for (std::size_t j = y.c.size(); j-- > 0;) {
      fmpq_poly_mul(acc.p, acc.p, rho.p);
      fmpq_poly_set_fmpz_poly(c.p, y.c[j].get());
      fmpq_poly_add(acc.p, acc.p, c.p);
      fmpq_poly_rem(acc.p, acc.p, b.p);
    }
    XPoly num;
    fmpq_poly_get_numerator(num.get(), acc.p);
    if (!num.is_zero()) out = gcd(out, num);
  }
  make_primitive(out);
  return out;
}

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

// Counts and certified boxes of the solutions {E(v) = 0, u = -s10(v) / s11(v)}.
void fill(StudySystem& out, const Elimination& e0, const Domain& dom, const Rational& width,
          const std::function<int(RootBox&, Box&)>& kind) {
  const auto shared = std::make_shared<const Elimination>(e0);  // kept by StudyPoint::refine
  const Elimination& e = *shared;
  out.complex_solutions = std::max<long>(0, e.E.degree());
  if (e.E.degree() < 1) return;
  const std::vector<RealRoot> roots = all_real_roots(e.E);
  out.real_solutions = static_cast<long>(roots.size());
  const slong prec =
      128 + 2 * std::max(std::labs(fmpz_poly_max_bits(e.s10.get())), std::labs(fmpz_poly_max_bits(e.s11.get())));
  // u = -s10 / s11 == c on the root: gcd(E, s10 + c s11) has a root in the v-interval.
  const auto u_on_side = [&](const RootBox& r, const Rational& c) {
    XPoly lin, g;
    fmpz_poly_scalar_mul_fmpz(lin.get(), e.s10.get(), c.den());
    fmpz_poly_scalar_addmul_fmpz(lin.get(), e.s11.get(), c.num());
    if (lin.is_zero()) return true;
    fmpz_poly_gcd(g.get(), e.E.get(), lin.get());
    return g.degree() > 0 && !real_roots(g.get(), r.x_lo(), r.x_hi()).empty();
  };
  for (const RealRoot& root : roots) {
    const auto xp = std::make_shared<RootBox>(e, root, std::vector<Rational>{dom.v0, dom.v1}, prec);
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
          for (const Rational& sd : {dom.u0, dom.u1})
            if (box.u0 <= sd && sd <= box.u1 && u_on_side(x, sd)) u_exact_side = true;
        if (u_exact_side) pu = Place::inside;
        if (pu == Place::outside || pv == Place::outside) break;
        if (pu == Place::inside && pv == Place::inside && box.u1 - box.u0 <= width && box.v1 - box.v0 <= width) break;
      }
      if (x.x_exact()) {
        if (x.y_known()) break;
        throw std::logic_error("study points: no enclosure of u at an exact root");
      }
      if (round > 20000) throw std::logic_error("study points: a box could not be decided");
      x.bisect();
    }
    if (pu != Place::inside || pv != Place::inside) continue;
    ++out.in_domain;
    StudyPoint sp;
    sp.box = box;
    sp.kind = kind ? kind(x, sp.box) : 0;
    sp.refine = box_refiner(shared, xp, [](const RootBox& r) { return Box{r.y_lo(), r.y_hi(), r.x_lo(), r.x_hi()}; });
    out.points.push_back(std::move(sp));
  }
  std::sort(out.points.begin(), out.points.end(),
            [](const StudyPoint& a, const StudyPoint& b) { return a.box.v0 < b.box.v0; });
}

// A certified sign of p on the solution's box, refining the box (0 if never decided).
int refine_sign(const ZPoly& p, RootBox& x, Box& box) {
  for (int round = 0; round < 200; ++round) {
    if (x.y_known()) {
      box = Box{x.y_lo(), x.y_hi(), x.x_lo(), x.x_hi()};
      if (const int s = box_sign(p, box)) return s;
    }
    if (x.x_exact()) return 0;
    for (int k = 0; k < 8; ++k) x.bisect();
  }
  return 0;
}

Elimination as_elimination(const XPoly& E, const Pair& p, const std::string& method) {
  Elimination e;
  e.x_var = var_v;
  e.y_var = var_u;
  e.E = E;
  make_primitive(e.E);
  e.s10 = p.s10;
  e.s11 = p.s11;
  e.method = method;
  return e;
}

}  // namespace

StudyPoints study_points(const Surface& surface, const StudyOptions& options) {
  if (options.width.sign() <= 0) throw std::invalid_argument("study points: the box width must be positive");
  const auto step = [&](std::string_view name) {
    if (options.progress) options.progress(name);
  };
  StudyPoints out;
  const Domain& dom = surface.domain;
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
  if (!eu) throw StudyError("S_u in the study fibres (u eliminated): " + why);
  if (eu->E.degree() != us.complex_solutions)
    throw std::logic_error("study points: the umbilics in the study fibres disagree with the umbilics module");
  out.S_u.complex_solutions = us.complex_solutions;
  out.S_u.real_solutions = us.real_solutions;
  out.S_u.in_domain = us.in_domain;
  for (const Umbilic& u : us.umbilics) out.S_u.points.push_back({u.box, u.ridges, u.refine});
  std::sort(out.S_u.points.begin(), out.S_u.points.end(),
            [](const StudyPoint& a, const StudyPoint& b) { return a.box.v0 < b.box.v0; });
  out.S_u.method = us.method + "; in the study fibres: " + eu->method;
  out.S_u.seconds = since(t);
  out.S_u.computed = true;

  // S_p: pairs (a, a'), (a, b), (a, b'); their common points on fibres good for all three,
  // minus the umbilics.
  t = Clock::now();
  step("S_p: subresultants of (a, a')");
  const Pair X = solve_pair(r.a, r.ap, "(a, a')", options.threads);
  step("S_p: subresultants of (a, b)");
  const Pair Y = solve_pair(r.a, r.b, "(a, b)", options.threads);
  step("S_p: subresultants of (a, b')");
  const Pair Z = solve_pair(r.a, r.bp, "(a, b')", options.threads);
  step("S_p: gcds");
  // Fibres of possible solutions (roots of every R*) that are bad for some pair: solved on the
  // point of a pair good there, exactly modulo their (small) polynomial.
  const XPoly all = gcd3(X.Rs, Y.Rs, Z.Rs);
  XPoly Bfib(all);
  {
    XPoly good = all;
    for (const Pair* p : {&X, &Y, &Z}) good = exact_quotient(good, gcd(good, p->Gamma));
    Bfib = exact_quotient(all, good);
    make_primitive(Bfib);
  }
  std::vector<std::pair<XPoly, const Pair*>> extra;  // (factor of solutions' v, the pair giving u)
  if (Bfib.degree() > 0) {
    const Pair* base = nullptr;
    for (const Pair* p : {&X, &Y, &Z})
      if (!base && gcd(Bfib, p->Gamma).degree() == 0) base = p;
    if (!base)
      throw StudyError("S_p: " + std::to_string(Bfib.degree()) +
                       " fibres of possible solutions hold several common points of every pair (not handled yet)");
    step("S_p: " + std::to_string(Bfib.degree()) + " special fibres, on the points of " + base->name);
    XPoly sol = vanishing_at_point(Bfib, base->s10, base->s11, {&r.a, &r.ap, &r.b, &r.bp});
    if (sol.degree() > 0) extra.emplace_back(std::move(sol), base);
  }
  XPoly W = gcd3(X.Phi, Y.Phi, Z.Phi);
  W = gcd(W, cross(X.s10, X.s11, Y.s10, Y.s11));
  W = gcd(W, cross(X.s10, X.s11, Z.s10, Z.s11));
  std::vector<std::pair<XPoly, const Pair*>> parts = {{W, &X}};
  for (auto& e : extra) parts.push_back(std::move(e));
  // The umbilics among them: same v and same u (both parameterizations are unique there).
  std::vector<Elimination> purple;
  for (const auto& [V, pair] : parts) {
    const XPoly U = gcd3(V, eu->E, cross(pair->s10, pair->s11, eu->s10, eu->s11));
    const XPoly Ep = exact_quotient(V, U);
    if (Ep.degree() > 0)
      purple.push_back(as_elimination(Ep, *pair, "u eliminated from (a, a'), (a, b), (a, b') by modular subresultants; "
                                                 "common points by gcds in v; umbilics removed by gcd"));
  }
  out.S_p.method = "u eliminated from (a, a'), (a, b), (a, b') by modular subresultants; common points by gcds in v (" +
                   std::to_string(Bfib.degree()) + " special fibres exactly modulo their polynomial); umbilics removed by gcd";
  step("S_p: real roots and boxes");
  const ZPoly Puu = r.P.du().du(), Puv = r.P.du().dv(), Pvv = r.P.dv().dv();
  const ZPoly deltaP2 = Puv * Puv - Puu * Pvv;
  for (const Elimination& ep : purple) {
    StudySystem part;
    fill(part, ep, dom, options.width, [&](RootBox& x, Box& b) { return refine_sign(deltaP2, x, b); });
    out.S_p.complex_solutions += part.complex_solutions;
    out.S_p.real_solutions += part.real_solutions;
    out.S_p.in_domain += part.in_domain;
    for (StudyPoint& q : part.points) out.S_p.points.push_back(std::move(q));
  }
  std::sort(out.S_p.points.begin(), out.S_p.points.end(),
            [](const StudyPoint& a, const StudyPoint& b) { return a.box.v0 < b.box.v0; });
  out.S_p.seconds = since(t);
  out.S_p.computed = true;

  // S_c: pair (P, P_u), minus the umbilics and the purple points.
  if (options.critical) {
    t = Clock::now();
    step("S_c: subresultants of (P, P_u)");
    const Pair C = solve_pair(r.P, r.P.du(), "(P, P_u)", options.threads);
    step("S_c: gcds");
    // Fibres with several common points of (P, P_u): not handled yet unless none.
    if (C.Gamma.degree() > 0)
      throw StudyError("S_c: " + std::to_string(C.Gamma.degree()) +
                       " fibres v = v0 hold several common points of (P, P_u) (umbilics are double roots of the "
                       "fibre gcd); not handled yet");
    const XPoly Uc = gcd3(C.Phi, eu->E, cross(C.s10, C.s11, eu->s10, eu->s11));
    const XPoly rest = exact_quotient(C.Phi, Uc);
    XPoly crit = rest;
    for (const Elimination& ep : purple) {
      const XPoly Pc = gcd3(crit, ep.E, cross(C.s10, C.s11, ep.s10, ep.s11));
      crit = exact_quotient(crit, Pc);
    }
    const Elimination ec = as_elimination(crit, C,
                                          "u eliminated from (P, P_u) by modular subresultants; umbilics and purple "
                                          "points removed by gcds");
    out.S_c.method = ec.method;
    step("S_c: real roots and boxes");
    fill(out.S_c, ec, dom, options.width, nullptr);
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
  return out;
}

}  // namespace jetridge::polysurf
