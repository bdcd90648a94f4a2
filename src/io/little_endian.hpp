// Values appended to a byte buffer in little-endian order (the binary PLY writers).
#pragma once

#include <bit>
#include <cstring>
#include <string>
#include <utility>

namespace jetridge::io_detail {

template <class T>
void append_le(std::string& out, T value) {
  unsigned char bytes[sizeof(T)];
  std::memcpy(bytes, &value, sizeof(T));
  if constexpr (std::endian::native == std::endian::big)
    for (std::size_t i = 0; i < sizeof(T) / 2; ++i) std::swap(bytes[i], bytes[sizeof(T) - 1 - i]);
  out.append(reinterpret_cast<const char*>(bytes), sizeof(T));
}

}  // namespace jetridge::io_detail
