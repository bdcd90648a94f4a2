// Structure check of PLY files. OpenMesh's PLY reader loops forever on some
// broken headers and reads past the end of short binary bodies, so the
// header is checked here and the body is walked against it (sizes and list
// lengths only; OpenMesh does the actual reading).
#include "io_detail.hpp"
#include "text_scan.hpp"

#include <cstdint>
#include <cstring>
#include <map>

namespace jetridge::io_detail {

namespace {

struct Property {
  std::string name;
  int size = 0;               // bytes of the value (of the items, for a list)
  bool is_float = false;      // of the value / the items
  bool is_list = false;
  int count_size = 0;         // bytes of a list's length
  bool count_signed = false;
};

struct Element {
  std::string name;
  std::size_t count = 0;
  std::vector<Property> properties;
};

enum class Format { ascii, binary_le, binary_be };

struct Header {
  Format format = Format::ascii;
  std::vector<Element> elements;
  std::size_t body_offset = 0;
};

struct ScalarType {
  int size = 0;  // 0: unknown type name
  bool is_float = false;
  bool is_signed = false;
};

ScalarType scalar_type(std::string_view t) {
  static const std::map<std::string_view, ScalarType> types = {
      {"char", {1, false, true}},   {"uchar", {1, false, false}}, {"int8", {1, false, true}},
      {"uint8", {1, false, false}}, {"short", {2, false, true}},  {"ushort", {2, false, false}},
      {"int16", {2, false, true}},  {"uint16", {2, false, false}}, {"int", {4, false, true}},
      {"uint", {4, false, false}},  {"int32", {4, false, true}},  {"uint32", {4, false, false}},
      {"float", {4, true, true}},   {"float32", {4, true, true}}, {"double", {8, true, true}},
      {"float64", {8, true, true}}};
  auto it = types.find(t);
  return it == types.end() ? ScalarType{} : it->second;
}

// Digits with at most one '.', up to 8 characters, and the value 1 (the only PLY version).
bool plain_version(std::string_view v) {
  if (v.empty() || v.size() > 8 || v.find_first_not_of("0123456789.") != std::string_view::npos) return false;
  const std::size_t dot = v.find('.');
  if (dot != std::string_view::npos && (dot == 0 || v.find('.', dot + 1) != std::string_view::npos)) return false;
  const std::string_view whole = v.substr(0, dot);
  const std::string_view fraction = dot == std::string_view::npos ? std::string_view{} : v.substr(dot + 1);
  return whole.find_first_not_of('0') == whole.size() - 1 && whole.back() == '1' &&
         fraction.find_first_not_of('0') == std::string_view::npos;
}

[[noreturn]] void bad_header(std::size_t line, const std::string& why) {
  throw Problem("malformed PLY header (line " + std::to_string(line) + "): " + why);
}

Header read_header(std::string_view bytes) {
  LineScanner lines(bytes, /*strip_comments=*/false);
  std::string_view line;
  if (!lines.next(line) || line != "ply") bad_header(1, "the file must start with 'ply'");
  Header h;
  bool have_format = false;
  while (lines.next(line)) {
    const std::size_t n = lines.line_number();
    auto t = tokens(line);
    if (t.empty()) continue;
    // OpenMesh, like the PLY specification, wants the format right after "ply".
    if (!have_format && t[0] != "format") bad_header(n, "expected the 'format' line right after 'ply'");
    if (t[0] == "comment" || t[0] == "obj_info") continue;
    if (t[0] == "end_header") {
      if (!have_format) bad_header(n, "no 'format' line");
      h.body_offset = lines.offset();
      return h;
    }
    if (t[0] == "format") {
      if (t.size() != 3) bad_header(n, "expected 'format <kind> 1.0'");
      // OpenMesh loops forever on a version that does not read as a number
      // ("x", "1e999", "/1.0"): only plain decimals ("1.0", "1") pass.
      if (!plain_version(t[2])) bad_header(n, "format version must be 1.0, not '" + excerpt(t[2]) + "'");
      if (t[1] == "ascii") h.format = Format::ascii;
      else if (t[1] == "binary_little_endian") h.format = Format::binary_le;
      else if (t[1] == "binary_big_endian") h.format = Format::binary_be;
      else bad_header(n, "unknown format '" + excerpt(t[1]) + "'");
      have_format = true;
    } else if (t[0] == "element") {
      long long count = -1;
      if (t.size() != 3 || !to_integer(t[2], count) || count < 0)
        bad_header(n, "expected 'element <name> <count>', got '" + excerpt(line) + "'");
      h.elements.push_back({std::string(t[1]), static_cast<std::size_t>(count), {}});
    } else if (t[0] == "property") {
      if (h.elements.empty()) bad_header(n, "property before any element");
      Property p;
      if (t.size() == 5 && t[1] == "list") {
        const ScalarType count = scalar_type(t[2]), item = scalar_type(t[3]);
        if (count.size == 0 || count.is_float || item.size == 0)
          bad_header(n, "bad list property '" + excerpt(line) + "'");
        p = {std::string(t[4]), item.size, item.is_float, true, count.size, count.is_signed};
      } else if (t.size() == 3) {
        const ScalarType type = scalar_type(t[1]);
        if (type.size == 0) bad_header(n, "unknown property type '" + excerpt(t[1]) + "'");
        p = {std::string(t[2]), type.size, type.is_float, false, 0, false};
      } else {
        bad_header(n, "expected 'property <type> <name>', got '" + excerpt(line) + "'");
      }
      h.elements.back().properties.push_back(p);
    } else {
      bad_header(n, "unknown keyword '" + excerpt(t[0]) + "'");
    }
  }
  throw Problem("malformed PLY header: no 'end_header' line");
}

const Element* find_element(const Header& h, std::string_view name) {
  for (const auto& e : h.elements)
    if (e.name == name) return &e;
  return nullptr;
}

bool has_scalar(const Element& e, std::string_view name) {
  for (const auto& p : e.properties)
    if (p.name == name && !p.is_list) return true;
  return false;
}

void check_semantics(const Header& h) {
  // OpenMesh would spin through the count of an element that holds nothing.
  for (const auto& e : h.elements)
    if (e.properties.empty() && e.count > 0)
      throw Problem("malformed PLY header: element '" + excerpt(e.name) + "' has no properties");
  const Element* vertex = find_element(h, "vertex");
  if (!vertex) throw Problem("PLY file has no 'vertex' element");
  if (!has_scalar(*vertex, "x") || !has_scalar(*vertex, "y") || !has_scalar(*vertex, "z"))
    throw Problem("PLY 'vertex' element lacks an x, y or z property");
  // OpenMesh misreads both of these instead of refusing them.
  for (const auto& p : vertex->properties)
    if (p.is_list) throw Problem("PLY list property '" + excerpt(p.name) + "' in the 'vertex' element is not supported");
  if (find_element(h, "face") && find_element(h, "face") < vertex)
    throw Problem("PLY 'face' element before the 'vertex' element is not supported");
  // OpenMesh takes the body's first values for the vertices whatever comes first: an element
  // before them was read as vertices and faces (a 324-byte file made it allocate 2.4 GB).
  if (vertex != &h.elements.front())
    throw Problem("PLY element '" + excerpt(h.elements.front().name) + "' before the 'vertex' element is not supported");
  for (const auto& e : h.elements)
    if ((e.name == "vertex" || e.name == "face") && &e != find_element(h, e.name))
      throw Problem("PLY element '" + e.name + "' appears twice in the header");
  if (const Element* face = find_element(h, "face")) {
    bool indices = false;
    for (const auto& p : face->properties)
      indices |= p.is_list && !p.is_float && (p.name == "vertex_indices" || p.name == "vertex_index");
    if (!indices) throw Problem("PLY 'face' element lacks an integer 'vertex_indices' list");
    // OpenMesh misreads every other face property: a scalar before the list is taken for its
    // length, and a float one after it (in binary, any one) makes it loop, growing, until killed.
    for (const auto& p : face->properties)
      if (!p.is_list || p.is_float || (p.name != "vertex_indices" && p.name != "vertex_index"))
        throw Problem("PLY 'face' property '" + excerpt(p.name) + "' is not supported (only the 'vertex_indices' list)");
    if (face->properties.size() > 1) throw Problem("PLY 'face' element has two vertex index lists");
  }
}

std::string promise(const Element& e) {
  return std::to_string(e.count) + " '" + e.name + "' elements";
}

// Ascii body: one token per scalar, a length then that many tokens per list.
void walk_ascii(std::string_view body, std::size_t first_line, const Header& h) {
  LineScanner lines(body, /*strip_comments=*/false);
  std::vector<std::string_view> toks;
  std::size_t next_tok = 0;
  std::string_view line;
  FloatScale scale;
  auto next_token = [&](const Element& e, std::size_t done) -> std::pair<std::string_view, std::size_t> {
    while (next_tok == toks.size()) {
      if (!lines.next(line))
        throw Problem("file ends after " + std::to_string(done) + " of the " + promise(e) +
                      " the header promises");
      toks = tokens(line);
      next_tok = 0;
    }
    return {toks[next_tok++], first_line + lines.line_number() - 1};
  };
  for (const Element& e : h.elements)
    for (std::size_t i = 0; i < e.count; ++i)
      for (const Property& p : e.properties) {
        long long items = 1;
        if (p.is_list) {
          auto [tok, ln] = next_token(e, i);
          items = require_integer_token(tok, ln, "list length");
          if (items < 0) throw Problem("line " + std::to_string(ln) + ": negative list length");
        }
        for (long long k = 0; k < items; ++k) {
          auto [tok, ln] = next_token(e, i);
          if (!p.is_float) require_integer_token(tok, ln, "integer value");
          else if (const double m = require_float_token(tok, ln); e.name == "vertex" && (p.name == "x" || p.name == "y" || p.name == "z"))
            scale.add(m, ln);
        }
      }
  scale.check();
}

std::uint64_t read_uint(const unsigned char* p, int size, bool big_endian) {
  std::uint64_t v = 0;
  for (int i = 0; i < size; ++i) v |= std::uint64_t(p[big_endian ? i : size - 1 - i]) << (8 * (size - 1 - i));
  return v;
}

// Binary body: the file must hold every element the header promises.
void walk_binary(std::string_view body, const Header& h) {
  const auto* data = reinterpret_cast<const unsigned char*>(body.data());
  const std::size_t size = body.size();
  const bool big_endian = h.format == Format::binary_be;
  std::size_t pos = 0;
  for (const Element& e : h.elements) {
    bool fixed = true;
    std::size_t stride = 0;
    for (const Property& p : e.properties) {
      fixed &= !p.is_list;
      stride += p.size;
    }
    auto truncated = [&](std::size_t done) {
      return Problem("truncated binary PLY: the file ends after " + std::to_string(done) + " of the " +
                     promise(e) + " the header promises");
    };
    if (fixed) {
      if (stride > 0 && e.count > (size - pos) / stride) throw truncated((size - pos) / stride);
      pos += e.count * stride;
      continue;
    }
    for (std::size_t i = 0; i < e.count; ++i)
      for (const Property& p : e.properties) {
        std::uint64_t items = 1;
        if (p.is_list) {
          if (size - pos < std::size_t(p.count_size)) throw truncated(i);
          items = read_uint(data + pos, p.count_size, big_endian);
          if (p.count_signed && (items >> (8 * p.count_size - 1)) != 0)
            throw Problem("binary PLY: negative list length in '" + e.name + "' element " +
                          std::to_string(i));
          pos += p.count_size;
        }
        if (items > (size - pos) / p.size) throw truncated(i);
        pos += items * p.size;
      }
  }
}

}  // namespace

ExpectedCounts check_ply(std::string_view bytes) {
  const Header h = read_header(bytes);
  check_semantics(h);
  const std::string_view body = bytes.substr(h.body_offset);
  if (h.format == Format::ascii) {
    std::size_t header_lines = 0;
    for (char c : bytes.substr(0, h.body_offset)) header_lines += (c == '\n');
    walk_ascii(body, header_lines + 1, h);
  } else {
    walk_binary(body, h);
  }
  ExpectedCounts counts;
  counts.vertices = find_element(h, "vertex")->count;
  const Element* face = find_element(h, "face");
  counts.faces = face ? face->count : 0;
  return counts;
}

}  // namespace jetridge::io_detail
