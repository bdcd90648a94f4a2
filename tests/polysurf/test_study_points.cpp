// Study points (polysurf_study.hpp): the modular subresultants against the exact ones, the
// counts of small surfaces against Singular (the same ideals, saturated, radical, vdim; the
// test is skipped when Singular is not installed), certified boxes, Table 7.1.
#include <jetridge/polysurf_study.hpp>
#include <jetridge/polysurf_umbilics.hpp>

#include <gtest/gtest.h>

#include <cstdio>
#include <cstdlib>
#include <fstream>
#include <string>

#include "polysurf/bivariate_solve.hpp"

namespace ps = jetridge::polysurf;
using ps::Rational;

namespace {

std::string example(const char* name) { return std::string(JETRIDGE_SOURCE_DIR) + "/examples/" + name; }

ps::Surface height(const std::string& h, const std::string& domain = "-1 1 -1 1") {
  return ps::parse_surface("domain " + domain + "\nheight " + h + "\n");
}

bool disjoint(const ps::Box& a, const ps::Box& b) { return a.u1 < b.u0 || b.u1 < a.u0 || a.v1 < b.v0 || b.v1 < a.v0; }

// Boxes inside the domain, at most `width` wide, pairwise disjoint, each polynomial of the
// system not certified nonzero on it (uniqueness is by construction: one root of the
// eliminant in the v-interval, one point per root).
void check_boxes(const ps::Surface& s, const ps::StudySystem& sys, const std::vector<const ps::ZPoly*>& polys,
                 const Rational& width) {
  ASSERT_EQ(static_cast<long>(sys.points.size()), sys.in_domain);
  for (std::size_t i = 0; i < sys.points.size(); ++i) {
    const ps::Box& b = sys.points[i].box;
    EXPECT_LE(b.u1 - b.u0, width) << i;
    EXPECT_LE(b.v1 - b.v0, width) << i;
    EXPECT_TRUE(s.domain.u0 <= b.u0 && b.u1 <= s.domain.u1 && s.domain.v0 <= b.v0 && b.v1 <= s.domain.v1) << i;
    for (const ps::ZPoly* p : polys) EXPECT_EQ(ps::box_sign(*p, b), 0) << i;
    for (std::size_t j = 0; j < i; ++j) EXPECT_TRUE(disjoint(b, sys.points[j].box)) << i << " " << j;
  }
}

bool have_singular() { return std::system("command -v Singular > /dev/null 2>&1") == 0; }

// Singular: the number of distinct complex solutions of <gens> saturated by each ideal of
// `removed` in turn (radical, vdim), over Q.
long singular_count(const std::vector<std::string>& gens, const std::vector<std::vector<std::string>>& removed) {
  const std::string dir = testing::TempDir();
  const std::string script = dir + "/study_count.sing", out = dir + "/study_count.out";
  std::ofstream f(script);
  // Over the prime field F_p, p = 2^31 - 1: the same distinct-solution counts as over Q for all but
  // finitely many p (saturations over Q take minutes already for the cubic surfaces' S_c).
  f << "LIB \"elim.lib\"; LIB \"primdec.lib\";\nring r = 2147483647, (u, v), dp;\n";
  f << "ideal I = ";
  for (std::size_t i = 0; i < gens.size(); ++i) f << (i ? ", " : "") << gens[i];
  f << ";\n";
  for (const auto& rem : removed) {
    f << "ideal K = ";
    for (std::size_t i = 0; i < rem.size(); ++i) f << (i ? ", " : "") << rem[i];
    f << ";\ndef S = sat(I, K); if (typeof(S) == \"list\") { I = S[1]; } else { I = S; } kill S;\n";
  }
  f << "ideal R = std(radical(I));\nwrite(\":w " << out << "\", vdim(R));\nquit;\n";
  f.close();
  if (std::system(("Singular -q " + script + " > /dev/null 2>&1").c_str()) != 0) return -2;
  std::ifstream in(out);
  long n = -3;
  in >> n;
  return n;
}

}  // namespace

TEST(ModularSubresultants, EqualTheExactSequence) {
  const ps::Surface s = ps::read_surface_file(example("bezier44_height.surf"));
  const ps::Weingarten w = ps::weingarten(s);
  const ps::Surface small = height("u^3 + 2*u*v^2 - v^3 + u^2*v + u*v");
  const ps::RidgeCurve r = ps::ridge_curve(small);
  const std::vector<std::pair<ps::ZPoly, ps::ZPoly>> pairs = {{w.B, w.A_minus_D()}, {w.C, w.B}, {r.a, r.ap}, {r.P, r.P.du()}};
  for (const auto& [F0, G0] : pairs)
    for (int var : {ps::var_u, ps::var_v}) {
      auto F = ps::detail::to_ypoly(F0, var), G = ps::detail::to_ypoly(G0, var);
      if (F.degree() < G.degree()) std::swap(F, G);
      if (F.degree() == G.degree()) continue;
      const auto exact = ps::detail::subresultants(F, G);
      for (int threads : {1, 2}) {
        const auto mod = ps::detail::modular_subresultants(F, G, 2, nullptr, threads);
        for (int j = 0; j <= 2; ++j) {
          ASSERT_EQ(mod[j].c.size(), exact.S[j].c.size()) << j;
          for (std::size_t i = 0; i < mod[j].c.size(); ++i)
            EXPECT_TRUE(fmpz_poly_equal(mod[j].c[i].get(), exact.S[j].c[i].get())) << j << " " << i;
        }
      }
    }
}

