// The self-contained HTML viewer page (view.hpp): metadata as JSON, arrays as deflated
// base64 in their own script elements, and the bundled viewer script.
#include <jetridge/io.hpp>
#include <jetridge/palette.hpp>
#include <jetridge/ridge_io.hpp>
#include <jetridge/view.hpp>

#include "lod.hpp"

#include <nlohmann/json.hpp>
#include <zlib.h>

#include <cctype>
#include <cmath>
#include <cstring>
#include <stdexcept>
#include <string_view>
#include <type_traits>

// The bundle (viewer/src, three.js), embedded by viewer_bundle.cpp.
extern "C" const char jetridge_viewer_js[];
extern "C" const char jetridge_viewer_js_end[];

namespace jetridge {

namespace {

void append_base64(std::string& out, const unsigned char* p, std::size_t n) {
  static constexpr char digits[] = "ABCDEFGHIJKLMNOPQRSTUVWXYZabcdefghijklmnopqrstuvwxyz0123456789+/";
  const std::size_t start = out.size();
  out.resize(start + (n + 2) / 3 * 4);
  char* o = out.data() + start;
  std::size_t i = 0;
  for (; i + 3 <= n; i += 3) {
    const std::uint32_t v = std::uint32_t(p[i]) << 16 | std::uint32_t(p[i + 1]) << 8 | p[i + 2];
    *o++ = digits[v >> 18], *o++ = digits[(v >> 12) & 63], *o++ = digits[(v >> 6) & 63], *o++ = digits[v & 63];
  }
  if (i < n) {
    const std::uint32_t v = std::uint32_t(p[i]) << 16 | (i + 1 < n ? std::uint32_t(p[i + 1]) << 8 : 0);
    *o++ = digits[v >> 18], *o++ = digits[(v >> 12) & 63];
    *o++ = i + 1 < n ? digits[(v >> 6) & 63] : '=';
    *o++ = '=';
  }
}

// zlib stream (what the browser's DecompressionStream("deflate") reads), fastest level: the
// arrays are mostly floats, which the higher levels barely shrink further.
std::string deflate_bytes(const void* data, std::size_t n) {
  uLongf size = compressBound(static_cast<uLong>(n));
  std::string out(size, '\0');
  if (compress2(reinterpret_cast<Bytef*>(out.data()), &size, static_cast<const Bytef*>(data), static_cast<uLong>(n), 1) != Z_OK)
    throw std::runtime_error("viewer: deflate failed");
  out.resize(size);
  return out;
}

// Before deflating, an array of w-byte elements is filtered, as the page undoes it
// (viewer/src/arrays.js): `delta` s replaces each element's bits by the zigzag of their
// difference (mod 2^8w) with the element s before (triangles and positions come in mesh order,
// so neighbours are close: small differences), and `shuffle` writes byte 0 of every element,
// then byte 1, ... (the high bytes, alike over the array, then deflate to almost nothing).
template <class U>
std::vector<unsigned char> filter_bytes(const U* in, std::size_t n, std::size_t stride, bool shuffle) {
  static_assert(std::is_unsigned_v<U>);
  constexpr std::size_t w = sizeof(U);
  std::vector<U> d(in, in + n);
  if (stride > 0)
    for (std::size_t i = n; i-- > 0;) {
      const U diff = static_cast<U>(d[i] - (i >= stride ? d[i - stride] : U(0)));
      // zigzag: 0, -1, 1, -2, ... -> 0, 1, 2, 3, ...
      d[i] = static_cast<U>(static_cast<U>(diff << 1) ^ static_cast<U>(-(diff >> (8 * w - 1))));
    }
  std::vector<unsigned char> out(n * w);
  const auto* b = reinterpret_cast<const unsigned char*>(d.data());
  if (shuffle && w > 1) {
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < w; ++k) out[k * n + i] = b[i * w + k];
  } else {
    std::memcpy(out.data(), b, n * w);
  }
  return out;
}

template <std::size_t W> struct UnsignedOf;
template <> struct UnsignedOf<1> { using type = std::uint8_t; };
template <> struct UnsignedOf<2> { using type = std::uint16_t; };
template <> struct UnsignedOf<4> { using type = std::uint32_t; };

struct Page {
  bool deflate = true;
  nlohmann::json arrays = nlohmann::json::object();
  std::string body;  // the array elements

