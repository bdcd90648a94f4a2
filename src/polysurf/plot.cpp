// The certified plot of P = 0 (thesis §7.8, Fig. 7.3), coloured by Sign_ridge (Def. 15).
// See polysurf_plot.hpp for the rules. Everything is exact integer arithmetic: the lit pixels,
// and the colours (Descartes sign tests of a, b, a', b' on the roots' intervals, or "undecided").
#include <jetridge/polysurf_plot.hpp>
#include <jetridge/polysurf_roots.hpp>

#include "polysurf/subresultants.hpp"  // detail::XPoly

#include <flint/fmpq_mpoly.h>
#include <flint/fmpz_poly.h>
#include <omp.h>

#include <algorithm>
#include <array>
#include <atomic>
#include <chrono>
#include <exception>
#include <memory>
#include <mutex>
#include <stdexcept>

namespace jetridge::polysurf {

const char* to_string(PixelColour c) {
  switch (c) {
    case PixelColour::none: return "none";
    case PixelColour::blue: return "blue";
    case PixelColour::red: return "red";
    case PixelColour::both: return "both";
    case PixelColour::undecided: return "undecided";
    case PixelColour::uncoloured: return "uncoloured";
  }
  return "?";
}

namespace {

using Clock = std::chrono::steady_clock;
double since(Clock::time_point& t) {
  const Clock::time_point now = Clock::now();
  const double s = std::chrono::duration<double>(now - t).count();
  t = now;
  return s;
}

// Pixel flags (CertifiedPlot::flags).
constexpr std::uint8_t lit_flag = 1, blue_flag = 2, red_flag = 4, undecided_flag = 8;

// The fibres of one direction: p(x, y) with x = fixed / n fixed and y free becomes
// n^D p(fixed / n, y) = sum_k C_k(fixed) y^k, C_k(x) = sum_e p_{e,k} n^(D - e) x^e, D = deg_x p.
// (For vertical fibres x = u, y = v; for horizontal ones x = v, y = u.)
class FibreTable {
 public:
  FibreTable(const ZPoly& p, int fixed_var, int n) {
    if (p.is_zero()) return;
    const int free_var = 1 - fixed_var;
    const long D = fixed_var == var_u ? p.degree_u() : p.degree_v();
    const long K = free_var == var_u ? p.degree_u() : p.degree_v();
    coeffs_.resize(static_cast<std::size_t>(K + 1));
    for (auto& c : coeffs_) fmpz_poly_init(&c);
    std::vector<Integer> npow(static_cast<std::size_t>(D + 1));
    fmpz_one(npow[0].get());
    for (long e = 1; e <= D; ++e) fmpz_mul_ui(npow[e].get(), npow[e - 1].get(), static_cast<ulong>(n));
    Integer c;
    for (long t = 0; t < p.terms(); ++t) {
      const long e = static_cast<long>(fixed_var == var_u ? p.exp_u(t) : p.exp_v(t));
      const long k = static_cast<long>(fixed_var == var_u ? p.exp_v(t) : p.exp_u(t));
      fmpz_mul(c.get(), p.coeff(t), npow[D - e].get());
      fmpz_poly_set_coeff_fmpz(&coeffs_[k], e, c.get());
    }
  }
  ~FibreTable() {
    for (auto& c : coeffs_) fmpz_poly_clear(&c);
  }
  FibreTable(const FibreTable&) = delete;
  FibreTable& operator=(const FibreTable&) = delete;

  // out = n^D p(fixed / n, y) as a polynomial in y (zero when p vanishes on the fibre).
  void on_fibre(fmpz_poly_t out, const fmpz_t fixed) const {
    const slong len = static_cast<slong>(coeffs_.size());
    fmpz_poly_fit_length(out, std::max<slong>(len, 1));
    for (slong k = 0; k < len; ++k) fmpz_poly_evaluate_fmpz(out->coeffs + k, &coeffs_[k], fixed);
    _fmpz_poly_set_length(out, len);
    _fmpz_poly_normalise(out);
  }

