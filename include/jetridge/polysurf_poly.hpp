// jetridge/polysurf_poly.hpp — exact rationals and bivariate polynomials in (u, v)
// for the polysurf layer: thin owning wrappers around FLINT's fmpq, fmpz_mpoly and
// fmpq_mpoly. Every polynomial lives in one shared context (variables u = index 0,
// v = index 1, lexicographic order u > v); get() hands the FLINT object to FLINT's
// own functions together with zctx() / qctx(). No floating point anywhere here.
#pragma once

#include <flint/fmpq.h>
#include <flint/fmpq_mpoly.h>
#include <flint/fmpz.h>
#include <flint/fmpz_mpoly.h>
#include <flint/fmpz_poly.h>

#include <compare>
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <type_traits>

namespace jetridge::polysurf {

// The shared bivariate contexts (thread-safe: read-only once built).
// qctx()->zctx is zctx(), so fmpq_mpoly's numerator polynomials are ZPolys.
const fmpz_mpoly_ctx_struct* zctx();
const fmpq_mpoly_ctx_struct* qctx();
inline constexpr int var_u = 0, var_v = 1;

// An exact rational number (fmpq_t, always canonical).
class Rational {
 public:
  Rational() { fmpq_init(q_); }
  Rational(long num, long den = 1);  // den != 0
  template <class T, class = std::enable_if_t<std::is_floating_point_v<T>>>
  Rational(T) = delete;  // a double would pass through long silently (0.25 -> 0): use parse or Rational(n, d)
  static Rational from_fmpq(const fmpq_t q) {
    Rational r;
    fmpq_set(r.q_, q);
    return r;
  }
  static Rational from_fmpz(const fmpz_t z) {
    Rational r;
    fmpq_set_fmpz(r.q_, z);
    return r;
  }
  Rational(const Rational& o) {
    fmpq_init(q_);
    fmpq_set(q_, o.q_);
  }
  Rational(Rational&& o) noexcept {
    fmpq_init(q_);
    fmpq_swap(q_, o.q_);
  }
  Rational& operator=(const Rational& o) { return fmpq_set(q_, o.q_), *this; }
  Rational& operator=(Rational&& o) noexcept { return fmpq_swap(q_, o.q_), *this; }
  ~Rational() { fmpq_clear(q_); }

  // "3", "-3/4", "0.15" (= 3/20), "1.5e-3", "2/0.5": exact. nullopt if malformed.
  static std::optional<Rational> parse(std::string_view text);

  fmpq* get() { return q_; }
  const fmpq* get() const { return q_; }
  const fmpz* num() const { return fmpq_numref(q_); }
  const fmpz* den() const { return fmpq_denref(q_); }
  int sign() const { return fmpq_sgn(q_); }
  bool is_zero() const { return fmpq_is_zero(q_); }
  std::string str() const;       // "-3/20", "7"
  double to_double() const;      // nearest double (for display and tests only)

  friend Rational operator+(const Rational& a, const Rational& b);
  friend Rational operator-(const Rational& a, const Rational& b);
  friend Rational operator*(const Rational& a, const Rational& b);
  friend Rational operator/(const Rational& a, const Rational& b);  // b != 0
  Rational operator-() const;
  friend bool operator==(const Rational& a, const Rational& b) { return fmpq_equal(a.q_, b.q_); }
  friend std::strong_ordering operator<=>(const Rational& a, const Rational& b) {
    const int c = fmpq_cmp(a.q_, b.q_);
    return c < 0 ? std::strong_ordering::less : c > 0 ? std::strong_ordering::greater : std::strong_ordering::equal;
  }

