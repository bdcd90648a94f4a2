// The Weingarten numerators (eq. 6.1), the ridge polynomial P (Thm. 14) and the
// turning-point polynomial Q (Thm. 15), exactly, on FLINT's fmpz_mpoly.
#include <jetridge/polysurf.hpp>

#include <flint/ulong_extras.h>

#include <array>
#include <chrono>
#include <random>
#include <stdexcept>

namespace jetridge::polysurf {

namespace {

using Clock = std::chrono::steady_clock;

void step(const ComputeOptions& o, std::string_view name) {
  if (o.progress) o.progress(name);
}

using Vec3 = std::array<ZPoly, 3>;

ZPoly dot(const Vec3& a, const Vec3& b) { return a[0] * b[0] + a[1] * b[1] + a[2] * b[2]; }
Vec3 cross(const Vec3& a, const Vec3& b) {
  return {a[1] * b[2] - a[2] * b[1], a[2] * b[0] - a[0] * b[2], a[0] * b[1] - a[1] * b[0]};
}
Vec3 derivative(const Vec3& a, int var) { return {a[0].derivative(var), a[1].derivative(var), a[2].derivative(var)}; }

ZPoly power(const ZPoly& p, int k) {
  ZPoly r(1);
  for (int i = 0; i < k; ++i) r = r * p;
  return r;
}

// Divides `p` by `d` as often as it divides exactly (d not constant); returns the count.
// Tries d^2 first: one division instead of two in the usual case (det I^2 divides P and Q).
int divide_out(ZPoly& p, const ZPoly& d) {
  if (d.total_degree() <= 0 || p.is_zero()) return 0;
  int k = 0;
  const ZPoly d2 = d * d;
  while (true) {
    std::optional<ZPoly> q = divide_exact(p, d2);
    if (!q) break;
    p = std::move(*q);
    k += 2;
  }
  if (std::optional<ZPoly> q = divide_exact(p, d)) {
    p = std::move(*q);
    ++k;
  }
  return k;
}

// Random points modulo a fixed 62-bit prime for the modular self-check.
struct ModularPoints {
  std::uint64_t prime;
  std::array<std::array<std::uint64_t, 2>, 4> points;
  ModularPoints() {
    prime = n_nextprime((UWORD(1) << 62) - 1000, 1);
    std::mt19937_64 rng(0x6a657472696467ULL);
    for (auto& p : points) p = {rng() % prime, rng() % prime};
  }
};

std::uint64_t mulmod(std::uint64_t a, std::uint64_t b, std::uint64_t m) {
  return static_cast<std::uint64_t>(static_cast<unsigned __int128>(a) * b % m);
}
std::uint64_t submod(std::uint64_t a, std::uint64_t b, std::uint64_t m) { return a >= b ? a - b : a + m - b; }

std::uint64_t fmpz_mod_word(const fmpz_t c, std::uint64_t m) {
  Integer r;
  fmpz_mod_ui(r.get(), c, m);
  return fmpz_get_ui(r.get());
}

}  // namespace

ZPoly Weingarten::p2() const {
  const ZPoly t = A - D;
  return t * t + 4 * (B * C);
}

namespace {
QPoly exact_of(const ZPoly& p, const Rational& scale) { return (Rational(1) / scale) * QPoly(p); }
}  // namespace
QPoly Weingarten::exact_A() const { return exact_of(A, scale_ABCD); }
QPoly Weingarten::exact_B() const { return exact_of(B, scale_ABCD); }
QPoly Weingarten::exact_C() const { return exact_of(C, scale_ABCD); }
QPoly Weingarten::exact_D() const { return exact_of(D, scale_ABCD); }
QPoly Weingarten::exact_detI() const { return exact_of(detI, scale_detI); }

Weingarten weingarten(const Surface& s) {
  // sigma Phi with integer coefficients.
  Integer sigma(1), d;
  for (const QPoly* c : {&s.x, &s.y, &s.z}) {
    c->denominator(d.get());
    fmpz_lcm(sigma.get(), sigma.get(), d.get());
  }
  const Vec3 phi = {s.x.scaled_to_integer(sigma.get()), s.y.scaled_to_integer(sigma.get()),
                    s.z.scaled_to_integer(sigma.get())};
  const Vec3 pu = derivative(phi, var_u), pv = derivative(phi, var_v);
  const Vec3 puu = derivative(pu, var_u), puv = derivative(pu, var_v), pvv = derivative(pv, var_v);
  const ZPoly e = dot(pu, pu), f = dot(pu, pv), g = dot(pv, pv);
  const Vec3 n = cross(pu, pv);
  const ZPoly l = dot(n, puu), m = dot(n, puv), nn = dot(n, pvv);

  Weingarten w;
  w.height = s.is_height();
  w.detI = e * g - f * f;
  if (w.detI.is_zero())
    throw SurfaceError("degenerate surface: det I = |Phi_u ^ Phi_v|^2 vanishes identically (the parameterization "
                       "is nowhere regular)");
  w.A = g * l - f * m;
  w.B = g * m - f * nn;
  w.C = e * m - f * l;
  w.D = e * nn - f * m;

  // Divide A..D by the gcd of their contents, det I by its content (both positive).
  Integer c1, c, cd;
  for (const ZPoly* p : {&w.A, &w.B, &w.C, &w.D}) {
    p->content(c.get());
    fmpz_gcd(c1.get(), c1.get(), c.get());
  }
  w.detI.content(cd.get());
  Integer s5, s4;
  fmpz_pow_ui(s4.get(), sigma.get(), 4);
  fmpz_mul(s5.get(), s4.get(), sigma.get());
  if (fmpz_is_zero(c1.get())) {
    fmpz_one(c1.get());  // II vanishes identically: a plane; P will vanish
  } else if (!fmpz_is_one(c1.get())) {
    for (ZPoly* p : {&w.A, &w.B, &w.C, &w.D}) p->divide_exact(c1.get());
  }
  if (!fmpz_is_one(cd.get())) w.detI.divide_exact(cd.get());
  // A_new = A_thesis * sigma^5 / c1, detI_new = detI_thesis * sigma^4 / cd.
  w.scale_ABCD = Rational::from_fmpz(s5.get()) / Rational::from_fmpz(c1.get());
  w.scale_detI = Rational::from_fmpz(s4.get()) / Rational::from_fmpz(cd.get());
  return w;
}

namespace {

// The derivative numerators of k1 along u and v: X_i, Y_i (Lemma 4's proof).
struct FirstOrder {
  ZPoly S, T, p2, J;         // A + D, A - D, p2, det I
  ZPoly Ju, Jv, p2u, p2v;
  ZPoly Xu, Xv, Yu, Yv;
};

FirstOrder first_order(const Weingarten& w) {
  FirstOrder o;
  o.S = w.A + w.D;
  o.T = w.A - w.D;
  o.J = w.detI;
  o.p2 = o.T * o.T + 4 * (w.B * w.C);
  o.Ju = o.J.du();
  o.Jv = o.J.dv();
  o.p2u = o.p2.du();
  o.p2v = o.p2.dv();
  o.Xu = 2 * (o.J * o.S.du()) - 3 * (o.S * o.Ju);
  o.Xv = 2 * (o.J * o.S.dv()) - 3 * (o.S * o.Jv);
  o.Yu = o.J * o.p2u - 3 * (o.p2 * o.Ju);
  o.Yv = o.J * o.p2v - 3 * (o.p2 * o.Jv);
  return o;
}

}  // namespace

RidgeCurve ridge_curve(const Surface& surface, const ComputeOptions& options) {
  const auto start = Clock::now();
  RidgeCurve r;
  step(options, "fundamental forms: A, B, C, D, det I");
  r.w = weingarten(surface);
  const Weingarten& w = r.w;

  step(options, "first derivatives of k1: X, Y");
  const FirstOrder o = first_order(w);
  r.p2 = o.p2;
  if (o.p2.is_zero())
    throw SurfaceError("every point is an umbilic (p2 = (A - D)^2 + 4BC vanishes identically: a piece of a plane "
                       "or sphere): there are no ridges");

  step(options, "a, b, a', b' (Lemma 4)");
  const ZPoly twoB = 2 * w.B, twoC = 2 * w.C;
  r.a = o.T * o.Xv - twoB * o.Xu - o.Yv;
  r.b = o.T * o.Yv - twoB * o.Yu - o.p2 * o.Xv;
  r.ap = o.T * o.Xu + o.Yu + twoC * o.Xv;
  r.bp = o.T * o.Yu + o.p2 * o.Xu + twoC * o.Yv;

  step(options, "P = 2(a'b - ab')");
  const ZPoly raw = 2 * (r.ap * r.b - r.a * r.bp);
  if (raw.is_zero())
    throw SurfaceError("the ridge polynomial P vanishes identically: every point is a ridge point (e.g. a cylinder "
                       "or a surface of revolution)");

  step(options, "P: dividing out det I and the content");
  r.P = raw;
  r.detI_power = divide_out(r.P, o.J);
  r.P.make_primitive(r.factor.get());

  if (options.check != SelfCheck::none) {
    step(options, "checking P B = a^2 p2 - b^2 and P C = -(a'^2 p2 - b'^2)");
    std::string failure;
    if (options.check == SelfCheck::exact) {
      // raw = factor detI^k P holds by construction (exact divisions), so the identities are checked on raw.
      if (!(raw * w.B == r.a * r.a * o.p2 - r.b * r.b)) failure = "P B != a^2 p2 - b^2";
      else if (!(raw * w.C == r.bp * r.bp - r.ap * r.ap * o.p2)) failure = "P C != -(a'^2 p2 - b'^2)";
    } else {
      failure = check_ridge_identities(r, options.check);
    }
    if (!failure.empty()) throw std::logic_error("polysurf self-check failed: " + failure);
  }
  r.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return r;
}

std::string check_ridge_identities(const RidgeCurve& r, SelfCheck mode) {
  if (mode == SelfCheck::none) return "";
  if (mode == SelfCheck::exact) {
    const ZPoly scaled = r.factor.get() * (power(r.w.detI, r.detI_power) * r.P);  // 2(a'b - ab')
    if (!(scaled == 2 * (r.ap * r.b - r.a * r.bp))) return "factor detI^k P != 2(a'b - ab')";
    if (!(scaled * r.w.B == r.a * r.a * r.p2 - r.b * r.b)) return "P B != a^2 p2 - b^2";
    if (!(scaled * r.w.C == r.bp * r.bp - r.ap * r.ap * r.p2)) return "P C != -(a'^2 p2 - b'^2)";
    return "";
  }
  static const ModularPoints mp;
  const std::uint64_t m = mp.prime;
  const std::uint64_t f = fmpz_mod_word(r.factor.get(), m);
  for (const auto& pt : mp.points) {
    auto ev = [&](const ZPoly& p) { return p.evaluate_mod(pt[0], pt[1], m); };
    std::uint64_t scaleP = mulmod(f, ev(r.P), m);
    const std::uint64_t J = ev(r.w.detI);
    for (int i = 0; i < r.detI_power; ++i) scaleP = mulmod(scaleP, J, m);
    const std::uint64_t a = ev(r.a), b = ev(r.b), ap = ev(r.ap), bp = ev(r.bp), p2 = ev(r.p2);
    const std::uint64_t B = ev(r.w.B), C = ev(r.w.C);
    if (mulmod(scaleP, B, m) != submod(mulmod(mulmod(a, a, m), p2, m), mulmod(b, b, m), m))
      return "P B != a^2 p2 - b^2";
    if (mulmod(scaleP, C, m) != submod(mulmod(bp, bp, m), mulmod(mulmod(ap, ap, m), p2, m), m))
      return "P C != -(a'^2 p2 - b'^2)";
    const std::uint64_t two = 2;
    if (scaleP != mulmod(two, submod(mulmod(ap, b, m), mulmod(a, bp, m), m), m)) return "P != 2(a'b - ab')";
  }
  return "";
}

TurningCurve turning_curve(const RidgeCurve& r, const ComputeOptions& options) {
  const auto start = Clock::now();
  const Weingarten& w = r.w;
  step(options, "turning points: second derivatives of k1 (U, V)");
  const FirstOrder o = first_order(w);
  // U'_ij = 2 J (X_i)_j - 5 J_j X_i (U_ij = p2 U'_ij), V_ij = 2 p2 J (Y_i)_j - J p2_j Y_i - 5 p2 J_j Y_i.
  const ZPoly twoJ = 2 * o.J, fiveJu = 5 * o.Ju, fiveJv = 5 * o.Jv;
  const ZPoly Uuu = twoJ * o.Xu.du() - fiveJu * o.Xu;
  const ZPoly Uuv = twoJ * o.Xu.dv() - fiveJv * o.Xu;
  const ZPoly Uvv = twoJ * o.Xv.dv() - fiveJv * o.Xv;
  const ZPoly twop2J = twoJ * o.p2, fivep2Ju = o.p2 * fiveJu, fivep2Jv = o.p2 * fiveJv;
  const ZPoly Vuu = twop2J * o.Yu.du() - (o.J * o.p2u + fivep2Ju) * o.Yu;
  const ZPoly Vuv = twop2J * o.Yu.dv() - (o.J * o.p2v + fivep2Jv) * o.Yu;
  const ZPoly Vvv = twop2J * o.Yv.dv() - (o.J * o.p2v + fivep2Jv) * o.Yv;

  step(options, "alpha, beta, alpha', beta' (Lemma 6)");
  const ZPoly p = -2 * w.B, q = o.T, rr = 2 * w.C;
  const ZPoly q2p2 = q * q + o.p2;
  TurningCurve t;
  // v1 = (p, q - s):  alpha = p2 (U'uu p^2 + 2 U'uv p q + U'vv (q^2 + p2)) - 2 (Vuv p + Vvv q)
  //                   beta  = Vuu p^2 + 2 Vuv p q + Vvv (q^2 + p2) - 2 p2^2 (U'uv p + U'vv q)
  const ZPoly pp = p * p, pq = p * q;
  t.alpha = o.p2 * (Uuu * pp + 2 * (Uuv * pq) + Uvv * q2p2) - 2 * (Vuv * p + Vvv * q);
  t.beta = Vuu * pp + 2 * (Vuv * pq) + Vvv * q2p2 - 2 * ((o.p2 * o.p2) * (Uuv * p + Uvv * q));
  // w1 = (q + s, r): alpha' = p2 (U'uu (q^2 + p2) + 2 U'uv q r + U'vv r^2) + 2 (Vuu q + Vuv r)
  //                  beta'  = Vuu (q^2 + p2) + 2 Vuv q r + Vvv r^2 + 2 p2^2 (U'uu q + U'uv r)
  const ZPoly qr = q * rr, r2 = rr * rr;
  t.alphap = o.p2 * (Uuu * q2p2 + 2 * (Uuv * qr) + Uvv * r2) + 2 * (Vuu * q + Vuv * rr);
  t.betap = Vuu * q2p2 + 2 * (Vuv * qr) + Vvv * r2 + 2 * ((o.p2 * o.p2) * (Uuu * q + Uuv * rr));

  step(options, "Q = (alpha^2 p2 - beta^2) / B^2");
  const ZPoly num = t.alpha * t.alpha * o.p2 - t.beta * t.beta;
  if (num.is_zero())
    throw SurfaceError("the turning-point polynomial Q vanishes identically (every ridge point is a turning point "
                       "or the ridge curve is degenerate)");
  if (w.B.is_zero())
    throw SurfaceError("B vanishes identically: Q = (alpha^2 p2 - beta^2) / B^2 is undefined for this "
                       "parameterization");
  std::optional<ZPoly> quotient = divide_exact(num, w.B * w.B);
  if (!quotient) throw std::logic_error("polysurf: B^2 does not divide alpha^2 p2 - beta^2");
  const ZPoly scaled = std::move(*quotient);  // factor detI^k Q
  t.Q = scaled;
  step(options, "Q: dividing out det I and the content");
  t.detI_power = divide_out(t.Q, o.J);
  t.Q.make_primitive(t.factor.get());

  if (options.check != SelfCheck::none) {
    step(options,
         "checking Q B^2 = alpha^2 p2 - beta^2, Q C^2 = alpha'^2 p2 - beta'^2, Q (D - A) = 2(alpha' beta - alpha "
         "beta')");
    std::string failure;
    if (options.check == SelfCheck::exact) {
      // scaled B^2 = alpha^2 p2 - beta^2 holds by construction (exact division).
      if (!(scaled * (w.C * w.C) == t.alphap * t.alphap * o.p2 - t.betap * t.betap))
        failure = "Q C^2 != alpha'^2 p2 - beta'^2";
      else if (!(scaled * (w.D - w.A) == 2 * (t.alphap * t.beta - t.alpha * t.betap)))
        failure = "Q (D - A) != 2(alpha' beta - alpha beta')";
    } else {
      failure = check_turning_identities(r, t, options.check);
    }
    if (!failure.empty()) throw std::logic_error("polysurf self-check failed: " + failure);
  }
  t.seconds = std::chrono::duration<double>(Clock::now() - start).count();
  return t;
}

std::string check_turning_identities(const RidgeCurve& r, const TurningCurve& t, SelfCheck mode) {
  if (mode == SelfCheck::none) return "";
  if (mode == SelfCheck::exact) {
    const ZPoly scaled = t.factor.get() * (power(r.w.detI, t.detI_power) * t.Q);
    if (!(scaled * (r.w.B * r.w.B) == t.alpha * t.alpha * r.p2 - t.beta * t.beta))
      return "Q B^2 != alpha^2 p2 - beta^2";
    if (!(scaled * (r.w.C * r.w.C) == t.alphap * t.alphap * r.p2 - t.betap * t.betap))
      return "Q C^2 != alpha'^2 p2 - beta'^2";
    if (!(scaled * (r.w.D - r.w.A) == 2 * (t.alphap * t.beta - t.alpha * t.betap)))
      return "Q (D - A) != 2(alpha' beta - alpha beta')";
    return "";
  }
  static const ModularPoints mp;
  const std::uint64_t m = mp.prime;
  const std::uint64_t f = fmpz_mod_word(t.factor.get(), m);
  for (const auto& pt : mp.points) {
    auto ev = [&](const ZPoly& p) { return p.evaluate_mod(pt[0], pt[1], m); };
    std::uint64_t scaleQ = mulmod(f, ev(t.Q), m);
    const std::uint64_t J = ev(r.w.detI);
    for (int i = 0; i < t.detI_power; ++i) scaleQ = mulmod(scaleQ, J, m);
    const std::uint64_t al = ev(t.alpha), be = ev(t.beta), alp = ev(t.alphap), bep = ev(t.betap), p2 = ev(r.p2);
    const std::uint64_t B = ev(r.w.B), C = ev(r.w.C), A = ev(r.w.A), D = ev(r.w.D);
    if (mulmod(scaleQ, mulmod(B, B, m), m) != submod(mulmod(mulmod(al, al, m), p2, m), mulmod(be, be, m), m))
      return "Q B^2 != alpha^2 p2 - beta^2";
    if (mulmod(scaleQ, mulmod(C, C, m), m) != submod(mulmod(mulmod(alp, alp, m), p2, m), mulmod(bep, bep, m), m))
      return "Q C^2 != alpha'^2 p2 - beta'^2";
    if (mulmod(scaleQ, submod(D, A, m), m) != mulmod(2, submod(mulmod(alp, be, m), mulmod(al, bep, m), m), m))
      return "Q (D - A) != 2(alpha' beta - alpha beta')";
  }
  return "";
}

PolyStats stats(const ZPoly& p) {
  PolyStats s;
  s.terms = p.terms();
  s.total_degree = p.total_degree();
  s.degree_u = p.degree_u();
  s.degree_v = p.degree_v();
  s.max_coeff_digits = p.max_coeff_digits();
  return s;
}

}  // namespace jetridge::polysurf
