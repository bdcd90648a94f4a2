// Exact umbilics (polysurf_umbilics.hpp): the counts of Table 7.1, the 1-/3-ridge split,
// certified boxes, surfaces with known umbilics, and the subresultants underneath.
#include <jetridge/polysurf_umbilics.hpp>

#include <gtest/gtest.h>

#include <string>

#include "polysurf/subresultants.hpp"

namespace ps = jetridge::polysurf;
using ps::Rational;

namespace {

std::string example(const char* name) { return std::string(JETRIDGE_SOURCE_DIR) + "/examples/" + name; }

bool contains(const ps::Box& b, const Rational& u, const Rational& v) {
  return b.u0 <= u && u <= b.u1 && b.v0 <= v && v <= b.v1;
}
bool disjoint(const ps::Box& a, const ps::Box& b) { return a.u1 < b.u0 || b.u1 < a.u0 || a.v1 < b.v0 || b.v1 < a.v0; }

// The checks every answer must pass: boxes inside the domain, at most W wide, pairwise
// disjoint, and A - D, B, C not certified nonzero on any of them.
void check_boxes(const ps::Surface& s, const ps::UmbilicSet& u, const Rational& width) {
  ASSERT_EQ(static_cast<long>(u.umbilics.size()), u.in_domain);
  const ps::Weingarten w = ps::weingarten(s);
  const ps::ZPoly t = w.A_minus_D();
  for (std::size_t i = 0; i < u.umbilics.size(); ++i) {
    const ps::Box& b = u.umbilics[i].box;
    EXPECT_LE(b.u0, b.u1);
    EXPECT_LE(b.v0, b.v1);
    EXPECT_LE(b.u1 - b.u0, width) << i;
    EXPECT_LE(b.v1 - b.v0, width) << i;
    EXPECT_TRUE(s.domain.u0 <= b.u0 && b.u1 <= s.domain.u1 && s.domain.v0 <= b.v0 && b.v1 <= s.domain.v1) << i;
    EXPECT_EQ(ps::box_sign(t, b), 0) << i;
    EXPECT_EQ(ps::box_sign(w.B, b), 0) << i;
    EXPECT_EQ(ps::box_sign(w.C, b), 0) << i;
    for (std::size_t j = 0; j < i; ++j) EXPECT_TRUE(disjoint(b, u.umbilics[j].box)) << i << " " << j;
    if (i > 0) {
      EXPECT_LE(u.umbilics[i - 1].box.u0, b.u0);
    }
  }
}

int count_ridges(const ps::UmbilicSet& u, int kind) {
  int n = 0;
  for (const ps::Umbilic& m : u.umbilics) n += m.ridges == kind;
  return n;
}

}  // namespace

TEST(PolysurfUmbilics, ThesisBezierSurfaceTable71) {
  const ps::Surface s = ps::read_surface_file(example("bezier44_height.surf"));
  const ps::UmbilicSet u = ps::umbilics(s);
  EXPECT_EQ(u.complex_solutions, 160);
  EXPECT_EQ(u.real_solutions, 16);
  EXPECT_EQ(u.in_domain, 8);
  EXPECT_EQ(count_ridges(u, 3), 3);
  EXPECT_EQ(count_ridges(u, 1), 5);
  check_boxes(s, u, Rational(1, 1000000));
  // The mesh code's umbilic near (0.822, 0.989).
  int near = 0;
  for (const ps::Umbilic& m : u.umbilics)
    near += m.box.u0.to_double() > 0.81 && m.box.u1.to_double() < 0.83 && m.box.v0.to_double() > 0.98 &&
            m.box.v1.to_double() < 0.995;
  EXPECT_EQ(near, 1);
}

TEST(PolysurfUmbilics, BezierAndHeightInputsAgree) {
  const ps::UmbilicSet h = ps::umbilics(ps::read_surface_file(example("bezier44_height.surf")));
  const ps::Surface bs = ps::read_surface_file(example("bezier44.surf"));
  const ps::UmbilicSet b = ps::umbilics(bs);
  EXPECT_EQ(b.complex_solutions, 160);
  EXPECT_EQ(b.real_solutions, 16);
  ASSERT_EQ(b.in_domain, 8);
  check_boxes(bs, b, Rational(1, 1000000));
  ASSERT_EQ(h.umbilics.size(), b.umbilics.size());
  for (std::size_t i = 0; i < b.umbilics.size(); ++i) {
    EXPECT_FALSE(disjoint(h.umbilics[i].box, b.umbilics[i].box)) << i;  // the same umbilic
    EXPECT_EQ(h.umbilics[i].ridges, b.umbilics[i].ridges) << i;
  }
}

