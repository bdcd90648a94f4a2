// The surface file format: exact numbers, polynomial syntax, statements, and errors that
// name the line and the column.
#include <jetridge/polysurf_parse.hpp>

#include <gtest/gtest.h>

#include <cstdint>
#include <string>
#include <vector>

namespace jetridge::polysurf {
namespace {

Rational q(long n, long d = 1) { return Rational(n, d); }

QPoly poly_of(const std::string& text) {
  return parse_surface("domain 0 1 0 1\nheight " + text + "\n").z;
}

TEST(polysurf_parse, NumbersAreExact) {
  EXPECT_EQ(*Rational::parse("0.15"), q(3, 20));
  EXPECT_EQ(*Rational::parse("-1.5e-3"), q(-3, 2000));
  EXPECT_EQ(*Rational::parse("2/0.5"), q(4));
  EXPECT_EQ(*Rational::parse(".25"), q(1, 4));
  EXPECT_EQ(*Rational::parse("1E2"), q(100));
  EXPECT_FALSE(Rational::parse("1/0"));
  EXPECT_FALSE(Rational::parse("1.2.3"));
  EXPECT_FALSE(Rational::parse(""));
  EXPECT_FALSE(Rational::parse("e5"));
}

TEST(polysurf_parse, PolynomialSyntax) {
  const QPoly u = QPoly::u(), v = QPoly::v(), one(q(1));
  EXPECT_EQ(poly_of("0.15*u"), q(3, 20) * u);
  EXPECT_EQ(poly_of("(u+v)/2"), q(1, 2) * (u + v));
  EXPECT_EQ(poly_of("-u^2"), -(u * u));            // unary minus binds looser than ^
  EXPECT_EQ(poly_of("2*-u"), q(-2) * u);
  EXPECT_EQ(poly_of("u**3 - 3/4*v"), u * u * u - q(3, 4) * v);
  EXPECT_EQ(poly_of("(u - v)^2"), u * u - q(2) * u * v + v * v);
  EXPECT_EQ(poly_of("1 - 2 - 3"), QPoly(q(-4)));    // left associative
  EXPECT_EQ(poly_of("12/3/2"), QPoly(q(2)));
  EXPECT_EQ(poly_of("u / (1/4)"), q(4) * u);
  EXPECT_EQ(poly_of("1.5e-3*v  # a comment"), q(3, 2000) * v);
}

TEST(polysurf_parse, Statements) {
  const Surface h = parse_surface("# a comment line\n\n  domain -1/2 0.5 0 2  \r\nheight u*v\n");
  EXPECT_EQ(h.kind, SurfaceKind::height);
  EXPECT_EQ(h.domain.u0, q(-1, 2));
  EXPECT_EQ(h.domain.u1, q(1, 2));
  EXPECT_EQ(h.domain.v1, q(2));
  EXPECT_EQ(h.x, QPoly::u());
  EXPECT_EQ(h.y, QPoly::v());

  const Surface p = parse_surface("z u^2\nx u + v\ny v\ndomain 0 1 0 1\n");
  EXPECT_EQ(p.kind, SurfaceKind::parametric);
  EXPECT_EQ(p.x, QPoly::u() + QPoly::v());
  EXPECT_EQ(p.total_degree(), 2);

  // Bezier of degree (1, 2): rows along v, points along u; several points per line, brackets optional.
  const Surface b = parse_surface(
      "bezier 1 2\n"
      "[0, 0, 0] [1, 0, 0]\n"
      "0 1/2 1   1 1/2 0\n"
      "0 1 0\n"
      "1 1 0\n");
  EXPECT_EQ(b.kind, SurfaceKind::bezier);
  ASSERT_EQ(b.control_points.size(), 6u);
  EXPECT_EQ(b.domain.u1, q(1));  // [0,1]^2 by default
  EXPECT_EQ(b.x, QPoly::u());
  EXPECT_EQ(b.y, QPoly::v());
  // z = sum B_k^1(u) B_l^2(v) z_kl = (1-u) * 2v(1-v) * 1
  const QPoly u = QPoly::u(), v = QPoly::v(), one(q(1));
  EXPECT_EQ(b.z, q(2) * (one - u) * v * (one - v));
}

TEST(polysurf_parse, ThesisExamplesAgree) {
  const std::string dir = std::string(JETRIDGE_SOURCE_DIR) + "/examples/";
  const Surface h = read_surface_file(dir + "bezier44_height.surf");
  const Surface b = read_surface_file(dir + "bezier44.surf");
  EXPECT_EQ(h.z, b.z);  // the thesis's h(u, v) is its Bezier patch
  EXPECT_EQ(b.x, QPoly::u());
  EXPECT_EQ(b.y, QPoly::v());
  EXPECT_EQ(h.z.total_degree(), 8);
  const Surface d5 = read_surface_file(dir + "degree5_height.surf");
  EXPECT_EQ(d5.z.degree_u(), 5);
  EXPECT_EQ(d5.z.degree_v(), 5);
  EXPECT_EQ(d5.z.evaluate(q(0), q(0)), q(1, 20));  // the constant 0.05
}

struct BadCase {
  const char* name;
  const char* text;
  int line, column;
  const char* word;
};

class polysurf_parse_error : public ::testing::TestWithParam<BadCase> {};

TEST_P(polysurf_parse_error, NamesLineAndColumn) {
  const BadCase& c = GetParam();
  try {
    parse_surface(c.text, "surf.txt");
    FAIL() << "accepted: " << c.text;
  } catch (const ParseError& e) {
    EXPECT_EQ(e.line, c.line) << e.what();
    EXPECT_EQ(e.column, c.column) << e.what();
    EXPECT_NE(e.message.find(c.word), std::string::npos) << e.what();
    const std::string prefix = "surf.txt:" + std::to_string(c.line) + ":" + std::to_string(c.column) + ": ";
    EXPECT_EQ(std::string(e.what()).rfind(prefix, 0), 0u) << e.what();
    EXPECT_EQ(std::string(e.what()).find('\n'), std::string::npos) << e.what();
  }
}

const BadCase bad_cases[] = {
    {"ImplicitProduct", "domain 0 1 0 1\nheight 2u\n", 2, 9, "missing '*'"},
    {"ImplicitProductSpace", "domain 0 1 0 1\nheight 2 u\n", 2, 10, "missing '*'"},
    {"TrailingOperator", "domain 0 1 0 1\nheight u +\n", 2, 11, "end of line"},
    {"Unclosed", "domain 0 1 0 1\nheight 3*(u + v\n", 2, 10, "unclosed"},
    {"Unbalanced", "domain 0 1 0 1\nheight u + v)\n", 2, 13, "unbalanced"},
    {"NegativeExponent", "domain 0 1 0 1\nheight u^-1\n", 2, 10, "non-negative integer"},
    {"FractionalExponent", "domain 0 1 0 1\nheight u^1.5\n", 2, 10, "non-negative integer"},
    {"DivisionByPolynomial", "domain 0 1 0 1\nheight u/v\n", 2, 10, "constant divisors"},
    {"DivisionByZero", "domain 0 1 0 1\nheight u/(1-1)\n", 2, 10, "division by zero"},
    {"UnknownVariable", "domain 0 1 0 1\nheight u + w\n", 2, 12, "unknown variable 'w'"},
    {"BadCharacter", "domain 0 1 0 1\nheight u % v\n", 2, 10, "unexpected character '%'"},
    {"NonAscii", "domain 0 1 0 1\nheight u\xc2\xb2\n", 2, 9, "non-ASCII"},
    {"MalformedNumber", "domain 0 1 0 1\nheight 1.2.3*u\n", 2, 8, "malformed number"},
    {"EmptyPolynomial", "domain 0 1 0 1\nheight   # nothing\n", 2, 10, "expected a polynomial"},
    {"ChainedPower", "domain 0 1 0 1\nheight u^2^3\n", 2, 11, "ambiguous"},
    {"HugeDegree", "domain 0 1 0 1\nheight u^40\n", 2, 9, "maximum total degree 30"},
    {"HugeProduct", "domain 0 1 0 1\nheight (u+v)^20 * (u-v)^20\n", 2, 17, "maximum total degree 30"},
    {"HugeExponent", "domain 0 1 0 1\nheight 2^100000\n", 2, 10, "too large"},
    {"HugeCoefficient", "domain 0 1 0 1\nheight (10^999)^20*u\n", 2, 16, "coefficients too large"},
    {"HugeCoefficientProduct", "domain 0 1 0 1\nheight 1e999*1e999*1e999*1e999*u\n", 2, 25, "coefficients too large"},
    {"ExponentRange", "domain 0 1 0 1\nheight 1e5000*u\n", 2, 8, "out of range"},
    // Division by a constant grows the denominators as much as a product grows numerators.
    {"HugeQuotient", "domain 0 1 0 1\nheight u/1e999/1e999/1e999/1e999\n", 2, 27, "coefficients too large"},
    {"HugeQuotientOfParentheses", "domain 0 1 0 1\nheight (u+1)/1e999/1e999/1e999/1e999*v\n", 2, 31,
     "coefficients too large"},
    {"DomainHuge", "domain 0 1e999 0 1\nheight u\n", 1, 10, "domain end u1"},
    {"DomainHugeQuotient", "domain 0 1 0 1e999/1e-999\nheight u\n", 1, 14, "domain end v1"},
    {"DomainTiny", "domain -1e-999 1 0 1\nheight u\n", 1, 8, "domain end u0"},
    {"Domain65Bits", "domain 0 36893488147419103232 0 1\nheight u\n", 1, 10, "at most 64 bits"},
    {"UnknownStatement", "domain 0 1 0 1\nheigth u\n", 2, 1, "unknown statement 'heigth'"},
    {"NotAStatement", "domain 0 1 0 1\n3*u\n", 2, 1, "expected a statement"},
    {"EmptyDomainU", "domain 1 0 0 1\nheight u\n", 1, 10, "empty domain"},
    {"EmptyDomainV", "domain 0 1 2 2\nheight u\n", 1, 14, "empty domain"},
    {"ShortDomain", "domain 0 1 0\nheight u\n", 1, 13, "expected v1"},
    {"LongDomain", "domain 0 1 0 1 5\nheight u\n", 1, 16, "four numbers"},
    {"DomainNotNumber", "domain 0 1 u 1\nheight u\n", 1, 12, "expected a number"},
    {"MissingDomain", "height u*v\n# end\n", 3, 1, "missing 'domain"},
    {"MissingSurface", "domain 0 1 0 1\n", 2, 1, "no surface"},
    {"MissingZ", "domain 0 1 0 1\nx u\ny v\n", 4, 1, "missing 'z'"},
    {"HeightAndX", "domain 0 1 0 1\nheight u\nx u\n", 3, 1, "cannot be combined"},
    {"DuplicateHeight", "domain 0 1 0 1\nheight u\nheight v\n", 3, 1, "duplicate 'height' (first at line 2)"},
    {"DuplicateDomain", "domain 0 1 0 1\ndomain 0 1 0 1\nheight u\n", 2, 1, "duplicate 'domain'"},
    {"BezierDegree", "bezier 0 2\n", 1, 8, "between 1 and 30"},
    {"BezierDegreeText", "bezier 2 x\n", 1, 10, "expected N"},
    {"BezierTooManyDegrees", "bezier 20 20\n", 1, 8, "exceeds the maximum 30"},
    {"BezierMissingPoints", "bezier 1 1\n0 0 0\n1 0 0\n0 1 0\n", 5, 1, "1 of the 4 control points"},
    {"BezierInterrupted", "bezier 1 1\n0 0 0\nheight u\n", 3, 1, "3 of the 4 control points"},
    {"BezierTwoCoordinates", "bezier 1 1\n0 0 0 1 0\n", 2, 7, "three coordinates"},
    {"BezierTooManyPoints", "bezier 1 1\n0 0 0 1 0 0 0 1 0 1 1 0 5 5 5\n", 2, 25, "too many control points"},
    {"BezierBadCoordinate", "bezier 1 1\n0 0 u\n", 2, 5, "expected a coordinate"},
    {"BezierAndHeight", "bezier 1 1\n0 0 0\n1 0 0\n0 1 0\n1 1 0\nheight u\n", 6, 1, "cannot be combined"},
};

INSTANTIATE_TEST_SUITE_P(Catalogue, polysurf_parse_error, ::testing::ValuesIn(bad_cases),
                         [](const auto& info) { return std::string(info.param.name); });

TEST(polysurf_parse, DeepNestingIsRefusedNotACrash) {
  const std::string deep = "domain 0 1 0 1\nheight " + std::string(100000, '(') + "u" + std::string(100000, ')') + "\n";
  try {
    parse_surface(deep);
    FAIL();
  } catch (const ParseError& e) {
    EXPECT_NE(e.message.find("nested too deeply"), std::string::npos) << e.what();
  }
  EXPECT_THROW(parse_surface("domain 0 1 0 1\nheight " + std::string(50000, '-') + "u\n"), ParseError);
  // Moderate nesting is fine.
  EXPECT_EQ(parse_surface("domain 0 1 0 1\nheight " + std::string(50, '(') + "u" + std::string(50, ')') + "\n").z,
            QPoly::u());
}

// Random token soup: every input is either a surface or a ParseError, never a crash.
TEST(polysurf_parse, RandomInputIsParsedOrRefused) {
  const char* pieces[] = {"u", "v", "+", "-", "*", "/", "^", "(", ")", "2", "0.5", "1/3", " ", "domain", "height",
                          "x", "y", "z", "bezier", "\n", "#", "[", ",", "]", "1e3", "**", "0", "7", "w", "\t"};
  std::uint64_t state = 12345;
  int parsed = 0, refused = 0;
  for (int k = 0; k < 2000; ++k) {
    std::string text = k % 2 ? "domain 0 1 0 1\nheight " : "";
    const int n = 1 + static_cast<int>(state % 40);
    for (int i = 0; i < n; ++i) {
      state = state * 6364136223846793005ULL + 1442695040888963407ULL;
      text += pieces[(state >> 33) % (sizeof pieces / sizeof *pieces)];
    }
    try {
      parse_surface(text);
      ++parsed;
    } catch (const ParseError& e) {
      ++refused;
      EXPECT_GE(e.line, 1);
      EXPECT_GE(e.column, 1);
    }
  }
  EXPECT_GT(parsed, 0);
  EXPECT_GT(refused, 0);
}

TEST(polysurf_parse, UnreadableFile) {
  EXPECT_THROW(read_surface_file("/nonexistent/surface.surf"), std::runtime_error);
}

TEST(polysurf_parse, DegreeCapIsAnOption) {
  ParseOptions o;
  o.max_degree = 4;
  EXPECT_THROW(parse_surface("domain 0 1 0 1\nheight u^5\n", "s", o), ParseError);
  EXPECT_NO_THROW(parse_surface("domain 0 1 0 1\nheight u^4\n", "s", o));
}

}  // namespace
}  // namespace jetridge::polysurf

