// Numbers as text for the writers: the shortest decimal that reads back as the same
// double (exact round trip, at most 17 digits), NaN as "nan".
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace jetridge::io_detail {

// Writes v at `at` (room for 25 characters needed); returns the end.
inline char* format_number(char* at, char* end, double v) {
  if (std::isnan(v)) {
    at[0] = 'n', at[1] = 'a', at[2] = 'n';
    return at + 3;
  }
  return std::to_chars(at, end, v).ptr;
}

inline void append_number(std::string& out, double v) {
  char buf[32];
  out.append(buf, format_number(buf, buf + sizeof buf, v));
}

inline void append_integer(std::string& out, long long v) {
  char buf[24];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, end);
}

}  // namespace jetridge::io_detail
