// The HTML viewer page (view.hpp): its metadata, its arrays decoded back (base64, then zlib) to
// the mesh, quantities and ridges; jetridge's own outputs read back; refusals.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/io.hpp>
#include <jetridge/polysurf_parse.hpp>
#include <jetridge/polysurf_sample.hpp>
#include <jetridge/ridge_io.hpp>
#include <jetridge/surfaces.hpp>
#include <jetridge/view.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <zlib.h>

#include <algorithm>
#include <cmath>
#include <cstring>

#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

std::string between(const std::string& s, const std::string& open, const std::string& close) {
  const std::size_t a = s.find(open);
  EXPECT_NE(a, std::string::npos) << open;
  if (a == std::string::npos) return {};
  const std::size_t b = s.find(close, a + open.size());
  return s.substr(a + open.size(), b - a - open.size());
}

std::string unbase64(const std::string& t) {
  std::string out;
  int bits = 0, n = 0;
  for (char c : t) {
    int v = c >= 'A' && c <= 'Z' ? c - 'A' : c >= 'a' && c <= 'z' ? c - 'a' + 26 : c >= '0' && c <= '9' ? c - '0' + 52 : c == '+' ? 62 : c == '/' ? 63 : -1;
    if (v < 0) continue;
    bits = bits << 6 | v, n += 6;
    if (n >= 8) out += static_cast<char>((bits >> (n - 8)) & 255), n -= 8;
  }
  return out;
}

// The array `name` of the page, as raw bytes.
std::string page_array(const std::string& html, const nlohmann::json& meta, const std::string& name, std::size_t bytes) {
  const auto& a = meta.at("arrays").at(name);
  const std::string data = unbase64(between(html, "<script type=\"text/plain\" id=\"" + a.at("id").get<std::string>() + "\">", "</script>"));
  if (!a.at("deflate").get<bool>()) return data;
  std::string out(bytes, '\0');
  uLongf size = bytes;
  EXPECT_EQ(uncompress(reinterpret_cast<Bytef*>(out.data()), &size, reinterpret_cast<const Bytef*>(data.data()), data.size()), Z_OK);
  EXPECT_EQ(size, bytes);
  // Undo the filters: byte planes back to elements, then the zigzag deltas.
  const std::size_t w = std::string(a.at("type")) == "u8" ? 1 : std::string(a.at("type")) == "i16" ? 2 : 4;
  const std::size_t n = bytes / w, stride = a.at("delta").get<std::size_t>();
  if (a.at("shuffle").get<bool>()) {
    std::string planes = out;
    for (std::size_t i = 0; i < n; ++i)
      for (std::size_t k = 0; k < w; ++k) out[i * w + k] = planes[k * n + i];
  }
  if (stride > 0) {
    auto* b = reinterpret_cast<unsigned char*>(out.data());
    const std::uint64_t mask = w == 4 ? 0xffffffffu : (std::uint64_t(1) << (8 * w)) - 1;
    auto get = [&](std::size_t i) { std::uint64_t x = 0; std::memcpy(&x, b + i * w, w); return x; };
    auto put = [&](std::size_t i, std::uint64_t x) { std::memcpy(b + i * w, &x, w); };
    for (std::size_t i = 0; i < n; ++i) {
      const std::uint64_t z = get(i), d = (z >> 1) ^ (0 - (z & 1));
      put(i, ((i >= stride ? get(i - stride) : 0) + d) & mask);
    }
  }
  return out;
}

template <class T>
std::vector<T> as(const std::string& bytes) {
  std::vector<T> v(bytes.size() / sizeof(T));
  std::memcpy(v.data(), bytes.data(), v.size() * sizeof(T));
  return v;
}

struct Fixture {
  TriMesh mesh;
  std::vector<MongeForm> forms;
  RidgeReport ridges;
};

Fixture bezier() {
  Fixture f;
  f.mesh = height_field_grid(HeightField::from_name("bezier"), 0, 1, 0, 1, 30, 30);
  for (double& x : f.mesh.positions) x += 100;  // far from the origin: the page stores offsets
  f.forms = estimate_mesh(f.mesh, EstimateOptions{});
  f.ridges = extract_ridges(view(f.mesh), f.forms, RidgeOptions{});
  return f;
}