namespace jetridge::polysurf {
namespace {

// 10^999 + k as a literal (1000 digits).
std::string big_literal(int k) { return "1" + std::string(998, '0') + std::to_string(k); }

// Sums of fractions multiply coprime denominators: the limit holds for + and - too, and the
// error names the operator that crossed it.
TEST(polysurf_parse, CoefficientLimitHoldsForSumsAndDifferences) {
  for (const char* op : {" + ", " - "}) {
    // 1/a1 + 1/a2 + 1/a3 has a 9957-bit denominator; the fourth term crosses 10^4 bits.
    std::string line = "height 1/" + big_literal(1);
    std::vector<std::size_t> columns;
    for (int k : {3, 7, 9}) {
      columns.push_back(line.size() + 2);  // 1-based column of the operator
      line += op + ("1/" + big_literal(k));
    }
    try {
      parse_surface("domain 0 1 0 1\n" + line + "\n", "s");
      FAIL() << "accepted four coprime 3319-bit denominators with '" << op << "'";
    } catch (const ParseError& e) {
      EXPECT_EQ(e.line, 2);
      EXPECT_EQ(e.column, static_cast<int>(columns[2])) << e.what();
      EXPECT_NE(e.message.find("coefficients too large"), std::string::npos) << e.what();
    }
    // Three of them stay within the limit.
    line = "height 1/" + big_literal(1);
    for (int k : {3, 7}) line += op + ("1/" + big_literal(k));
    EXPECT_NO_THROW(parse_surface("domain 0 1 0 1\n" + line + "\n"));
  }
}

TEST(polysurf_parse, DomainEndsUpTo64Bits) {
  const Surface s = parse_surface("domain -18446744073709551615 1/18446744073709551615 0 1e19\nheight u\n");
  EXPECT_EQ(s.domain.u0, -*Rational::parse("18446744073709551615"));
  EXPECT_EQ(s.domain.v1, *Rational::parse("10000000000000000000"));
  EXPECT_THROW(parse_surface("domain 0 1e20 0 1\nheight u\n"), ParseError);
}

}  // namespace
}  // namespace jetridge::polysurf