 private:
  std::vector<fmpz_poly_struct> coeffs_;
};

// Scratch of sign_on_interval.
struct IntervalScratch {
  detail::XPoly g;
  Integer c, A, W, power, one;
  IntervalScratch() { fmpz_one(one.get()); }
};

// The sign of p on the whole closed interval [lo, hi] (lo < hi), exactly: -1 or +1 when p has
// no root there, 0 when p is identically zero, 2 when undecided (p may vanish in the interval).
// With x = (lo + hi t) / (1 + t), t in ]0, oo[ <-> x in ]lo, hi[, R(t) = (1 + t)^d p(x) (up to a
// positive factor) has R(0) ~ p(hi) and leading coefficient ~ p(lo); when all its coefficients are
// of one sign (zeros allowed inside, not at the ends), Descartes' rule certifies that
// p has no root in ]lo, hi[, nor at lo, hi: its sign there is that of R's coefficients.
int sign_on_interval(const fmpz_poly_t p, const fmpq_t lo, const fmpq_t hi, IntervalScratch& w) {
  if (fmpz_poly_is_zero(p)) return 0;
  const slong d = fmpz_poly_degree(p);
  if (d == 0) return fmpz_sgn(p->coeffs);
  // x = (A + W t) / c, t in [0, 1]: g(t) = c^d p(x), then R(t) = (1 + t)^d g(1 / (1 + t)).
  fmpz_lcm(w.c.get(), fmpq_denref(lo), fmpq_denref(hi));
  fmpz_divexact(w.A.get(), w.c.get(), fmpq_denref(lo));
  fmpz_mul(w.A.get(), w.A.get(), fmpq_numref(lo));
  fmpz_divexact(w.W.get(), w.c.get(), fmpq_denref(hi));
  fmpz_mul(w.W.get(), w.W.get(), fmpq_numref(hi));
  fmpz_sub(w.W.get(), w.W.get(), w.A.get());
  fmpz_poly_set(w.g.get(), p);
  fmpz* g = w.g.get()->coeffs;
  fmpz_one(w.power.get());
  for (slong j = d - 1; j >= 0; --j) {
    fmpz_mul(w.power.get(), w.power.get(), w.c.get());
    fmpz_mul(g + j, g + j, w.power.get());
  }
  _fmpz_poly_taylor_shift(g, w.A.get(), d + 1);
  if (fmpz_is_zero(g)) return 2;  // p(lo) = 0
  fmpz_one(w.power.get());
  for (slong j = 1; j <= d; ++j) {
    fmpz_mul(w.power.get(), w.power.get(), w.W.get());
    fmpz_mul(g + j, g + j, w.power.get());
  }
  for (slong j = 0; j < (d + 1) / 2; ++j) fmpz_swap(g + j, g + d - j);
  _fmpz_poly_taylor_shift(g, w.one.get(), d + 1);
  const int s = fmpz_sgn(g + d);  // the sign of p(lo)
  if (fmpz_is_zero(g)) return 2;  // p(hi) = 0
  for (slong j = 0; j < d; ++j)
    if (fmpz_sgn(g + j) == -s) return 2;
  return s;
}

int product_sign(int x, int y) {
  if (x == 0 || y == 0) return 0;
  if (x == 2 || y == 2) return 2;
  return x * y;
}

// Def. 15 on a set of curve points where ab and a'b' have the signs given (2: undecided), as a
// pixel flag. On P = 0 the two products never have strictly opposite signs, so one certified
// negative product makes every curve point of the set blue (ab <= 0, a'b' < 0 or the reverse).
std::uint8_t colour_flag(int ab, int apbp) {
  const bool neg = ab == -1 || apbp == -1, pos = ab == 1 || apbp == 1;
  if (neg && !pos) return blue_flag;
  if (pos && !neg) return red_flag;
  return undecided_flag;  // purple (both 0), mixed (never on P = 0) or undecided
}

// The four polynomials of Sign_ridge (a, b, a', b') restricted to one fibre, each restricted when
// first needed (a' and b' are needed only where ab is undecided).
struct SignFibre {
  std::array<detail::XPoly, 4> p;
  std::array<bool, 4> ready{};
  const std::vector<std::unique_ptr<FibreTable>>* tables = nullptr;
  const fmpz* fixed = nullptr;
  double seconds = 0;  // spent restricting
  void reset(const std::vector<std::unique_ptr<FibreTable>>* t, const fmpz* x) {
    tables = t;
    fixed = x;
    ready = {};
    seconds = 0;
  }
  const fmpz_poly_struct* get(int k);
};

// Certified colour of the curve points on the fibre in [lo, hi]: the signs already decided in
// `sg` (2: not yet) are kept, as they hold on any sub-interval.
std::uint8_t colour_on(SignFibre& s, const fmpq_t lo, const fmpq_t hi, std::array<int, 4>& sg,
                       IntervalScratch& w) {
  for (int pair = 0; pair < 2; ++pair) {
    for (int k = 2 * pair; k < 2 * pair + 2; ++k)
      if (sg[k] == 2) sg[k] = sign_on_interval(s.get(k), lo, hi, w);
    const int prod = product_sign(sg[2 * pair], sg[2 * pair + 1]);
    if (prod == 1 || prod == -1) break;  // decides alone (the other pair cannot contradict it)
  }
  return colour_flag(product_sign(sg[0], sg[1]), product_sign(sg[2], sg[3]));
}

std::uint8_t colour_at(SignFibre& s, const fmpq_t x) {
  std::array<int, 4> sg;
  for (int k = 0; k < 4; ++k) sg[k] = sign_at(s.get(k), fmpq_numref(x), fmpq_denref(x));
  const int ab = sg[0] * sg[1], apbp = sg[2] * sg[3];
  if ((ab < 0 && apbp <= 0) || (ab <= 0 && apbp < 0)) return blue_flag;
  if ((ab > 0 && apbp >= 0) || (ab >= 0 && apbp > 0)) return red_flag;
  return undecided_flag;  // purple (ab = a'b' = 0) or mixed
}

const fmpz_poly_struct* SignFibre::get(int k) {
  if (!ready[k]) {
    Clock::time_point t = Clock::now();
    (*tables)[k]->on_fibre(p[k].get(), fixed);
    ready[k] = true;
    seconds += since(t);
  }
  return p[k].get();
}

struct Event {
  std::size_t pixel;
  std::uint8_t flag;
};

struct FibreResult {
  std::vector<Event> events;
  long roots = 0, grid_roots = 0, tests = 0, refined = 0;
  bool vanishing = false;
};

struct Tables {
  int n;
  FibreTable P_v, P_h;                   // vertical (u fixed) and horizontal (v fixed) fibres
  std::vector<std::unique_ptr<FibreTable>> sign_v, sign_h;  // a, b, a', b' (empty: no colours)
  Tables(const ZPoly& P, const ZPoly* sign_polys, int n_) : n(n_), P_v(P, var_u, n_), P_h(P, var_v, n_) {
    if (!sign_polys) return;
    for (int k = 0; k < 4; ++k) {
      sign_v.push_back(std::make_unique<FibreTable>(sign_polys[k], var_u, n_));
      sign_h.push_back(std::make_unique<FibreTable>(sign_polys[k], var_v, n_));
    }
  }
};

// A root of the fibre's square-free part s located on the grid (Fig. 7.3, step 3): exactly the
// grid point k/n (at_grid), or inside the side ]k/n, (k+1)/n[ with ]lo, hi[ inside that side
// isolating it, s having the sign `sign_right_of_lo` on ]lo, root[. lo == hi: the root is lo.
struct GridRoot {
  long k = 0;
  bool at_grid = false;
  Rational lo, hi;
  int sign_right_of_lo = 0;
};

struct GridScratch {
  Integer num, den, point, value;
};

// The root's position against the grid points k/n: none inside its dyadic interval (3a), or a
// binary search on the exact signs of s at those inside (3b), with grid(x) = n^d s(x / n).
GridRoot locate_on_grid(const DyadicRoot& root, const fmpz_poly_t grid, int n, GridScratch& w) {
  GridRoot g;
  g.sign_right_of_lo = root.sign_right_of_lo;
  const auto k2 = static_cast<flint_bitcnt_t>(root.k);
  fmpz* num = w.num.get();
  fmpz* den = w.den.get();
  // lo = c / 2^k: floor(lo n), and whether lo n is an integer (lo on the grid).
  fmpz_mul_ui(num, root.c.get(), static_cast<ulong>(n));
  fmpz_fdiv_q_2exp(den, num, k2);
  const long floor_lo = fmpz_get_si(den);
  const bool lo_on_grid = fmpz_is_zero(num) || fmpz_val2(num) >= k2;
  fmpz_one(den);
  fmpz_mul_2exp(den, den, k2);
  fmpq_set_fmpz_frac(g.lo.get(), root.c.get(), den);
  if (root.exact) {
    g.hi = g.lo;
    g.at_grid = lo_on_grid;
    g.k = floor_lo;
    return g;
  }
  fmpz_add_ui(num, root.c.get(), 1);
  fmpq_set_fmpz_frac(g.hi.get(), num, den);
  // The grid points strictly inside ]lo, hi[ are kl..kr.
  fmpz_mul_ui(num, num, static_cast<ulong>(n));
  fmpz_cdiv_q_2exp(num, num, k2);  // ceil(hi n)
  long kl = floor_lo + 1, kr = fmpz_get_si(num) - 1;
  while (kl <= kr) {
    const long mid = kl + (kr - kl) / 2;
    fmpz_set_si(w.point.get(), mid);
    fmpz_poly_evaluate_fmpz(w.value.get(), grid, w.point.get());
    const int sg = fmpz_sgn(w.value.get());
    if (sg == 0) {  // a root at the grid point: a corner of pixels
      g.at_grid = true;
      g.k = mid;
      g.lo = g.hi = Rational(mid, n);
      g.sign_right_of_lo = 0;
      return g;
    }
    if (sg == root.sign_right_of_lo)
      kl = mid + 1;  // s keeps its sign from lo to the root: the root is right of mid / n
    else
      kr = mid - 1;
  }
  // Inside the side ]k/n, (k+1)/n[: clip ]lo, hi[ to it (same side of the root, same sign at lo).
  g.k = kl - 1;
  const Rational side_lo(g.k, n), side_hi(g.k + 1, n);
  if (side_lo > g.lo) g.lo = side_lo;
  if (side_hi < g.hi) g.hi = side_hi;
  return g;
}

// The certified colour flag of a root (blue, red or undecided): exact Sign_ridge at a rational
// root; otherwise the sign tests on ]lo, hi[, bisected (exactly, on s) while undecided.
std::uint8_t colour_of_root(GridRoot& g, const fmpz_poly_t s, int refinements, SignFibre& sign,
                            IntervalScratch& w, bool& refined) {
  if (g.lo == g.hi) return colour_at(sign, g.lo.get());
  std::array<int, 4> sg{2, 2, 2, 2};
  std::uint8_t flag = colour_on(sign, g.lo.get(), g.hi.get(), sg, w);
  refined = flag == undecided_flag && refinements > 0;
  for (int r = 0; r < refinements && flag == undecided_flag; ++r) {
    const Rational mid = (g.lo + g.hi) / Rational(2);
    const int sm = sign_at(s, mid);
    if (sm == 0) {
      g.lo = g.hi = mid;
      return colour_at(sign, mid.get());
    }
    (sm == g.sign_right_of_lo ? g.lo : g.hi) = mid;
    flag = colour_on(sign, g.lo.get(), g.hi.get(), sg, w);
  }
  return flag;
}

// Per-thread scratch (no allocation per fibre once warm, apart from the result events).
struct Worker {
  detail::XPoly f, s, grid;  // restriction, square-free part, square-free part scaled to the grid
  UnitIntervalIsolator isolator;
  std::vector<DyadicRoot> roots;
  SignFibre sign;
  IntervalScratch interval;
  GridScratch scratch;
  Integer fixed;
  PlotTimes times;
};

// grid(x) = n^d s(x / n): its sign at the integer k is that of s at k / n.
void scale_to_grid(fmpz_poly_t out, const fmpz_poly_t s, int n) {
  fmpz_poly_set(out, s);
  const slong d = fmpz_poly_degree(s);
  fmpz_t np;
  fmpz_init_set_ui(np, 1);
  for (slong j = d - 1; j >= 0; --j) {
    fmpz_mul_ui(np, np, static_cast<ulong>(n));
    fmpz_mul(out->coeffs + j, out->coeffs + j, np);
  }
  fmpz_clear(np);
}

// Processes one fibre: `vertical` (u = idx / n) or horizontal (v = idx / n).
void process_fibre(const Tables& T, bool vertical, int idx, int refinements, Worker& w, FibreResult& out) {
  const int n = T.n;
  Clock::time_point t = Clock::now();
  fmpz_set_si(w.fixed.get(), idx);
  (vertical ? T.P_v : T.P_h).on_fibre(w.f.get(), w.fixed.get());
  w.times.restriction += since(t);

  const bool colours = !T.sign_v.empty();
  w.sign.reset(vertical ? &T.sign_v : &T.sign_h, w.fixed.get());
  // The restrictions of a, b, a', b' happen while colouring; they are counted apart.
  auto account_sign_restrictions = [&] {
    w.times.colouring -= w.sign.seconds;
    w.times.sign_restriction += w.sign.seconds;
  };
  // The pixel (a, b) with a along the free coordinate's cells and b the fibre's side.
  auto light = [&](long cell, long side_cell, std::uint8_t flag) {
    if (cell < 0 || cell >= n || side_cell < 0 || side_cell >= n) return;
    const long i = vertical ? side_cell : cell, j = vertical ? cell : side_cell;
    out.events.push_back({static_cast<std::size_t>(i) + static_cast<std::size_t>(n) * static_cast<std::size_t>(j),
                          static_cast<std::uint8_t>(lit_flag | flag)});
  };
  // A root inside the side ]cell/n, (cell+1)/n[ lights the pixels on both sides of the fibre
  // (Fig. 7.3, 3a); a root at the grid point k/n the pixels around the corner (3b).
  auto light_side = [&](long cell, std::uint8_t flag) {
    light(cell, idx - 1, flag);
    light(cell, idx, flag);
  };
  auto light_corner = [&](long k, std::uint8_t flag) {
    for (long c : {k - 1, k})
      for (long sc : {idx - 1, idx}) light(c, sc, flag);
  };

  if (fmpz_poly_is_zero(w.f.get())) {  // P vanishes on the fibre: a component, every side is lit
    out.vanishing = true;
    for (long k = 0; k < n; ++k) {
      std::uint8_t flag = 0;
      if (colours) {  // every point of the side is on the curve: signs on the whole side
        std::array<int, 4> sg{2, 2, 2, 2};
        flag = colour_on(w.sign, Rational(k, n).get(), Rational(k + 1, n).get(), sg, w.interval);
      }
      light_side(k, flag);
    }
    w.times.colouring += since(t);
    account_sign_restrictions();
    return;
  }
  if (fmpz_poly_degree(w.f.get()) < 1) return;

  squarefree_part(w.s.get(), w.f.get());
  w.times.square_free += since(t);
  if (fmpz_poly_degree(w.s.get()) < 1) return;
  out.tests += w.isolator.isolate(w.s.get(), w.roots);
  w.times.isolation += since(t);
  if (w.roots.empty()) return;
  scale_to_grid(w.grid.get(), w.s.get(), n);
  out.roots += static_cast<long>(w.roots.size());

  for (const DyadicRoot& root : w.roots) {
    GridRoot g = locate_on_grid(root, w.grid.get(), n, w.scratch);
    if (g.at_grid) ++out.grid_roots;
    w.times.location += since(t);
    std::uint8_t flag = 0;
    if (colours) {
      bool refined = false;
      flag = colour_of_root(g, w.s.get(), refinements, w.sign, w.interval, refined);
      out.refined += refined;
    }
    if (g.at_grid)
      light_corner(g.k, flag);
    else
      light_side(g.k, flag);
    w.times.colouring += since(t);
  }
  account_sign_restrictions();
}

CertifiedPlot run_plot(const ZPoly& P, const ZPoly* sign_polys, const PlotOptions& options) {
  const int n = options.resolution;
  if (n < 1 || n > max_plot_resolution)
    throw std::invalid_argument("certified_plot: resolution must be in 1.." + std::to_string(max_plot_resolution));
  if (P.is_zero()) throw std::invalid_argument("certified_plot: P is identically zero");
  const Clock::time_point start = Clock::now();
  Clock::time_point t = start;
  const Tables T(P, sign_polys, n);
  CertifiedPlot plot;
  plot.resolution = n;
  plot.seconds.setup = since(t);
  plot.fibres = 2L * (n + 1);
  plot.flags.assign(static_cast<std::size_t>(n) * static_cast<std::size_t>(n), 0);

  std::vector<FibreResult> results(static_cast<std::size_t>(plot.fibres));
  const int threads = options.threads > 0 ? options.threads : omp_get_max_threads();
  plot.threads = threads;
  std::atomic<long> done{0};
  std::exception_ptr error;
  std::mutex error_mutex;
  std::vector<PlotTimes> times(static_cast<std::size_t>(threads));
#pragma omp parallel num_threads(threads)
  {
    Worker w;
#pragma omp for schedule(dynamic, 1)
    for (long f = 0; f < plot.fibres; ++f) {
      try {
        const bool vertical = f % 2 == 0;  // interleaved: both directions progress together
        process_fibre(T, vertical, static_cast<int>(f / 2), options.colour_refinements, w, results[f]);
      } catch (...) {
        std::lock_guard<std::mutex> lock(error_mutex);
        if (!error) error = std::current_exception();
      }
      const long d = ++done;
      if (options.progress && omp_get_thread_num() == 0) options.progress(d, plot.fibres);
    }
    times[omp_get_thread_num()] = w.times;
  }
  if (error) std::rethrow_exception(error);

  for (const FibreResult& r : results) {
    for (const Event& e : r.events) plot.flags[e.pixel] |= e.flag;
    plot.roots += r.roots;
    plot.grid_roots += r.grid_roots;
    plot.descartes_tests += r.tests;
    plot.refined_roots += r.refined;
    plot.vanishing_fibres += r.vanishing;
  }
  for (const PlotTimes& s : times) {
    plot.seconds.restriction += s.restriction;
    plot.seconds.square_free += s.square_free;
    plot.seconds.isolation += s.isolation;
    plot.seconds.location += s.location;
    plot.seconds.sign_restriction += s.sign_restriction;
    plot.seconds.colouring += s.colouring;
  }
  plot.seconds.wall = std::chrono::duration<double>(Clock::now() - start).count();
  return plot;
}

}  // namespace

PixelColour CertifiedPlot::colour(int i, int j) const {
  const std::uint8_t f = flags[static_cast<std::size_t>(i) + static_cast<std::size_t>(resolution) * j];
  if (!(f & lit_flag)) return PixelColour::none;
  if (f & undecided_flag) return PixelColour::undecided;
  const bool blue = f & blue_flag, red = f & red_flag;
  if (blue && red) return PixelColour::both;
  if (blue) return PixelColour::blue;
  if (red) return PixelColour::red;
  return PixelColour::uncoloured;
}

std::vector<LitPixel> CertifiedPlot::lit_pixels() const {
  std::vector<LitPixel> out;
  for (int j = 0; j < resolution; ++j)
    for (int i = 0; i < resolution; ++i)
      if (lit(i, j)) out.push_back({i, j, colour(i, j)});
  return out;
}

long CertifiedPlot::count(PixelColour c) const {
  long k = 0;
  for (int j = 0; j < resolution; ++j)
    for (int i = 0; i < resolution; ++i) k += colour(i, j) == c;
  return k;
}

ZPoly normalize_to_unit_square(const ZPoly& p, const Domain& d) {
  if (!(d.u0 < d.u1) || !(d.v0 < d.v1)) throw std::invalid_argument("normalize_to_unit_square: empty domain");
  if (d.u0 == Rational(0) && d.u1 == Rational(1) && d.v0 == Rational(0) && d.v1 == Rational(1)) return p;
  const QPoly su = QPoly(d.u0) + (d.u1 - d.u0) * QPoly::u();
  const QPoly sv = QPoly(d.v0) + (d.v1 - d.v0) * QPoly::v();
  const QPoly pq(p);
  QPoly composed;
  const fmpq_mpoly_struct* subs[2] = {su.get(), sv.get()};
  fmpq_mpoly_struct* args[2] = {const_cast<fmpq_mpoly_struct*>(subs[0]), const_cast<fmpq_mpoly_struct*>(subs[1])};
  if (!fmpq_mpoly_compose_fmpq_mpoly(composed.get(), pq.get(), args, qctx(), qctx()))
    throw std::runtime_error("normalize_to_unit_square: composition failed");
  Integer den;
  composed.denominator(den.get());
  ZPoly out = composed.scaled_to_integer(den.get());
  Integer content;
  out.content(content.get());
  if (!fmpz_is_zero(content.get())) out.divide_exact(content.get());
  return out;
}

CertifiedPlot certified_plot(const ZPoly& P, const PlotOptions& options) { return run_plot(P, nullptr, options); }

CertifiedPlot certified_plot(const ZPoly& P, const ZPoly& a, const ZPoly& b, const ZPoly& ap, const ZPoly& bp,
                             const PlotOptions& options) {
  const ZPoly polys[4] = {a, b, ap, bp};
  return run_plot(P, polys, options);
}

CertifiedPlot certified_plot(const RidgeCurve& r, const Domain& domain, const PlotOptions& options) {
  const Clock::time_point start = Clock::now();
  const ZPoly polys[4] = {normalize_to_unit_square(r.a, domain), normalize_to_unit_square(r.b, domain),
                          normalize_to_unit_square(r.ap, domain), normalize_to_unit_square(r.bp, domain)};
  const ZPoly P = normalize_to_unit_square(r.P, domain);
  const double normalize = std::chrono::duration<double>(Clock::now() - start).count();
  CertifiedPlot plot = run_plot(P, polys, options);
  plot.seconds.setup += normalize;
  plot.seconds.wall += normalize;
  return plot;
}

}  // namespace jetridge::polysurf
