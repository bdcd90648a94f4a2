// Structure checks of OBJ and STL files. OpenMesh silently drops an OBJ
// vertex it cannot parse (shifting every later index), reads NaN in ASCII
// STL as 0 and treats a truncated binary STL as an empty ASCII one.
// Face counts are not compared afterwards: both readers drop faces with a
// repeated corner (degenerate anyway), and STL corners are merged by position.
#include "io_detail.hpp"
#include "text_scan.hpp"

#include <cmath>
#include <cstdint>
#include <cstring>
#include <limits>

namespace jetridge::io_detail {

ExpectedCounts check_obj(std::string_view bytes) {
  LineScanner lines(bytes);
  std::string_view line;
  std::size_t vertices = 0;
  FloatScale scale;
  while (lines.next(line)) {
    const auto t = tokens(line);
    if (t.empty()) continue;
    const std::size_t n = lines.line_number();
    if (t[0] == "v") {
      if (t.size() < 4)
        throw Problem("line " + std::to_string(n) + ": vertex with fewer than 3 coordinates");
      for (std::size_t i = 1; i < t.size(); ++i) {
        const double m = require_float_token(t[i], n);
        if (i <= 3) scale.add(m, n);  // x y z; then w or a colour
      }
      ++vertices;
    } else if (t[0] == "f") {
      if (t.size() < 4)
        throw Problem("line " + std::to_string(n) + ": face with fewer than 3 corners");
      // OpenMesh reads indices as int and silently drops a face whose index
      // does not fit: every part of every corner must be a 32-bit index.
      for (std::size_t i = 1; i < t.size(); ++i) {
        std::string_view corner = t[i];
        for (int part = 0; !corner.empty() || part == 0; ++part) {
          const std::size_t slash = corner.find('/');
          const std::string_view item = corner.substr(0, slash);
          corner = slash == std::string_view::npos ? std::string_view{} : corner.substr(slash + 1);
          if (item.empty() && part > 0) continue;  // "1//3": no texture index
          const long long index = require_integer_token(item, n, part == 0 ? "vertex index" : "texture or normal index");
          if (index > std::numeric_limits<std::int32_t>::max() || index < -std::numeric_limits<std::int32_t>::max())
            throw Problem("line " + std::to_string(n) + ": index " + std::string(item) + " out of range");
        }
      }
    }
  }
  scale.check();
  return {vertices, std::nullopt};
}

namespace {

constexpr std::size_t stl_header = 84, stl_facet = 50;

std::uint32_t le32(const char* p) {
  const auto* u = reinterpret_cast<const unsigned char*>(p);
  return u[0] | (u[1] << 8) | (u[2] << 16) | (std::uint32_t(u[3]) << 24);
}

ExpectedCounts check_binary_stl(std::string_view bytes, std::size_t facets) {
  for (std::size_t f = 0; f < facets; ++f)
    for (int k = 3; k < 12; ++k) {  // the 9 corner coordinates after the normal
      float x;
      std::memcpy(&x, bytes.data() + stl_header + f * stl_facet + 4 * k, 4);
      if (!std::isfinite(x))
        throw Problem("facet " + std::to_string(f) + " has a non-finite coordinate");
    }
  return {};
}

ExpectedCounts check_ascii_stl(std::string_view bytes) {
  LineScanner lines(bytes, /*strip_comments=*/false);
  std::string_view line;
  std::size_t facets = 0, corners = 0;
  FloatScale scale;
  bool ended = false;  // the last statement is "endsolid": a file cut between two facets is not
  while (lines.next(line)) {
    const auto t = tokens(line);
    if (t.empty()) continue;
    const std::size_t n = lines.line_number();
    ended = t[0] == "endsolid";
    if (t[0] == "facet") {
      if (corners != 3 * facets)
        throw Problem("line " + std::to_string(n) + ": the previous facet does not have 3 vertices");
      ++facets;
    } else if (t[0] == "vertex") {
      if (t.size() != 4) throw Problem("line " + std::to_string(n) + ": vertex needs 3 coordinates");
      for (std::size_t i = 1; i < 4; ++i) scale.add(require_float_token(t[i], n), n);
      ++corners;
    }
  }
  if (corners != 3 * facets)
    throw Problem("file ends inside facet " + std::to_string(facets - 1) + " (truncated STL)");
  if (!ended)
    throw Problem("file ends after " + std::to_string(facets) + " facets without 'endsolid' (truncated STL)");
  scale.check();
  return {};
}

}  // namespace

ExpectedCounts check_stl(std::string_view bytes) {
  // A binary STL is exactly 84 + 50 n bytes; OpenMesh decides the same way.
  if (bytes.size() >= stl_header) {
    const std::size_t facets = le32(bytes.data() + 80);
    if (bytes.size() == stl_header + stl_facet * facets) return check_binary_stl(bytes, facets);
  }
  std::string_view start = bytes.substr(0, 512);
  start.remove_prefix(std::min(start.find_first_not_of(" \t\r\n"), start.size()));
  const bool ascii_start = start.starts_with("solid");
  if (ascii_start && start.find('\0') == std::string_view::npos) return check_ascii_stl(bytes);
  if (bytes.size() < stl_header)
    throw Problem("truncated binary STL: " + std::to_string(bytes.size()) +
                  " bytes, shorter than the 84-byte header");
  const std::size_t facets = le32(bytes.data() + 80);
  throw Problem("not an ASCII STL, and truncated or padded as a binary one: its header promises " +
                std::to_string(facets) + " facets (" + std::to_string(stl_header + stl_facet * facets) +
                " bytes), the file has " + std::to_string(bytes.size()) + " bytes");
}

}  // namespace jetridge::io_detail
