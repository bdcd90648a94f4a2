// The OFF reader: jetridge's own, in one pass over the bytes, with double
// coordinates. (OpenMesh's OFF reader stores floats, reads uninitialised memory
// on a short or malformed body, cannot skip comments or blank lines, and reads
// faces token by token, so that a face colour shifts every later face.)
// Every line is checked; errors name the line.
#include "io_detail.hpp"
#include "text_scan.hpp"

#include <charconv>
#include <cmath>

namespace jetridge::io_detail {

namespace {

struct OffHeader {
  bool texcoords = false, colors = false, normals = false;
};

OffHeader parse_magic(std::string_view word) {
  OffHeader h;
  std::string_view w = word;
  if (w.starts_with("ST")) { h.texcoords = true; w.remove_prefix(2); }
  if (w.starts_with("C")) { h.colors = true; w.remove_prefix(1); }
  if (w.starts_with("N")) { h.normals = true; w.remove_prefix(1); }
  if (w == "OFF") return h;
  if (w.ends_with("OFF"))
    throw Problem("unsupported OFF variant '" + excerpt(word) + "' (only [ST][C][N]OFF)");
  throw Problem("malformed OFF header: the file must start with OFF, not '" + excerpt(word) + "'");
}

// A colour is 1 (colour map index), 3 or 4 values.
bool colour_size(std::size_t n) { return n == 0 || n == 1 || n == 3 || n == 4; }

std::string at(std::size_t line) { return "line " + std::to_string(line) + ": "; }

// The common lines, read straight from the bytes: "x y z" (plain OFF) and "k i1 .. ik"
// with nothing else on the line. Anything unusual (signs, colours, non-finite values, an
// index out of range) returns false and the line goes through the general, checking path,
// which also words the errors.
inline bool space(char c) { return c == ' ' || c == '\t'; }

bool fast_vertex(std::string_view line, double* xyz) {
  const char* p = line.data();
  const char* const end = p + line.size();
  for (int k = 0; k < 3; ++k) {
    while (p < end && space(*p)) ++p;
    const auto [q, ec] = std::from_chars(p, end, xyz[k]);
    if (ec != std::errc() || q == p || (q < end && !space(*q)) || !std::isfinite(xyz[k])) return false;
    p = q;
  }
  while (p < end && space(*p)) ++p;
  return p == end;
}

bool fast_face(std::string_view line, long long nv, std::vector<index_t>& corners) {
  const char* p = line.data();
  const char* const end = p + line.size();
  auto integer = [&](long long& v) {
    while (p < end && space(*p)) ++p;
    const char* first = p;
    v = 0;
    while (p < end && *p >= '0' && *p <= '9' && p - first < 12) v = 10 * v + (*p++ - '0');
    return p > first && (p == end || space(*p));
  };
  long long k = 0;
  if (!integer(k) || k < 3 || k > 64) return false;
  const std::size_t mark = corners.size();
  for (long long c = 0; c < k; ++c) {
    long long i = 0;
    if (!integer(i) || i >= nv) {
      corners.resize(mark);
      return false;
    }
    corners.push_back(static_cast<index_t>(i));
  }
  while (p < end && space(*p)) ++p;
  if (p != end) corners.resize(mark);
  return p == end;
}

}  // namespace

PolygonSoup read_off(std::string_view bytes, ExpectedCounts& expected) {
  LineScanner lines(bytes);
  std::string_view line;
  if (!lines.next_nonblank(line)) throw Problem("empty file (no OFF header)");
  std::vector<std::string_view> toks;
  tokens(line, toks);
  const OffHeader header = parse_magic(toks[0]);
  if (toks.size() > 1 && toks[1] == "BINARY") throw Problem("binary OFF is not supported (convert it to PLY)");

  // The counts may follow the magic word on its line, or be on the next.
  std::vector<std::string_view> counts(toks.begin() + 1, toks.end());
  if (counts.empty()) {
    if (!lines.next_nonblank(line)) throw Problem("malformed OFF header: no element counts");
    tokens(line, counts);
  }
  long long nv = -1, nf = -1, ne = 0;
  const bool counts_ok = counts.size() == 3 && to_integer(counts[0], nv) && to_integer(counts[1], nf) &&
                         to_integer(counts[2], ne) && nv >= 0 && nf >= 0 && ne >= 0;
  if (!counts_ok)
    throw Problem("malformed OFF header: line " + std::to_string(lines.line_number()) +
                  " should hold 'vertices faces edges' counts, not '" + excerpt(line) + "'");
  // A header cannot promise more elements than the bytes can hold (a vertex line
  // takes at least 6 bytes, a face line 4), so a lying header cannot exhaust memory.
  if (static_cast<unsigned long long>(nv) > bytes.size() / 6)
    throw Problem("file ends before the " + std::to_string(nv) + " vertices the header promises");
  if (static_cast<unsigned long long>(nf) > bytes.size() / 4)
    throw Problem("file ends before the " + std::to_string(nf) + " faces the header promises");

  PolygonSoup soup;
  soup.positions.resize(3 * static_cast<std::size_t>(nv));
  soup.normals.assign(header.normals ? 3 * static_cast<std::size_t>(nv) : 0, 0.0);
  soup.normal_set.assign(static_cast<std::size_t>(nv), header.normals ? 1 : 0);
  soup.corners.reserve(3 * static_cast<std::size_t>(nf));
  soup.polygon_end.reserve(static_cast<std::size_t>(nf));

  // A vertex line: x y z [nx ny nz] [colour] [u v].
  const std::size_t used = header.normals ? 6 : 3;
  const std::size_t required = used + (header.texcoords ? 2 : 0);
  const bool plain = !header.normals && !header.colors && !header.texcoords;
  for (long long v = 0; v < nv; ++v) {
    if (!lines.next_nonblank(line))
      throw Problem("file ends after " + std::to_string(v) + " of the " + std::to_string(nv) +
                    " vertices the header promises");
    if (plain && fast_vertex(line, &soup.positions[3 * v])) continue;
    const std::size_t n = lines.line_number();
    tokens(line, toks);
    if (toks.size() < required)
      throw Problem(at(n) + "vertex " + std::to_string(v) + " has " + std::to_string(toks.size()) +
                    " values, expected at least " + std::to_string(required));
    if (header.colors && !colour_size(toks.size() - required))
      throw Problem(at(n) + "vertex " + std::to_string(v) + " has a colour of " +
                    std::to_string(toks.size() - required) + " values (1, 3 or 4 expected)");
    for (std::size_t k = 0; k < toks.size(); ++k) {
      const double x = require_finite_token(toks[k], n);
      if (k < 3) soup.positions[3 * v + k] = x;
      else if (k < used) soup.normals[3 * v + k - 3] = x;
    }
  }

  // A face line: k i1 .. ik [colour].
  for (long long f = 0; f < nf; ++f) {
    if (!lines.next_nonblank(line))
      throw Problem("file ends after " + std::to_string(f) + " of the " + std::to_string(nf) +
                    " faces the header promises");
    if (fast_face(line, nv, soup.corners)) {
      soup.polygon_end.push_back(soup.corners.size());
      continue;
    }
    const std::size_t n = lines.line_number();
    tokens(line, toks);
    const long long corners = require_integer_token(toks[0], n, "corner count");
    const long long extra = static_cast<long long>(toks.size()) - 1 - corners;
    if (corners < 1 || extra < 0 || !colour_size(static_cast<std::size_t>(extra)))
      throw Problem(at(n) + "face " + std::to_string(f) + " announces " + excerpt(toks[0]) +
                    " corners but the line holds " + std::to_string(toks.size() - 1) + " values");
    for (long long c = 1; c <= corners; ++c) {
      const long long index = require_integer_token(toks[c], n, "vertex index");
      if (index < 0 || index >= nv)
        throw Problem(at(n) + "face " + std::to_string(f) + " refers to vertex " + std::to_string(index) +
                      ", out of range (the file has " + std::to_string(nv) + " vertices)");
      soup.corners.push_back(static_cast<index_t>(index));
    }
    for (std::size_t c = corners + 1; c < toks.size(); ++c) require_finite_token(toks[c], n);
    soup.polygon_end.push_back(soup.corners.size());
  }
  // Whatever follows the faces is ignored.
  expected = {static_cast<std::size_t>(nv), static_cast<std::size_t>(nf)};
  return soup;
}

}  // namespace jetridge::io_detail
