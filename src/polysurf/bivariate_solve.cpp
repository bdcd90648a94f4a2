// Modular subresultants with certified bounds (see bivariate_solve.hpp).
#include "polysurf/bivariate_solve.hpp"

#include <flint/fmpz.h>
#include <flint/nmod_poly.h>
#include <flint/ulong_extras.h>

#include <algorithm>
#include <cmath>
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

void trim(Vec& v) { v.resize(static_cast<std::size_t>(degree_of(v) + 1)); }

// c * A mod B over the field (B != 0), c = lc(B)^(deg A - deg B + 1): the pseudo-remainder.
Vec prem(const Field& F, Vec A, const Vec& B) {
  const long db = degree_of(B);
  const ulong lb = B[static_cast<std::size_t>(db)], ilb = F.inv(lb);
  const long da = degree_of(A);
  for (long k = da; k >= db; --k) {
    const ulong t = F.mul(A[static_cast<std::size_t>(k)], ilb);
    if (t == 0) continue;
    for (long j = 0; j <= db; ++j)
      A[static_cast<std::size_t>(k - db + j)] =
          F.sub(A[static_cast<std::size_t>(k - db + j)], F.mul(t, B[static_cast<std::size_t>(j)]));
  }
  A.resize(static_cast<std::size_t>(std::max(db, 0L)));
  trim(A);
  const ulong c = F.pow(lb, da - db + 1);
  for (ulong& a : A) a = F.mul(a, c);
  return A;
}

void scale(const Field& F, Vec& v, ulong c) {
  for (ulong& a : v) a = F.mul(a, c);
}

// The normal Lazard–Ducos sequence at one point: out[j] = S_j for j <= kmax; false if the
// sequence is not normal there.
bool normal_sequence(const Field& F, const Vec& f, const Vec& g, int kmax, std::vector<Vec>& out) {
  const long p = static_cast<long>(f.size()) - 1, q = static_cast<long>(g.size()) - 1;
  if (f.back() == 0 || g.back() == 0) return false;
  out.assign(static_cast<std::size_t>(kmax + 1), Vec());
  const ulong lg = g.back();
  if (q <= kmax) {
    Vec s = g;
    scale(F, s, F.pow(lg, p - q - 1));
    out[static_cast<std::size_t>(q)] = std::move(s);
  }
  ulong s = F.pow(lg, p - q);
  Vec A = g, B = prem(F, f, g);
  while (true) {
    const long d = degree_of(A), e = degree_of(B);
    if (e != d - 1) return false;
    if (d - 1 <= kmax) out[static_cast<std::size_t>(d - 1)] = B;
    if (e == 0) return true;
    const ulong den = F.mul(s, A[static_cast<std::size_t>(d)]);
    Vec next = prem(F, A, B);
    scale(F, next, F.inv(den));
    A = std::move(B);
    s = A[static_cast<std::size_t>(e)];
    B = std::move(next);
  }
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
  const double bits = static_cast<double>(q) * l1_bits(F) + static_cast<double>(p) * l1_bits(G) + 2;
  // Output layout: coefficient i of S_j at index j (j + 1) / 2 + i.
  const int outputs = (kmax + 1) * (kmax + 2) / 2;
  // Primes: 62-bit, from a fixed start, until their product exceeds 2^bits.
  std::vector<ulong> primes;
  {
    double have = 0;
    ulong pr = (UWORD(1) << 62) + 1;
    while (have < bits) {
      do pr -= 2;
      while (!n_is_prime(pr));
      primes.push_back(pr);
      have += std::log2(static_cast<double>(pr));
    }
  }
  const std::size_t np = primes.size();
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
    const auto eval = [&](const std::vector<Vec>& P, ulong x, Vec& out) {
      out.resize(P.size());
      for (std::size_t j = 0; j < P.size(); ++j) {
        ulong acc = 0;
        const Vec& c = P[j];
        for (std::size_t i = c.size(); i-- > 0;) acc = Fd.add(Fd.mul(acc, x), c[i]);
        out[j] = acc;
      }
    };
    std::vector<ulong> xs;
    std::vector<std::vector<ulong>> ys(static_cast<std::size_t>(outputs));
    Vec f, g;
    std::vector<Vec> S;
    long rejected = 0;
    for (ulong x = 1; static_cast<long>(xs.size()) < N; ++x) {
      eval(Fr, x, f);
      eval(Gr, x, g);
      if (!normal_sequence(Fd, f, g, kmax, S)) {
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
    nmod_poly_t t;
    nmod_poly_init(t, primes[k]);
    for (int o = 0; o < outputs; ++o) {
      nmod_poly_interpolate_nmod_vec_fast(t, xs.data(), ys[static_cast<std::size_t>(o)].data(), N);
      for (slong e = 0; e < t->length; ++e) residues[static_cast<std::size_t>(o)][static_cast<std::size_t>(e) * np + k] = t->coeffs[e];
    }
    nmod_poly_clear(t);
  };
  threads = std::max(1, threads);
  if (threads == 1) {
    for (std::size_t k = 0; k < np && failure.empty(); ++k) run_prime(k);
  } else {
    std::vector<std::thread> pool;
    for (int t = 0; t < threads; ++t)
      pool.emplace_back([&, t] {
        for (std::size_t k = static_cast<std::size_t>(t); k < np; k += static_cast<std::size_t>(threads)) {
          {
            std::lock_guard<std::mutex> lock(failure_mutex);
            if (!failure.empty()) return;
          }
          run_prime(k);
        }
      });
    for (std::thread& th : pool) th.join();
  }
  if (!failure.empty()) throw NotNormal(failure);

  fmpz_comb_t comb;
  fmpz_comb_temp_t temp;
  fmpz_comb_init(comb, primes.data(), static_cast<slong>(np));
  fmpz_comb_temp_init(temp, comb);
  std::vector<YPoly> out(static_cast<std::size_t>(kmax + 1));
  Integer c;
  for (int j = 0; j <= kmax; ++j) {
    YPoly& Sj = out[static_cast<std::size_t>(j)];
    Sj.c.resize(static_cast<std::size_t>(j + 1));
    for (int i = 0; i <= j; ++i) {
      const std::vector<ulong>& r = residues[static_cast<std::size_t>(j * (j + 1) / 2 + i)];
      XPoly& X = Sj.c[static_cast<std::size_t>(i)];
      for (long e = N - 1; e >= 0; --e) {
        fmpz_multi_CRT_ui(c.get(), r.data() + static_cast<std::size_t>(e) * np, comb, temp, 1);
        if (!fmpz_is_zero(c.get())) fmpz_poly_set_coeff_fmpz(X.get(), e, c.get());
      }
    }
    Sj.normalize();
  }
  fmpz_comb_temp_clear(temp);
  fmpz_comb_clear(comb);
  if (stats) {
    stats->primes = static_cast<long>(np);
    stats->points = N;
    stats->degree_bound = N - 1;
    stats->bits_bound = static_cast<long>(bits);
  }
  return out;
}

}  // namespace jetridge::polysurf::detail
