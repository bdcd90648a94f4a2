// Memory a command may use: what the machine has available now, and the --memory option.
#pragma once

#include <sys/resource.h>

#include <algorithm>
#include <cctype>
#include <cmath>
#include <cstdlib>
#include <fstream>
#include <stdexcept>
#include <string>

namespace cli_memory {

// The available memory (MemAvailable), or less under a limit of the address space
// (ulimit -v). 0 when unknown.
inline double available_bytes() {
  double bytes = 0;
  std::ifstream meminfo("/proc/meminfo");
  for (std::string key; meminfo >> key;) {
    double kb = 0;
    meminfo >> kb;
    if (key == "MemAvailable:") bytes = kb * 1024;
    meminfo.ignore(256, '\n');
  }
  struct rlimit as {};
  if (::getrlimit(RLIMIT_AS, &as) == 0 && as.rlim_cur != RLIM_INFINITY)
    bytes = bytes > 0 ? std::min(bytes, static_cast<double>(as.rlim_cur)) : static_cast<double>(as.rlim_cur);
  return bytes;
}

// The default limit of the exact computations: a safe share of what is available (other
// programs keep the rest), 0 (none) when unknown.
inline double default_limit_bytes() { return 0.75 * available_bytes(); }

// --memory SIZE: bytes, or a number with K, M, G or T (powers of 1024), e.g. "1G", "1.5G",
// "800M"; at least 64M. Empty: the default. One-line error otherwise.
inline double parse_limit(const std::string& text) {
  if (text.empty()) return default_limit_bytes();
  char* end = nullptr;
  const double x = std::strtod(text.c_str(), &end);
  double scale = 1;
  std::string unit(end ? end : "");
  if (!unit.empty() && (unit.back() == 'B' || unit.back() == 'b')) unit.pop_back();
  if (unit.size() == 1) {
    switch (std::toupper(static_cast<unsigned char>(unit[0]))) {
      case 'K': scale = 1024.0; break;
      case 'M': scale = 1024.0 * 1024; break;
      case 'G': scale = 1024.0 * 1024 * 1024; break;
      case 'T': scale = 1024.0 * 1024 * 1024 * 1024; break;
      default: scale = 0;
    }
  } else if (!unit.empty()) {
    scale = 0;
  }
  const double bytes = x * scale;
  if (end == text.c_str() || scale == 0 || !std::isfinite(bytes) || bytes < 64.0 * 1024 * 1024 || bytes > 1e18)
    throw std::invalid_argument("--memory must be a size of at least 64M, such as 800M, 1G or 1.5G, not '" + text + "'");
  return bytes;
}

}  // namespace cli_memory
