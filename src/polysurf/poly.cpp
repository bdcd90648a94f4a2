// Exact rationals and bivariate polynomials (FLINT wrappers), see polysurf_poly.hpp.
#include <jetridge/polysurf_poly.hpp>

#include <flint/fmpz_poly.h>
#include <flint/fmpz_vec.h>
#include <flint/nmod_vec.h>

#include <cctype>
#include <memory>
#include <stdexcept>
#include <vector>

namespace jetridge::polysurf {

ThreadCacheRelease::~ThreadCacheRelease() { flint_cleanup(); }

namespace {

struct Contexts {
  fmpq_mpoly_ctx_t q;
  Contexts() { fmpq_mpoly_ctx_init(q, 2, ORD_LEX); }
  ~Contexts() { fmpq_mpoly_ctx_clear(q); }
};

const Contexts& contexts() {
  static const Contexts c;
  return c;
}

// FLINT strings are allocated with flint_malloc.
std::string take_flint_string(char* s) {
  std::string out(s);
  flint_free(s);
  return out;
}

}  // namespace

const fmpz_mpoly_ctx_struct* zctx() { return contexts().q->zctx; }
const fmpq_mpoly_ctx_struct* qctx() { return contexts().q; }

// ---------------------------------------------------------------- Rational

Rational::Rational(long num, long den) {
  if (den == 0) throw std::invalid_argument("Rational: zero denominator");
  fmpq_init(q_);
  fmpq_set_si(q_, num, 1);
  if (den != 1) {
    fmpq_t d;
    fmpq_init(d);
    fmpq_set_si(d, den, 1);
    fmpq_div(q_, q_, d);
    fmpq_clear(d);
  }
}

std::optional<Rational> Rational::parse(std::string_view text) {
  // [sign] decimal [e[sign]digits] [/ decimal [e[sign]digits]]
  auto parse_decimal = [](std::string_view s, Rational& out) -> bool {
    std::size_t i = 0;
    bool negative = false;
    if (i < s.size() && (s[i] == '+' || s[i] == '-')) negative = s[i++] == '-';
    std::string digits;
    long frac = 0;
    bool any = false, dot = false;
    for (; i < s.size(); ++i) {
      const char c = s[i];
      if (std::isdigit(static_cast<unsigned char>(c))) {
        digits += c;
        any = true;
        if (dot) ++frac;
      } else if (c == '.' && !dot) {
        dot = true;
      } else {
        break;
      }
    }
    if (!any || digits.size() > 10000) return false;
    long exponent = 0;
    if (i < s.size() && (s[i] == 'e' || s[i] == 'E')) {
      ++i;
      bool eneg = false;
      if (i < s.size() && (s[i] == '+' || s[i] == '-')) eneg = s[i++] == '-';
      if (i == s.size()) return false;
      for (; i < s.size(); ++i) {
        if (!std::isdigit(static_cast<unsigned char>(s[i])) || exponent > 1000) return false;
        exponent = exponent * 10 + (s[i] - '0');
      }
      if (eneg) exponent = -exponent;
    }
    if (i != s.size()) return false;
    fmpz_t n, p;
    fmpz_init(n);
    fmpz_init(p);
    fmpz_set_str(n, digits.c_str(), 10);
    if (negative) fmpz_neg(n, n);
    const long shift = exponent - frac;
    fmpz_set_ui(p, 10);
    fmpz_pow_ui(p, p, static_cast<unsigned long>(shift < 0 ? -shift : shift));
    if (shift >= 0) {
      fmpz_mul(n, n, p);
      fmpq_set_fmpz(out.get(), n);
    } else {
      fmpq_set_fmpz_frac(out.get(), n, p);
    }
    fmpz_clear(n);
    fmpz_clear(p);
    return true;
  };
  const std::size_t slash = text.find('/');
  Rational num, den(1);
  if (!parse_decimal(text.substr(0, slash), num)) return std::nullopt;
  if (slash != std::string_view::npos) {
    if (!parse_decimal(text.substr(slash + 1), den) || den.is_zero()) return std::nullopt;
  }
  return num / den;
}

std::string Rational::str() const { return take_flint_string(fmpq_get_str(nullptr, 10, q_)); }
double Rational::to_double() const { return fmpq_get_d(q_); }

Rational operator+(const Rational& a, const Rational& b) {
  Rational r;
  fmpq_add(r.q_, a.q_, b.q_);
  return r;
}
Rational operator-(const Rational& a, const Rational& b) {
  Rational r;
  fmpq_sub(r.q_, a.q_, b.q_);
  return r;
}
Rational operator*(const Rational& a, const Rational& b) {
  Rational r;
  fmpq_mul(r.q_, a.q_, b.q_);
  return r;
}
Rational operator/(const Rational& a, const Rational& b) {
  if (b.is_zero()) throw std::domain_error("Rational: division by zero");
  Rational r;
  fmpq_div(r.q_, a.q_, b.q_);
  return r;
}
Rational Rational::operator-() const {
  Rational r;
  fmpq_neg(r.q_, q_);
  return r;
}

std::string Integer::str() const { return take_flint_string(fmpz_get_str(nullptr, 10, z_)); }

// ---------------------------------------------------------------- ZPoly

ZPoly::ZPoly(long c) {
  fmpz_mpoly_init(p_, zctx());
  fmpz_mpoly_set_si(p_, c, zctx());
}
ZPoly ZPoly::u() {
  ZPoly r;
  fmpz_mpoly_gen(r.p_, var_u, zctx());
  return r;
}
ZPoly ZPoly::v() {
  ZPoly r;
  fmpz_mpoly_gen(r.p_, var_v, zctx());
  return r;
}

ZPoly ZPoly::derivative(int var) const {
  ZPoly r;
  fmpz_mpoly_derivative(r.p_, p_, var, zctx());
  return r;
}
ZPoly ZPoly::operator-() const {
  ZPoly r;
  fmpz_mpoly_neg(r.p_, p_, zctx());
  return r;
}
ZPoly& ZPoly::operator+=(const ZPoly& b) {
  fmpz_mpoly_add(p_, p_, b.p_, zctx());
  return *this;
}
ZPoly& ZPoly::operator-=(const ZPoly& b) {
  fmpz_mpoly_sub(p_, p_, b.p_, zctx());
  return *this;
}
ZPoly operator+(const ZPoly& a, const ZPoly& b) {
  ZPoly r;
  fmpz_mpoly_add(r.p_, a.p_, b.p_, zctx());
  return r;
}
ZPoly operator-(const ZPoly& a, const ZPoly& b) {
  ZPoly r;
  fmpz_mpoly_sub(r.p_, a.p_, b.p_, zctx());
  return r;
}
ZPoly operator*(const ZPoly& a, const ZPoly& b) {
  ZPoly r;
  // Our bivariate polynomials are dense: Kronecker substitution into one fmpz_poly product
  // (FLINT's mul_dense) beats the default's choice of array multiplication at mid sizes.
  if (!fmpz_mpoly_mul_dense(r.p_, a.p_, b.p_, zctx())) fmpz_mpoly_mul(r.p_, a.p_, b.p_, zctx());
  return r;
}
ZPoly operator*(long c, const ZPoly& a) {
  ZPoly r;
  fmpz_mpoly_scalar_mul_si(r.p_, a.p_, c, zctx());
  return r;
}
ZPoly operator*(const fmpz_t c, const ZPoly& a) {
  ZPoly r;
  fmpz_mpoly_scalar_mul_fmpz(r.p_, a.p_, c, zctx());
  return r;
}

namespace {

// Kronecker substitution u -> x, v -> x^n (injective on polynomials of degree < n in u).
void kronecker(fmpz_poly_t out, const ZPoly& p, unsigned long n) {
  fmpz_poly_zero(out);
  for (long i = p.terms() - 1; i >= 0; --i)  // ascending exponents: one allocation
    fmpz_poly_set_coeff_fmpz(out, static_cast<slong>(p.exp_u(i) + n * p.exp_v(i)), p.coeff(i));
}

}  // namespace

std::optional<ZPoly> divide_exact(const ZPoly& a, const ZPoly& b) {
  if (b.is_zero()) throw std::domain_error("ZPoly: division by zero");
  ZPoly q;
  if (a.is_zero()) return q;
  // Dense case: one univariate exact division after Kronecker substitution with n = deg_u(a) + 1.
  // If K(b) divides K(a) with quotient k, and the polynomial Q read back from k (degree < n in u)
  // satisfies deg_u(Q) + deg_u(b) < n, then K(bQ) = K(b) k = K(a) with both sides of degree < n
  // in u, so bQ = a exactly.
  const long du = a.degree_u(), dv = a.degree_v();
  // (Measured on the thesis's surfaces: twice as fast as the heap division for P, no faster for the
  // ten times larger numerators of Q, so only up to 10^4 terms.)
  if (a.terms() >= 64 && a.terms() <= 10000 && a.terms() * 4 >= (du + 1) * (dv + 1)) {
    const unsigned long n = static_cast<unsigned long>(du + 1);
    fmpz_poly_t ka, kb, kq;
    fmpz_poly_init(ka);
    fmpz_poly_init(kb);
    fmpz_poly_init(kq);
    kronecker(ka, a, n);
    kronecker(kb, b, n);
    const bool divides = fmpz_poly_divides(kq, ka, kb);
    long qdu = -1;
    if (divides) {
      fmpz_mpoly_zero(q.p_, zctx());
      ulong exps[2];
      for (slong e = fmpz_poly_length(kq) - 1; e >= 0; --e) {
        const fmpz* c = kq->coeffs + e;
        if (fmpz_is_zero(c)) continue;
        exps[var_u] = static_cast<ulong>(e) % n;
        exps[var_v] = static_cast<ulong>(e) / n;
        fmpz_mpoly_push_term_fmpz_ui(q.p_, c, exps, zctx());
      }
      fmpz_mpoly_sort_terms(q.p_, zctx());
      qdu = q.degree_u();
    }
    fmpz_poly_clear(ka);
    fmpz_poly_clear(kb);
    fmpz_poly_clear(kq);
    if (!divides) return std::nullopt;  // K(b) does not divide K(a), so b does not divide a
    if (qdu + b.degree_u() < static_cast<long>(n)) return q;
    // Not certified by degrees (cannot happen when b divides a): decide by the sparse division.
  }
  if (!fmpz_mpoly_divides(q.p_, a.p_, b.p_, zctx())) return std::nullopt;
  return q;
}

void ZPoly::content(fmpz_t out) const { _fmpz_vec_content(out, p_->coeffs, p_->length); }

void ZPoly::make_primitive(fmpz_t factor) {
  content(factor);
  if (fmpz_is_zero(factor)) return;
  if (fmpz_sgn(p_->coeffs + 0) < 0) fmpz_neg(factor, factor);
  if (!fmpz_is_one(factor)) fmpz_mpoly_scalar_divexact_fmpz(p_, p_, factor, zctx());
}

void ZPoly::divide_exact(const fmpz_t c) { fmpz_mpoly_scalar_divexact_fmpz(p_, p_, c, zctx()); }

namespace {

// Powers num^i den^(d-i), i = 0..d: the numerators of x^i over the common denominator den^d.
std::vector<Integer> homogeneous_powers(const fmpz* num, const fmpz* den, long d) {
  std::vector<Integer> t(static_cast<std::size_t>(d + 1));
  if (d < 0) return t;
  // t[i] = num^i * den^(d-i): build num^i ascending, then multiply by den^(d-i) descending.
  std::vector<Integer> nump(static_cast<std::size_t>(d + 1));
  fmpz_one(nump[0].get());
  for (long i = 1; i <= d; ++i) fmpz_mul(nump[i].get(), nump[i - 1].get(), num);
  Integer denp(1);
  for (long i = d; i >= 0; --i) {
    fmpz_mul(t[i].get(), nump[i].get(), denp.get());
    fmpz_mul(denp.get(), denp.get(), den);
  }
  return t;
}

// value * den_u^du * den_v^dv, an integer.
void scaled_value(fmpz_t out, const ZPoly& p, const Rational& u, const Rational& v) {
  fmpz_zero(out);
  if (p.is_zero()) return;
  const long du = p.degree_u(), dv = p.degree_v();
  const std::vector<Integer> pu = homogeneous_powers(u.num(), u.den(), du);
  const std::vector<Integer> pv = homogeneous_powers(v.num(), v.den(), dv);
  Integer t;
  for (long i = 0; i < p.terms(); ++i) {
    fmpz_mul(t.get(), pu[p.exp_u(i)].get(), pv[p.exp_v(i)].get());
    fmpz_addmul(out, t.get(), p.coeff(i));
  }
}

}  // namespace

Rational ZPoly::evaluate(const Rational& u, const Rational& v) const {
  Integer value, denominator, dpow;
  scaled_value(value.get(), *this, u, v);
  if (is_zero()) return Rational();
  fmpz_pow_ui(denominator.get(), u.den(), static_cast<unsigned long>(degree_u()));
  fmpz_pow_ui(dpow.get(), v.den(), static_cast<unsigned long>(degree_v()));
  fmpz_mul(denominator.get(), denominator.get(), dpow.get());
  Rational r;
  fmpq_set_fmpz_frac(r.get(), value.get(), denominator.get());
  return r;
}

void ZPoly::restrict_to(fmpz_poly_t out, int var, const Rational& q) const {
  // Term c u^i v^j with v = n/d: c n^j d^(D - j) u^i, D = deg_v f (symmetrically for u).
  const int keep = var == var_v ? var_u : var_v;
  const long D = var == var_v ? degree_v() : degree_u();
  fmpz_poly_zero(out);
  if (D < 0) return;
  std::vector<Integer> npow(D + 1), dpow(D + 1);
  fmpz_one(npow[0].get());
  fmpz_one(dpow[0].get());
  for (long k = 1; k <= D; ++k) {
    fmpz_mul(npow[k].get(), npow[k - 1].get(), q.num());
    fmpz_mul(dpow[k].get(), dpow[k - 1].get(), q.den());
  }
  Integer t, c;
  for (long i = 0; i < terms(); ++i) {
    const long e_fixed = static_cast<long>(var == var_v ? exp_v(i) : exp_u(i));
    const long e_keep = static_cast<long>(keep == var_u ? exp_u(i) : exp_v(i));
    fmpz_mul(t.get(), coeff(i), npow[e_fixed].get());
    fmpz_mul(t.get(), t.get(), dpow[D - e_fixed].get());
    fmpz_poly_get_coeff_fmpz(c.get(), out, e_keep);
    fmpz_add(c.get(), c.get(), t.get());
    fmpz_poly_set_coeff_fmpz(out, e_keep, c.get());
  }
}

int ZPoly::sign_at(const Rational& u, const Rational& v) const {
  Integer value;
  scaled_value(value.get(), *this, u, v);
  return fmpz_sgn(value.get());
}

std::uint64_t ZPoly::evaluate_mod(std::uint64_t u, std::uint64_t v, std::uint64_t modulus) const {
  nmod_t mod;
  nmod_init(&mod, modulus);
  const mp_limb_t alphas[2] = {u % modulus, v % modulus};
  return fmpz_mpoly_evaluate_all_nmod(p_, alphas, zctx(), mod);
}

namespace {
void append_monomial(std::string& out, unsigned long eu, unsigned long ev, bool after_coefficient) {
  bool star = after_coefficient;
  auto var = [&](const char* name, unsigned long e) {
    if (e == 0) return;
    if (star) out += '*';
    out += name;
    if (e > 1) out += '^' + std::to_string(e);
    star = true;
  };
  var("u", eu);
  var("v", ev);
}
}  // namespace

std::string ZPoly::str() const {
  if (is_zero()) return "0";
  std::string out;
  out.reserve(static_cast<std::size_t>(terms()) * 24);
  Integer a;
  for (long i = 0; i < terms(); ++i) {
    const fmpz* c = coeff(i);
    const bool negative = fmpz_sgn(c) < 0;
    if (i == 0) {
      if (negative) out += '-';
    } else {
      out += negative ? " - " : " + ";
    }
    fmpz_abs(a.get(), c);
    const unsigned long eu = exp_u(i), ev = exp_v(i);
    const bool monomial = eu + ev > 0;
    const bool unit = fmpz_is_one(a.get());
    if (!unit || !monomial) out += a.str();
    append_monomial(out, eu, ev, !unit || !monomial);
  }
  return out;
}

long ZPoly::max_coeff_digits() const {
  if (is_zero()) return 0;
  long best = 0;
  for (long i = 1; i < terms(); ++i)
    if (fmpz_cmpabs(coeff(i), coeff(best)) > 0) best = i;
  Integer a;
  fmpz_abs(a.get(), coeff(best));
  return static_cast<long>(a.str().size());
}

// ---------------------------------------------------------------- QPoly

QPoly::QPoly(const Rational& c) {
  fmpq_mpoly_init(p_, qctx());
  fmpq_mpoly_set_fmpq(p_, c.get(), qctx());
}
QPoly::QPoly(const ZPoly& z) {
  fmpq_mpoly_init(p_, qctx());
  fmpz_mpoly_set(p_->zpoly, z.get(), zctx());
  fmpq_one(p_->content);
  fmpq_mpoly_reduce(p_, qctx());
}
QPoly QPoly::u() {
  QPoly r;
  fmpq_mpoly_gen(r.p_, var_u, qctx());
  return r;
}
QPoly QPoly::v() {
  QPoly r;
  fmpq_mpoly_gen(r.p_, var_v, qctx());
  return r;
}
Rational QPoly::constant() const {
  Rational r;
  fmpq_mpoly_get_fmpq(r.get(), p_, qctx());
  return r;
}
QPoly QPoly::derivative(int var) const {
  QPoly r;
  fmpq_mpoly_derivative(r.p_, p_, var, qctx());
  return r;
}
QPoly QPoly::operator-() const {
  QPoly r;
  fmpq_mpoly_neg(r.p_, p_, qctx());
  return r;
}
QPoly operator+(const QPoly& a, const QPoly& b) {
  QPoly r;
  fmpq_mpoly_add(r.p_, a.p_, b.p_, qctx());
  return r;
}
QPoly operator-(const QPoly& a, const QPoly& b) {
  QPoly r;
  fmpq_mpoly_sub(r.p_, a.p_, b.p_, qctx());
  return r;
}
QPoly operator*(const QPoly& a, const QPoly& b) {
  QPoly r;
  fmpq_mpoly_mul(r.p_, a.p_, b.p_, qctx());
  return r;
}
QPoly operator*(const Rational& c, const QPoly& a) {
  QPoly r;
  fmpq_mpoly_scalar_mul_fmpq(r.p_, a.p_, c.get(), qctx());
  return r;
}
QPoly QPoly::pow(unsigned long e) const {
  QPoly r;
  if (!fmpq_mpoly_pow_ui(r.p_, p_, e, qctx())) throw std::overflow_error("QPoly::pow: exponent too large");
  return r;
}

void QPoly::denominator(fmpz_t d) const {
  if (is_zero()) {
    fmpz_one(d);
    return;
  }
  fmpz_set(d, fmpq_denref(p_->content));
}

ZPoly QPoly::scaled_to_integer(const fmpz_t d) const {
  fmpq_t c;
  fmpq_init(c);
  fmpq_mul_fmpz(c, p_->content, d);
  if (!fmpz_is_one(fmpq_denref(c))) {
    fmpq_clear(c);
    throw std::invalid_argument("QPoly::scaled_to_integer: the scaled polynomial is not integral");
  }
  ZPoly r;
  fmpz_mpoly_scalar_mul_fmpz(r.get(), p_->zpoly, fmpq_numref(c), zctx());
  fmpq_clear(c);
  return r;
}

Rational QPoly::evaluate(const Rational& u, const Rational& v) const {
  Rational r;
  Rational uu = u, vv = v;
  fmpq* vals[2] = {uu.get(), vv.get()};
  if (!fmpq_mpoly_evaluate_all_fmpq(r.get(), p_, vals, qctx()))
    throw std::overflow_error("QPoly::evaluate: value too large");
  return r;
}

std::string QPoly::str() const {
  const char* vars[2] = {"u", "v"};
  return take_flint_string(fmpq_mpoly_get_str_pretty(p_, vars, qctx()));
}

}  // namespace jetridge::polysurf