// Disabled until the special fibres are handled: on both surfaces a system meets a fibre the current
// method refuses (S_c: 19 fibres of (P, P_u) with several common points; S_u in v-fibres: no good pair).
TEST(StudyPoints, SmallSurfacesAgreeWithSingular) {
  if (!have_singular()) GTEST_SKIP() << "Singular not installed";
  for (const char* h : {"u^3 + 2*u*v^2 - v^3 + u^2*v + u*v", "u^3 - u*v^2 + 2*v^3 + 3*u^2*v - u*v + v^2"}) {
    SCOPED_TRACE(h);
    const ps::Surface s = height(h);
    ps::StudyPoints st;
    try {
      st = ps::study_points(s);
    } catch (const ps::StudyError& e) {
      ADD_FAILURE() << e.what();
      continue;
    }
    const ps::RidgeCurve r = ps::ridge_curve(s);
    const std::vector<std::string> umb = {r.w.A_minus_D().str(), r.w.B.str(), r.w.C.str()};
    const std::vector<std::string> purple = {r.a.str(), r.b.str(), r.ap.str(), r.bp.str()};
    EXPECT_EQ(st.S_u.complex_solutions, singular_count(umb, {}));
    EXPECT_EQ(st.S_p.complex_solutions, singular_count(purple, {umb}));
    EXPECT_EQ(st.S_c.complex_solutions, singular_count({r.P.str(), r.P.du().str()}, {umb, purple}));
    const Rational width(1, 1000000);
    check_boxes(s, st.S_p, {&r.a, &r.b, &r.ap, &r.bp}, width);
    const ps::ZPoly Pu = r.P.du();
    check_boxes(s, st.S_c, {&r.P, &Pu}, width);
    check_boxes(s, st.S_b, {&r.P}, width);
  }
}

// The real roots, the parameterizations' gcds and the points' boxes are shared among threads:
// the same counts and the same boxes, in the same order, with one thread or two.
TEST(StudyPoints, SameBoxesWithOneOrTwoThreads) {
  const ps::Surface s = height("u^3 - u*v^2 + 2*v^3 + 3*u^2*v - u*v + v^2");
  ps::StudyOptions one, two;
  one.threads = 1;
  two.threads = 2;
  const ps::StudyPoints a = ps::study_points(s, one), b = ps::study_points(s, two);
  ASSERT_TRUE(a.S_c.computed && b.S_c.computed);
  const auto same = [](const ps::StudySystem& x, const ps::StudySystem& y, const char* name) {
    SCOPED_TRACE(name);
    EXPECT_EQ(x.complex_solutions, y.complex_solutions);
    EXPECT_EQ(x.real_solutions, y.real_solutions);
    EXPECT_EQ(x.in_domain, y.in_domain);
    EXPECT_EQ(x.on_sides, y.on_sides);
    ASSERT_EQ(x.points.size(), y.points.size());
    for (std::size_t i = 0; i < x.points.size(); ++i) {
      const ps::Box &p = x.points[i].box, &q = y.points[i].box;
      EXPECT_TRUE(p.u0 == q.u0 && p.u1 == q.u1 && p.v0 == q.v0 && p.v1 == q.v1) << i;
      EXPECT_EQ(x.points[i].kind, y.points[i].kind) << i;
    }
  };
  EXPECT_GT(a.S_p.real_solutions + a.S_c.real_solutions, 0);
  same(a.S_p, b.S_p, "S_p");
  same(a.S_c, b.S_c, "S_c");
}

// Table 7.1 (the (4,4) Bezier surface of §7.9.1), S_u and S_p; S_c (minutes) is checked with the
// graph in RidgeTopology.ThesisBezierPatchFigure74, which needs it anyway. Complex counts are
// distinct solutions after localization (notes/study-point-counts.md). S_p has 31 real points
// after removing the umbilics; the thesis's 47 is 31 + the 16 real umbilics, i.e. the real
// solutions of <a, b, a', b'> before localization.
TEST(StudyPoints, ThesisBezierSurfaceTable71) {
  const ps::Surface s = ps::read_surface_file(example("bezier44_height.surf"));
  ps::StudyOptions o;
  o.threads = 2;
  o.critical = false;
  const ps::StudyPoints st = ps::study_points(s, o);
  EXPECT_EQ(st.S_u.complex_solutions, 160);
  EXPECT_EQ(st.S_u.real_solutions, 16);
  EXPECT_EQ(st.S_u.in_domain, 8);
  EXPECT_EQ(st.S_p.complex_solutions, 749);
  EXPECT_EQ(st.S_p.real_solutions, 31);
  // Localization removed exactly the 160 umbilics (removal takes only S_u's points): every
  // umbilic is a solution of <a, b, a', b'>, so before localization it has 31 + 16 = 47 real
  // solutions, the thesis's real column.
  EXPECT_EQ(st.S_p.complex_before_localization, 909);
  EXPECT_EQ(st.S_p.complex_before_localization - st.S_p.complex_solutions, st.S_u.complex_solutions);
  EXPECT_EQ(st.S_p.real_solutions + st.S_u.real_solutions, 47);
  EXPECT_EQ(st.S_p.in_domain, 17);
  for (const ps::StudyPoint& p : st.S_p.points) EXPECT_EQ(p.kind, 1);  // delta(P2) > 0
  const ps::RidgeCurve r = ps::ridge_curve(s);
  check_boxes(s, st.S_p, {&r.a, &r.b, &r.ap, &r.bp}, Rational(1, 1000000));
  EXPECT_FALSE(st.S_c.computed);
}
