// a, b, a', b' and Sign_ridge against a floating-point evaluation of the ridge definition
// (directional derivatives of k1, k2 along the principal vectors, from a hand-written 2-jet),
// exactly at rational points and certified on boxes.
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
using jetridge::testing::JetFn;

struct TestSurface {
  const char* name;
  const char* text;
  JetFn jet;
};

// h = u^3/3 + u v^2 - v^3/5 + u^2/2 + 0.3 v^2
const TestSurface cubic_height{
    "cubic_height", "domain -1 1 -1 1\nheight u^3/3 + u*v^2 - v^3/5 + u^2/2 + 0.3*v^2\n",
    HeightJet{[](double u, double v) {
      return std::array<double, 5>{u * u + v * v + u, 2 * u * v - 0.6 * v * v + 0.6 * v, 2 * u + 1, 2 * v,
                                   2 * u - 1.2 * v + 0.6};
    }}};

// x = u + v^2/3, y = v - u v / 4, z = u^2 - v^2/2 + u^3/5
const TestSurface parametric{"parametric", "domain -1 1 -1 1\nx u + v^2/3\ny v - u*v/4\nz u^2 - v^2/2 + u^3/5\n",
                             [](double u, double v) {
                               Jet2 j;
                               j.pu = {1, -v / 4, 2 * u + 0.6 * u * u};
                               j.pv = {2 * v / 3, 1 - u / 4, -v};
                               j.puu = {0, 0, 2 + 1.2 * u};
                               j.puv = {0, -0.25, 0};
                               j.pvv = {2.0 / 3, 0, -1};
                               return j;
                             }};

// Even in u, so u = 0 is a line of symmetry, hence a ridge: h = u^2 + 3v^2 + v^3 + u^2 v.
const TestSurface symmetric{"symmetric", "domain -2 2 -2 2\nheight u^2 + 3*v^2 + v^3 + u^2*v\n",
                            HeightJet{[](double u, double v) {
                              return std::array<double, 5>{2 * u + 2 * u * v, 6 * v + 3 * v * v + u * u, 2 + 2 * v,
                                                           2 * u, 6 + 6 * v};
                            }}};

int sgn(double x) { return (x > 0) - (x < 0); }

Rational random_rational(std::mt19937& rng, int range, int den) {
  std::uniform_int_distribution<int> d(-range, range);
  return Rational(d(rng), den);
}

class polysurf_signs : public ::testing::TestWithParam<const TestSurface*> {};

// The exact signs of a s + b, a' s + b', a s - b, a' s - b' are those of <grad k1, v1>,
// <grad k1, w1>, <grad k2, v2>, <grad k2, w2> computed numerically, wherever the latter are
// clearly nonzero; and a s + b is exactly 4 lambda^3 mu s detI^(5/2) <grad k1, v1>.
TEST_P(polysurf_signs, DirectionalDerivativesAgreeWithFloatingPoint) {
  const TestSurface& ts = *GetParam();
  const RidgeCurve r = ridge_curve(parse_surface(ts.text, ts.name));
  const double lambda = r.w.scale_ABCD.to_double(), mu = r.w.scale_detI.to_double();
  std::mt19937 rng(7);
  int compared = 0, agreed = 0, magnitudes = 0;
  const int points = 60;
  for (int k = 0; k < points; ++k) {
    const Rational uq = random_rational(rng, 400, 1000), vq = random_rational(rng, 400, 1000);
    const double u = uq.to_double(), v = vq.to_double();
    const ExtremalitySigns exact = extremality_signs(r, uq, vq);
    const int exact_signs[4] = {exact.dk1_v1, exact.dk1_w1, exact.dk2_v2, exact.dk2_w2};
    const Curvatures c = jetridge::testing::curvatures(ts.jet, u, v);
    if (c.k1 - c.k2 < 1e-3) continue;  // near an umbilic
    const int which[4] = {1, 1, 2, 2};
    const bool w[4] = {false, true, false, true};
    for (int i = 0; i < 4; ++i) {
      const auto g = jetridge::testing::gradient(ts.jet, u, v, which[i]);
      const auto d = jetridge::testing::principal_vector(c, which[i], w[i]);
      const double value = g[0] * d[0] + g[1] * d[1];
      const double scale = std::hypot(g[0], g[1]) * std::hypot(d[0], d[1]);
      if (scale < 1e-9 || std::abs(value) < 1e-5 * scale) continue;
      ++compared;
      agreed += sgn(value) == exact_signs[i];
      EXPECT_EQ(sgn(value), exact_signs[i]) << ts.name << " at (" << u << ", " << v << "), derivative " << i;
      if (i <= 1) {
        // Magnitude: the exact numerators over the numerical value (the thesis's vectors are 2 detI^(3/2) d).
        const double p2 = r.p2.evaluate(uq, vq).to_double(), s = std::sqrt(p2);
        const double x = (i == 0 ? r.a : r.ap).evaluate(uq, vq).to_double();
        const double y = (i == 0 ? r.b : r.bp).evaluate(uq, vq).to_double();
        const double thesis_s = s / lambda;
        const double expected = 4 * lambda * lambda * lambda * mu * thesis_s * std::pow(c.detI, 2.5) *
                                (2 * std::pow(c.detI, 1.5) * value);
        EXPECT_NEAR((x * s + y) / expected, 1.0, 1e-5) << ts.name << " at (" << u << ", " << v << ")";
        ++magnitudes;
      }
    }
  }
  EXPECT_GE(compared, 3 * points);  // most points are away from the curves
  EXPECT_EQ(agreed, compared);
  EXPECT_GE(magnitudes, points);
}

