// The ridge polynomial P (Thm. 14) on the thesis's surfaces: its size, the identities
// P B = a^2 p2 - b^2 and P C = -(a'^2 p2 - b'^2) as polynomials, the height and Bezier
// inputs of the same patch, and the refused surfaces.
#include <jetridge/polysurf.hpp>

#include <gtest/gtest.h>

#include <string>

namespace jetridge::polysurf {
namespace {

std::string example(const char* name) { return std::string(JETRIDGE_SOURCE_DIR) + "/examples/" + name; }

ComputeOptions unchecked() {
  ComputeOptions o;
  o.check = SelfCheck::none;
  return o;
}

ZPoly power(const ZPoly& p, int k) {
  ZPoly r(1);
  for (int i = 0; i < k; ++i) r = r * p;
  return r;
}

// The identities of Thm. 14 recomputed here from the stored pieces, exactly.
void expect_thm14_identities(const RidgeCurve& r) {
  const ZPoly scaled = r.factor.get() * (power(r.w.detI, r.detI_power) * r.P);
  EXPECT_EQ(scaled, 2 * (r.ap * r.b - r.a * r.bp)) << "P != 2(a'b - ab') / (factor det I^k)";
  EXPECT_EQ(scaled * r.w.B, r.a * r.a * r.p2 - r.b * r.b) << "P B != a^2 p2 - b^2";
  EXPECT_EQ(scaled * r.w.C, -(r.ap * r.ap * r.p2 - r.bp * r.bp)) << "P C != -(a'^2 p2 - b'^2)";
  EXPECT_EQ(r.p2, (r.w.A - r.w.D) * (r.w.A - r.w.D) + 4 * (r.w.B * r.w.C));
}

// The size of P (thesis §6.5.3 and §7.9.1): 1907 terms, total degree 84, degree 43 in u and v.
TEST(polysurf_ridge, Bezier44HeightMatchesTheThesis) {
  const RidgeCurve r = ridge_curve(read_surface_file(example("bezier44_height.surf")), unchecked());
  const PolyStats s = stats(r.P);
  EXPECT_EQ(s.terms, 1907);
  EXPECT_EQ(s.total_degree, 84);
  EXPECT_EQ(s.degree_u, 43);
  EXPECT_EQ(s.degree_v, 43);
  // For a height function det I^2 divides P (Table 6.1's height column), and P is primitive.
  EXPECT_EQ(r.detI_power, 2);
  Integer content;
  r.P.content(content.get());
  EXPECT_TRUE(fmpz_is_one(content.get()));
  EXPECT_GT(fmpz_sgn(r.P.coeff(0)), 0);
  expect_thm14_identities(r);
  EXPECT_EQ(check_ridge_identities(r, SelfCheck::exact), "");
  EXPECT_EQ(check_ridge_identities(r, SelfCheck::modular), "");
}

TEST(polysurf_ridge, HeightAndBezierInputsGiveTheSameP) {
  const RidgeCurve h = ridge_curve(read_surface_file(example("bezier44_height.surf")), unchecked());
  const RidgeCurve b = ridge_curve(read_surface_file(example("bezier44.surf")));  // with the exact self-check
  EXPECT_EQ(h.P, b.P);
  EXPECT_EQ(b.detI_power, 2);
  EXPECT_FALSE(b.w.height);
}

// §7.9.2: the degree-5 surface h' has a ridge polynomial of total degree 110 with 3245 terms.
TEST(polysurf_ridge, Degree5MatchesTheThesis) {
  ComputeOptions o;
  o.check = SelfCheck::modular;
  const RidgeCurve r = ridge_curve(read_surface_file(example("degree5_height.surf")), o);
  EXPECT_EQ(r.P.total_degree(), 110);
  EXPECT_EQ(r.P.terms(), 3245);
  EXPECT_EQ(r.detI_power, 2);
}

// The stored A..D, det I are the thesis's eq. 6.1 up to the documented positive scales.
TEST(polysurf_ridge, WeingartenNumeratorsOfAHeightFunction) {
  const Surface s = parse_surface("domain 0 1 0 1\nheight u^3/3 + u*v^2 - v^3/5 + u^2/2 + 0.3*v^2\n");
  const Weingarten w = weingarten(s);
  const QPoly h = s.z, hu = h.derivative(var_u), hv = h.derivative(var_v);
  const QPoly huu = hu.derivative(var_u), huv = hu.derivative(var_v), hvv = hv.derivative(var_v);
  const QPoly one(Rational(1)), e = one + hu * hu, f = hu * hv, g = one + hv * hv;
  EXPECT_EQ(w.exact_A(), g * huu - f * huv);
  EXPECT_EQ(w.exact_B(), g * huv - f * hvv);
  EXPECT_EQ(w.exact_C(), e * huv - f * huu);
  EXPECT_EQ(w.exact_D(), e * hvv - f * huv);
  EXPECT_EQ(w.exact_detI(), one + hu * hu + hv * hv);
  EXPECT_GT(w.scale_ABCD.sign(), 0);
  EXPECT_GT(w.scale_detI.sign(), 0);
  // Integer coefficients with no common content among A..D.
  Integer c, all;
  for (const ZPoly* p : {&w.A, &w.B, &w.C, &w.D}) {
    p->content(c.get());
    fmpz_gcd(all.get(), all.get(), c.get());
  }
  EXPECT_TRUE(fmpz_is_one(all.get()));
}

TEST(polysurf_ridge, IdentitiesOnAGeneralParameterization) {
  const Surface s = parse_surface("domain -1 1 -1 1\nx u + v^2/3\ny v - u*v/4\nz u^2 - v^2/2 + u^3/5\n");
  const RidgeCurve r = ridge_curve(s);
  ASSERT_FALSE(r.P.is_zero());
  expect_thm14_identities(r);
  // Reparameterizing by a rational scaling of u leaves the ridge set unchanged: P(2u, v) up to a constant.
  const Surface t = parse_surface("domain -1 1 -1 1\nx 2*u + v^2/3\ny v - 2*u*v/4\nz 4*u^2 - v^2/2 + 8*u^3/5\n");
  const RidgeCurve rt = ridge_curve(t);
  const Rational u(1, 7), v(-2, 9);
  const Rational p = r.P.evaluate(Rational(2) * u, v), pt = rt.P.evaluate(u, v);
  ASSERT_FALSE(p.is_zero());
  const Rational u2(-3, 11), v2(5, 13);
  const Rational ratio = pt / p, ratio2 = rt.P.evaluate(u2, v2) / r.P.evaluate(Rational(2) * u2, v2);
  EXPECT_EQ(ratio, ratio2);
}

TEST(polysurf_ridge, ProgressNamesTheSteps) {
  std::vector<std::string> steps;
  ComputeOptions o;
  o.progress = [&](std::string_view s) { steps.emplace_back(s); };
  ridge_curve(parse_surface("domain 0 1 0 1\nheight u^3 + u*v^2 + v^4\n"), o);
  ASSERT_GE(steps.size(), 5u);
  EXPECT_NE(steps.front().find("fundamental forms"), std::string::npos);
  EXPECT_NE(steps.back().find("checking"), std::string::npos);
}

struct Refused {
  const char* name;
  const char* text;
  const char* word;
};

class polysurf_refused : public ::testing::TestWithParam<Refused> {};

TEST_P(polysurf_refused, IsASurfaceError) {
  const Refused& c = GetParam();
  try {
    ridge_curve(parse_surface(c.text));
    FAIL() << "accepted " << c.name;
  } catch (const SurfaceError& e) {
    EXPECT_NE(std::string(e.what()).find(c.word), std::string::npos) << e.what();
  }
}

const Refused refused[] = {
    {"Degenerate", "domain 0 1 0 1\nx u + v\ny (u + v)^2\nz u + v\n", "det I"},
    {"ConstantMap", "domain 0 1 0 1\nx 1\ny 2\nz 3\n", "det I"},
    {"BezierDegenerate", "bezier 1 1\n0 0 0 0 0 0\n1 1 1 1 1 1\n", "det I"},
    {"Plane", "domain 0 1 0 1\nheight u + 2*v - 3\n", "umbilic"},
    {"PlaneParametric", "domain 0 1 0 1\nx u\ny v\nz 0\n", "umbilic"},
    {"Cylinder", "domain 0 1 0 1\nheight u^2\n", "vanishes identically"},
    {"Revolution", "domain 0 1 0 1\nheight u^2 + v^2\n", "vanishes identically"},
};

INSTANTIATE_TEST_SUITE_P(Catalogue, polysurf_refused, ::testing::ValuesIn(refused),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(polysurf_poly, TextFormIsReadableBack) {
  const ZPoly u = ZPoly::u(), v = ZPoly::v();
  const ZPoly p = 3 * (u * u * v) - u + (-1) * (v * v) + ZPoly(-7) + u * v;
  EXPECT_EQ(p.str(), "3*u^2*v + u*v - u - v^2 - 7");  // lex order, u > v
  // Parsing the text back gives the same polynomial.
  const QPoly back = parse_surface("domain 0 1 0 1\nheight " + p.str() + "\n").z;
  EXPECT_EQ(back, QPoly(p));
  EXPECT_EQ(ZPoly().str(), "0");
  EXPECT_EQ(ZPoly(5).str(), "5");
  EXPECT_EQ((-1 * u).str(), "-u");
}

}  // namespace
}  // namespace jetridge::polysurf

namespace jetridge::polysurf {
namespace {

// Exact division: the dense (Kronecker) path, its degree certificate, and the sparse fallback.
TEST(polysurf_poly, DivideExact) {
  const ZPoly u = ZPoly::u(), v = ZPoly::v();
  ZPoly dense;  // all 81 monomials of bidegree (8, 8)
  for (int i = 0; i <= 8; ++i)
    for (int j = 0; j <= 8; ++j) {
      ZPoly m(1 + ((3 * i + 5 * j) % 7) - 3);
      for (int k = 0; k < i; ++k) m = m * u;
      for (int k = 0; k < j; ++k) m = m * v;
      dense += m;
    }
  const ZPoly b = u * v - 3 * u + ZPoly(2);
  const std::optional<ZPoly> q = divide_exact(dense * b, b);
  ASSERT_TRUE(q);
  EXPECT_EQ(*q, dense);
  EXPECT_FALSE(divide_exact(dense * b + ZPoly(1), b));
  // K(b) divides K(a) after Kronecker substitution (v -> x^18) although b does not divide a:
  // a = D (v - u^9), b = (u - 1) D; the degree certificate rejects the univariate quotient.
  ZPoly u9(1);
  for (int k = 0; k < 9; ++k) u9 = u9 * u;
  EXPECT_FALSE(divide_exact(dense * (v - u9), (u - ZPoly(1)) * dense));
  EXPECT_TRUE(divide_exact(dense * (v - u9), dense));
}

}  // namespace
}  // namespace jetridge::polysurf