  // `stride`: the delta filter's (0: none); the byte shuffle goes with deflate.
  template <class T>
  void add(const std::string& name, const char* type, const std::vector<T>& v, std::size_t stride = 0) {
    const std::string id = "jr-" + name;
    if (!deflate) stride = 0;
    arrays[name] = {{"id", id}, {"type", type}, {"count", v.size()}, {"deflate", deflate}, {"delta", stride},
                    {"shuffle", deflate && sizeof(T) > 1}};
    body += "<script type=\"text/plain\" id=\"" + id + "\">";
    if (deflate) {
      using U = typename UnsignedOf<sizeof(T)>::type;
      const std::vector<unsigned char> f = filter_bytes(reinterpret_cast<const U*>(v.data()), v.size(), stride, true);
      const std::string z = deflate_bytes(f.data(), f.size());
      append_base64(body, reinterpret_cast<const unsigned char*>(z.data()), z.size());
    } else {
      append_base64(body, reinterpret_cast<const unsigned char*>(v.data()), v.size() * sizeof(T));
    }
    body += "</script>\n";
  }
};

nlohmann::json rgb_json(Rgb8 c) { return {c[0], c[1], c[2]}; }

std::int16_t unit16(double x) { return std::isfinite(x) ? static_cast<std::int16_t>(std::lround(std::clamp(x, -1.0, 1.0) * 32767)) : 0; }

// Text that may sit inside a <script> element: no "</" (JSON and JavaScript both read "<\/").
std::string script_safe(std::string s) {
  for (std::size_t at = 0; (at = s.find("</", at)) != std::string::npos; at += 3) s.replace(at, 2, "<\\/");
  return s;
}

// The script: only "</script" would end its element early (inside a string; "<\/" reads the same).
std::string script_element_safe(std::string s) {
  for (std::size_t at = 0; (at = s.find("</", at)) != std::string::npos; at += 3) {
    std::string word = s.substr(at + 2, 6);
    for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
    if (word == "script") s.replace(at, 2, "<\\/");
  }
  return s;
}

std::string html_escape(const std::string& s) {
  std::string o;
  for (char c : s) {
    if (c == '<') o += "&lt;";
    else if (c == '>') o += "&gt;";
    else if (c == '&') o += "&amp;";
    else if (c == '"') o += "&quot;";
    else o += c;
  }
  return o;
}

}  // namespace

bool viewer_available() { return jetridge_viewer_js_end - jetridge_viewer_js > 1000; }

