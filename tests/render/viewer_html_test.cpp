// The HTML viewer page (view.hpp): its metadata, its arrays decoded back (base64, then zlib) to
// the mesh, quantities and ridges; jetridge's own outputs read back; refusals.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/io.hpp>
#include <jetridge/ridge_io.hpp>
#include <jetridge/surfaces.hpp>
#include <jetridge/view.hpp>

#include <gtest/gtest.h>
#include <nlohmann/json.hpp>
#include <zlib.h>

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

}  // namespace
}  // namespace jetridge