TEST(ViewerHtml, ArraysDecodeToTheMeshQuantitiesAndRidges) {
  if (!viewer_available()) GTEST_SKIP() << "built without the viewer's script";
  const Fixture f = bezier();
  ASSERT_FALSE(f.ridges.lines.empty());
  for (bool deflate : {true, false}) {
    ViewOptions o;
    o.title = "a <title> & \"quotes\"";
    o.deflate = deflate;
    o.up = parse_up_axis("-y");
    const std::string html = viewer_html(view(f.mesh), f.forms, &f.ridges, o);
    EXPECT_EQ(html.rfind("<!doctype html>", 0), 0u);
    EXPECT_NE(html.find("<title>a &lt;title&gt; &amp; &quot;quotes&quot;</title>"), std::string::npos);
    // Self-contained: no external script, style sheet or image.
    EXPECT_EQ(html.find("src=\"http"), std::string::npos);
    EXPECT_EQ(html.find("<link"), std::string::npos);
    const nlohmann::json meta = nlohmann::json::parse(between(html, "<script type=\"application/json\" id=\"jr-meta\">", "</script>"));
    const std::size_t nv = f.mesh.num_vertices();
    EXPECT_EQ(meta["vertices"], nv);
    EXPECT_EQ(meta["up"], (std::vector<double>{0, -1, 0}));
    const auto centre = meta["centre"].get<std::vector<double>>();
    const auto p = as<float>(page_array(html, meta, "positions", 12 * nv));
    ASSERT_EQ(p.size(), 3 * nv);
    for (std::size_t i = 0; i < 3 * nv; ++i) EXPECT_EQ(p[i], static_cast<float>(f.mesh.positions[i] - centre[i % 3]));
    const auto t = as<std::uint32_t>(page_array(html, meta, "indices", 4 * f.mesh.triangles.size()));
    EXPECT_TRUE(std::equal(t.begin(), t.end(), f.mesh.triangles.begin()));
    const auto k1 = as<float>(page_array(html, meta, "k1", 4 * nv));
    const auto n = as<std::int16_t>(page_array(html, meta, "normal", 6 * nv));
    for (std::size_t v = 0; v < nv; v += 17) {
      EXPECT_EQ(k1[v], static_cast<float>(f.forms[v].k1));
      for (int k = 0; k < 3; ++k) EXPECT_NEAR(n[3 * v + k] / 32767.0, f.forms[v].n[k], 1e-4);
    }
    // Segments: every segment of every line, in order, with its class.
    std::size_t segs = 0;
    for (const RidgeLine& l : f.ridges.lines) segs += ridge_segment_count(l);
    const auto cls = as<std::uint8_t>(page_array(html, meta, "segment_class", segs));
    const auto sp = as<float>(page_array(html, meta, "segments", 24 * segs));
    const RidgeLine& l0 = f.ridges.lines[0];
    EXPECT_EQ(cls[0], ridge_class(l0.color, ridge_segment_type(l0, 0)));
    EXPECT_EQ(sp[3], static_cast<float>(l0.points[3] - centre[0]));
    EXPECT_EQ(meta["umbilics"].size(), f.ridges.umbilics.size());
    // The quantities' default ranges are the palette's.
    const std::vector<float> mean = quantity_values(f.forms, Quantity::mean);
    EXPECT_DOUBLE_EQ(meta["quantities"][2]["range"][1].get<double>(), robust_range(mean, Quantity::mean).hi);
    EXPECT_EQ(meta["palette"]["ridge_class"][1], (std::vector<int>{0, 190, 40}));
    // Nothing ends the script elements early: one "</script>" per element.
    std::size_t scripts = 0;
    for (std::size_t at = 0; (at = html.find("<script", at)) != std::string::npos; ++at) ++scripts;
    std::size_t ends = 0;
    for (std::size_t at = 0; (at = html.find("</script>", at)) != std::string::npos; ++at) ++ends;
    EXPECT_EQ(scripts, ends);
  }
  // Shading only: no quantities, no ridges.
  const std::string bare = viewer_html(view(f.mesh), {}, nullptr);
  const nlohmann::json meta = nlohmann::json::parse(between(bare, "<script type=\"application/json\" id=\"jr-meta\">", "</script>"));
  EXPECT_FALSE(meta.contains("quantities"));
  EXPECT_FALSE(meta["arrays"].contains("segments"));
  // Refusals.
  EXPECT_THROW(viewer_html(view(f.mesh), std::span(f.forms).first(3), nullptr), std::invalid_argument);
  EXPECT_THROW(viewer_html(MeshView{f.mesh.positions, {}}, {}, nullptr), std::invalid_argument);
}