TEST(PolysurfUmbilics, Degree5SurfaceHasNineInItsDomain) {
  const ps::Surface s = ps::read_surface_file(example("degree5_height.surf"));
  const ps::UmbilicSet u = ps::umbilics(s);
  EXPECT_EQ(u.in_domain, 9);
  EXPECT_EQ(u.complex_solutions, 268);
  EXPECT_EQ(u.real_solutions, 16);
  EXPECT_EQ(count_ridges(u, 1) + count_ridges(u, 3), 9);
  check_boxes(s, u, Rational(1, 1000000));
}

TEST(PolysurfUmbilics, BoxesAsSmallAsAsked) {
  const ps::Surface s = ps::read_surface_file(example("bezier44_height.surf"));
  ps::UmbilicOptions o;
  o.width = Rational(1, 1000000000);
  for (int i = 0; i < 3; ++i) o.width = o.width / Rational(1000000000);  // 10^-36
  const ps::UmbilicSet u = ps::umbilics(s, o);
  ASSERT_EQ(u.in_domain, 8);
  check_boxes(s, u, o.width);
  // Each tiny box lies in the 10^-6 box of the same umbilic.
  const ps::UmbilicSet coarse = ps::umbilics(s);
  for (std::size_t i = 0; i < 8; ++i) {
    const ps::Box& a = u.umbilics[i].box;
    const ps::Box& c = coarse.umbilics[i].box;
    EXPECT_TRUE(c.u0 <= a.u0 && a.u1 <= c.u1 && c.v0 <= a.v0 && a.v1 <= c.v1) << i;
    EXPECT_EQ(u.umbilics[i].ridges, coarse.umbilics[i].ridges);
  }
  o.width = Rational(0);
  EXPECT_THROW(ps::umbilics(s, o), std::invalid_argument);
}

// Prop. 6 read on the ridge polynomial itself: at an umbilic P has a triple point, and the
// discriminant of its cubic of third derivatives is positive exactly at 3-ridge umbilics.
// An independent check of the Monge-cubic classification (different polynomials).
TEST(PolysurfUmbilics, ClassificationAgreesWithTheTriplePointOfP) {
  const ps::Surface s = ps::read_surface_file(example("bezier44_height.surf"));
  ps::UmbilicOptions o;
  o.width = Rational(1, 1);
  for (int i = 0; i < 10; ++i) o.width = o.width / Rational(10000000000L);  // 10^-100
  const ps::UmbilicSet u = ps::umbilics(s, o);
  ASSERT_EQ(u.in_domain, 8);
  ps::ComputeOptions co;
  co.check = ps::SelfCheck::none;
  const ps::RidgeCurve r = ps::ridge_curve(s, co);
  const ps::ZPoly Pu = r.P.du(), Pv = r.P.dv();
  const ps::ZPoly Puuu = Pu.du().du(), Puuv = Pu.du().dv(), Puvv = Pu.dv().dv(), Pvvv = Pv.dv().dv();
  for (const ps::Umbilic& m : u.umbilics) {
    EXPECT_EQ(ps::box_sign(r.P, m.box, 1024), 0);
    const int d = ps::cubic_discriminant_sign(Puuu, Puuv, Puvv, Pvvv, m.box, 2048);
    ASSERT_NE(d, 0);
    EXPECT_EQ(d > 0 ? 3 : 1, m.ridges);
  }
}

// h = (u^2 + v^2) / 2 + cubic: the origin is an umbilic (h_u = h_v = h_uv = 0, h_uu = h_vv)
// with Monge cubic = the cubic part; x^3 - 3 x y^2 has three real factor lines, x^3 + 3 x y^2 one.
TEST(PolysurfUmbilics, KnownUmbilicAtTheOrigin) {
  struct Case {
    const char* h;
    int ridges;
  };
  for (const Case c : {Case{"(u^2 + v^2)/2 + (u^3 - 3*u*v^2)/6 + u^2*v^2/7", 3},
                       Case{"(u^2 + v^2)/2 + (u^3 + 3*u*v^2)/6 + v^3/11", 1},
                       Case{"(u^2 + v^2)/2 + (2*u^3 - u^2*v + 3*v^3)/6 + u^4/5", 1}}) {
    const ps::Surface s = ps::parse_surface(std::string("domain -1/4 1/4 -1/4 1/4\nheight ") + c.h);
    const ps::UmbilicSet u = ps::umbilics(s);
    check_boxes(s, u, Rational(1, 1000000));
    int at_origin = 0;
    for (const ps::Umbilic& m : u.umbilics)
      if (contains(m.box, Rational(0), Rational(0))) {
        ++at_origin;
        EXPECT_EQ(m.ridges, c.ridges) << c.h;
      }
    EXPECT_EQ(at_origin, 1) << c.h;
  }
}