 private:
  fmpq_t q_;
};

// A bivariate polynomial with integer coefficients.
class ZPoly {
 public:
  ZPoly() { fmpz_mpoly_init(p_, zctx()); }
  explicit ZPoly(long c);
  ZPoly(const ZPoly& o) {
    fmpz_mpoly_init(p_, zctx());
    fmpz_mpoly_set(p_, o.p_, zctx());
  }
  ZPoly(ZPoly&& o) noexcept {
    fmpz_mpoly_init(p_, zctx());
    fmpz_mpoly_swap(p_, o.p_, zctx());
  }
  ZPoly& operator=(const ZPoly& o) { return fmpz_mpoly_set(p_, o.p_, zctx()), *this; }
  ZPoly& operator=(ZPoly&& o) noexcept { return fmpz_mpoly_swap(p_, o.p_, zctx()), *this; }
  ~ZPoly() { fmpz_mpoly_clear(p_, zctx()); }
  static ZPoly u();
  static ZPoly v();

  fmpz_mpoly_struct* get() { return p_; }
  const fmpz_mpoly_struct* get() const { return p_; }

  bool is_zero() const { return fmpz_mpoly_is_zero(p_, zctx()); }
  long terms() const { return fmpz_mpoly_length(p_, zctx()); }
  long degree_u() const { return fmpz_mpoly_degree_si(p_, var_u, zctx()); }  // -1 for zero
  long degree_v() const { return fmpz_mpoly_degree_si(p_, var_v, zctx()); }
  long total_degree() const { return fmpz_mpoly_total_degree_si(p_, zctx()); }
  // Term i (0 <= i < terms()), in the context's order (lex, highest first).
  const fmpz* coeff(long i) const { return p_->coeffs + i; }
  unsigned long exp_u(long i) const { return fmpz_mpoly_get_term_var_exp_ui(p_, i, var_u, zctx()); }
  unsigned long exp_v(long i) const { return fmpz_mpoly_get_term_var_exp_ui(p_, i, var_v, zctx()); }

  ZPoly derivative(int var) const;
  ZPoly du() const { return derivative(var_u); }
  ZPoly dv() const { return derivative(var_v); }
  ZPoly operator-() const;
  ZPoly& operator+=(const ZPoly& b);
  ZPoly& operator-=(const ZPoly& b);
  friend ZPoly operator+(const ZPoly& a, const ZPoly& b);
  friend ZPoly operator-(const ZPoly& a, const ZPoly& b);
  friend ZPoly operator*(const ZPoly& a, const ZPoly& b);
  friend ZPoly operator*(long c, const ZPoly& a);
  friend ZPoly operator*(const fmpz_t c, const ZPoly& a);
  friend bool operator==(const ZPoly& a, const ZPoly& b) { return fmpz_mpoly_equal(a.p_, b.p_, zctx()); }

  // The quotient a / b when b divides a exactly, else nullopt (b != 0).
  friend std::optional<ZPoly> divide_exact(const ZPoly& a, const ZPoly& b);
  // The positive gcd of the coefficients (0 for the zero polynomial).
  void content(fmpz_t out) const;
  // Divides by the content and makes the leading coefficient (lex order) positive;
  // returns the signed factor removed: *this(before) = factor * *this(after).
  void make_primitive(fmpz_t factor);
  void divide_exact(const fmpz_t c);  // every coefficient divisible by c != 0

  // Exact value at a rational point.
  Rational evaluate(const Rational& u, const Rational& v) const;
  // Sign (-1, 0, +1) of the value at a rational point, without forming the rational.
  int sign_at(const Rational& u, const Rational& v) const;
  // The restriction to the line {var = q} as an integer polynomial in the other variable,
  // scaled by den(q)^D (D: the degree in var) so that it is exact and has the same signs.
  void restrict_to(fmpz_poly_t out, int var, const Rational& q) const;
  // Value modulo the word-size prime `modulus` at (u, v) given modulo it.
  std::uint64_t evaluate_mod(std::uint64_t u, std::uint64_t v, std::uint64_t modulus) const;