// A mesh above `coarse_above` faces gets a coarse copy on its own vertices: about the asked
// number of triangles, spread over the whole model, facing the same way as the mesh there.
TEST(ViewerHtml, LargeMeshGetsACoarseCopyOnItsOwnVertices) {
  if (!viewer_available()) GTEST_SKIP() << "built without the viewer's script";
  const TriMesh mesh = height_field_grid(HeightField::from_name("bezier"), 0, 1, 0, 1, 120, 120);  // 28 800 faces
  const std::size_t nv = mesh.num_vertices(), nf = mesh.num_faces();
  ViewOptions o;
  o.coarse_above = 10000;
  o.coarse_faces = 2000;
  const std::string html = viewer_html(view(mesh), {}, nullptr, o);
  const nlohmann::json meta = nlohmann::json::parse(between(html, "<script type=\"application/json\" id=\"jr-meta\">", "</script>"));
  ASSERT_TRUE(meta.contains("coarse"));
  const std::size_t cv = meta["coarse"]["vertices"], cf = meta["coarse"]["faces"];
  EXPECT_LE(cf, 2000u);
  EXPECT_GE(cf, 1000u);  // the simplifier gets near the target, not far below it
  const auto vs = as<std::uint32_t>(page_array(html, meta, "coarse_vertices", 4 * cv));
  const auto ts = as<std::uint32_t>(page_array(html, meta, "coarse_indices", 12 * cf));
  ASSERT_EQ(vs.size(), cv);
  for (std::size_t i = 0; i < cv; ++i) {
    ASSERT_LT(vs[i], nv);
    if (i > 0) EXPECT_LT(vs[i - 1], vs[i]);  // increasing: each mesh vertex once
  }
  std::vector<char> used(cv, 0);
  const auto& P = mesh.positions;
  auto corner = [&](std::uint32_t c, int k) { return P[3 * vs[c] + k]; };
  double lo[2] = {1e9, 1e9}, hi[2] = {-1e9, -1e9}, area = 0, flipped = 0;
  for (std::size_t t = 0; t < cf; ++t) {
    const std::uint32_t a = ts[3 * t], b = ts[3 * t + 1], c = ts[3 * t + 2];
    ASSERT_LT(std::max({a, b, c}), cv);
    EXPECT_TRUE(a != b && b != c && a != c);
    used[a] = used[b] = used[c] = 1;
    // The grid is a height field over (x, y) with its triangles counter-clockwise seen from +z:
    // the coarse triangles keep that orientation, but for a few slivers where clustering folds
    // the surface (drawn from both sides, they do not show).
    const double ux = corner(b, 0) - corner(a, 0), uy = corner(b, 1) - corner(a, 1);
    const double wx = corner(c, 0) - corner(a, 0), wy = corner(c, 1) - corner(a, 1);
    const double cross = ux * wy - uy * wx;
    area += 0.5 * cross;
    if (cross <= 0) flipped -= 0.5 * cross;
    for (std::uint32_t v : {a, b, c})
      for (int k = 0; k < 2; ++k) lo[k] = std::min(lo[k], corner(v, k)), hi[k] = std::max(hi[k], corner(v, k));
  }
  EXPECT_EQ(std::count(used.begin(), used.end(), 0), 0);  // no vertex the triangles do not use
  // It covers the unit square the mesh covers.
  for (int k = 0; k < 2; ++k) {
    EXPECT_LT(lo[k], 0.05);
    EXPECT_GT(hi[k], 0.95);
  }
  EXPECT_NEAR(area, 1.0, 0.05);
  EXPECT_LT(flipped, 0.002);
  // Orientation check is real: the mesh's own triangles are counter-clockwise too.
  {
    const auto& T = mesh.triangles;
    const double ux = P[3 * T[1]] - P[3 * T[0]], uy = P[3 * T[1] + 1] - P[3 * T[0] + 1];
    const double wx = P[3 * T[2]] - P[3 * T[0]], wy = P[3 * T[2] + 1] - P[3 * T[0] + 1];
    EXPECT_GT(ux * wy - uy * wx, 0);
  }
  // At or below the threshold, or with 0, no coarse copy.
  for (std::size_t above : {nf, std::size_t(0)}) {
    o.coarse_above = above;
    const std::string h = viewer_html(view(mesh), {}, nullptr, o);
    const nlohmann::json m = nlohmann::json::parse(between(h, "<script type=\"application/json\" id=\"jr-meta\">", "</script>"));
    EXPECT_FALSE(m.contains("coarse"));
    EXPECT_FALSE(m["arrays"].contains("coarse_indices"));
  }
}