// Def. 15 at the rational points: from the exact signs of ab and a'b'.
TEST_P(polysurf_signs, SignRidgeFollowsDefinition15) {
  const TestSurface& ts = *GetParam();
  const RidgeCurve r = ridge_curve(parse_surface(ts.text, ts.name));
  const PairSign signer(r.a, r.b, r.ap, r.bp);
  std::mt19937 rng(11);
  for (int k = 0; k < 40; ++k) {
    const Rational u = random_rational(rng, 500, 997), v = random_rational(rng, 500, 991);
    const int ab = r.a.sign_at(u, v) * r.b.sign_at(u, v), apbp = r.ap.sign_at(u, v) * r.bp.sign_at(u, v);
    const RidgeSign s = signer.at(u, v);
    EXPECT_EQ(s, sign_ridge(r, u, v));
    if (ab < 0 && apbp <= 0) { EXPECT_EQ(s, RidgeSign::blue); }
    if (ab > 0 && apbp >= 0) { EXPECT_EQ(s, RidgeSign::red); }
    if (ab * apbp < 0) { EXPECT_EQ(s, RidgeSign::mixed); }
  }
}

// Boxes: a certified colour holds at every sample point of the box.
TEST_P(polysurf_signs, BoxSignsAreCertified) {
  const TestSurface& ts = *GetParam();
  const RidgeCurve r = ridge_curve(parse_surface(ts.text, ts.name));
  const PairSign signer(r.a, r.b, r.ap, r.bp);
  std::mt19937 rng(13);
  int decided = 0;
  const int boxes = 40;
  for (int k = 0; k < boxes; ++k) {
    const Rational u0 = random_rational(rng, 450, 1000), v0 = random_rational(rng, 450, 1000);
    const Rational w(1, 512);
    const Box box{u0, u0 + w, v0, v0 + w};
    const RidgeSign s = signer.on(box);
    if (s == RidgeSign::undecided) continue;
    ++decided;
    for (int i = 0; i <= 2; ++i)
      for (int j = 0; j <= 2; ++j) {
        const Rational u = u0 + Rational(i) * w / Rational(2), v = v0 + Rational(j) * w / Rational(2);
        const RidgeSign at = signer.at(u, v);
        if (s == RidgeSign::blue) {
          EXPECT_TRUE(at == RidgeSign::blue || at == RidgeSign::mixed) << to_string(at);
        }
        if (s == RidgeSign::red) {
          EXPECT_TRUE(at == RidgeSign::red || at == RidgeSign::mixed) << to_string(at);
        }
        if (s == RidgeSign::mixed) { EXPECT_EQ(at, RidgeSign::mixed); }
      }
  }
  EXPECT_GE(decided, boxes / 2);
}