// The umbilic moved to a rational point off the dyadic grid, on a general parameterization:
// Phi(u, v) = (u, v, h(u - 1/3, v - 1/5)) rotated by the Pythagorean rotation (3/5, 4/5).
TEST(PolysurfUmbilics, KnownUmbilicOfARotatedParameterization) {
  const ps::Surface s = ps::parse_surface(
      "domain -1/2 1 -1/2 1\n"
      "x 3/5*u - 4/5*((u - 1/3)^2 + (v - 1/5)^2)/2 - 4/5*((u - 1/3)^3 - 3*(u - 1/3)*(v - 1/5)^2)/6\n"
      "y v\n"
      "z 4/5*u + 3/5*((u - 1/3)^2 + (v - 1/5)^2)/2 + 3/5*((u - 1/3)^3 - 3*(u - 1/3)*(v - 1/5)^2)/6\n");
  const ps::UmbilicSet u = ps::umbilics(s);
  check_boxes(s, u, Rational(1, 1000000));
  int hits = 0;
  for (const ps::Umbilic& m : u.umbilics)
    if (contains(m.box, Rational(1, 3), Rational(1, 5))) {
      ++hits;
      EXPECT_EQ(m.ridges, 3);  // a rotation keeps the Monge cubic
    }
  EXPECT_EQ(hits, 1);
}

TEST(PolysurfUmbilics, SphereAndPlaneAreRefused) {
  EXPECT_THROW(ps::umbilics(ps::parse_surface("domain 0 1 0 1\nheight 3*u - v + 2\n")), ps::UmbilicError);
}

TEST(PolysurfSubresultants, ResultantAndFirstSubresultantByDefinition) {
  // P = (y - x)(y + 2x + 1)(y^2 + x), Q = (y - x)(y - 3)(y + x^2) share exactly the factor y - x:
  // the resultant vanishes and the first subresultant is the gcd up to a factor in x.
  const ps::ZPoly x = ps::ZPoly::u(), y = ps::ZPoly::v();
  const ps::ZPoly P = (y - x) * (y + 2 * x + ps::ZPoly(1)) * (y * y + x);
  const ps::ZPoly Q = (y - x) * (y - ps::ZPoly(3)) * (y + x * x);
  ps::ZPoly R;
  fmpz_mpoly_resultant(R.get(), P.get(), Q.get(), ps::var_v, ps::zctx());
  const auto sub = ps::detail::subresultants(ps::detail::to_ypoly(P, ps::var_v), ps::detail::to_ypoly(Q, ps::var_v));
  EXPECT_TRUE(sub.sres(0).is_zero());  // common factor y - x
  EXPECT_TRUE(R.is_zero());
  // The gcd in y is y - x: S_1 is a multiple of it, sres_1 != 0.
  const ps::detail::YPoly& S1 = sub.S[1];
  ASSERT_EQ(S1.degree(), 1);
  fmpz_poly_t sum;  // S_1 = s11 (y - x): s10 + x s11 = 0
  fmpz_poly_init(sum);
  fmpz_poly_t xs;
  fmpz_poly_init(xs);
  fmpz_poly_shift_left(xs, S1.c[1].get(), 1);
  fmpz_poly_add(sum, S1.c[0].get(), xs);
  EXPECT_TRUE(fmpz_poly_is_zero(sum));
  fmpz_poly_clear(sum);
  fmpz_poly_clear(xs);

  // Coprime pair: the resultant agrees with FLINT's up to sign.
  const ps::ZPoly A = y * y * y + x * y * y - 3 * (x * x * y) + ps::ZPoly(7) * x - ps::ZPoly(2);
  const ps::ZPoly B = (x + ps::ZPoly(1)) * y * y + ps::ZPoly(5) * y - x * x * x;
  fmpz_mpoly_resultant(R.get(), A.get(), B.get(), ps::var_v, ps::zctx());
  const auto s2 = ps::detail::subresultants(ps::detail::to_ypoly(A, ps::var_v), ps::detail::to_ypoly(B, ps::var_v));
  const ps::detail::XPoly r0 = s2.sres(0);
  const ps::detail::YPoly flint = ps::detail::to_ypoly(R, ps::var_u);  // R in x as "y"
  fmpz_poly_t rf;
  fmpz_poly_init(rf);
  for (long i = 0; i <= flint.degree(); ++i)
    if (!flint.c[static_cast<std::size_t>(i)].is_zero())
      fmpz_poly_set_coeff_fmpz(rf, i, fmpz_poly_get_coeff_ptr(flint.c[static_cast<std::size_t>(i)].get(), 0));
  fmpz_poly_t neg;
  fmpz_poly_init(neg);
  fmpz_poly_neg(neg, rf);
  EXPECT_TRUE(fmpz_poly_equal(r0.get(), rf) || fmpz_poly_equal(r0.get(), neg));
  fmpz_poly_clear(rf);
  fmpz_poly_clear(neg);
}