std::string viewer_html(const MeshView& mesh, std::span<const MongeForm> forms, const RidgeReport* ridges,
                        const ViewOptions& options) {
  if (!viewer_available())
    throw std::invalid_argument("jetridge was built without the viewer's script (npm ci in viewer/, then rebuild)");
  const std::size_t nv = mesh.num_vertices(), nf = mesh.num_faces();
  if (nf == 0) throw std::invalid_argument("viewer: the mesh has no faces");
  if (!forms.empty() && forms.size() != nv)
    throw std::invalid_argument("viewer: " + std::to_string(forms.size()) + " quantities for " + std::to_string(nv) + " vertices");
  for (index_t v : mesh.triangles)
    if (v < 0 || static_cast<std::size_t>(v) >= nv) throw std::invalid_argument("viewer: a triangle's vertex index is out of range");

  Page page;
  page.deflate = options.deflate;
  nlohmann::json meta;
  meta["title"] = options.title;
  meta["vertices"] = nv;
  meta["faces"] = nf;
  std::array<double, 3> up{0, 0, 0};
  up[options.up.axis % 3] = options.up.negative ? -1 : 1;
  meta["up"] = up;
  {
    // The frame of the view angles (render.hpp): azimuth from a toward b around u; the first view
    // is the PNG's automatic one.
    std::array<double, 3> fa{0, 0, 0}, fb;
    fa[(options.up.axis + 1) % 3] = 1;
    fb = {up[1] * fa[2] - up[2] * fa[1], up[2] * fa[0] - up[0] * fa[2], up[0] * fa[1] - up[1] * fa[0]};
    meta["frame"] = {{"a", fa}, {"b", fb}, {"u", up}};
    const ViewAngles v = default_view(mesh, options.up);
    meta["view"] = {{"azimuth", v.azimuth}, {"elevation", v.elevation}};
  }

  // Positions relative to the bounding box's centre, so that float32 keeps the detail of a
  // model far from the origin; the offset goes with them.
  double lo[3] = {INFINITY, INFINITY, INFINITY}, hi[3] = {-INFINITY, -INFINITY, -INFINITY};
  for (std::size_t i = 0; i < nv; ++i)
    for (int k = 0; k < 3; ++k) lo[k] = std::min(lo[k], mesh.positions[3 * i + k]), hi[k] = std::max(hi[k], mesh.positions[3 * i + k]);
  const double centre[3] = {0.5 * (lo[0] + hi[0]), 0.5 * (lo[1] + hi[1]), 0.5 * (lo[2] + hi[2])};
  meta["centre"] = {centre[0], centre[1], centre[2]};
  meta["size"] = std::sqrt((hi[0] - lo[0]) * (hi[0] - lo[0]) + (hi[1] - lo[1]) * (hi[1] - lo[1]) + (hi[2] - lo[2]) * (hi[2] - lo[2]));
  {
    std::vector<float> p(3 * nv);
    for (std::size_t i = 0; i < 3 * nv; ++i) p[i] = static_cast<float>(mesh.positions[i] - centre[i % 3]);
    page.add("positions", "f32", p, 3);
    std::vector<std::uint32_t> t(mesh.triangles.begin(), mesh.triangles.end());
    page.add("indices", "u32", t, 1);
    if (options.coarse_above > 0 && nf > options.coarse_above && options.coarse_faces > 0) {
      // At most a quarter of the faces: a copy that is much cheaper to draw, or none.
      const view_detail::CoarseMesh c = view_detail::coarse_mesh(p, t, std::min(options.coarse_faces, nf / 4));
      if (!c.triangles.empty()) {
        page.add("coarse_vertices", "u32", c.vertices, 1);
        page.add("coarse_indices", "u32", c.triangles, 1);
        meta["coarse"] = {{"vertices", c.vertices.size()}, {"faces", c.triangles.size() / 3}};
      }
    }
  }

  // The palette (palette.hpp), so that the page draws the same colours as the other outputs.
  nlohmann::json pal;
  for (const char* which : {"diverging", "sequential"}) {
    nlohmann::json t = nlohmann::json::array();
    for (Rgb8 c : which[0] == 'd' ? diverging_table() : sequential_table()) t.push_back(rgb_json(c));
    pal[which] = t;
  }
  pal["ridge_class"] = nlohmann::json::array();
  pal["ridge_class_name"] = nlohmann::json::array();
  for (int c = 0; c < 4; ++c) pal["ridge_class"].push_back(rgb_json(ridge_class_rgb(c))), pal["ridge_class_name"].push_back(ridge_class_name(c));
  pal["umbilic"] = {{"lemon", rgb_json(palette::lemon)}, {"monstar", rgb_json(palette::monstar)}, {"star", rgb_json(palette::star)}};
  pal["turning"] = rgb_json(palette::turning);
  pal["purple"] = rgb_json(palette::purple);
  pal["missing"] = rgb_json(palette::missing);
  pal["surface"] = rgb_json(palette::surface);
  pal["no_flag"] = rgb_json(flags_rgb(0));
  pal["flags"] = nlohmann::json::array();
  for (const FlagEntry& e : flag_entries()) pal["flags"].push_back({{"bit", e.bit}, {"name", e.name}, {"rgb", rgb_json(e.rgb)}});
  meta["palette"] = pal;

  if (!forms.empty()) {
    std::vector<float> k1(nv), k2(nv), cond(nv);
    std::vector<std::int16_t> n(3 * nv), d1(3 * nv);
    std::vector<std::uint8_t> flags(nv);
    for (std::size_t i = 0; i < nv; ++i) {
      const MongeForm& m = forms[i];
      k1[i] = static_cast<float>(m.k1), k2[i] = static_cast<float>(m.k2);
      cond[i] = static_cast<float>(quantity_value(m, Quantity::condition));
      for (int k = 0; k < 3; ++k) n[3 * i + k] = unit16(m.n[k]), d1[3 * i + k] = unit16(m.d1[k]);
      flags[i] = static_cast<std::uint8_t>(m.flags & 0xff);
    }
    page.add("k1", "f32", k1, 1);
    page.add("k2", "f32", k2, 1);
    page.add("log10_condition", "f32", cond, 1);
    page.add("normal", "i16", n, 3);
    page.add("d1", "i16", d1, 3);
    page.add("flags", "u8", flags);
    nlohmann::json qs = nlohmann::json::array();
    for (int q = 0; q < quantity_count; ++q) {
      const QuantityInfo& info = quantity_info(static_cast<Quantity>(q));
      const std::vector<float> values = quantity_values(forms, info.quantity);
      const ColorRange r = robust_range(values, info.quantity);
      qs.push_back({{"name", info.name},
                    {"label", info.label},
                    {"map", info.map == ColorMapKind::diverging ? "diverging" : info.map == ColorMapKind::sequential ? "sequential" : "categorical"},
                    {"range", {r.lo, r.hi}}});
    }
    meta["quantities"] = qs;
  }

  if (ridges) {
    // Segments as pairs of points, each with its colour class and line; per line its
    // strength, sharpness and whether it is a crest.
    std::vector<float> seg;
    std::vector<std::uint8_t> cls, crest;
    std::vector<std::uint32_t> line_of;
    std::vector<float> strength, sharpness;
    for (std::size_t l = 0; l < ridges->lines.size(); ++l) {
      const RidgeLine& line = ridges->lines[l];
      if (line.points.size() % 3 != 0) throw std::invalid_argument("viewer: ridge line " + std::to_string(l) + " has a broken point list");
      const std::size_t n = line.num_points(), segs = ridge_segment_count(line);
      for (std::size_t s = 0; s < segs; ++s) {
        for (std::size_t e : {s, (s + 1) % n})
          for (int k = 0; k < 3; ++k) seg.push_back(static_cast<float>(line.points[3 * e + k] - centre[k]));
        cls.push_back(static_cast<std::uint8_t>(ridge_class(line.color, ridge_segment_type(line, s))));
        line_of.push_back(static_cast<std::uint32_t>(l));
      }
      strength.push_back(static_cast<float>(line.strength));
      sharpness.push_back(static_cast<float>(line.sharpness));
      crest.push_back(line.crest);
    }
    page.add("segments", "f32", seg, 3);
    page.add("segment_class", "u8", cls);
    page.add("segment_line", "u32", line_of, 1);
    page.add("line_strength", "f32", strength);
    page.add("line_sharpness", "f32", sharpness);
    page.add("line_crest", "u8", crest);
    for (const auto* pts : {&ridges->turning_points, &ridges->purple_points}) {
      std::vector<float> p;
      for (const auto& q : *pts)
        for (int k = 0; k < 3; ++k) p.push_back(static_cast<float>(q[k] - centre[k]));
      page.add(pts == &ridges->turning_points ? "turning" : "purple", "f32", p, 3);
    }
    std::vector<char> on_line(ridges->umbilics.size(), 0);
    for (const RidgeLine& line : ridges->lines)
      for (index_t u : line.umbilics)
        if (u >= 0 && static_cast<std::size_t>(u) < on_line.size()) on_line[u] = 1;
    nlohmann::json um = nlohmann::json::array();
    for (const Umbilic& u : ridges->umbilics)
      um.push_back({{"p", {u.position[0] - centre[0], u.position[1] - centre[1], u.position[2] - centre[2]}},
                    {"type", to_string(u.kind)},
                    {"ridges", u.ridges},
                    {"index", u.index},
                    {"on_line", on_line[&u - ridges->umbilics.data()] != 0}});
    meta["umbilics"] = um;
    meta["lines"] = ridges->lines.size();
  }
  if (options.graph) {
    // The certified graph over the domain and lifted: positions relative to the mesh's centre.
    const ViewGraph& g = *options.graph;
    if (options.mesh_uv.size() != 2 * nv) throw std::invalid_argument("viewer: the graph needs (u, v) at every mesh vertex");
    if (g.uv.size() != 2 * g.num_vertices() || g.edges.size() != 2 * g.num_edges() || g.samples < 2 ||
        g.xyz.size() != 3 * g.num_vertices() || g.edge_xyz.size() != 3 * std::size_t(g.samples) * g.num_edges())
      throw std::invalid_argument("viewer: the graph is not lifted onto the surface (lift_graph)");
    for (std::uint32_t v : g.edges)
      if (v >= g.num_vertices()) throw std::invalid_argument("viewer: a graph edge's vertex is out of range");
    const auto f32 = [](std::span<const double> v, const double* shift, int dim) {
      std::vector<float> out(v.size());
      for (std::size_t i = 0; i < v.size(); ++i) out[i] = static_cast<float>(v[i] - (shift ? shift[i % dim] : 0.0));
      return out;
    };
    page.add("mesh_uv", "f32", f32(options.mesh_uv, nullptr, 2), 2);
    page.add("graph_uv", "f32", f32(g.uv, nullptr, 2));
    page.add("graph_xyz", "f32", f32(g.xyz, centre, 3));
    page.add("graph_edge_xyz", "f32", f32(g.edge_xyz, centre, 3), 3);
    std::vector<std::uint8_t> kind(g.kind.size());
    for (std::size_t i = 0; i < kind.size(); ++i) kind[i] = static_cast<std::uint8_t>(g.kind[i]);
    page.add("graph_kind", "u8", kind);
    page.add("graph_edges", "u32", g.edges, 2);
    page.add("graph_edge_color", "u8", g.edge_color);
    meta["graph"] = {{"domain", g.domain}, {"samples", g.samples}, {"complete", g.complete},
                     {"kinds", {"regular", "border", "critical", "purple", "umbilic-1", "umbilic-3"}}};
    pal["graph"] = {{"edge", {rgb_json(palette::missing), rgb_json(ridge_class_rgb(0)), rgb_json(ridge_class_rgb(2))}},
                    {"critical", rgb_json(palette::critical)},
                    {"purple", rgb_json(palette::purple)},
                    {"umbilic-1", rgb_json(palette::umbilic1)},
                    {"umbilic-3", rgb_json(palette::umbilic3)}};
    meta["palette"] = pal;
  }
  meta["arrays"] = page.arrays;

  std::string html;
  const std::size_t js = static_cast<std::size_t>(jetridge_viewer_js_end - jetridge_viewer_js);
  html.reserve(page.body.size() + js + 4096);
  html += "<!doctype html>\n<html lang=\"en\"><head><meta charset=\"utf-8\">\n<meta name=\"viewport\" content=\"width=device-width, initial-scale=1\">\n<title>";
  html += html_escape(options.title);
  html += "</title>\n<meta name=\"generator\" content=\"jetridge view\">\n</head><body>\n<script type=\"application/json\" id=\"jr-meta\">";
  html += script_safe(meta.dump());
  html += "</script>\n";
  html += page.body;
  html += "<script>\n";
  html += script_element_safe(std::string(jetridge_viewer_js, js));
  html += "\n</script>\n</body></html>\n";
  return html;
}

void write_viewer_html(const std::string& path, const MeshView& mesh, std::span<const MongeForm> forms,
                       const RidgeReport* ridges, const ViewOptions& options) {
  write_file_atomic(path, viewer_html(mesh, forms, ridges, options));
}

}  // namespace jetridge