TEST(ViewerHtml, ReadsBackTheReportAndTheQuantities) {
  const Fixture f = bezier();
  testing::TempDir dir;
  RidgeRunInfo info;
  info.vertices = f.mesh.num_vertices();
  info.faces = f.mesh.num_faces();
  write_ridge_report(dir.path("r.json"), f.ridges, info);
  const RidgeReport r = read_ridge_report(dir.path("r.json"));
  ASSERT_EQ(r.lines.size(), f.ridges.lines.size());
  ASSERT_EQ(r.umbilics.size(), f.ridges.umbilics.size());
  EXPECT_EQ(r.turning_points.size(), f.ridges.turning_points.size());
  EXPECT_EQ(r.purple_points.size(), f.ridges.purple_points.size());
  for (std::size_t i = 0; i < r.lines.size(); ++i) {
    EXPECT_EQ(r.lines[i].color, f.ridges.lines[i].color);
    EXPECT_EQ(r.lines[i].num_points(), f.ridges.lines[i].num_points());
    EXPECT_EQ(ridge_segment_count(r.lines[i]), ridge_segment_count(f.ridges.lines[i]));
    for (std::size_t s = 0; s < ridge_segment_count(r.lines[i]); ++s)
      EXPECT_EQ(ridge_segment_type(r.lines[i], s), ridge_segment_type(f.ridges.lines[i], s));
    EXPECT_DOUBLE_EQ(r.lines[i].strength, f.ridges.lines[i].strength);
  }
  EXPECT_EQ(r.umbilics[0].kind, f.ridges.umbilics[0].kind);
  write_quantities_csv(dir.path("q.csv"), f.mesh.positions, f.forms);
  write_quantities_ply(dir.path("q.ply"), f.mesh.positions, f.mesh.triangles, f.forms, PlyColors{});
  for (const char* name : {"q.csv", "q.ply"}) {
    const std::vector<MongeForm> q = read_quantities(dir.path(name), f.mesh.num_vertices());
    for (std::size_t v = 0; v < q.size(); v += 13) {
      EXPECT_EQ(q[v].k1, f.forms[v].k1) << name;  // shortest round-trip decimals, doubles
      EXPECT_EQ(q[v].d1[2], f.forms[v].d1[2]) << name;
      EXPECT_EQ(q[v].flags, f.forms[v].flags) << name;
      EXPECT_EQ(q[v].condition, f.forms[v].condition) << name;
    }
    EXPECT_THROW(read_quantities(dir.path(name), f.mesh.num_vertices() + 1), InputError) << name;
  }
  EXPECT_THROW(read_ridge_report(dir.path("q.csv")), InputError);
  EXPECT_THROW(read_ridge_report(dir.path("missing.json")), InputError);
  EXPECT_THROW(read_quantities(dir.path("r.json"), 3), InputError);
}