// Segments of a rational fibre (PairSign::on_fibre): the same colour as the box of zero height,
// and a certified colour holds at sample points of the segment.
TEST_P(polysurf_signs, FibreSegmentSignsAgreeWithBoxSigns) {
  const TestSurface& ts = *GetParam();
  const RidgeCurve r = ridge_curve(parse_surface(ts.text, ts.name));
  const PairSign signer(r.a, r.b, r.ap, r.bp);
  std::mt19937 rng(17);
  int decided = 0, compared = 0;
  for (int k = 0; k < 12; ++k) {
    const Rational v = random_rational(rng, 450, 1000);
    const PairSign::OnFibre fibre = signer.on_fibre(v);
    EXPECT_EQ(fibre.v(), v);
    for (int j = 0; j < 4; ++j) {
      const Rational u0 = random_rational(rng, 450, 1000), w(1, 256);
      const RidgeSign s = fibre.on(u0, u0 + w), b = signer.on(Box{u0, u0 + w, v, v});
      if (s != RidgeSign::undecided && b != RidgeSign::undecided) {
        ++compared;
        EXPECT_EQ(s, b);
      }
      if (s == RidgeSign::undecided) continue;
      ++decided;
      for (int i = 0; i <= 4; ++i) {
        const RidgeSign at = signer.at(u0 + Rational(i) * w / Rational(4), v);
        if (s == RidgeSign::blue) { EXPECT_TRUE(at == RidgeSign::blue || at == RidgeSign::mixed) << to_string(at); }
        if (s == RidgeSign::red) { EXPECT_TRUE(at == RidgeSign::red || at == RidgeSign::mixed) << to_string(at); }
        if (s == RidgeSign::mixed) { EXPECT_EQ(at, RidgeSign::mixed); }
      }
    }
  }
  EXPECT_GE(decided, 24);
  EXPECT_GE(compared, 20);
  // A point segment is the exact sign there.
  const Rational u(1, 3), v(2, 7);
  EXPECT_EQ(signer.on_fibre(v).on(u, u), signer.at(u, v));
}

INSTANTIATE_TEST_SUITE_P(Surfaces, polysurf_signs, ::testing::Values(&cubic_height, &parametric, &symmetric),
                         [](const auto& info) { return std::string(info.param->name); });

// On the line of symmetry u = 0 (a ridge: P(0, v) = 0 exactly), Sign_ridge gives the colour of
// the curvature across the line: blue (-1) when it is k1, i.e. w11 > w22 there.
TEST(polysurf_signs, ColourOnALineOfSymmetry) {
  const RidgeCurve r = ridge_curve(parse_surface(symmetric.text));
  const PairSign signer(r.a, r.b, r.ap, r.bp);
  int blue = 0, red = 0;
  for (int k = -19; k <= 19; ++k) {
    const Rational v(k, 10);
    EXPECT_TRUE(r.P.evaluate(Rational(0), v).is_zero()) << "v = " << v.str();
    const Curvatures c = jetridge::testing::curvatures(symmetric.jet, 0.0, v.to_double());
    if (std::abs(c.w11 - c.w22) < 1e-6) continue;  // an umbilic on the line
    const RidgeSign expected = c.w11 > c.w22 ? RidgeSign::blue : RidgeSign::red;
    EXPECT_EQ(signer.at(Rational(0), v), expected) << "v = " << v.str();
    (expected == RidgeSign::blue ? blue : red)++;
    // A small box around the point: the same colour, or undecided.
    const Rational d(1, 1000);
    const RidgeSign boxed = signer.on(Box{-d, d, v - d, v + d});
    EXPECT_TRUE(boxed == expected || boxed == RidgeSign::undecided) << "v = " << v.str() << ": " << to_string(boxed);
  }
  EXPECT_GT(blue, 5);
  EXPECT_GT(red, 5);
}

TEST(polysurf_signs, RootForm) {
  // x sqrt(z) + y exactly: sqrt(2) - 1 > 0, sqrt(2) - 3/2 < 0, 2 sqrt(9/4) - 3 = 0.
  EXPECT_EQ(sign_of_root_form(Rational(1), Rational(2), Rational(-1)), 1);
  EXPECT_EQ(sign_of_root_form(Rational(1), Rational(2), Rational(-3, 2)), -1);
  EXPECT_EQ(sign_of_root_form(Rational(2), Rational(9, 4), Rational(-3)), 0);
  EXPECT_EQ(sign_of_root_form(Rational(-1), Rational(0), Rational(0)), 0);
  EXPECT_EQ(sign_of_root_form(Rational(-1), Rational(3), Rational(-1)), -1);
}

}  // namespace
}  // namespace jetridge::polysurf
