// Study points of a system that vanishes on a whole fibre outside the domain: the ridge
// polynomial of x = u, y = v - 0.07 v^2 contains the line 7v - 50 = 0 (where y_v = 0), along
// the fibres v = const; there P = P_u = 0 on the whole line. The line holds no point of the
// closed domain, so S_c is solved on the other fibres (it was refused: "the system vanishes on
// a whole fibre"); on a domain through the line the refusal stays.
#include <jetridge/polysurf_parse.hpp>
#include <jetridge/polysurf_study.hpp>

#include <gtest/gtest.h>

#include <string>

namespace ps = jetridge::polysurf;

namespace {

const char* fold(const char* domain) {
  static std::string text;
  text = std::string(domain) + "\nx u\ny v - 0.07*v^2\nz u^2 + 0.7*v^2 + 0.3*u^3\n";
  return text.c_str();
}

TEST(StudyPoints, CurveAlongAFibreOutsideTheDomain) {
  const ps::StudyPoints st = ps::study_points(ps::parse_surface(fold("domain 0 1 0.05 1")));
  ASSERT_TRUE(st.stopped.empty()) << st.stopped;
  ASSERT_TRUE(st.S_c.computed);
  EXPECT_NE(st.S_c.method.find("vanishes on the whole fibres 7*v-50 = 0"), std::string::npos) << st.S_c.method;
  // The isolated solutions are still counted and boxed: 92 complex, 10 real (the exchanged
  // parameters give the same counts, measured), and the points in D certified inside it.
  EXPECT_GT(st.S_c.complex_solutions, 0);
  EXPECT_GE(st.S_c.real_solutions, st.S_c.in_domain);
  for (const ps::StudyPoint& p : st.S_c.points) {
    EXPECT_GE(p.box.v0, ps::Rational(1, 20));
    EXPECT_LE(p.box.v1, ps::Rational(1));
  }
}

TEST(StudyPoints, CurveAlongAFibreInsideTheDomainIsRefused) {
  try {
    ps::study_points(ps::parse_surface(fold("domain 0 1 0.05 8")));  // 50/7 ~ 7.14 in [0.05, 8]
    FAIL() << "expected a refusal";
  } catch (const ps::StudyError& e) {
    EXPECT_NE(std::string(e.what()).find("vanishes on a whole fibre"), std::string::npos) << e.what();
  }
}

}  // namespace