// The coloured PLY: the extra properties after the documented ones, colours of the map.
TEST(ViewerHtml, ColouredPlyHasScalarsAndColours) {
  const Fixture f = bezier();
  testing::TempDir dir;
  PlyColors c;
  c.quantity = Quantity::gauss;
  c.range = ColorRange{-1, 1};
  write_quantities_ply(dir.path("c.ply"), f.mesh.positions, f.mesh.triangles, f.forms, c);
  const std::string bytes = testing::read_file(dir.path("c.ply"));
  const std::size_t end = bytes.find("end_header\n") + 11;
  const std::string header = bytes.substr(0, end);
  EXPECT_NE(header.find("property uchar degree\nproperty float mean_curvature\nproperty float gaussian_curvature\n"
                        "property float shape_index\nproperty float curvedness\nproperty float quality\n"
                        "property uchar red\nproperty uchar green\nproperty uchar blue\nelement face"),
            std::string::npos);
  constexpr std::size_t stride = 26 * 8 + 4 + 8 + 1 + 5 * 4 + 3;
  for (std::size_t v = 0; v < f.mesh.num_vertices(); v += 11) {
    const char* p = bytes.data() + end + v * stride + 26 * 8 + 4 + 8 + 1;
    float x[5];
    std::memcpy(x, p, 20);
    EXPECT_EQ(x[1], static_cast<float>(f.forms[v].k1 * f.forms[v].k2));
    EXPECT_EQ(x[4], x[1]);  // quality: the coloured quantity
    const Rgb8 want = quantity_rgb(Quantity::gauss, x[4], {-1, 1});
    EXPECT_EQ(std::memcmp(p + 20, want.data(), 3), 0);
  }
  // OpenMesh (MeshLab's kind of reader) still reads the mesh.
  const TriMesh back = read_mesh(dir.path("c.ply"));
  EXPECT_EQ(back.num_faces(), f.mesh.num_faces());
}

