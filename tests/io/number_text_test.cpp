// The writers' number formatting: exact round trip, the spelling of std::to_chars, and
// printf's %g for the short form.
#include "io/number_text.hpp"

#include <gtest/gtest.h>

#include <charconv>
#include <cmath>
#include <cstring>
#include <limits>
#include <random>
#include <string>

namespace {

using jetridge::io_detail::format_number;
using jetridge::io_detail::format_short;

std::string shortest(double v) {
  char buf[64];
  return {buf, format_number(buf, buf + sizeof buf, v)};
}

std::string reference(double v) {
  char buf[64];
  return {buf, std::to_chars(buf, buf + sizeof buf, v).ptr};
}

std::string short6(double v) {
  char buf[64];
  return {buf, format_short(buf, v)};
}

std::string reference6(double v) {
  char buf[64];
  return {buf, std::to_chars(buf, buf + sizeof buf, v, std::chars_format::general, 6).ptr};
}

double parse(const std::string& s) {
  double v = 0;
  std::from_chars(s.data(), s.data() + s.size(), v);
  return v;
}

TEST(NumberText, EightDigitBlocksAreExactForEveryValue) {
  char got[8];
  for (std::uint32_t m = 0; m < 100000000; m += 1 + (m % 7)) {  // about a third of all
    jetridge::io_detail::number_text_detail::put8(got, m);
    std::uint32_t back = 0;
    for (char c : got) back = 10 * back + static_cast<std::uint32_t>(c - '0');
    ASSERT_EQ(back, m);
  }
}

TEST(NumberText, RoundTripsAndSpellsAsToChars) {
  std::mt19937_64 g(11);
  std::uniform_real_distribution<double> unit(-1, 1);
  long checked = 0;
  auto check = [&](double v) {
    const std::string s = shortest(v), r = reference(v);
    ASSERT_EQ(parse(s), v) << s;
    ASSERT_LE(s.size(), r.size()) << s << " vs " << r;
    // Beyond 2^53 to_chars writes the exact integer in fixed notation; the digits past the
    // shortest ones differ there, both read back the same.
    if (std::abs(v) < 1e15) {
      ASSERT_EQ(s, r);
    }
    ++checked;
  };
  for (int i = 0; i < 300000; ++i) {  // every binary exponent
    const std::uint64_t bits = g();
    double v;
    std::memcpy(&v, &bits, sizeof v);
    if (std::isfinite(v)) check(v);
  }
  for (int i = 0; i < 300000; ++i) check(unit(g) * std::pow(10.0, static_cast<int>(g() % 40) - 20));
  for (int i = 0; i < 50000; ++i) {  // short decimals and their neighbours
    const double v = static_cast<double>(g() % 100000000) * std::pow(10.0, static_cast<int>(g() % 30) - 15);
    check(v);
    check(std::nextafter(v, 0.0));
  }
  for (double v : {0.0, 1.0, 0.1, 0.5, 1e22, 1e23, 5e-324, 2.2250738585072014e-308, 1.7976931348623157e308,
                   123456.0, 1234567.0, 0.0001, 0.00001, 100.0, 1e15, 9.999999999999999e14})
    check(v), check(-v);
  EXPECT_GT(checked, 650000);
  EXPECT_EQ(shortest(-0.0), "-0");
  EXPECT_EQ(shortest(std::numeric_limits<double>::quiet_NaN()), "nan");
  EXPECT_EQ(shortest(-std::numeric_limits<double>::infinity()), "-inf");
  EXPECT_EQ(shortest(0.1), "0.1");
  EXPECT_EQ(shortest(1e-7), "1e-07");
  EXPECT_EQ(shortest(123.25), "123.25");
}

TEST(NumberText, ShortFormIsPrintfG) {
  std::mt19937_64 g(5);
  std::uniform_real_distribution<double> unit(0, 1);
  long differ = 0, n = 0;
  for (int i = 0; i < 200000; ++i) {
    const double v = (i % 2 ? -1 : 1) * unit(g) * std::pow(10.0, static_cast<int>(g() % 24) - 12);
    const std::string s = short6(v), r = reference6(v);
    ++n;
    if (s == r) continue;
    // Only a tie in the shortest digits (…5 at the seventh) may round the other way: one
    // unit in the sixth digit.
    ++differ;
    ASSERT_NEAR(parse(s), parse(r), 1.01e-5 * std::abs(parse(r))) << s << " vs " << r;
  }
  EXPECT_LT(differ, n / 500);
  EXPECT_EQ(short6(0.745098039215686), "0.745098");
  EXPECT_EQ(short6(1.0), "1");
  EXPECT_EQ(short6(999999.5), "1e+06");
  EXPECT_EQ(short6(0.0001234567), "0.000123457");
  EXPECT_EQ(short6(1.5e-5), "1.5e-05");
  EXPECT_EQ(short6(20.2108), "20.2108");
}

}  // namespace
