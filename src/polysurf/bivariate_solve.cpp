// Modular subresultants with certified bounds (see bivariate_solve.hpp).
#include "polysurf/bivariate_solve.hpp"

#include "polysurf/budget.hpp"

#include <flint/fmpz.h>
#include <flint/nmod_poly.h>
#include <flint/ulong_extras.h>

#include <algorithm>
#include <cmath>
#include <exception>
#include <memory>
#include <mutex>
#include <thread>

namespace jetridge::polysurf::detail {

namespace {

using Vec = std::vector<ulong>;

struct Field {
  nmod_t mod;
  explicit Field(ulong p) { nmod_init(&mod, p); }
  ulong mul(ulong a, ulong b) const { return nmod_mul(a, b, mod); }
  ulong add(ulong a, ulong b) const { return nmod_add(a, b, mod); }
  ulong sub(ulong a, ulong b) const { return nmod_sub(a, b, mod); }
  ulong inv(ulong a) const { return n_invmod(a, mod.n); }
  ulong pow(ulong a, long e) const { return n_powmod2_ui_preinv(a, static_cast<ulong>(e), mod.n, mod.ninv); }
};

long degree_of(const Vec& v) {
  long d = static_cast<long>(v.size()) - 1;
  while (d >= 0 && v[static_cast<std::size_t>(d)] == 0) --d;
  return d;
}

// w * t mod p with w's Shoup constant: two word products, no division (the hot loop).
struct Shoup {
  ulong w = 0, pre = 0;
  Shoup() = default;
  Shoup(ulong w_, ulong p) : w(w_), pre(n_mulmod_precomp_shoup(w_, p)) {}
  ulong operator()(ulong t, ulong p) const { return n_mulmod_shoup(w, t, pre, p); }
};

// A <- lc(B)^(deg A - deg B + 1) A mod B, division-free (deg A >= deg B >= 1; A is resized
// to deg B coefficients). Each elimination step multiplies A by lc(B), so the power is exact
// even when a coefficient to eliminate is already zero: prem is unique.
void prem_in_place(const Field& F, Vec& A, long da, const Vec& B, long db) {
  const ulong p = F.mod.n;
  const Shoup lb(B[static_cast<std::size_t>(db)], p);
  for (long k = da; k >= db; --k) {
    const ulong t = A[static_cast<std::size_t>(k)];
    const long shift = k - db;
    for (long j = 0; j < shift; ++j) A[static_cast<std::size_t>(j)] = lb(A[static_cast<std::size_t>(j)], p);
    if (t == 0) {
      for (long j = shift; j < k; ++j) A[static_cast<std::size_t>(j)] = lb(A[static_cast<std::size_t>(j)], p);
    } else {
      const Shoup tt(t, p);
      for (long j = shift; j < k; ++j)
        A[static_cast<std::size_t>(j)] =
            F.sub(lb(A[static_cast<std::size_t>(j)], p), tt(B[static_cast<std::size_t>(j - shift)], p));
    }
  }
  A.resize(static_cast<std::size_t>(db));
}

// The normal Lazard–Ducos sequence at one point (the same values as the formulas over Z[x]):
//   S_q = lc(g)^(p-q-1) g,  s = lc(g)^(p-q),  A = g,  B = prem(f, g) = S_{q-1},
//   then while deg B > 0: next = prem(A, B) / (s lc(A)), A = B, s = lc(A), B = next (= S_{deg B - 1}).
// Normal: every degree drops by exactly one. The vectors are kept up to a scalar, as fractions
// n / d, so the only inversion is one per point at the end (prem is homogeneous:
// prem(alpha A, beta B) = alpha beta^2 prem(A, B) when deg A = deg B + 1).
// out[j] = S_j for j <= kmax; false if the sequence is not normal there.
struct Scratch {
  Vec A, B, next;
  std::vector<Vec> raw;            // S_j up to its scalar
  std::vector<ulong> num, den;     // scalar of S_j = num / den
};
bool normal_sequence(const Field& F, const Vec& f, const Vec& g, int kmax, std::vector<Vec>& out, Scratch& w) {
  const long p = static_cast<long>(f.size()) - 1, q = static_cast<long>(g.size()) - 1;
  if (f.back() == 0 || g.back() == 0) return false;
  const std::size_t K = static_cast<std::size_t>(kmax + 1);
  w.raw.resize(K);
  w.num.assign(K, 1);
  w.den.assign(K, 1);
  const ulong lg = g.back();
  if (q <= kmax) {
    w.raw[static_cast<std::size_t>(q)] = g;
    w.num[static_cast<std::size_t>(q)] = F.pow(lg, p - q - 1);
  }
  ulong sn = F.pow(lg, p - q), sd = 1;  // s
  ulong bn = 1, bd = 1;                 // B = (bn / bd) * w.B
  w.A = g;
  w.B = f;
  prem_in_place(F, w.B, p, g, q);
  long d = q;
  while (true) {
    const long e = degree_of(w.B);
    if (e != d - 1) return false;
    if (d - 1 <= kmax) {
      w.raw[static_cast<std::size_t>(d - 1)] = w.B;
      w.num[static_cast<std::size_t>(d - 1)] = bn;
      w.den[static_cast<std::size_t>(d - 1)] = bd;
    }
    if (e == 0) break;
    const ulong lcA = w.A[static_cast<std::size_t>(d)];
    w.next = w.A;
    prem_in_place(F, w.next, d, w.B, e);
    // next = prem(A, B) / (s lc(A)); with A = (an/ad) w.A, B = (bn/bd) w.B its scalar is
    // (an/ad) (bn/bd)^2 / ((sn/sd) (an/ad) lcA) = bn^2 sd / (bd^2 sn lcA): A's scalar cancels.
    const ulong nn = F.mul(F.mul(bn, bn), sd), nd = F.mul(F.mul(F.mul(bd, bd), sn), lcA);
    // A <- B, s <- lc(A) = (bn / bd) lc(w.B)
    std::swap(w.A, w.B);
    sn = F.mul(bn, w.A[static_cast<std::size_t>(e)]);
    sd = bd;
    std::swap(w.B, w.next);
    bn = nn;
    bd = nd;
    d = e;
  }
  // One inversion: the product of the denominators (all nonzero: products of nonzero leading
  // coefficients), then each inverse by prefix products.
  std::vector<ulong> prefix(K + 1, 1);
  for (std::size_t j = 0; j < K; ++j) prefix[j + 1] = F.mul(prefix[j], w.den[j]);
  ulong inv = F.inv(prefix[K]);
  out.resize(K);
  for (std::size_t j = K; j-- > 0;) {
    const ulong inv_j = F.mul(inv, prefix[j]);  // 1 / den[j]
    inv = F.mul(inv, w.den[j]);
    const ulong c = F.mul(w.num[j], inv_j);
    Vec& o = out[j];
    o = w.raw[j];
    for (ulong& a : o) a = F.mul(a, c);
  }
  return true;
}

// Garner's mixed-radix Chinese remaindering for a fixed list of word primes: the digits
// y_k = (r_k - (y_0 + y_1 m_0 + ... + y_{k-1} m_0..m_{k-2})) / (m_0..m_{k-1}) mod m_k with Shoup
// constants, then the integer in the symmetric range by Horner on limbs. Any prefix of the
// primes can be used (smaller outputs need fewer).
class Garner {
 public:
  explicit Garner(const std::vector<ulong>& m) : m_(m), n_(m.size()) {
    mod_.resize(n_ * n_);
    inv_.resize(n_);
    for (std::size_t k = 0; k < n_; ++k) {
      ulong prod = 1;
      for (std::size_t j = 0; j < k; ++j) {
        const ulong mj = m_[j] % m_[k];
        mod_[k * n_ + j] = Shoup(mj, m_[k]);
        prod = n_mulmod2(prod, mj, m_[k]);
      }
      inv_[k] = Shoup(k == 0 ? 1 : n_invmod(prod, m_[k]), m_[k]);
    }
    // M_n and M_n / 2 for every prefix length n (limbs, little-endian).
    prefix_.resize(n_ + 1);
    prefix_[0] = {1};
    for (std::size_t k = 0; k < n_; ++k) {
      std::vector<ulong> x = prefix_[k];
      x.push_back(mpn_mul_1(x.data(), x.data(), static_cast<mp_size_t>(x.size()), m_[k]));
      while (x.size() > 1 && x.back() == 0) x.pop_back();
      prefix_[k + 1] = std::move(x);
    }
  }
  // out = the integer in (-M/2, M/2] congruent to r[k] mod m_k, k < n (M = m_0 .. m_{n-1}).
  void reconstruct(Integer& out, const ulong* r, std::size_t n, std::vector<ulong>& scratch) const {
    std::vector<ulong>& y = scratch;
    y.resize(n + 1);
    for (std::size_t k = 0; k < n; ++k) {
      const ulong mk = m_[k];
      ulong s = 0;
      for (std::size_t j = k; j-- > 0;) {  // s = y_j + m_j s  (mod m_k)
        const ulong yj = y[j] >= mk ? y[j] - mk : y[j];
        s = mod_[k * n_ + j](s, mk);
        s = n_addmod(s, yj, mk);
      }
      const ulong rk = r[k] >= mk ? r[k] % mk : r[k];
      y[k] = inv_[k](n_submod(rk, s, mk), mk);
    }
    // X = y_0 + m_0 (y_1 + m_1 (y_2 + ...)) in limbs.
    std::vector<ulong> X(n + 1, 0);
    mp_size_t len = 1;
    X[0] = y[n - 1];
    for (std::size_t k = n - 1; k-- > 0;) {
      const ulong carry = mpn_mul_1(X.data(), X.data(), len, m_[k]);
      if (carry) X[static_cast<std::size_t>(len++)] = carry;
      if (mpn_add_1(X.data(), X.data(), len, y[k])) X[static_cast<std::size_t>(len++)] = 1;
    }
    while (len > 1 && X[static_cast<std::size_t>(len - 1)] == 0) --len;
    // Symmetric range: X > M / 2 means X - M (compare 2X with M).
    const std::vector<ulong>& M = prefix_[n];
    std::vector<ulong> twoX(static_cast<std::size_t>(len) + 1, 0);
    twoX[static_cast<std::size_t>(len)] = mpn_lshift(twoX.data(), X.data(), len, 1);
    mp_size_t tl = len + 1;
    while (tl > 1 && twoX[static_cast<std::size_t>(tl - 1)] == 0) --tl;
    const mp_size_t ml = static_cast<mp_size_t>(M.size());
    const bool big = tl > ml || (tl == ml && mpn_cmp(twoX.data(), M.data(), ml) > 0);
    if (!big) {
      fmpz_set_ui_array(out.get(), X.data(), len);
      return;
    }
    std::vector<ulong> D(M);  // M - X
    mpn_sub(D.data(), M.data(), ml, X.data(), len);
    mp_size_t dl = ml;
    while (dl > 1 && D[static_cast<std::size_t>(dl - 1)] == 0) --dl;
    fmpz_set_ui_array(out.get(), D.data(), dl);
    fmpz_neg(out.get(), out.get());
  }