// A parametric surface's page: Phi on a grid of the domain, and a certified graph read back from
// the topology JSON, lifted onto the surface.
TEST(ViewerHtml, ParametricSurfaceWithItsCertifiedGraph) {
  if (!viewer_available()) GTEST_SKIP() << "built without the viewer's script";
  const polysurf::Surface surface = polysurf::parse_surface("domain -1 1 0 2\nx u + v\ny v^2 - u/3\nz u*v^2 + 1/4\n");
  const polysurf::SurfaceSampler phi(surface);
  // The sampler is Phi (to rounding) at rational points.
  for (auto [u, v] : {std::pair{-0.75, 1.5}, std::pair{0.5, 0.25}, std::pair{1.0, 2.0}}) {
    const auto p = phi(u, v);
    const polysurf::Rational ru = *polysurf::Rational::parse(std::to_string(u)), rv = *polysurf::Rational::parse(std::to_string(v));
    EXPECT_NEAR(p[0], surface.x.evaluate(ru, rv).to_double(), 1e-14);
    EXPECT_NEAR(p[1], surface.y.evaluate(ru, rv).to_double(), 1e-14);
    EXPECT_NEAR(p[2], surface.z.evaluate(ru, rv).to_double(), 1e-14);
  }
  std::vector<double> uv;
  const TriMesh mesh = parametric_grid(phi, {-1, 1, 0, 2}, 9, uv);
  ASSERT_EQ(mesh.num_vertices(), 81u);
  EXPECT_EQ(mesh.num_faces(), 2u * 8 * 8);
  ASSERT_EQ(uv.size(), 2 * 81u);
  EXPECT_EQ(uv[2 * 80], 1.0);
  EXPECT_EQ(uv[2 * 80 + 1], 2.0);
  EXPECT_EQ(mesh.positions[3 * 80 + 2], phi(1, 2)[2]);
  // The first triangle turns counterclockwise in (u, v).
  const auto* t = mesh.triangles.data();
  const double cross = (uv[2 * t[1]] - uv[2 * t[0]]) * (uv[2 * t[2] + 1] - uv[2 * t[0] + 1]) -
                       (uv[2 * t[1] + 1] - uv[2 * t[0] + 1]) * (uv[2 * t[2]] - uv[2 * t[0]]);
  EXPECT_GT(cross, 0);

  testing::TempDir dir;
  const std::string json = dir.write("g.json", R"({"domain": ["-1", "1", "0", "2"], "complete": true,
    "vertices": [{"u": -0.5, "v": 0.5, "kind": "umbilic-3"}, {"u": 0.5, "v": 1.5, "kind": "regular"},
                 {"u": 0.0, "v": 2.0, "kind": "border"}],
    "edges": [{"a": 0, "b": 1, "color": "blue"}, {"a": 1, "b": 2, "color": "red"}]})");
  ViewGraph g = read_topology_graph(json);
  ASSERT_EQ(g.num_vertices(), 3u);
  ASSERT_EQ(g.num_edges(), 2u);
  EXPECT_EQ(g.kind[0], GraphVertexKind::umbilic3);
  EXPECT_EQ(g.edge_color[1], 2);
  EXPECT_EQ(g.domain[0], -1.0);
  lift_graph(g, phi, 5);
  ASSERT_EQ(g.edge_xyz.size(), 3u * 5 * 2);
  // The middle sample of edge 0 is Phi at the middle of its (u, v) segment.
  EXPECT_EQ(g.edge_xyz[3 * 2 + 2], phi(0, 1)[2]);

  ViewOptions o;
  o.graph = &g;
  o.mesh_uv = uv;
  const std::vector<MongeForm> forms = estimate_mesh(mesh, EstimateOptions{});
  const std::string html = viewer_html(view(mesh), forms, nullptr, o);
  const nlohmann::json meta = nlohmann::json::parse(between(html, "<script type=\"application/json\" id=\"jr-meta\">", "</script>"));
  const auto centre = meta["centre"].get<std::vector<double>>();
  EXPECT_EQ(meta["graph"]["samples"], 5);
  EXPECT_EQ(meta["graph"]["domain"][3], 2.0);
  const auto xyz = as<float>(page_array(html, meta, "graph_xyz", 4 * 9));
  for (int k = 0; k < 3; ++k) EXPECT_EQ(xyz[3 + k], static_cast<float>(phi(0.5, 1.5)[k] - centre[k]));
  const auto e = as<std::uint32_t>(page_array(html, meta, "graph_edges", 4 * 4));
  EXPECT_EQ(e, (std::vector<std::uint32_t>{0, 1, 1, 2}));
  const auto muv = as<float>(page_array(html, meta, "mesh_uv", 4 * uv.size()));
  EXPECT_EQ(muv[2 * 80], 1.0f);
  EXPECT_EQ(meta["palette"]["graph"]["umbilic-3"], (std::vector<int>{0, 190, 40}));
  // Refusals: no (u, v) for the mesh; a graph not lifted; not a topology document.
  o.mesh_uv = {};
  EXPECT_THROW(viewer_html(view(mesh), forms, nullptr, o), std::invalid_argument);
  o.mesh_uv = uv;
  ViewGraph flat = read_topology_graph(json);
  o.graph = &flat;
  EXPECT_THROW(viewer_html(view(mesh), forms, nullptr, o), std::invalid_argument);
  EXPECT_THROW(read_topology_graph(dir.write("bad.json", R"({"vertices": []})")), InputError);
  EXPECT_THROW(read_topology_graph(dir.write("bad2.json", R"({"domain": ["0", "1", "0", "1"], "vertices": [{"u": 0, "v": 0, "kind": "regular"}],
    "edges": [{"a": 0, "b": 3, "color": "blue"}]})")), InputError);
  EXPECT_THROW(read_topology_graph(dir.path("missing.json")), InputError);
}

}  // namespace
}  // namespace jetridge
