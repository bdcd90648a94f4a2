// Numbers as text for the writers.
//  format_number: the shortest decimal that reads back as the same double (exact round
//    trip, at most 17 digits), spelled as std::to_chars(first, last, v) spells it (fixed or
//    scientific, whichever is shorter); NaN as "nan".
//  format_short: 6 significant digits in the manner of printf's %g (colours, comments).
// The shortest digits come from Dragonbox (fmt's implementation, header-only); the digits are
// written here with a two-digit table. std::to_chars costs about 2.5x as much per double
// (docs/benchmarks.md), and the ridge writers format hundreds of thousands of them.
#pragma once

#ifndef FMT_HEADER_ONLY
#define FMT_HEADER_ONLY 1  // whoever includes this header; the library target also sets it
#endif
#include <fmt/format.h>

#include <charconv>
#include <cmath>
#include <cstdint>
#include <cstring>
#include <string>

namespace jetridge::io_detail {

namespace number_text_detail {

inline constexpr char kPairs[] =
    "00010203040506070809101112131415161718192021222324252627282930313233343536373839"
    "40414243444546474849505152535455565758596061626364656667686970717273747576777879"
    "8081828384858687888990919293949596979899";

inline int count_digits(std::uint64_t s) {
  static constexpr std::uint64_t kPow10[] = {1ull, 10ull, 100ull, 1000ull, 10000ull, 100000ull, 1000000ull,
                                             10000000ull, 100000000ull, 1000000000ull, 10000000000ull,
                                             100000000000ull, 1000000000000ull, 10000000000000ull,
                                             100000000000000ull, 1000000000000000ull, 10000000000000000ull,
                                             100000000000000000ull, 1000000000000000000ull,
                                             10000000000000000000ull};
  const int b = 63 - __builtin_clzll(s | 1);  // floor(log2 s)
  const int n = (b * 1233 >> 12) + 1;          // floor(log10 2^b) + 1: n or n - 1 digits
  return n + (n < 20 && s >= kPow10[n]);
}

// The 8 digits of m < 10^8 (leading zeros kept) at `at`: m / 10^6 in 52-bit fixed point,
// then two digits per multiplication by 100 (exact for every m < 10^8, tested exhaustively).
inline void put8(char* at, std::uint32_t m) {
  constexpr std::uint64_t kScale = 4503599628ull;  // ceil(2^52 / 10^6)
  constexpr std::uint64_t kMask = (1ull << 52) - 1;
  std::uint64_t f = m * kScale;
  for (int k = 0; k < 4; ++k) {
    const unsigned pair = static_cast<unsigned>(f >> 52);
    at[2 * k] = kPairs[2 * pair], at[2 * k + 1] = kPairs[2 * pair + 1];
    f = (f & kMask) * 100;
  }
}

// The 17 digits of s < 10^17 (leading zeros kept) at d[0..17); d has room for 48.
inline void put17(char* d, std::uint64_t s) {
  const std::uint64_t hi = s / 100000000, lo = s % 100000000;
  d[0] = static_cast<char>('0' + hi / 100000000);
  put8(d + 1, static_cast<std::uint32_t>(hi % 100000000));
  put8(d + 9, static_cast<std::uint32_t>(lo));
}

// Decimal exponent as to_chars and printf write it: sign, at least two digits.
inline char* put_exponent(char* at, int x) {
  *at++ = 'e';
  *at++ = x < 0 ? '-' : '+';
  if (x < 0) x = -x;
  if (x >= 100) {
    *at++ = static_cast<char>('0' + x / 100);
    x %= 100;
  }
  at[0] = kPairs[2 * x], at[1] = kPairs[2 * x + 1];
  return at + 2;
}

// s * 10^e, s of n <= 17 digits, in fixed notation (scientific = false) or as d.ddde+XX.
// Every copy has a fixed size (no library call): `at` needs room for 48 characters.
inline char* put_decimal(char* at, std::uint64_t s, int n, int e, bool scientific) {
  char buf[48];
  put17(buf, s);
  const char* d = buf + 17 - n;  // the n digits, then at least 14 readable bytes
  const int x = n - 1 + e;       // decimal exponent of the first digit
  if (scientific) {
    at[0] = d[0];
    if (n == 1) return put_exponent(at + 1, x);
    at[1] = '.';
    std::memcpy(at + 2, d + 1, 16);
    return put_exponent(at + n + 1, x);
  }
  if (e >= 0) {  // ddd000 (e is small here)
    std::memcpy(at, d, 17);
    std::memcpy(at + n, "00000000", 8);
    if (e > 8) std::memset(at + n + 8, '0', static_cast<std::size_t>(e - 8));
    return at + n + e;
  }
  if (x >= 0) {  // dd.ddd: the point after x + 1 <= 16 digits
    std::memcpy(at, d, 16);
    at[x + 1] = '.';
    std::memcpy(at + x + 2, d + x + 1, 16);
    return at + n + 1;
  }
  // 0.000ddd
  std::memcpy(at, "0.000000", 8);
  if (-x - 1 > 6) std::memset(at + 2, '0', static_cast<std::size_t>(-x - 1));
  std::memcpy(at + 1 - x, d, 17);
  return at + 1 - x + n;
}

// Fixed or scientific, whichever is shorter (fixed on a tie), as std::to_chars's plain
// format chooses.
inline char* put_shortest(char* at, std::uint64_t s, int n, int e) {
  const int x = n - 1 + e;
  const int ax = x < 0 ? -x : x;
  const int sci_len = n + (n > 1) + 2 + (ax >= 100 ? 3 : 2);
  const int fixed_len = e >= 0 ? n + e : (x >= 0 ? n + 1 : n + 1 - x);
  return put_decimal(at, s, n, e, fixed_len > sci_len);
}

}  // namespace number_text_detail

// Writes v at `at` (room for 48 characters needed); returns the end.
inline char* format_number(char* at, char* /*end*/, double v) {
  using namespace number_text_detail;
  if (!std::isfinite(v)) {
    const char* t = std::isnan(v) ? "nan" : (v < 0 ? "-inf" : "inf");
    const std::size_t len = std::strlen(t);
    std::memcpy(at, t, len);
    return at + len;
  }
  if (std::signbit(v)) *at++ = '-', v = -v;
  if (v == 0) {
    *at = '0';
    return at + 1;
  }
  const auto dec = fmt::detail::dragonbox::to_decimal(v);
  return put_shortest(at, dec.significand, count_digits(dec.significand), dec.exponent);
}

// Writes v with 6 significant digits as printf("%g") does (trailing zeros dropped); the
// shortest round-trip digits are rounded half up, so a value whose shortest spelling ends
// exactly in 5 at the seventh digit may differ from %g in the last digit.
inline char* format_short(char* at, double v) {
  using namespace number_text_detail;
  if (!std::isfinite(v) || v == 0) return format_number(at, nullptr, v);
  if (std::signbit(v)) *at++ = '-', v = -v;
  const auto dec = fmt::detail::dragonbox::to_decimal(v);
  std::uint64_t s = dec.significand;
  int e = dec.exponent;
  int n = count_digits(s);
  if (n > 6) {
    std::uint64_t p = 1;
    for (int k = 6; k < n; ++k) p *= 10;
    const std::uint64_t q = s / p, r = s % p;
    s = q + (2 * r >= p);
    e += n - 6;
    n = 6;
    if (s == 1000000) s = 100000, ++e;
  }
  while (s % 10 == 0) s /= 10, ++e, --n;
  const int x = n - 1 + e;
  return put_decimal(at, s, n, e, x < -4 || x >= 6);
}

inline void append_number(std::string& out, double v) {
  char buf[48];
  out.append(buf, format_number(buf, buf + sizeof buf, v));
}

inline void append_short(std::string& out, double v) {
  char buf[48];
  out.append(buf, format_short(buf, v));
}

inline void append_integer(std::string& out, long long v) {
  char buf[24];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, end);
}

}  // namespace jetridge::io_detail