 private:
  std::vector<ulong> m_;
  std::size_t n_;
  std::vector<Shoup> mod_;  // m_j mod m_k at [k n + j]
  std::vector<Shoup> inv_;  // 1 / (m_0 .. m_{k-1}) mod m_k
  std::vector<std::vector<ulong>> prefix_;
};

// The 62-bit primes below 2^62 in decreasing order until their product exceeds 2^bits: one
// list for the process, extended on demand (the fibre solving's bounds reach 10^5 primes,
// seconds of primality tests each time), the search polled for the limits.
std::vector<ulong> word_primes(double bits) {
  static std::mutex mutex;
  static std::vector<ulong> list;
  static std::vector<double> log_product;  // log2 of the product of the first k + 1
  std::lock_guard<std::mutex> lock(mutex);
  ulong pr = list.empty() ? (UWORD(1) << 62) + 1 : list.back();
  for (long k = 0; log_product.empty() || log_product.back() < bits; ++k) {
    if ((k & 255) == 255) poll();
    do pr -= 2;
    while (!n_is_prime(pr));
    list.push_back(pr);
    log_product.push_back((log_product.empty() ? 0.0 : log_product.back()) + std::log2(static_cast<double>(pr)));
  }
  const std::size_t n = static_cast<std::size_t>(std::lower_bound(log_product.begin(), log_product.end(), bits) -
                                                 log_product.begin()) + 1;
  return std::vector<ulong>(list.begin(), list.begin() + static_cast<long>(std::min(n, list.size())));
}

double l1_bits(const YPoly& P) {
  Integer sum, a;
  for (const XPoly& c : P.c)
    for (slong i = 0; i <= c.degree(); ++i) {
      fmpz_abs(a.get(), c.get()->coeffs + i);
      fmpz_add(sum.get(), sum.get(), a.get());
    }
  return static_cast<double>(fmpz_bits(sum.get()));  // >= log2(sum)
}

long x_degree(const YPoly& P) {
  long d = 0;
  for (const XPoly& c : P.c) d = std::max(d, c.degree());
  return d;
}

}  // namespace

void make_primitive(XPoly& p) {
  if (p.is_zero()) return;
  fmpz_poly_primitive_part(p.get(), p.get());
  if (fmpz_sgn(fmpz_poly_lead(p.get())) < 0) fmpz_poly_neg(p.get(), p.get());
}

XPoly gcd(const XPoly& a, const XPoly& b) {
  XPoly g;
  fmpz_poly_gcd(g.get(), a.get(), b.get());
  make_primitive(g);
  return g;
}

XPoly exact_quotient(const XPoly& a, const XPoly& b) {
  XPoly q;
  if (!fmpz_poly_divides(q.get(), a.get(), b.get())) throw std::logic_error("exact_quotient: not a divisor");
  return q;
}

std::vector<YPoly> modular_subresultants(const YPoly& F, const YPoly& G, int kmax, ModularStats* stats, int threads) {
  const long p = F.degree(), q = G.degree();
  if (q < 1 || p <= q || kmax < 0 || kmax > q) throw std::invalid_argument("modular_subresultants: degrees");
  const long dF = x_degree(F), dG = x_degree(G);
  const long N = q * dF + p * dG + 1;  // points: the bound for S_0 (the largest) + 1
  const double lF = l1_bits(F), lG = l1_bits(G);
  const double bits = static_cast<double>(q) * lF + static_cast<double>(p) * lG + 2;
  // Output layout: coefficient i of S_j at index j (j + 1) / 2 + i.
  const int outputs = (kmax + 1) * (kmax + 2) / 2;
  // Primes: 62-bit, from a fixed start, until their product exceeds 2^bits.
  const std::vector<ulong> primes = word_primes(bits);
  const std::size_t np = primes.size();
  // The memory of this step: the residues (outputs x points x primes words), each thread's
  // values at the points, and the integer outputs (S_j's own degree and size bounds).
  {
    const int nthreads = threads <= 0 ? std::max(1, static_cast<int>(std::thread::hardware_concurrency())) : threads;
    double need = 8.0 * outputs * static_cast<double>(N) * (static_cast<double>(np) + 3.0 * nthreads) +
                  (np > 1024 ? 64.0 * static_cast<double>(np) * std::log2(static_cast<double>(np))
                             : 20.0 * static_cast<double>(np) * static_cast<double>(np));  // the CRT's tables
    for (int j = 0; j <= kmax; ++j)
      need += (j + 1.0) * static_cast<double>(std::min(N, (q - j) * dF + (p - j) * dG + 1)) *
              ((static_cast<double>(q - j) * lF + static_cast<double>(p - j) * lG) / 8.0 + 16.0);
    reserve(need, "the subresultants (degrees " + std::to_string(p) + ", " + std::to_string(q) + " in the eliminated "
                  "variable, " + std::to_string(N - 1) + " in the other, " + std::to_string(static_cast<long>(bits)) +
                  "-bit bound)");
  }
  Budget* const budget = current_budget();
  std::exception_ptr worker_error;
  // residues[o][e * np + k]: coefficient x^e of output o modulo primes[k].
  std::vector<std::vector<ulong>> residues(static_cast<std::size_t>(outputs),
                                           std::vector<ulong>(static_cast<std::size_t>(N) * np, 0));
  std::mutex failure_mutex;
  std::string failure;
  const auto run_prime = [&](std::size_t k) {
    const Field Fd(primes[k]);
    const auto reduce = [&](const YPoly& P) {
      std::vector<Vec> r(P.c.size());
      for (std::size_t j = 0; j < P.c.size(); ++j) {
        nmod_poly_t t;
        nmod_poly_init(t, primes[k]);
        fmpz_poly_get_nmod_poly(t, P.c[j].get());
        r[j].assign(t->coeffs, t->coeffs + t->length);
        nmod_poly_clear(t);
      }
      return r;
    };
    const std::vector<Vec> Fr = reduce(F), Gr = reduce(G);
    // The coefficients (polynomials in x) at x = 1, 2, 3, ... by forward differences: one
    // addition per coefficient and degree at each step, no multiplication.
    struct Differences {
      std::vector<Vec> d;  // d[j][i] = (Delta^i c_j)(x)
      void init(const Field& Fd, const std::vector<Vec>& P) {
        d.resize(P.size());
        for (std::size_t j = 0; j < P.size(); ++j) {
          const Vec& c = P[j];
          const std::size_t n = c.size();
          Vec& t = d[j];
          t.assign(n, 0);
          for (std::size_t x = 1; x <= n; ++x) {  // values at x = 1..n
            ulong acc = 0;
            for (std::size_t i = n; i-- > 0;) acc = Fd.add(Fd.mul(acc, x), c[i]);
            t[x - 1] = acc;
          }
          for (std::size_t i = 1; i < n; ++i)  // in place: t[i] = Delta^i c(1)
            for (std::size_t m = n - 1; m >= i; --m) t[m] = Fd.sub(t[m], t[m - 1]);
        }
      }
      void values(Vec& out) const {
        out.resize(d.size());
        for (std::size_t j = 0; j < d.size(); ++j) out[j] = d[j].empty() ? 0 : d[j][0];
      }
      void step(const Field& Fd) {
        for (Vec& t : d)
          for (std::size_t i = 0; i + 1 < t.size(); ++i) t[i] = Fd.add(t[i], t[i + 1]);
      }
    };
    Differences DF, DG;
    DF.init(Fd, Fr);
    DG.init(Fd, Gr);
    std::vector<ulong> xs;
    std::vector<std::vector<ulong>> ys(static_cast<std::size_t>(outputs));
    Vec f, g;
    std::vector<Vec> S;
    Scratch scratch;
    long rejected = 0;
    for (ulong x = 1; static_cast<long>(xs.size()) < N; ++x, DF.step(Fd), DG.step(Fd)) {
      if ((x & 15) == 0 && budget) budget->poll();
      DF.values(f);
      DG.values(g);
      if (!normal_sequence(Fd, f, g, kmax, S, scratch)) {
        if (++rejected > 64 && xs.empty()) {
          std::lock_guard<std::mutex> lock(failure_mutex);
          failure = "the subresultant sequence is not normal";
          return;
        }
        continue;
      }
      xs.push_back(x);
      for (int j = 0; j <= kmax; ++j)
        for (int i = 0; i <= j; ++i) {
          const Vec& s = S[static_cast<std::size_t>(j)];
          ys[static_cast<std::size_t>(j * (j + 1) / 2 + i)].push_back(
              static_cast<std::size_t>(i) < s.size() ? s[static_cast<std::size_t>(i)] : 0);
        }
      if (rejected > N) {
        std::lock_guard<std::mutex> lock(failure_mutex);
        failure = "too many non-normal points";
        return;
      }
    }
    // One subproduct tree and one set of interpolation weights for all outputs.
    mp_ptr* tree = _nmod_poly_tree_alloc(N);
    _nmod_poly_tree_build(tree, xs.data(), N, Fd.mod);
    std::vector<ulong> weights(static_cast<std::size_t>(N)), coeffs(static_cast<std::size_t>(N));
    _nmod_poly_interpolation_weights(weights.data(), tree, N, Fd.mod);
    for (int o = 0; o < outputs; ++o) {
      if (budget) {
        try {
          budget->poll();
        } catch (...) {
          _nmod_poly_tree_free(tree, N);
          throw;
        }
      }
      _nmod_poly_interpolate_nmod_vec_fast_precomp(coeffs.data(), ys[static_cast<std::size_t>(o)].data(), tree,
                                                   weights.data(), N, Fd.mod);
      for (long e = 0; e < N; ++e)
        residues[static_cast<std::size_t>(o)][static_cast<std::size_t>(e) * np + k] = coeffs[static_cast<std::size_t>(e)];
    }
    _nmod_poly_tree_free(tree, N);
  };
  // 0: all cores, the rule of every threads option.
  if (threads <= 0) threads = std::max(1, static_cast<int>(std::thread::hardware_concurrency()));
  if (threads == 1) {
    for (std::size_t k = 0; k < np && failure.empty(); ++k) run_prime(k);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        const ThreadCacheRelease release;
        const BudgetScope scope(budget);
        try {
          for (std::size_t k = static_cast<std::size_t>(t); k < np; k += static_cast<std::size_t>(threads)) {
            {
              std::lock_guard<std::mutex> lock(failure_mutex);
              if (!failure.empty() || worker_error) return;
            }
            run_prime(k);
          }
        } catch (...) {  // a limit reached or out of memory: rethrown on the calling thread
          std::lock_guard<std::mutex> lock(failure_mutex);
          if (!worker_error) worker_error = std::current_exception();
        }
      });
    for (std::thread& th : pool) th.join();
  }
  if (worker_error) std::rethrow_exception(worker_error);
  if (!failure.empty()) throw NotNormal(failure);

  // Chinese remaindering of each coefficient, on both threads. Garner's tables take
  // 20 primes^2 bytes: past 1024 primes (a 63000-bit bound) FLINT's product tree instead, with
  // all the primes for every output (the same integers: each fits their product).
  const bool tree = np > 1024;
  std::unique_ptr<Garner> garner;
  fmpz_comb_t comb;
  if (tree) fmpz_comb_init(comb, primes.data(), static_cast<slong>(np));
  else garner = std::make_unique<Garner>(primes);
  struct CombRelease {
    fmpz_comb_struct* c;
    ~CombRelease() {
      if (c) fmpz_comb_clear(c);
    }
  } comb_release{tree ? comb : nullptr};
  std::vector<YPoly> out(static_cast<std::size_t>(kmax + 1));
  struct Job {
    const std::vector<ulong>* r;
    XPoly* X;
    long terms;
    std::size_t nprimes;
  };
  std::vector<Job> jobs;
  for (int j = 0; j <= kmax; ++j) {
    YPoly& Sj = out[static_cast<std::size_t>(j)];
    Sj.c.resize(static_cast<std::size_t>(j + 1));
    // S_j's own bounds: degree (q - j) dF + (p - j) dG, bits (q - j) l1(F) + (p - j) l1(G).
    const long terms = std::min(N, (q - j) * dF + (p - j) * dG + 1);
    const double bits_j = static_cast<double>(q - j) * lF + static_cast<double>(p - j) * lG + 2;
    std::size_t nj = 0;
    for (double have = 0; nj < np && have < bits_j; ++nj) have += std::log2(static_cast<double>(primes[nj]));
    for (int i = 0; i <= j; ++i)
      jobs.push_back({&residues[static_cast<std::size_t>(j * (j + 1) / 2 + i)], &Sj.c[static_cast<std::size_t>(i)],
                      terms, nj});
  }
  for (Job& jb : jobs) fmpz_poly_fit_length(jb.X->get(), jb.terms);
  const auto run_crt = [&](int t) {
    Integer c;
    std::vector<ulong> scratch;
    fmpz_comb_temp_t temp;
    if (tree) fmpz_comb_temp_init(temp, comb);
    struct TempRelease {
      fmpz_comb_temp_struct* t;
      ~TempRelease() {
        if (t) fmpz_comb_temp_clear(t);
      }
    } temp_release{tree ? temp : nullptr};
    for (Job& jb : jobs)
      for (long e = t; e < jb.terms; e += threads) {
        if (budget) budget->poll();  // one reconstruction is O(primes^2): thousands of primes take ms
        if (tree) fmpz_multi_CRT_ui(c.get(), jb.r->data() + static_cast<std::size_t>(e) * np, comb, temp, 1);
        else garner->reconstruct(c, jb.r->data() + static_cast<std::size_t>(e) * np, jb.nprimes, scratch);
        fmpz_swap(jb.X->get()->coeffs + e, c.get());
      }
  };
  if (threads == 1) {
    run_crt(0);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        const ThreadCacheRelease release;
        const BudgetScope scope(budget);
        try {
          run_crt(t);
        } catch (...) {
          std::lock_guard<std::mutex> lock(failure_mutex);
          if (!worker_error) worker_error = std::current_exception();
        }
      });
    for (std::thread& th : pool) th.join();
  }
  if (worker_error) std::rethrow_exception(worker_error);
  for (Job& jb : jobs) {
    _fmpz_poly_set_length(jb.X->get(), jb.terms);
    _fmpz_poly_normalise(jb.X->get());
  }
  for (YPoly& Sj : out) Sj.normalize();
  if (stats) {
    stats->primes = static_cast<long>(np);
    stats->points = N;
    stats->degree_bound = N - 1;
    stats->bits_bound = static_cast<long>(bits);
  }
  return out;
}

}  // namespace jetridge::polysurf::detail
