// Fibre decomposition of bivariate systems (see fibres.hpp).
#include "polysurf/fibres.hpp"

#include <jetridge/polysurf_roots.hpp>
#include <jetridge/polysurf_study.hpp>

#include "polysurf/ball.hpp"
#include "polysurf/budget.hpp"
#include "polysurf/elimination.hpp"

#include <acb_poly.h>
#include <cstdio>
#include <arb_fmpz_poly.h>
#include <flint/fmpz_poly_factor.h>

namespace jetridge::polysurf::detail {

namespace {

XPoly gcd3(const XPoly& a, const XPoly& b, const XPoly& c) { return gcd(gcd(a, b), c); }

XPoly mul(const XPoly& a, const XPoly& b) {
  XPoly r;
  fmpz_poly_mul(r.get(), a.get(), b.get());
  return r;
}

XPoly one() {
  XPoly r;
  fmpz_poly_set_ui(r.get(), 1);
  return r;
}

// K = Q[v] / (f), f irreducible of degree n with leading coefficient c, represented as
// Z[w] / (fw) with w = c v and fw(w) = c^(n-1) f(w / c) monic: reductions are exact divisions by a
// monic polynomial (no rationals), and the Euclidean algorithm in K[u] runs on pseudo-remainders
// with integer contents removed (no inverses in K, whose sizes would multiply at each step).
struct NumberField {
  XPoly fw;
  Integer c;
  long n = 0;
  explicit NumberField(const XPoly& f) {
    n = f.degree();
    fmpz_set(c.get(), fmpz_poly_lead(f.get()));
    Integer pw(1);
    for (long i = n; i >= 0; --i) {  // coefficient i of fw: f_i c^(n-1-i), i < n; 1 at n
      if (i == n) {
        fmpz_poly_set_coeff_ui(fw.get(), n, 1);
        continue;
      }
      Integer t;
      fmpz_mul(t.get(), f.get()->coeffs + i, pw.get());
      fmpz_poly_set_coeff_fmpz(fw.get(), i, t.get());
      fmpz_mul(pw.get(), pw.get(), c.get());
    }
  }
  void reduce(XPoly& a) const {
    if (a.degree() >= n) fmpz_poly_rem(a.get(), a.get(), fw.get());
  }
  XPoly mul(const XPoly& a, const XPoly& b) const {
    XPoly r;
    fmpz_poly_mul(r.get(), a.get(), b.get());
    reduce(r);
    return r;
  }
  // c^D p(w / c) for a polynomial p in v of degree <= D.
  XPoly from_v(const XPoly& p, long D) const {
    XPoly r;
    Integer pw;
    fmpz_pow_ui(pw.get(), c.get(), static_cast<ulong>(D));
    for (long i = 0; i <= p.degree(); ++i) {
      Integer t;
      fmpz_mul(t.get(), p.get()->coeffs + i, pw.get());
      fmpz_poly_set_coeff_fmpz(r.get(), i, t.get());
      if (i < D) fmpz_divexact(pw.get(), pw.get(), c.get());
    }
    reduce(r);
    return r;
  }
};

// Polynomials in u over K, coefficient i of u^i, no zero leading coefficient (empty: zero).
// Defined up to a nonzero factor of K (only their roots matter).
using KPoly = std::vector<XPoly>;

void trim(KPoly& a) {
  while (!a.empty() && a.back().is_zero()) a.pop_back();
}

void primitive(KPoly& a) {
  Integer g;
  for (const XPoly& x : a) {
    Integer cx;
    fmpz_poly_content(cx.get(), x.get());
    fmpz_gcd(g.get(), g.get(), cx.get());
  }
  if (fmpz_is_zero(g.get()) || fmpz_is_one(g.get())) return;
  for (XPoly& x : a) fmpz_poly_scalar_divexact_fmpz(x.get(), x.get(), g.get());
}

KPoly to_kpoly(const ZPoly& p, const NumberField& K) {
  const YPoly y = to_ypoly(p, var_u);
  long D = 0;
  for (const XPoly& c : y.c) D = std::max(D, c.degree());
  KPoly out;
  for (const XPoly& c : y.c) out.push_back(K.from_v(c, D));
  trim(out);
  primitive(out);
  return out;
}

// lc(B)^(deg A - deg B + 1) A mod B (B nonzero), its content removed; the quotient too if asked.
KPoly prem(KPoly A, const KPoly& B, const NumberField& K, KPoly* quotient = nullptr) {
  const long db = static_cast<long>(B.size()) - 1, da = static_cast<long>(A.size()) - 1;
  const XPoly& lb = B.back();
  if (quotient) quotient->assign(static_cast<std::size_t>(std::max(da - db + 1, 0L)), XPoly());
  for (long k = da; k >= db; --k) {
    poll();
    const XPoly t = A[static_cast<std::size_t>(k)];
    for (XPoly& x : A) x = K.mul(x, lb);
    if (quotient) {
      for (XPoly& q : *quotient) q = K.mul(q, lb);
      (*quotient)[static_cast<std::size_t>(k - db)] = t;
    }
    if (t.is_zero()) continue;
    for (long j = 0; j <= db; ++j) {
      const XPoly m = K.mul(t, B[static_cast<std::size_t>(j)]);
      fmpz_poly_sub(A[static_cast<std::size_t>(k - db + j)].get(), A[static_cast<std::size_t>(k - db + j)].get(), m.get());
    }
  }
  A.resize(static_cast<std::size_t>(std::max(std::min(da + 1, db), 0L)));
  trim(A);
  primitive(A);
  return A;
}

// A gcd in K[u] (up to a factor of K; zero if both are zero), by subresultants over Z[w]
// (sizes stay polynomial, unlike a remainder sequence over K): with leading coefficients nonzero
// in K, the gcd at w = alpha is S_k for the least k whose principal coefficient is nonzero mod fw.
KPoly kgcd(KPoly A, KPoly B, const NumberField& K) {
  if (A.size() < B.size()) std::swap(A, B);
  if (B.empty()) {
    primitive(A);
    return A;
  }
  if (B.size() == 1) return B;  // a nonzero constant
  if (A.size() == B.size()) {   // A <- lc(B) A - lc(A) B: one degree less, same gcd
    const XPoly la = A.back(), lb = B.back();
    for (std::size_t j = 0; j < A.size(); ++j) {
      XPoly t = K.mul(A[j], lb);
      fmpz_poly_sub(t.get(), t.get(), K.mul(B[j], la).get());
      A[j] = std::move(t);
    }
    trim(A);
    primitive(A);
    return kgcd(std::move(A), std::move(B), K);
  }
  YPoly P, Q;
  P.c = A;
  Q.c = B;
  const long q = static_cast<long>(B.size()) - 1;
  // The gcd is usually of small degree: S_0 .. S_kmax first, kmax doubled while every principal
  // coefficient vanishes mod fw.
  for (long kmax = std::min(2L, q);; kmax = std::min(2 * kmax + 1, q)) {
    Subresultants sub;
    try {  // the modular engine (certified bounds) when the sequence over Z[w] is normal
      sub.S = modular_subresultants(P, Q, static_cast<int>(kmax), nullptr, 1);
    } catch (const NotNormal&) {
      sub = subresultants(P, Q);
      kmax = q;
    }
    for (long k = 0; k <= kmax; ++k) {
      XPoly s = sub.sres(k);
      K.reduce(s);
      if (s.is_zero()) continue;
      if (k == 0) return KPoly{one()};
      KPoly g(sub.S[static_cast<std::size_t>(k)].c);
      for (XPoly& x : g) K.reduce(x);
      trim(g);
      primitive(g);
      return g;
    }
    if (kmax == q) break;
  }
  throw std::logic_error("number field gcd: no nonzero principal subresultant");
}

// A / B up to a factor of K (B divides A).
KPoly quotient(const KPoly& A, const KPoly& B, const NumberField& K) {
  KPoly q;
  const KPoly r = prem(A, B, K, &q);
  if (!r.empty()) throw std::logic_error("number field: not a divisor");
  trim(q);
  primitive(q);
  return q;
}

KPoly derivative(const KPoly& a) {
  KPoly d;
  for (std::size_t i = 1; i < a.size(); ++i) {
    XPoly c;
    fmpz_poly_scalar_mul_ui(c.get(), a[i].get(), i);
    d.push_back(std::move(c));
  }
  trim(d);
  return d;
}

// Whether g(u0) = 0 in K, u0 rational: den^deg g(num / den), an integer combination.
bool vanishes_at(const KPoly& g, const Rational& u0, const NumberField& K) {
  XPoly acc;
  Integer dp(1);
  for (std::size_t i = g.size(); i-- > 0;) {  // acc = acc num + g_i den^(deg - i)
    fmpz_poly_scalar_mul_fmpz(acc.get(), acc.get(), u0.num());
    XPoly t;
    fmpz_poly_scalar_mul_fmpz(t.get(), g[i].get(), dp.get());
    fmpz_poly_add(acc.get(), acc.get(), t.get());
    fmpz_mul(dp.get(), dp.get(), u0.den());
  }
  K.reduce(acc);
  return acc.is_zero();
}

// Certified absence of common points on the fibres of f (every complex root alpha): the roots z
// of the lowest-degree polynomial at alpha in isolating discs (Arb), and for each some other
// polynomial certified nonzero at (alpha, z). False when undecided (a point probably exists).
bool no_points_on_fibres(const NumberField& K, const std::vector<const ZPoly*>& polys) {
  // Exact degrees in u over K first (a leading coefficient that is zero in K is a ball around 0
  // at every conjugate, and would hide the true degree), then balls at the conjugates: a nonzero
  // element of K is nonzero at every conjugate (f irreducible), so the true leading coefficients
  // are certified nonzero at a high enough precision.
  std::vector<KPoly> ks;
  for (const ZPoly* p : polys) {
    KPoly h = to_kpoly(*p, K);
    if (h.empty()) return false;  // vanishes on the whole fibre: the others decide, exactly
    ks.push_back(std::move(h));
  }
  const slong n = K.n;
  for (slong prec = 128; prec <= 2048; prec *= 2) {
    acb_ptr alphas = _acb_vec_init(n);  // the roots of fw (w = lc(f) v)
    arb_fmpz_poly_complex_roots(alphas, K.fw.get(), 0, prec);
    bool all = true;
    for (slong i = 0; i < n && all; ++i) {
      poll();
      // Each polynomial's coefficients at alpha; the lowest degree one gives the candidate u.
      std::size_t best = ks.size();
      long best_deg = 1L << 30;
      std::vector<acb_ptr> co(ks.size());
      for (std::size_t j = 0; j < ks.size(); ++j) {
        co[j] = _acb_vec_init(static_cast<slong>(ks[j].size()));
        for (std::size_t k = 0; k < ks[j].size(); ++k)
          arb_fmpz_poly_evaluate_acb(co[j] + k, ks[j][k].get(), alphas + i, prec);
        const long d = static_cast<long>(ks[j].size()) - 1;
        if (!acb_contains_zero(co[j] + d) && d < best_deg) best_deg = d, best = j;
      }
      bool ok = best < ks.size();
      if (ok && best_deg >= 1) {
        acb_ptr z = _acb_vec_init(best_deg);
        acb_poly_t P;
        acb_poly_init(P);
        acb_poly_fit_length(P, best_deg + 1);
        for (long k = 0; k <= best_deg; ++k) acb_set(P->coeffs + k, co[best] + k);
        _acb_poly_set_length(P, best_deg + 1);
        if (acb_poly_find_roots(z, P, nullptr, 0, prec) < best_deg) ok = false;
        for (long r = 0; ok && r < best_deg; ++r) {
          bool excluded = false;
          for (std::size_t j = 0; j < ks.size() && !excluded; ++j) {
            if (j == best) continue;
            acb_t val;
            acb_init(val);
            for (std::size_t k = ks[j].size(); k-- > 0;) {
              acb_mul(val, val, z + r, prec);
              acb_add(val, val, co[j] + k, prec);
            }
            excluded = !acb_contains_zero(val);
            acb_clear(val);
          }
          if (!excluded) ok = false;
        }
        acb_poly_clear(P);
        _acb_vec_clear(z, best_deg);
      }
      // best_deg == 0: a nonzero constant, no point at all.
      for (std::size_t j = 0; j < ks.size(); ++j) _acb_vec_clear(co[j], static_cast<slong>(ks[j].size()));
      if (!ok) all = false;
    }
    _acb_vec_clear(alphas, n);
    if (all) return true;
  }
  return false;
}

}  // namespace

long Pieces::count() const {
  long n = 0;
  for (const ParamPiece& p : params) n += std::max(0L, p.E.degree());
  for (const FieldPiece& f : fields) n += f.f.degree() * f.degree();
  return n;
}

XPoly cross(const XPoly& s10, const XPoly& s11, const XPoly& t10, const XPoly& t11) {
  XPoly a, b;
  fmpz_poly_mul(a.get(), s10.get(), t11.get());
  fmpz_poly_mul(b.get(), t10.get(), s11.get());
  fmpz_poly_sub(a.get(), a.get(), b.get());
  return a;
}

PairFibres decompose_pair(const ZPoly& F0, const ZPoly& G0, const std::string& name, int kmax, int threads) {
  YPoly F = to_ypoly(F0, var_u), G = to_ypoly(G0, var_u);
  if (F.degree() < G.degree()) std::swap(F, G);
  if (G.degree() < 1)
    throw StudyError("pair " + name + ": degrees in u " + std::to_string(F.degree()) + ", " +
                     std::to_string(G.degree()) + " (need one >= 1)");
  // Equal degrees in u: F <- lc(G) F - lc(F) G, of lower degree. Where G = 0 it is lc(G) F, so
  // the pair gains only points on the fibres lc(G)(v) = 0: those fibres are made special
  // (solved exactly with the original polynomials of the system).
  XPoly forced = one();
  while (F.degree() == G.degree()) {
    const XPoly lf = F.lead(), lg = G.lead();
    YPoly H;
    H.c.resize(F.c.size());
    for (std::size_t j = 0; j < F.c.size(); ++j) {
      XPoly a, b;
      fmpz_poly_mul(a.get(), lg.get(), F.c[j].get());
      if (j < G.c.size()) fmpz_poly_mul(b.get(), lf.get(), G.c[j].get());
      fmpz_poly_sub(H.c[j].get(), a.get(), b.get());
    }
    H.normalize();
    if (H.is_zero()) throw StudyError("pair " + name + ": a common factor (not zero-dimensional)");
    forced = mul(forced, lg);
    F = std::move(G);
    G = std::move(H);
    if (G.degree() < 1) {  // lc(G) F - lc(F) G in v only: every common point is on its fibres
      PairFibres p;
      p.name = name;
      XPoly all = mul(G.c[0], forced);
      squarefree_part(p.Rs.get(), all.get());
      p.special = p.Rs;
      return p;
    }
  }
  kmax = std::min<int>(kmax, static_cast<int>(G.degree()));
  // Where both leading coefficients vanish the subresultants do not specialize: such fibres
  // are special (and those forced above).
  const XPoly L = mul(gcd(F.lead(), G.lead()), forced);
  std::vector<YPoly> S;
  const auto t0 = std::chrono::steady_clock::now();
  try {
    S = modular_subresultants(F, G, kmax, nullptr, threads);
  } catch (const NotNormal&) {
    // A defective sequence over Z[v] (a gap in the degrees: symmetric surfaces): no point
    // specializes it, so the exact subresultants (Lazard–Ducos, defective steps included).
    // S_j are the same determinants, so the fibre decomposition below is unchanged.
    Subresultants sub = subresultants(F, G);
    S.assign(sub.S.begin(), sub.S.begin() + kmax + 1);
  }
  PairFibres p;
  p.name = name;
  if (S[0].is_zero()) throw StudyError("pair " + name + ": a common factor (not zero-dimensional)");
  {
    // The forced fibres belong to R*: they may hold solutions of the system.
    XPoly all = forced.degree() > 0 ? mul(S[0].c[0], forced) : S[0].c[0];
    squarefree_part(p.Rs.get(), all.get());
  }
  const auto coeff = [&](int j, int i) {
    const YPoly& Sj = S[static_cast<std::size_t>(j)];
    return static_cast<std::size_t>(i) < Sj.c.size() ? Sj.c[static_cast<std::size_t>(i)] : XPoly();
  };
  XPoly rest = exact_quotient(p.Rs, gcd(p.Rs, L));  // fibres where the subresultants specialize
  make_primitive(rest);
  // R_1: s11 != 0, one point u = -s10 / s11.
  {
    const XPoly s11 = coeff(1, 1);
    const XPoly bad = s11.is_zero() ? rest : gcd(rest, s11);
    const XPoly R1 = exact_quotient(rest, bad);
    if (R1.degree() > 0) p.singles.push_back({R1, coeff(1, 0), s11});
    rest = bad;
  }
  // R_2: s11 = 0, s22 != 0: the fibre gcd is S_2; a square (one double point) where its
  // discriminant vanishes.
  if (kmax >= 2 && rest.degree() > 0) {
    const XPoly s22 = coeff(2, 2), s21 = coeff(2, 1), s20 = coeff(2, 0);
    if (!s22.is_zero()) {
      const XPoly R2 = exact_quotient(rest, gcd(rest, s22));
      XPoly disc, t;
      fmpz_poly_mul(disc.get(), s21.get(), s21.get());
      fmpz_poly_mul(t.get(), s20.get(), s22.get());
      fmpz_poly_scalar_mul_ui(t.get(), t.get(), 4);
      fmpz_poly_sub(disc.get(), disc.get(), t.get());
      const XPoly R2a = disc.is_zero() ? R2 : gcd(R2, disc);
      if (R2a.degree() > 0) {
        XPoly d;
        fmpz_poly_scalar_mul_ui(d.get(), s22.get(), 2);
        p.singles.push_back({R2a, s21, d});
      }
    }
  }
  XPoly special = p.Rs;
  for (const ParamPiece& s : p.singles) special = exact_quotient(special, s.E);
  make_primitive(special);
  p.special = special;
  p.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  return p;
}

XPoly vanishing_at_point(const XPoly& B, const XPoly& s10, const XPoly& s11, const std::vector<const ZPoly*>& polys) {
  if (B.degree() <= 0) return B;
  QX b, n, d, g, sinv, t, rho, acc, c;
  fmpq_poly_set_fmpz_poly(b.get(), B.get());
  fmpq_poly_set_fmpz_poly(n.get(), s10.get());
  fmpq_poly_rem(n.get(), n.get(), b.get());
  fmpq_poly_set_fmpz_poly(d.get(), s11.get());
  fmpq_poly_rem(d.get(), d.get(), b.get());
  fmpq_poly_xgcd(g.get(), sinv.get(), t.get(), d.get(), b.get());  // sinv d = 1 mod B
  if (fmpq_poly_degree(g.get()) != 0) throw std::logic_error("study points: the denominator vanishes on the fibres");
  fmpq_poly_mul(rho.get(), n.get(), sinv.get());
  fmpq_poly_neg(rho.get(), rho.get());
  fmpq_poly_rem(rho.get(), rho.get(), b.get());
  XPoly out = B;
  for (const ZPoly* h : polys) {
    const YPoly y = to_ypoly(*h, var_u);
    fmpq_poly_zero(acc.get());
    for (std::size_t j = y.c.size(); j-- > 0;) {
      fmpq_poly_mul(acc.get(), acc.get(), rho.get());
      fmpq_poly_set_fmpz_poly(c.get(), y.c[j].get());
      fmpq_poly_add(acc.get(), acc.get(), c.get());
      fmpq_poly_rem(acc.get(), acc.get(), b.get());
    }
    XPoly num;
    fmpq_poly_get_numerator(num.get(), acc.get());
    if (!num.is_zero()) out = gcd(out, num);
  }
  make_primitive(out);
  return out;
}

ParamPiece impose(const ParamPiece& x, const PairFibres& Y, const std::vector<const ZPoly*>& polys) {
  const XPoly V = gcd(x.E, Y.Rs);
  XPoly E = one();
  if (V.degree() > 0) {
    for (const ParamPiece& y : Y.singles) {
      poll();
      XPoly W = gcd(V, y.E);
      if (W.degree() > 0) W = gcd(W, cross(x.n, x.d, y.n, y.d));
      if (W.degree() > 0) E = mul(E, W);
    }
    const XPoly B = gcd(V, Y.special);
    if (B.degree() > 0) {
      const XPoly W = vanishing_at_point(B, x.n, x.d, polys);
      if (W.degree() > 0) E = mul(E, W);
    }
  }
  make_primitive(E);
  return {E, x.n, x.d};
}

std::vector<FieldPiece> solve_on_fibres(const XPoly& B, const std::vector<const ZPoly*>& polys, long max_degree,
                                        const std::pair<Rational, Rational>* v_range, XPoly* outside_fibres) {
  std::vector<FieldPiece> out;
  // Every polynomial vanishes on the fibres of f: allowed only outside the domain's v-range.
  const auto whole_fibre = [&](const XPoly& f) {
    if (!v_range || !real_roots(f.get(), v_range->first, v_range->second).empty())
      throw StudyError("the system vanishes on a whole fibre (not zero-dimensional)");
    if (outside_fibres) {
      if (outside_fibres->is_zero()) fmpz_poly_one(outside_fibres->get());
      fmpz_poly_mul(outside_fibres->get(), outside_fibres->get(), f.get());
    }
  };
  if (B.degree() <= 0) return out;
  if (B.degree() > max_degree)
    throw StudyError(std::to_string(B.degree()) + " special fibres (several points, or both leading coefficients zero): "
                     "more than the exact fibre solver takes (" + std::to_string(max_degree) + ")");
  struct Factors {  // owned: a limit reached (or an error) inside the loop frees it
    fmpz_poly_factor_t f;
    Factors() { fmpz_poly_factor_init(f); }
    ~Factors() { fmpz_poly_factor_clear(f); }
  } factors;
  fmpz_poly_factor_struct* const fac = factors.f;
  fmpz_poly_factor(fac, B.get());
  for (slong i = 0; i < fac->num; ++i) {
    poll();
    FieldPiece fp;
    fp.f = XPoly(fac->p + i);
    make_primitive(fp.f);
    const NumberField K(fp.f);
    KPoly g;
    if (fp.f.degree() == 1) {
      // A rational fibre v0 = -f0 / f1: gcds in Z[u] (w = f1 v0 = -f0, the polynomials at it).
      XPoly G;
      bool any = false;
      for (const ZPoly* p : polys) {
        const KPoly h = to_kpoly(*p, K);
        if (h.empty()) continue;
        XPoly hu;
        for (std::size_t j = 0; j < h.size(); ++j)
          if (!h[j].is_zero()) fmpz_poly_set_coeff_fmpz(hu.get(), static_cast<slong>(j), h[j].get()->coeffs);
        G = any ? gcd(G, hu) : hu;
        any = true;
      }
      if (!any) {
        whole_fibre(fp.f);
        continue;
      }
      if (G.degree() < 1) continue;
      XPoly sq;
      squarefree_part(sq.get(), G.get());
      for (slong j = 0; j <= sq.degree(); ++j) {
        XPoly c;
        fmpz_poly_set_coeff_fmpz(c.get(), 0, sq.get()->coeffs + j);
        g.push_back(std::move(c));
      }
      fp.g = std::move(g);
      out.push_back(std::move(fp));
      continue;
    }
    if (no_points_on_fibres(K, polys)) continue;  // no point at all on these conjugate fibres
    // Smallest degree first: the gcd shrinks fastest.
    std::vector<KPoly> hs;
    for (const ZPoly* p : polys) {
      KPoly h = to_kpoly(*p, K);
      if (!h.empty()) hs.push_back(std::move(h));  // zero: vanishes on the whole fibre, the others decide
    }
    if (hs.empty()) {
      whole_fibre(fp.f);
      continue;
    }
    std::sort(hs.begin(), hs.end(), [](const KPoly& a, const KPoly& b) { return a.size() < b.size(); });
    g = hs[0];
    for (std::size_t j = 1; j < hs.size() && g.size() >= 2; ++j) g = kgcd(std::move(g), hs[j], K);
    if (g.size() < 2) continue;
    const KPoly c = kgcd(g, derivative(g), K);
    if (c.size() > 1) g = quotient(g, c, K);
    fp.g = std::move(g);
    out.push_back(std::move(fp));
  }
  return out;
}

void remove_points(Pieces& s, const Pieces& T, const std::vector<const ZPoly*>& t_polys) {
  for (ParamPiece& x : s.params) {
    for (const ParamPiece& t : T.params) {
      poll();
      if (x.E.degree() <= 0) break;
      XPoly U = gcd(x.E, t.E);
      if (U.degree() > 0) U = gcd(U, cross(x.n, x.d, t.n, t.d));
      if (U.degree() > 0) x.E = exact_quotient(x.E, U);
    }
    for (const FieldPiece& t : T.fields) {
      if (x.E.degree() <= 0) break;
      const XPoly B = gcd(x.E, t.f);
      if (B.degree() <= 0) continue;
      const XPoly W = vanishing_at_point(B, x.n, x.d, t_polys);
      if (W.degree() > 0) x.E = exact_quotient(x.E, W);
    }
    make_primitive(x.E);
  }
  std::erase_if(s.params, [](const ParamPiece& x) { return x.E.degree() <= 0; });
  for (FieldPiece& fp : s.fields) {
    const NumberField K(fp.f);
    KPoly h = fp.g;
    for (const ZPoly* p : t_polys) {
      if (h.size() < 2) break;
      KPoly q = to_kpoly(*p, K);
      if (!q.empty()) h = kgcd(std::move(h), std::move(q), K);
    }
    if (h.size() >= 2) fp.g = quotient(fp.g, h, K);
  }
  std::erase_if(s.fields, [](const FieldPiece& f) { return f.g.size() < 2; });
}

std::vector<FieldPoint> field_points_on_fibre(const FieldPiece& fp, RealRoot v, const Rational& width,
                                             const Domain& dom) {
  const NumberField K(fp.f);
  const slong m = fp.degree();
  std::vector<FieldPoint> out;
  const Rational two(2);
  // The rational sides of the domain that are roots of g(v0, .) exactly.
  std::vector<Rational> exact_sides;
  for (const Rational& c : {dom.u0, dom.u1})
    if (vanishes_at(fp.g, c, K)) exact_sides.push_back(c);
  for (slong prec = 128;; prec *= 2) {
    poll();
    if (prec > (1L << 20)) throw std::logic_error("study points: a fibre's roots could not be separated");
    const auto halve = [&] {
      const Rational mid = (v.lo + v.hi) / two;
      const int s = sign_at(fp.f.get(), mid);
      if (s == 0) v.lo = v.hi = mid;
      else if (s == v.sign_right_of_lo) v.lo = mid;
      else v.hi = mid;
    };
    // v within the width, then prec / 4 more halvings for the precision.
    for (int k = 0; k < prec / 2 && !v.exact() && v.hi - v.lo > width; ++k) halve();
    for (int k = 0; k < prec / 4 && !v.exact(); ++k) halve();
    Ball vb;  // w = c v
    set_interval(vb.get(), v.lo, v.hi, prec);
    arb_mul_fmpz(vb.get(), vb.get(), K.c.get(), prec);
    acb_poly_t P;
    acb_poly_init(P);
    acb_poly_fit_length(P, m + 1);
    {
      Ball c;
      for (slong i = 0; i <= m; ++i) {
        arb_fmpz_poly_evaluate_arb(c.get(), fp.g[static_cast<std::size_t>(i)].get(), vb.get(), prec);
        acb_set_arb(P->coeffs + i, c.get());
      }
      _acb_poly_set_length(P, m + 1);
    }
    acb_ptr roots = _acb_vec_init(m);
    if (acb_contains_zero(P->coeffs + m)) {  // the leading coefficient needs more precision
      _acb_vec_clear(roots, m);
      acb_poly_clear(P);
      continue;
    }
    acb_poly_find_roots(roots, P, nullptr, 0, prec);
    const slong isolated = _acb_poly_validate_roots(roots, P->coeffs, m + 1, prec);
    bool ok = isolated == m;
    std::vector<FieldPoint> pts;
    for (slong i = 0; ok && i < m; ++i) {
      acb_srcptr z = roots + i;
      if (!arb_contains_zero(acb_imagref(z))) continue;  // not real
      acb_t c;
      acb_init(c);
      acb_conj(c, z);
      bool alone = true;
      for (slong j = 0; j < m && alone; ++j)
        if (j != i && acb_overlaps(c, roots + j)) alone = false;
      acb_clear(c);
      if (!alone) {
        ok = false;
        break;
      }
      // Real (its disc is the only one meeting its conjugate).
      FieldPoint q;
      q.box.v0 = v.lo;
      q.box.v1 = v.hi;
      q.box.u0 = lower_bound(acb_realref(z), prec);
      q.box.u1 = upper_bound(acb_realref(z), prec);
      for (const Rational& c0 : exact_sides)
        if (q.box.u0 <= c0 && c0 <= q.box.u1) {
          q.box.u0 = q.box.u1 = c0;
          q.u_exact = true;
        }
      const Place pu = q.u_exact ? Place::inside : place(q.box.u0, q.box.u1, dom.u0, dom.u1);
      if (pu == Place::undecided || (q.box.u1 - q.box.u0) > width) ok = false;
      pts.push_back(q);
    }
    _acb_vec_clear(roots, m);
    acb_poly_clear(P);
    const Place pv = place(v.lo, v.hi, dom.v0, dom.v1);
    if (pv == Place::undecided && !v.exact()) ok = false;
    if (ok) return pts;
  }
}

}  // namespace jetridge::polysurf::detail
