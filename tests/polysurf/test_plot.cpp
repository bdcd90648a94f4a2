// The certified plot (polysurf_plot.hpp) against an independent brute force: for every pixel side,
// the real roots of P on the closed side counted by a Sturm sequence (integer pseudo-remainders, not
// Descartes), corners by exact evaluation, then the rules of Fig. 7.3. Also: a circle against
// the exact geometry of pixels, thread-count independence, and certified colours.
#include <jetridge/polysurf_plot.hpp>
#include <jetridge/polysurf_roots.hpp>

#include <gtest/gtest.h>

#include <flint/fmpq_poly.h>

#include <random>
#include <set>
#include <utility>
#include <vector>

namespace jetridge::polysurf {
namespace {

using PixelSet = std::set<std::pair<int, int>>;

ZPoly U() { return ZPoly::u(); }
ZPoly V() { return ZPoly::v(); }
ZPoly C(long c) { return ZPoly(c); }

// ---- the brute force ----

// P(x = t, free variable y) as an fmpq_poly in y; t fixed (vertical: x = u).
void fibre(fmpq_poly_t out, const ZPoly& P, bool vertical, const Rational& t) {
  fmpq_poly_zero(out);
  fmpq_t c, tp;
  fmpq_init(c);
  fmpq_init(tp);
  fmpq_poly_t term;
  fmpq_poly_init(term);
  for (long k = 0; k < P.terms(); ++k) {
    const unsigned long e = vertical ? P.exp_u(k) : P.exp_v(k), f = vertical ? P.exp_v(k) : P.exp_u(k);
    fmpq_pow_si(tp, t.get(), static_cast<slong>(e));
    fmpq_mul_fmpz(c, tp, P.coeff(k));
    fmpq_poly_zero(term);
    fmpq_poly_set_coeff_fmpq(term, static_cast<slong>(f), c);
    fmpq_poly_add(out, out, term);
  }
  fmpq_poly_clear(term);
  fmpq_clear(c);
  fmpq_clear(tp);
}

// The Sturm sequence of the square-free part s = f / gcd(f, f') (FLINT's gcd): s, s', then
// -rem(p_{i-1}, p_i), computed in integers as pseudo-remainders divided by their content, signs
// kept (a Sturm sequence up to positive factors). V(a) - V(b) counts the roots of f in ]a, b].
struct Sturm {
  std::vector<fmpz_poly_struct> seq;
  explicit Sturm(const fmpq_poly_t fq) {
    fmpz_poly_t f, df, g;
    fmpz_poly_init(f);
    fmpz_poly_init(df);
    fmpz_poly_init(g);
    fmpq_poly_get_numerator(f, fq);
    fmpz_poly_derivative(df, f);
    fmpz_poly_gcd(g, f, df);
    push();
    fmpz_poly_div(&seq.back(), f, g);  // exact: g divides f
    push();
    fmpz_poly_derivative(&seq.back(), &seq[0]);
    Integer content;
    while (fmpz_poly_degree(&seq.back()) > 0) {
      const fmpz_poly_struct& a = seq[seq.size() - 2];
      const fmpz_poly_struct& b = seq.back();
      fmpz_poly_t r;
      fmpz_poly_init(r);
      ulong e = 0;
      fmpz_poly_pseudo_rem(r, &e, &a, &b);  // lc(b)^e a = q b + r
      if (fmpz_poly_is_zero(r)) {
        fmpz_poly_clear(r);
        break;
      }
      const bool flip = fmpz_sgn(b.coeffs + b.length - 1) < 0 && e % 2 == 1;
      if (!flip) fmpz_poly_neg(r, r);  // -rem, up to the positive factor lc(b)^e or its absolute value
      fmpz_poly_content(content.get(), r);
      fmpz_poly_scalar_divexact_fmpz(r, r, content.get());
      push();
      fmpz_poly_swap(&seq.back(), r);
      fmpz_poly_clear(r);
    }
    fmpz_poly_clear(f);
    fmpz_poly_clear(df);
    fmpz_poly_clear(g);
  }
  void push() {
    seq.emplace_back();
    fmpz_poly_init(&seq.back());
  }
  ~Sturm() {
    for (auto& p : seq) fmpz_poly_clear(&p);
  }
  int variations(const Rational& x) const {
    int changes = 0, last = 0;
    fmpq_t y;
    fmpq_init(y);
    for (const auto& p : seq) {
      fmpz_poly_evaluate_fmpq(y, &p, x.get());
      const int s = fmpq_sgn(y);
      if (s != 0 && last != 0 && s != last) ++changes;
      if (s != 0) last = s;
    }
    fmpq_clear(y);
    return changes;
  }
  bool root_at(const Rational& x) const {
    fmpq_t y;
    fmpq_init(y);
    fmpz_poly_evaluate_fmpq(y, &seq[0], x.get());
    const bool z = fmpq_is_zero(y);
    fmpq_clear(y);
    return z;
  }
};

PixelSet brute_force(const ZPoly& P, int n) {
  PixelSet lit;
  auto light = [&](bool vertical, long cell, long side) {
    if (cell < 0 || cell >= n || side < 0 || side >= n) return;
    lit.insert(vertical ? std::pair<int, int>(side, cell) : std::pair<int, int>(cell, side));
  };
  for (bool vertical : {true, false})
    for (int i = 0; i <= n; ++i) {
      fmpq_poly_t f;
      fmpq_poly_init(f);
      fibre(f, P, vertical, Rational(i, n));
      if (fmpq_poly_is_zero(f)) {
        for (int k = 0; k < n; ++k) light(vertical, k, i - 1), light(vertical, k, i);
      } else if (fmpq_poly_degree(f) > 0) {
        const Sturm s(f);
        for (int k = 0; k <= n; ++k)
          if (s.root_at(Rational(k, n)))  // a corner: the pixels around it
            for (int c : {k - 1, k}) light(vertical, c, i - 1), light(vertical, c, i);
        for (int k = 0; k < n; ++k) {
          const int inside = s.variations(Rational(k, n)) - s.variations(Rational(k + 1, n)) -
                             (s.root_at(Rational(k + 1, n)) ? 1 : 0);
          if (inside > 0) light(vertical, k, i - 1), light(vertical, k, i);
        }
      }
      fmpq_poly_clear(f);
    }
  return lit;
}

PixelSet lit_set(const CertifiedPlot& p) {
  PixelSet s;
  for (const LitPixel& x : p.lit_pixels()) s.insert({x.i, x.j});
  return s;
}

PlotOptions at(int n, int threads = 0) {
  PlotOptions o;
  o.resolution = n;
  o.threads = threads;
  return o;
}

void expect_brute_force(const ZPoly& P, int n, const char* what) {
  const CertifiedPlot plot = certified_plot(P, at(n));
  EXPECT_EQ(lit_set(plot), brute_force(P, n)) << what << " at n = " << n;
  for (const LitPixel& x : plot.lit_pixels()) EXPECT_EQ(x.colour, PixelColour::uncoloured);
}

// ---- hand-made curves ----

TEST(polysurf_plot, CircleLightsThePixelsItMeets) {
  // (u - 1/2)^2 + (v - 1/2)^2 = 1/9, times 36.
  const ZPoly P = 9 * (2 * U() - C(1)) * (2 * U() - C(1)) + 9 * (2 * V() - C(1)) * (2 * V() - C(1)) - C(4);
  for (int n : {3, 6, 32, 45}) {
    const CertifiedPlot plot = certified_plot(P, at(n));
    // Geometry: the closed pixel meets the circle iff min distance <= 1/3 <= max distance to the centre.
    PixelSet expected;
    const Rational half(1, 2), r2(1, 9);
    for (int i = 0; i < n; ++i)
      for (int j = 0; j < n; ++j) {
        auto axis = [&](int k, Rational& near, Rational& far) {
          const Rational a = Rational(k, n) - half, b = Rational(k + 1, n) - half;
          const Rational a2 = a * a, b2 = b * b;
          near = (a.sign() <= 0 && b.sign() >= 0) ? Rational(0) : (a2 < b2 ? a2 : b2);
          far = a2 > b2 ? a2 : b2;
        };
        Rational nu, fu, nv, fv;
        axis(i, nu, fu);
        axis(j, nv, fv);
        if (nu + nv <= r2 && r2 <= fu + fv) expected.insert({i, j});
      }
    EXPECT_EQ(lit_set(plot), expected) << n;
    EXPECT_EQ(lit_set(plot), brute_force(P, n)) << n;
  }
  // At n = 3 the centre pixel lies inside the circle; the 8 others are lit.
  EXPECT_EQ(certified_plot(P, at(3)).lit_pixels().size(), 8u);
}

TEST(polysurf_plot, RootsAtGridCornersAndOnGridLines) {
  // The two diagonals pass through every corner (k/8, k/8) and (k/8, 1 - k/8); u = 1/4 is the
  // fibre i = 2 at n = 8, where P vanishes identically; v = 3/8 is a horizontal component.
  const ZPoly P = (U() - V()) * (U() + V() - C(1)) * (4 * U() - C(1)) * (8 * V() - C(3));
  for (int n : {8, 7, 16, 5}) expect_brute_force(P, n, "diagonals and grid lines");
  const CertifiedPlot p8 = certified_plot(P, at(8));
  EXPECT_EQ(p8.vanishing_fibres, 2);  // u = 2/8 and v = 3/8
  EXPECT_GT(p8.grid_roots, 0);
  for (int k = 0; k < 8; ++k) {
    EXPECT_TRUE(p8.lit(k, k));
    EXPECT_TRUE(p8.lit(1, k) && p8.lit(2, k));  // both sides of u = 2/8
    EXPECT_TRUE(p8.lit(k, 2) && p8.lit(k, 3));  // both sides of v = 3/8
  }
  // The corner (4/8, 4/8) where the diagonals cross lights its four pixels.
  EXPECT_TRUE(p8.lit(3, 3) && p8.lit(3, 4) && p8.lit(4, 3) && p8.lit(4, 4));
  // Corner (1/8, 1/8) on the diagonal lights (0, 1) and (1, 0) too, which the line only touches.
  EXPECT_TRUE(p8.lit(0, 1) && p8.lit(1, 0));
}

TEST(polysurf_plot, TangencyAndCloseRoots) {
  // A circle of centre (3/10, 1/2) and radius 1/4: tangent to the fibre v = 1/4 (j = 2 at n = 8)
  // at u = 3/10 (inside the side ]2/8, 3/8[), a double root of P(u, 1/4).
  const ZPoly circle = 4 * (10 * U() - C(3)) * (10 * U() - C(3)) + 4 * (10 * V() - C(5)) * (10 * V() - C(5)) - C(25);
  expect_brute_force(circle, 8, "tangent circle");
  const CertifiedPlot t = certified_plot(circle, at(8));
  EXPECT_TRUE(t.lit(2, 1) && t.lit(2, 2));  // both pixels along the tangent side
  // A tiny ellipse crossing v = 1/2 at u = 0.310 and 0.312: two roots on one side ]2/8, 3/8[.
  const ZPoly close = (1000 * U() - C(310)) * (1000 * U() - C(312)) + 1000 * (2 * V() - C(1)) * (2 * V() - C(1));
  expect_brute_force(close, 8, "two close roots");
  const CertifiedPlot c = certified_plot(close, at(8));
  EXPECT_EQ(lit_set(c), (PixelSet{{2, 3}, {2, 4}}));
  EXPECT_EQ(c.roots, 2);  // both on v = 4/8, none elsewhere
  // A double root exactly at a grid corner: the parabola v - 1/2 = 4 (u - 1/4)^2 touches v = 1/2 at u = 2/8.
  const ZPoly parabola = 4 * (2 * V() - C(1)) - 2 * (4 * U() - C(1)) * (4 * U() - C(1));
  expect_brute_force(parabola, 8, "tangent at a corner");
  EXPECT_TRUE(certified_plot(parabola, at(8)).lit(1, 3));
}

TEST(polysurf_plot, RandomCurvesAgreeWithTheBruteForce) {
  std::mt19937 rng(11);
  std::uniform_int_distribution<int> coeff(-9, 9), deg(1, 5), pick(0, 5);
  for (int trial = 0; trial < 60; ++trial) {
    const int n = trial % 3 == 0 ? 8 : trial % 3 == 1 ? 5 : 13;
    ZPoly P;
    const int d = deg(rng);
    for (int a = 0; a <= d; ++a)
      for (int b = 0; a + b <= d; ++b) {
        ZPoly m = C(coeff(rng));
        for (int k = 0; k < a; ++k) m = m * U();
        for (int k = 0; k < b; ++k) m = m * V();
        P += m;
      }
    // Factors that put roots on grid lines and corners, and squares (tangencies everywhere).
    switch (pick(rng)) {
      case 0: P = P * (n * U() - C(3)); break;
      case 1: P = P * (U() - V()); break;
      case 2: P = P * P; break;
      case 3: P = P * (2 * n * V() - C(2 * 2 + 1)); break;  // v = 5/(2n): between grid lines
      default: break;
    }
    if (P.is_zero()) continue;
    expect_brute_force(P, n, ("random " + std::to_string(trial)).c_str());
  }
}

// ---- the ridge curve: small surfaces, threads, colours ----

TEST(polysurf_plot, RidgeCurvesOfSmallSurfacesAgreeWithTheBruteForce) {
  // Ridge polynomials of total degree 10-19 on their normalized domains. u^3 + v^3 is symmetric about
  // u = v, a ridge through every grid corner (k/n, k/n) of the normalized square.
  const char* surfaces[] = {
      "domain -1 1 -1 2\nheight u*v + u^3/3\n",
      "domain -1 1 -1 1\nheight u^2 + 2*v^2 + u^3/5\n",
      "domain -1 1 -1 1\nheight u^3 + v^3\n",
      "domain -1 1 -1 1\nheight u^3/3 + u*v^2 - v^3/5 + u^2/2 + 0.3*v^2\n",
  };
  for (const char* text : surfaces) {
    const Surface s = parse_surface(text);
    const RidgeCurve r = ridge_curve(s);
    ASSERT_LE(r.P.total_degree(), 19) << text;
    const ZPoly P = normalize_to_unit_square(r.P, s.domain);
    for (int n : {10, 16, 33}) {
      const CertifiedPlot plot = certified_plot(r, s.domain, at(n));
      EXPECT_EQ(lit_set(plot), brute_force(P, n)) << text << " n = " << n;
      EXPECT_FALSE(plot.lit_pixels().empty()) << text;
      EXPECT_EQ(plot.count(PixelColour::uncoloured), 0) << text;
    }
  }
  const Surface cubic = parse_surface(surfaces[2]);
  const CertifiedPlot diagonal = certified_plot(ridge_curve(cubic), cubic.domain, at(16));
  EXPECT_GE(diagonal.grid_roots, 2 * 17);  // each corner (k/16, k/16) on both of its fibres
  for (int k = 0; k < 16; ++k) EXPECT_TRUE(diagonal.lit(k, k));
}



const RidgeCurve& bezier_ridges() {
  static const RidgeCurve r = [] {
    ComputeOptions o;
    o.check = SelfCheck::modular;
    return ridge_curve(read_surface_file(std::string(JETRIDGE_SOURCE_DIR) + "/examples/bezier44_height.surf"), o);
  }();
  return r;
}

TEST(polysurf_plot, TheThesisSurfaceAgreesWithTheBruteForce) {
  // The (4,4) patch's P (degree 43 in u and v) on the whole square, at resolutions that are not
  // powers of two.
  const RidgeCurve& r = bezier_ridges();
  for (int n : {7, 30}) {
    const PixelSet lit = lit_set(certified_plot(r, Domain{}, at(n)));
    EXPECT_EQ(lit, brute_force(r.P, n)) << n;
    EXPECT_LT(lit.size(), static_cast<std::size_t>(n) * n);
  }
}

TEST(polysurf_plot, DoesNotDependOnTheThreadCount) {
  const RidgeCurve& r = bezier_ridges();
  const CertifiedPlot one = certified_plot(r, Domain{}, at(96, 1));
  for (int threads : {2, 3}) {
    const CertifiedPlot many = certified_plot(r, Domain{}, at(96, threads));
    EXPECT_EQ(one.flags, many.flags) << threads;
    EXPECT_EQ(one.roots, many.roots);
    EXPECT_EQ(one.descartes_tests, many.descartes_tests);
  }
  EXPECT_EQ(one.fibres, 2 * 97);
  EXPECT_GT(one.count(PixelColour::blue), 100);
  EXPECT_GT(one.count(PixelColour::red), 100);
}

// n^deg P(i/n, v) as an fmpz_poly in v.
void vertical_fibre(fmpz_poly_t out, const ZPoly& P, int i, int n) {
  fmpq_poly_t f;
  fmpq_poly_init(f);
  fibre(f, P, true, Rational(i, n));
  fmpq_poly_get_numerator(out, f);
  fmpq_poly_clear(f);
}

TEST(polysurf_plot, ColoursAgreeWithPairSignAtTheRoots) {
  // Every root of P on the vertical fibres, isolated independently and refined to 2^-200, gets
  // PairSign's certified Sign_ridge on its tiny box (Arb, a different method from the plot's exact
  // Descartes tests); the pixels that root lights never carry only the opposite colour.
  const RidgeCurve& r = bezier_ridges();
  const int n = 40;
  const CertifiedPlot plot = certified_plot(r, Domain{}, at(n));
  const PairSign sign(r.a, r.b, r.ap, r.bp);
  long roots = 0, decided = 0;
  Rational tiny(1);  // 2^-200: PairSign's Horner enclosures need boxes that small here
  for (int k = 0; k < 200; ++k) tiny = tiny / Rational(2);
  for (int i = 0; i <= n; ++i) {
    fmpz_poly_t f;
    fmpz_poly_init(f);
    vertical_fibre(f, r.P, i, n);
    for (RealRoot root : real_roots(f, Rational(0), Rational(1))) {
      ++roots;
      refine_root(f, root, tiny);
      const Rational cell_lo = Rational(static_cast<long>((root.lo * Rational(n)).to_double()), n);
      if (root.exact() || root.lo < cell_lo || root.hi > cell_lo + Rational(1, n)) continue;  // at a grid point
      const int cell = static_cast<int>((cell_lo * Rational(n)).to_double() + 0.5);
      const RidgeSign s = sign.on(Box{Rational(i, n), Rational(i, n), root.lo, root.hi});
      if (s != RidgeSign::blue && s != RidgeSign::red) continue;
      ++decided;
      const PixelColour opposite = s == RidgeSign::blue ? PixelColour::red : PixelColour::blue;
      for (int side : {i - 1, i})
        if (side >= 0 && side < n) {
          EXPECT_TRUE(plot.lit(side, cell)) << i << " " << cell;
          EXPECT_NE(plot.colour(side, cell), opposite) << side << " " << cell;
        }
    }
    fmpz_poly_clear(f);
  }
  EXPECT_GT(roots, 4 * n);
  EXPECT_GT(decided, roots * 9 / 10);
  // The lit set is that of the uncoloured plot of P, and most pixels have one certified colour.
  EXPECT_EQ(lit_set(plot), lit_set(certified_plot(r.P, at(n))));
  EXPECT_EQ(plot.count(PixelColour::uncoloured), 0);
  EXPECT_GT(plot.count(PixelColour::blue) + plot.count(PixelColour::red),
            static_cast<long>(plot.lit_pixels().size() * 9 / 10));
}

TEST(polysurf_plot, SymmetryLineIsARidgeOfTheKnownColour) {
  // h = u^2 + 3v^2 + v^3 + u^2 v on [-2, 2]^2 is even in u: u = 0 is a ridge, the fibre u = 1/2 of the
  // normalized domain, where P vanishes identically. Its colour is the exact Sign_ridge at (0, v).
  const Surface s = parse_surface("domain -2 2 -2 2\nheight u^2 + 3*v^2 + v^3 + u^2*v\n");
  const RidgeCurve r = ridge_curve(s);
  const int n = 32;
  const CertifiedPlot plot = certified_plot(r, s.domain, at(n));
  EXPECT_GE(plot.vanishing_fibres, 1);
  const PairSign sign(r.a, r.b, r.ap, r.bp);
  int same = 0;
  for (int j = 0; j < n; ++j) {
    ASSERT_TRUE(plot.lit(n / 2 - 1, j) && plot.lit(n / 2, j)) << j;
    // The midpoint of the side u = 0, v in [-2 + 4j/n, -2 + 4(j+1)/n] of the original domain.
    const RidgeSign mid = sign.at(Rational(0), Rational(-2) + Rational(4 * j + 2, n));
    for (int i : {n / 2 - 1, n / 2}) {
      const PixelColour c = plot.colour(i, j);
      if (c == PixelColour::blue) {
        EXPECT_EQ(mid, RidgeSign::blue) << j;
      }
      if (c == PixelColour::red) {
        EXPECT_EQ(mid, RidgeSign::red) << j;
      }
      same += (c == PixelColour::blue && mid == RidgeSign::blue) || (c == PixelColour::red && mid == RidgeSign::red);
    }
  }
  EXPECT_GT(same, n);  // most of the 2n pixels along the line
}

TEST(polysurf_plot, NormalizedDomainAndBadArguments) {
  const ZPoly P = U() * U() - 3 * V() + C(1);
  const Domain d{Rational(-2), Rational(2), Rational(1), Rational(3, 2)};
  const ZPoly q = normalize_to_unit_square(P, d);
  // q(s, t) = c P(-2 + 4s, 1 + t/2) with one positive constant c.
  const Rational s1(1, 3), t1(2, 7), s2(3, 5), t2(1, 9);
  const Rational c1 = q.evaluate(s1, t1) / P.evaluate(Rational(-2) + Rational(4) * s1, Rational(1) + t1 / Rational(2));
  const Rational c2 = q.evaluate(s2, t2) / P.evaluate(Rational(-2) + Rational(4) * s2, Rational(1) + t2 / Rational(2));
  EXPECT_EQ(c1, c2);
  EXPECT_GT(c1.sign(), 0);
  EXPECT_THROW(certified_plot(P, at(0)), std::invalid_argument);
  EXPECT_THROW(certified_plot(P, at(max_plot_resolution + 1)), std::invalid_argument);
  EXPECT_THROW(certified_plot(ZPoly(), at(8)), std::invalid_argument);
  EXPECT_THROW(normalize_to_unit_square(P, Domain{Rational(1), Rational(1), Rational(0), Rational(1)}),
               std::invalid_argument);
  // A constant P lights nothing.
  EXPECT_TRUE(certified_plot(C(5), at(8)).lit_pixels().empty());
}

}  // namespace
}  // namespace jetridge::polysurf
