// Numbers as text for the writers: the shortest decimal that reads back as the same
// double (exact round trip, at most 17 digits), NaN as "nan".
#pragma once

#include <charconv>
#include <cmath>
#include <string>

namespace jetridge::io_detail {

inline void append_number(std::string& out, double v) {
  if (std::isnan(v)) {
    out += "nan";
    return;
  }
  char buf[32];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, end);
}

inline void append_integer(std::string& out, long long v) {
  char buf[24];
  auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  out.append(buf, end);
}

}  // namespace jetridge::io_detail