namespace jetridge::polysurf {
namespace {

// Singular parametrizations are accepted with a certain warning; regular ones get none.
TEST(polysurf_parse, SingularParametrizationsAreWarned) {
  // Phi_u = (2u, 0, 2u) vanishes on u = 0: a curve of singular points through the domain.
  auto w = parametrization_warnings(parse_surface("domain -1 1 -1 1\nx u^2\ny v\nz u^2 + v^2\n"));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("singular"), std::string::npos) << w[0];
  // The same with the singular line off the sample grid (u = 1/3 in [0, 1]): the common factor
  // of the normal's components changes sign across the domain.
  w = parametrization_warnings(parse_surface("domain 0 1 0 1\nx (u-1/3)^2\ny v\nz (u-1/3)^2 + v^2\n"));
  ASSERT_EQ(w.size(), 1u);
  EXPECT_NE(w[0].find("along the curve"), std::string::npos) << w[0];
  // A constant parametrization is refused by the computations themselves (det I = 0): no warning.
  EXPECT_TRUE(parametrization_warnings(parse_surface("domain 0 1 0 1\nx 1\ny 2\nz 3\n")).empty());
  // Outside the domain the singular line does not matter.
  EXPECT_TRUE(parametrization_warnings(parse_surface("domain 1 2 -1 1\nx u^2\ny v\nz u^2 + v^2\n")).empty());
  EXPECT_TRUE(parametrization_warnings(parse_surface("domain 0 1 0 1\nheight u^3 - 3*u*v^2\n")).empty());
  EXPECT_TRUE(parametrization_warnings(read_surface_file(std::string(JETRIDGE_SOURCE_DIR) + "/examples/bezier44.surf")).empty());
}

}  // namespace
}  // namespace jetridge::polysurf
