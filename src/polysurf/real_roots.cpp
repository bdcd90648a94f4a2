// Real root isolation (thesis §7.5.2–7.5.3): square-free part by FLINT's modular gcd, then
// Descartes' rule of signs on dyadic intervals with Vincent–Collins–Akritas bisection.
//
// For the interval (c/2^k, (c+1)/2^k) we keep q(x) = 2^(k d) f((x + c) / 2^k) up to a positive
// power of 2, whose roots in (0, 1) are those of f in the interval. Descartes' bound on them is
// the number of sign variations of (1 + x)^d q(1 / (1 + x)) (reverse, then Taylor shift by 1):
// 0 means no root, 1 exactly one; otherwise bisect: q_left(x) = 2^d q(x / 2), q_right(x) =
// q_left(x + 1). For a square-free f the bisection terminates (Vincent's theorem).
#include <jetridge/polysurf_roots.hpp>

#include <flint/nmod_poly.h>

#include "polysurf/budget.hpp"

#include <algorithm>
#include <stdexcept>

namespace jetridge::polysurf {

long sign_variations(const fmpz* coeffs, long length) {
  long changes = 0;
  int last = 0;
  for (long j = 0; j < length; ++j) {
    const int s = fmpz_sgn(coeffs + j);
    if (s == 0) continue;
    if (last != 0 && s != last) ++changes;
    last = s;
  }
  return changes;
}

int sign_at(const fmpz_poly_t f, const fmpz_t p, const fmpz_t q) {
  const slong len = fmpz_poly_length(f);
  if (len == 0) return 0;
  fmpz_t h, qpow;
  fmpz_init_set(h, f->coeffs + len - 1);
  fmpz_init_set_ui(qpow, 1);
  for (slong j = len - 2; j >= 0; --j) {
    fmpz_mul(qpow, qpow, q);
    fmpz_mul(h, h, p);
    fmpz_addmul(h, f->coeffs + j, qpow);
  }
  const int s = fmpz_sgn(h);
  fmpz_clear(h);
  fmpz_clear(qpow);
  return s;
}

int sign_at(const fmpz_poly_t f, const Rational& x) { return sign_at(f, x.num(), x.den()); }

namespace {

// Thesis §7.5.3: if f is square-free modulo a prime p that does not divide its leading
// coefficient, f is square-free (a square factor g^2 of f would stay one modulo p, with the
// same degree). One gcd in Z/p instead of FLINT's multi-modular gcd over Z, the usual case.
bool squarefree_modulo_a_prime(const fmpz_poly_t f) {
  const mp_limb_t p = (UWORD(1) << 62) - 57;  // prime
  if (fmpz_fdiv_ui(f->coeffs + f->length - 1, p) == 0) return false;
  nmod_poly_t fp, dfp, g;
  nmod_poly_init(fp, p);
  nmod_poly_init(dfp, p);
  nmod_poly_init(g, p);
  fmpz_poly_get_nmod_poly(fp, f);
  nmod_poly_derivative(dfp, fp);
  nmod_poly_gcd(g, fp, dfp);
  const bool coprime = nmod_poly_degree(g) == 0;
  nmod_poly_clear(fp);
  nmod_poly_clear(dfp);
  nmod_poly_clear(g);
  return coprime;
}

}  // namespace

void squarefree_part(fmpz_poly_t out, const fmpz_poly_t f) {
  if (fmpz_poly_is_zero(f)) throw std::invalid_argument("squarefree_part: zero polynomial");
  if (fmpz_poly_degree(f) <= 1 || squarefree_modulo_a_prime(f)) {
    fmpz_poly_primitive_part(out, f);  // also makes the leading coefficient positive
    return;
  }
  fmpz_poly_t df, g;
  fmpz_poly_init(df);
  fmpz_poly_init(g);
  fmpz_poly_derivative(df, f);
  fmpz_poly_gcd(g, f, df);
  if (fmpz_poly_degree(g) > 0)
    fmpz_poly_div(out, f, g);
  else
    fmpz_poly_set(out, f);
  fmpz_poly_primitive_part(out, out);
  fmpz_poly_clear(df);
  fmpz_poly_clear(g);
}

// ---- the bisection ----

struct UnitIntervalIsolator::Node {
  fmpz_poly_t q;
  fmpz_t c;
  long k = 0;
  bool root_at_lo = false;  // the interval's left end is an exact root (found when splitting)
  Node() {
    fmpz_poly_init(q);
    fmpz_init(c);
  }
  ~Node() {
    fmpz_poly_clear(q);
    fmpz_clear(c);
  }
};

UnitIntervalIsolator::~UnitIntervalIsolator() {
  for (Node* n : nodes_) delete n;
  if (test_) {
    fmpz_poly_clear(test_);
    delete test_;
  }
}

UnitIntervalIsolator::Node& UnitIntervalIsolator::push() {
  if (depth_ == nodes_.size()) nodes_.push_back(new Node);
  return *nodes_[depth_++];
}

namespace {

// Divides every coefficient by the largest power of 2 dividing all of them (keeps sizes down).
void remove_power_of_two(fmpz_poly_t q) {
  flint_bitcnt_t v = ~flint_bitcnt_t(0);
  for (slong j = 0; j < q->length; ++j)
    if (!fmpz_is_zero(q->coeffs + j)) v = std::min<flint_bitcnt_t>(v, fmpz_val2(q->coeffs + j));
  if (v == 0 || v == ~flint_bitcnt_t(0)) return;
  for (slong j = 0; j < q->length; ++j) fmpz_fdiv_q_2exp(q->coeffs + j, q->coeffs + j, v);
}

// Sign of q on (0, eps) for small eps: that of its lowest nonzero coefficient.
int sign_near_zero(const fmpz_poly_t q) {
  for (slong j = 0; j < q->length; ++j)
    if (const int s = fmpz_sgn(q->coeffs + j)) return s;
  return 0;
}

void emit(std::vector<DyadicRoot>& out, const fmpz_t c, long k, bool exact, int sign) {
  out.emplace_back();
  DyadicRoot& r = out.back();
  fmpz_set(r.c.get(), c);
  r.k = k;
  r.exact = exact;
  r.sign_right_of_lo = sign;
}

}  // namespace

long UnitIntervalIsolator::isolate(const fmpz_poly_t f, std::vector<DyadicRoot>& out) {
  out.clear();
  const slong d = fmpz_poly_degree(f);
  if (d < 1) throw std::invalid_argument("UnitIntervalIsolator: degree < 1");
  if (!test_) {
    test_ = new fmpz_poly_struct;
    fmpz_poly_init(test_);
  }
  fmpz_t zero, one;
  fmpz_init(zero);
  fmpz_init_set_ui(one, 1);
  if (fmpz_is_zero(f->coeffs)) emit(out, zero, 0, true, 0);

  long tests = 0;
  depth_ = 0;
  {
    Node& root = push();
    fmpz_poly_set(root.q, f);
    fmpz_zero(root.c);
    root.k = 0;
    root.root_at_lo = false;
  }
  while (depth_ > 0) {
    if ((tests & 31) == 31) detail::poll();  // a limit reached: the nodes stay owned by the isolator
    Node& n = *nodes_[--depth_];  // popped; its slot is reused below as the left child
    if (n.root_at_lo) emit(out, n.c, n.k, true, 0);
    // Descartes' bound for the roots of q in (0, 1).
    ++tests;
    fmpz_poly_fit_length(test_, d + 1);
    for (slong j = 0; j <= d; ++j) fmpz_set(test_->coeffs + j, n.q->coeffs + (d - j));
    _fmpz_poly_set_length(test_, d + 1);
    _fmpz_poly_taylor_shift(test_->coeffs, one, d + 1);
    const long v = sign_variations(test_->coeffs, d + 1);
    if (v == 0) continue;
    if (v == 1) {
      emit(out, n.c, n.k, false, sign_near_zero(n.q));
      continue;
    }
    // Split at the midpoint (2c + 1) / 2^(k+1). The left child takes this node's slot: n is
    // nodes_[depth_], so push() returns n itself first; build the right child second.
    Node& left = push();  // == n
    for (slong j = 0; j < d; ++j) fmpz_mul_2exp(left.q->coeffs + j, left.q->coeffs + j, d - j);
    remove_power_of_two(left.q);
    fmpz_mul_2exp(left.c, left.c, 1);
    left.k += 1;
    left.root_at_lo = false;  // emitted above
    // The right child, pushed next; then the two are swapped so that the left one is on top of
    // the stack, processed first: the roots come out sorted.
    Node& right = push();
    fmpz_poly_set(right.q, left.q);
    _fmpz_poly_taylor_shift(right.q->coeffs, one, d + 1);
    fmpz_add_ui(right.c, left.c, 1);
    right.k = left.k;
    right.root_at_lo = fmpz_is_zero(right.q->coeffs);
    std::swap(nodes_[depth_ - 1], nodes_[depth_ - 2]);
  }
  {
    fmpz_t f1;  // f(1)
    fmpz_init(f1);
    for (slong j = 0; j <= d; ++j) fmpz_add(f1, f1, f->coeffs + j);
    if (fmpz_is_zero(f1)) emit(out, one, 0, true, 0);
    fmpz_clear(f1);
  }
  fmpz_clear(zero);
  fmpz_clear(one);
  return tests;
}

// ---- rational intervals ----

namespace {

Rational dyadic(const fmpz_t c, long k) {
  Rational r;
  fmpz_t den;
  fmpz_init(den);
  fmpz_one(den);
  fmpz_mul_2exp(den, den, static_cast<flint_bitcnt_t>(k));
  fmpq_set_fmpz_frac(r.get(), c, den);
  fmpz_clear(den);
  return r;
}

}  // namespace

std::vector<RealRoot> real_roots_unit_interval_squarefree(const fmpz_poly_t f) {
  UnitIntervalIsolator iso;
  std::vector<DyadicRoot> d;
  iso.isolate(f, d);
  std::vector<RealRoot> out;
  out.reserve(d.size());
  fmpz_t c1;
  fmpz_init(c1);
  for (const DyadicRoot& r : d) {
    RealRoot x;
    x.lo = dyadic(r.c.get(), r.k);
    if (r.exact) {
      x.hi = x.lo;
    } else {
      fmpz_add_ui(c1, r.c.get(), 1);
      x.hi = dyadic(c1, r.k);
    }
    x.sign_right_of_lo = r.sign_right_of_lo;
    out.push_back(std::move(x));
  }
  fmpz_clear(c1);
  return out;
}

std::vector<RealRoot> real_roots(const fmpz_poly_t f, const Rational& lo, const Rational& hi) {
  if (fmpz_poly_is_zero(f)) throw std::invalid_argument("real_roots: zero polynomial");
  if (hi < lo) throw std::invalid_argument("real_roots: empty interval");
  if (lo == hi) {
    if (sign_at(f, lo) != 0) return {};
    RealRoot r;
    r.lo = r.hi = lo;
    return {r};
  }
  fmpz_poly_t s;
  fmpz_poly_init(s);
  squarefree_part(s, f);
  std::vector<RealRoot> out;
  const slong d = fmpz_poly_degree(s);
  if (d >= 1) {
    // x = (A + W t) / c with c the common denominator of lo and hi: g(t) = c^d s(x), t in [0, 1].
    fmpz_t c, A, W;
    fmpz_init(c);
    fmpz_init(A);
    fmpz_init(W);
    fmpz_lcm(c, lo.den(), hi.den());
    const Rational width = hi - lo;
    fmpz_divexact(A, c, lo.den());
    fmpz_mul(A, A, lo.num());
    fmpz_divexact(W, c, width.den());
    fmpz_mul(W, W, width.num());
    fmpz_poly_t F, lin, g;
    fmpz_poly_init(F);
    fmpz_poly_init(lin);
    fmpz_poly_init(g);
    fmpz_poly_set(F, s);
    fmpz_t cp;
    fmpz_init_set_ui(cp, 1);
    for (slong j = d - 1; j >= 0; --j) {
      fmpz_mul(cp, cp, c);
      fmpz_mul(F->coeffs + j, F->coeffs + j, cp);
    }
    fmpz_poly_set_coeff_fmpz(lin, 0, A);
    fmpz_poly_set_coeff_fmpz(lin, 1, W);
    fmpz_poly_compose(g, F, lin);
    // s has a positive leading coefficient and W > 0, so g does too: primitive_part only
    // divides by the positive content, and g(t) has the sign of s(x): sign_right_of_lo carries over.
    fmpz_poly_primitive_part(g, g);
    for (RealRoot& r : real_roots_unit_interval_squarefree(g)) {
      RealRoot x;
      x.lo = lo + width * r.lo;
      x.hi = r.exact() ? x.lo : lo + width * r.hi;
      x.sign_right_of_lo = r.sign_right_of_lo;
      out.push_back(std::move(x));
    }
    fmpz_clear(cp);
    fmpz_poly_clear(F);
    fmpz_poly_clear(lin);
    fmpz_poly_clear(g);
    fmpz_clear(c);
    fmpz_clear(A);
    fmpz_clear(W);
  }
  fmpz_poly_clear(s);
  return out;
}

std::vector<RealRoot> real_roots(const fmpz_poly_t f) {
  if (fmpz_poly_is_zero(f)) throw std::invalid_argument("real_roots: zero polynomial");
  const slong d = fmpz_poly_degree(f);
  if (d < 1) return {};
  // Cauchy: every root has |x| < 1 + max |f_j| / |f_d| <= 2^e.
  slong top = 0;
  for (slong j = 0; j < d; ++j) top = std::max<slong>(top, static_cast<slong>(fmpz_bits(f->coeffs + j)));
  const slong lead = static_cast<slong>(fmpz_bits(f->coeffs + d));
  const slong e = std::max<slong>(1, top - lead + 2);
  fmpz_t b;
  fmpz_init_set_ui(b, 1);
  fmpz_mul_2exp(b, b, static_cast<flint_bitcnt_t>(e));
  const Rational B = Rational::from_fmpz(b);
  fmpz_clear(b);
  return real_roots(f, -B, B);
}

void refine_root(const fmpz_poly_t f, RealRoot& root, const Rational& width) {
  if (width.sign() <= 0) throw std::invalid_argument("refine_root: width must be positive");
  if (root.exact()) return;
  fmpz_poly_t s;
  fmpz_poly_init(s);
  squarefree_part(s, f);
  while (root.hi - root.lo > width) {
    const Rational m = (root.lo + root.hi) / Rational(2);
    const int sm = sign_at(s, m);
    if (sm == 0) {
      root.lo = root.hi = m;
      root.sign_right_of_lo = 0;
      break;
    }
    if (sm == root.sign_right_of_lo)
      root.lo = m;
    else
      root.hi = m;
  }
  fmpz_poly_clear(s);
}

}  // namespace jetridge::polysurf
