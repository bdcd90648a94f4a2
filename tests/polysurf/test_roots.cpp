// Real root isolation (polysurf_roots.hpp): roots known exactly, multiple and close roots,
// roots at the interval ends and midpoints, and the count of all real roots against FLINT's
// Sturm sequence on random polynomials.
#include <jetridge/polysurf_roots.hpp>

#include <gtest/gtest.h>

#include <flint/fmpq_poly.h>

#include <random>
#include <vector>

namespace jetridge::polysurf {
namespace {

// An owning fmpz_poly for the tests.
struct Z {
  fmpz_poly_t p;
  Z() { fmpz_poly_init(p); }
  ~Z() { fmpz_poly_clear(p); }
  Z(const Z&) = delete;
};

// prod (den_i x - num_i)^mult_i
void from_roots(fmpz_poly_t out, const std::vector<std::array<long, 3>>& roots) {
  fmpz_poly_one(out);
  Z lin;
  for (const auto& [num, den, mult] : roots) {
    fmpz_poly_zero(lin.p);
    fmpz_poly_set_coeff_si(lin.p, 0, -num);
    fmpz_poly_set_coeff_si(lin.p, 1, den);
    for (long k = 0; k < mult; ++k) fmpz_poly_mul(out, out, lin.p);
  }
}

bool contains(const RealRoot& r, const Rational& x) { return r.exact() ? r.lo == x : r.lo < x && x < r.hi; }

// The sign just right of lo is that of the square-free part on ]lo, root[ (checked on a refined lo).
void check_sign_right_of_lo(const fmpz_poly_t f, const RealRoot& r) {
  if (r.exact()) return;
  Z s;
  squarefree_part(s.p, f);
  RealRoot t = r;
  refine_root(f, t, (r.hi - r.lo) / Rational(1 << 20));
  if (t.exact()) return;
  EXPECT_EQ(sign_at(s.p, t.lo), r.sign_right_of_lo);
  EXPECT_EQ(sign_at(s.p, t.hi), -r.sign_right_of_lo);
}

TEST(polysurf_roots, KnownRationalRootsWithMultiplicities) {
  Z f;
  from_roots(f.p, {{{1, 3, 3}}, {{2, 3, 2}}, {{1, 2, 1}}, {{0, 1, 1}}, {{1, 1, 2}}, {{7, 5, 1}}, {{-1, 4, 1}}});
  const std::vector<RealRoot> r = real_roots(f.p, Rational(0), Rational(1));
  // 0, 1/3, 1/2, 2/3, 1 in [0, 1] (7/5 and -1/4 outside).
  ASSERT_EQ(r.size(), 5u);
  const Rational expected[5] = {Rational(0), Rational(1, 3), Rational(1, 2), Rational(2, 3), Rational(1)};
  for (int k = 0; k < 5; ++k) {
    EXPECT_TRUE(contains(r[k], expected[k])) << k << ": " << r[k].lo.str() << " " << r[k].hi.str();
    check_sign_right_of_lo(f.p, r[k]);
  }
  EXPECT_TRUE(r[0].exact());
  EXPECT_TRUE(r[2].exact());  // a dyadic midpoint of the bisection
  EXPECT_TRUE(r[4].exact());
  EXPECT_EQ(real_roots(f.p).size(), 7u);
  EXPECT_EQ(real_roots(f.p, Rational(-1), Rational(-1, 4)).size(), 1u);
  EXPECT_EQ(real_roots(f.p, Rational(1, 3), Rational(1, 3)).size(), 1u);
  EXPECT_EQ(real_roots(f.p, Rational(1, 5), Rational(1, 5)).size(), 0u);
}

TEST(polysurf_roots, IrrationalAndCloseRoots) {
  Z f;
  // x^2 - 2 on [0, 2].
  fmpz_poly_set_coeff_si(f.p, 0, -2);
  fmpz_poly_set_coeff_si(f.p, 2, 1);
  std::vector<RealRoot> r = real_roots(f.p, Rational(0), Rational(2));
  ASSERT_EQ(r.size(), 1u);
  refine_root(f.p, r[0], Rational(1, 1000000));
  EXPECT_LT(r[0].lo * r[0].lo, Rational(2));
  EXPECT_GT(r[0].hi * r[0].hi, Rational(2));
  EXPECT_LE(r[0].hi - r[0].lo, Rational(1, 1000000));
  check_sign_right_of_lo(f.p, r[0]);

  // Two roots 10^-12 apart near 1/3, plus a double one in between them and a third nearby.
  Z g;
  const long big = 1000000000000L;
  from_roots(g.p, {{{big / 3, big, 1}}, {{big / 3 + 1, big, 1}}, {{3 * big + 1, 9 * big, 2}}});
  r = real_roots(g.p, Rational(0), Rational(1));
  ASSERT_EQ(r.size(), 3u);
  for (std::size_t k = 0; k + 1 < r.size(); ++k) EXPECT_LE(r[k].hi, r[k + 1].lo);
  for (const RealRoot& x : r) check_sign_right_of_lo(g.p, x);
}

TEST(polysurf_roots, CountsAgreeWithSturmOnRandomPolynomials) {
  std::mt19937 rng(7);
  std::uniform_int_distribution<int> coeff(-20, 20), degree(1, 14), mult(1, 3);
  for (int trial = 0; trial < 300; ++trial) {
    Z f, g;
    const int d = degree(rng);
    for (int j = 0; j <= d; ++j) fmpz_poly_set_coeff_si(f.p, j, coeff(rng));
    if (fmpz_poly_degree(f.p) < 1) continue;
    // Sometimes square a factor, so that the input is not square-free.
    if (trial % 3 == 0) {
      fmpz_poly_set(g.p, f.p);
      for (int k = 1; k < mult(rng); ++k) fmpz_poly_mul(f.p, f.p, g.p);
    }
    Z s;
    squarefree_part(s.p, f.p);
    // FLINT's Sturm count, on s / x when 0 is a root (it would count 0 with the positive roots).
    const bool zero_root = fmpz_is_zero(s.p->coeffs);
    Z s0;
    fmpz_poly_shift_right(s0.p, s.p, zero_root ? 1 : 0);
    slong neg = 0, pos = 0;
    if (fmpz_poly_degree(s0.p) >= 1) _fmpz_poly_num_real_roots_sturm(&neg, &pos, s0.p->coeffs, s0.p->length);
    const std::vector<RealRoot> all = real_roots(f.p);
    EXPECT_EQ(static_cast<slong>(all.size()), neg + pos + zero_root) << trial;
    for (std::size_t k = 0; k + 1 < all.size(); ++k) EXPECT_LE(all[k].hi, all[k + 1].lo) << trial;
    for (const RealRoot& r : all) {
      check_sign_right_of_lo(f.p, r);
      if (r.exact()) {
        EXPECT_EQ(sign_at(f.p, r.lo), 0);
      }
    }
    // Roots in [0, 1] are those of the full list in [0, 1].
    const std::vector<RealRoot> unit = real_roots(f.p, Rational(0), Rational(1));
    long in_unit = 0;
    for (const RealRoot& r : all) {
      RealRoot t = r;
      // Refine until the interval is on one side of 0 and of 1 (or the root is exact).
      while (!t.exact() && ((t.lo < Rational(0) && Rational(0) < t.hi) || (t.lo < Rational(1) && Rational(1) < t.hi)))
        refine_root(f.p, t, (t.hi - t.lo) / Rational(2));
      if (t.exact() ? (Rational(0) <= t.lo && t.lo <= Rational(1)) : (Rational(0) <= t.lo && t.hi <= Rational(1)))
        ++in_unit;
    }
    EXPECT_EQ(static_cast<long>(unit.size()), in_unit) << trial;
  }
}

TEST(polysurf_roots, SquareFreePart) {
  Z f, s, expect;
  from_roots(f.p, {{{1, 3, 4}}, {{-2, 1, 2}}, {{5, 7, 1}}});
  fmpz_poly_scalar_mul_si(f.p, f.p, -6);
  squarefree_part(s.p, f.p);
  from_roots(expect.p, {{{1, 3, 1}}, {{-2, 1, 1}}, {{5, 7, 1}}});
  EXPECT_TRUE(fmpz_poly_equal(s.p, expect.p));
  EXPECT_EQ(sign_variations(s.p->coeffs, s.p->length), 2);
}

}  // namespace
}  // namespace jetridge::polysurf