  // "c*u^i*v^j + ..." (readable by Singular, Maple and PARI/GP), "0" for zero.
  std::string str() const;
  // Decimal digits of the largest |coefficient| (0 for the zero polynomial).
  long max_coeff_digits() const;

 private:
  fmpz_mpoly_t p_;
};

// A bivariate polynomial with rational coefficients.
class QPoly {
 public:
  QPoly() { fmpq_mpoly_init(p_, qctx()); }
  explicit QPoly(const Rational& c);
  explicit QPoly(const ZPoly& z);
  QPoly(const QPoly& o) {
    fmpq_mpoly_init(p_, qctx());
    fmpq_mpoly_set(p_, o.p_, qctx());
  }
  QPoly(QPoly&& o) noexcept {
    fmpq_mpoly_init(p_, qctx());
    fmpq_mpoly_swap(p_, o.p_, qctx());
  }
  QPoly& operator=(const QPoly& o) { return fmpq_mpoly_set(p_, o.p_, qctx()), *this; }
  QPoly& operator=(QPoly&& o) noexcept { return fmpq_mpoly_swap(p_, o.p_, qctx()), *this; }
  ~QPoly() { fmpq_mpoly_clear(p_, qctx()); }
  static QPoly u();
  static QPoly v();

  fmpq_mpoly_struct* get() { return p_; }
  const fmpq_mpoly_struct* get() const { return p_; }

  bool is_zero() const { return fmpq_mpoly_is_zero(p_, qctx()); }
  bool is_constant() const { return fmpq_mpoly_is_fmpq(p_, qctx()); }
  Rational constant() const;  // when is_constant()
  long terms() const { return fmpq_mpoly_length(p_, qctx()); }
  long degree_u() const { return fmpq_mpoly_degree_si(p_, var_u, qctx()); }
  long degree_v() const { return fmpq_mpoly_degree_si(p_, var_v, qctx()); }
  long total_degree() const { return fmpq_mpoly_total_degree_si(p_, qctx()); }

  QPoly derivative(int var) const;
  QPoly operator-() const;
  friend QPoly operator+(const QPoly& a, const QPoly& b);
  friend QPoly operator-(const QPoly& a, const QPoly& b);
  friend QPoly operator*(const QPoly& a, const QPoly& b);
  friend QPoly operator*(const Rational& c, const QPoly& a);
  QPoly pow(unsigned long e) const;
  friend bool operator==(const QPoly& a, const QPoly& b) { return fmpq_mpoly_equal(a.p_, b.p_, qctx()); }

  // The least positive integer d with d * *this integral, and d * *this.
  void denominator(fmpz_t d) const;
  ZPoly scaled_to_integer(const fmpz_t d) const;  // d * *this, which must be integral

  Rational evaluate(const Rational& u, const Rational& v) const;
  std::string str() const;

 private:
  fmpq_mpoly_t p_;
};

// RAII fmpz for local use.
class Integer {
 public:
  Integer() { fmpz_init(z_); }
  explicit Integer(long v) { fmpz_init_set_si(z_, v); }
  Integer(const Integer& o) { fmpz_init_set(z_, o.z_); }
  Integer& operator=(const Integer& o) { return fmpz_set(z_, o.z_), *this; }
  ~Integer() { fmpz_clear(z_); }
  fmpz* get() { return z_; }
  const fmpz* get() const { return z_; }
  std::string str() const;

 private:
  fmpz_t z_;
};

// FLINT keeps caches per thread (its mpz pool, prime tables) that are lost, not freed, when
// a thread exits: every thread that does exact arithmetic and then ends (std::thread,
// std::async) holds one of these until its end, which frees them (flint_cleanup()).
struct ThreadCacheRelease {
  ThreadCacheRelease() = default;
  ~ThreadCacheRelease();
  ThreadCacheRelease(const ThreadCacheRelease&) = delete;
  ThreadCacheRelease& operator=(const ThreadCacheRelease&) = delete;
};

}  // namespace jetridge::polysurf
