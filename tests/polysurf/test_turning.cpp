// Turning points (Thm. 15): alpha, beta, alpha', beta' against the numerical Hessian of the
// principal curvatures along the principal vectors, the identities of eq. 6.7, Sign_turn.
#include <jetridge/polysurf.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <random>

#include "polysurf/numeric_reference.hpp"

namespace jetridge::polysurf {
namespace {

using jetridge::testing::Curvatures;
using jetridge::testing::HeightJet;
using jetridge::testing::Jet2;

int sgn(double x) { return (x > 0) - (x < 0); }

ZPoly power(const ZPoly& p, int k) {
  ZPoly r(1);
  for (int i = 0; i < k; ++i) r = r * p;
  return r;
}

const char* cubic_text = "domain -1 1 -1 1\nheight u^3/3 + u*v^2 - v^3/5 + u^2/2 + 0.3*v^2\n";
const HeightJet cubic_jet{[](double u, double v) {
  return std::array<double, 5>{u * u + v * v + u, 2 * u * v - 0.6 * v * v + 0.6 * v, 2 * u + 1, 2 * v,
                               2 * u - 1.2 * v + 0.6};
}};

// The identities of eq. 6.7 as polynomials, recomputed here.
void expect_eq67(const RidgeCurve& r, const TurningCurve& t) {
  const ZPoly scaled = t.factor.get() * (power(r.w.detI, t.detI_power) * t.Q);
  EXPECT_EQ(scaled * (r.w.B * r.w.B), t.alpha * t.alpha * r.p2 - t.beta * t.beta);
  EXPECT_EQ(scaled * (r.w.C * r.w.C), t.alphap * t.alphap * r.p2 - t.betap * t.betap);
  EXPECT_EQ(scaled * (r.w.D - r.w.A), 2 * (t.alphap * t.beta - t.alpha * t.betap));
}

TEST(polysurf_turning, IdentitiesOfEq67) {
  const RidgeCurve r = ridge_curve(parse_surface(cubic_text));
  const TurningCurve t = turning_curve(r);  // with the exact self-check
  ASSERT_FALSE(t.Q.is_zero());
  expect_eq67(r, t);
  EXPECT_GE(t.detI_power, 1);  // the thesis divides Q by det I for height functions
  const RidgeCurve g =
      ridge_curve(parse_surface("domain -1 1 -1 1\nx u + v^2/3\ny v - u*v/4\nz u^2 - v^2/2 + u^3/5\n"));
  const TurningCurve tg = turning_curve(g);
  expect_eq67(g, tg);
  EXPECT_EQ(check_turning_identities(g, tg, SelfCheck::modular), "");
}

// The (4,4) Bezier patch: Q within the thesis's degree bound 42d - 56 = 280 (Table 6.1, height, d = 8).
TEST(polysurf_turning, Bezier44) {
  ComputeOptions o;
  o.check = SelfCheck::modular;
  const RidgeCurve r =
      ridge_curve(read_surface_file(std::string(JETRIDGE_SOURCE_DIR) + "/examples/bezier44_height.surf"), o);
  const TurningCurve t = turning_curve(r, o);
  EXPECT_LE(t.Q.total_degree(), 42 * 8 - 56);
  EXPECT_GE(t.detI_power, 1);
  EXPECT_EQ(check_turning_identities(r, t, SelfCheck::modular), "");
}

// alpha s + beta = Numer(Hess k1)(v1, v1) etc. (Lemma 6), in sign and in magnitude:
// alpha s + beta = 8 lambda^6 mu^2 p2 s detI^(7/2) Hess(k1)(v1, v1) with the thesis's v1.
TEST(polysurf_turning, HessiansAgreeWithFloatingPoint) {
  const RidgeCurve r = ridge_curve(parse_surface(cubic_text));
  const TurningCurve t = turning_curve(r);
  const double lambda = r.w.scale_ABCD.to_double(), mu = r.w.scale_detI.to_double();
  std::mt19937 rng(5);
  std::uniform_int_distribution<int> d(-350, 350);
  int compared = 0, magnitudes = 0;
  for (int k = 0; k < 40; ++k) {
    const Rational uq(d(rng), 1000), vq(d(rng), 1000);
    const double u = uq.to_double(), v = vq.to_double();
    const Curvatures c = jetridge::testing::curvatures(cubic_jet, u, v);
    if (c.k1 - c.k2 < 1e-2) continue;
    const ExtremalitySigns exact = hessian_signs(r, t, uq, vq);
    const int exact_signs[4] = {exact.dk1_v1, exact.dk1_w1, exact.dk2_v2, exact.dk2_w2};
    const int which[4] = {1, 1, 2, 2};
    const bool w[4] = {false, true, false, true};
    for (int i = 0; i < 4; ++i) {
      const auto h = jetridge::testing::hessian(cubic_jet, u, v, which[i]);
      const auto x = jetridge::testing::principal_vector(c, which[i], w[i]);
      const double value = h[0] * x[0] * x[0] + 2 * h[1] * x[0] * x[1] + h[2] * x[1] * x[1];
      const double scale = (std::abs(h[0]) + 2 * std::abs(h[1]) + std::abs(h[2])) * (x[0] * x[0] + x[1] * x[1]);
      if (scale < 1e-9 || std::abs(value) < 1e-3 * scale) continue;
      ++compared;
      EXPECT_EQ(sgn(value), exact_signs[i]) << "(" << u << ", " << v << "), Hessian " << i;
      if (i <= 1) {
        const double p2 = r.p2.evaluate(uq, vq).to_double(), s = std::sqrt(p2);
        const double al = (i == 0 ? t.alpha : t.alphap).evaluate(uq, vq).to_double();
        const double be = (i == 0 ? t.beta : t.betap).evaluate(uq, vq).to_double();
        const double thesis_s = s / lambda, thesis_p2 = thesis_s * thesis_s;
        const double v_scale = 2 * std::pow(c.detI, 1.5);  // thesis vector = v_scale * numeric vector
        const double expected = 8 * std::pow(lambda, 6) * mu * mu * thesis_p2 * thesis_s * std::pow(c.detI, 3.5) *
                                v_scale * v_scale * value;
        EXPECT_NEAR((al * s + be) / expected, 1.0, 2e-3) << "(" << u << ", " << v << "), Hessian " << i;
        ++magnitudes;
      }
    }
  }
  EXPECT_GE(compared, 60);
  EXPECT_GE(magnitudes, 30);
}

TEST(polysurf_turning, SignTurnFollowsDefinition16) {
  const RidgeCurve r = ridge_curve(parse_surface(cubic_text));
  const TurningCurve t = turning_curve(r);
  std::mt19937 rng(3);
  std::uniform_int_distribution<int> d(-500, 500);
  for (int k = 0; k < 40; ++k) {
    const Rational u(d(rng), 997), v(d(rng), 991);
    const int ab = t.alpha.sign_at(u, v) * t.beta.sign_at(u, v);
    const int apbp = t.alphap.sign_at(u, v) * t.betap.sign_at(u, v);
    const RidgeSign s = sign_turn(t, u, v);
    if (ab < 0 && apbp <= 0) { EXPECT_EQ(s, RidgeSign::blue); }
    if (ab > 0 && apbp >= 0) { EXPECT_EQ(s, RidgeSign::red); }
    if (ab * apbp < 0) { EXPECT_EQ(s, RidgeSign::mixed); }
  }
  // A box: certified colours hold at its corners.
  const Box box{Rational(1, 5), Rational(1, 5) + Rational(1, 256), Rational(-1, 7), Rational(-1, 7) + Rational(1, 256)};
  const RidgeSign b = sign_turn(t, box);
  if (b == RidgeSign::blue || b == RidgeSign::red) {
    const RidgeSign corner = sign_turn(t, box.u0, box.v0);
    EXPECT_TRUE(corner == b || corner == RidgeSign::mixed);
  }
}

}  // namespace
}  // namespace jetridge::polysurf
