// Colour maps in the pictures: the palette itself, each quantity's extremes where the surface
// has them (Bézier grid, ellipsoid), the up axis (bunny00 upright), the legend and colour bar
// beside the model.
#include <jetridge/differential_quantities.hpp>
#include <jetridge/io.hpp>
#include <jetridge/palette.hpp>
#include <jetridge/render.hpp>
#include <jetridge/ridge_io.hpp>
#include <jetridge/surfaces.hpp>

#include <gtest/gtest.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>

#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

// The position t on a map (and the shading factor s) that best explain a pixel: the picture
// is the map's colour times a shading factor in [0.45, 1].
double map_position(const std::uint8_t* px, bool diverging) {
  double best = 1e30, best_t = -1;
  for (int i = 0; i <= 200; ++i) {
    const double t = i / 200.0;
    const Rgb8 c = diverging ? diverging_rgb(t) : sequential_rgb(t);
    // Least-squares shading factor for this colour.
    double cc = 0, cp = 0;
    for (int k = 0; k < 3; ++k) cc += double(c[k]) * c[k], cp += double(c[k]) * px[k];
    const double s = std::clamp(cp / std::max(cc, 1.0), 0.4, 1.05);
    double e = 0;
    for (int k = 0; k < 3; ++k) e += (s * c[k] - px[k]) * (s * c[k] - px[k]);
    if (e < best) best = e, best_t = t;
  }
  return best_t;
}

bool is_background(const std::uint8_t* p) { return p[0] == 255 && p[1] == 255 && p[2] == 255; }

RenderOptions picture(int w, int h) {
  RenderOptions o;
  o.width = w;
  o.height = h;
  o.white_background = true;
  o.legend = true;
  return o;
}

TEST(Palette, MapsAndRanges) {
  // Diverging: blue at 0, near white in the middle, red at 1; sequential: viridis's ends.
  const Rgb8 lo = diverging_rgb(0), mid = diverging_rgb(0.5), hi = diverging_rgb(1);
  EXPECT_GT(lo[2], lo[0] + 100);
  EXPECT_GT(hi[0], hi[2] + 100);
  EXPECT_GT(mid[0], 240);
  EXPECT_GT(mid[2], 240);
  EXPECT_EQ(sequential_rgb(0), (Rgb8{{68, 1, 84}}));
  EXPECT_EQ(sequential_rgb(1), (Rgb8{{253, 231, 37}}));
  EXPECT_EQ(sequential_rgb(-3), sequential_rgb(0));
  EXPECT_EQ(diverging_rgb(std::nan("")), diverging_rgb(0));
  // Lightness of viridis increases monotonically (a sequential map reads as "more").
  double prev = -1;
  for (int i = 0; i <= 20; ++i) {
    const Rgb8 c = sequential_rgb(i / 20.0);
    const double l = 0.2126 * c[0] + 0.7152 * c[1] + 0.0722 * c[2];
    EXPECT_GT(l, prev) << i;
    prev = l;
  }
  // Quantities at one point: k1 = 2, k2 = -1.
  MongeForm m;
  set_nan(m);
  m.k1 = 2, m.k2 = -1, m.condition = 1000, m.flags = monge_flag::boundary | monge_flag::ill_conditioned;
  EXPECT_DOUBLE_EQ(quantity_value(m, Quantity::mean), 0.5);
  EXPECT_DOUBLE_EQ(quantity_value(m, Quantity::gauss), -2);
  EXPECT_DOUBLE_EQ(quantity_value(m, Quantity::k1_minus_k2), 3);
  EXPECT_DOUBLE_EQ(quantity_value(m, Quantity::curvedness), std::sqrt(2.5));
  EXPECT_NEAR(quantity_value(m, Quantity::shape_index), 2 / M_PI * std::atan2(1.0, 3.0), 1e-15);
  EXPECT_NEAR(quantity_value(m, Quantity::condition), 3, 1e-12);
  // Flags: the most serious bit wins.
  EXPECT_EQ(quantity_rgb(Quantity::flags, quantity_value(m, Quantity::flags), {}), flags_rgb(monge_flag::ill_conditioned));
  EXPECT_NE(flags_rgb(monge_flag::boundary), flags_rgb(0));
  // A sphere (outward normal, k = -1) is a convex cap: shape index -1.
  m.k1 = m.k2 = -1;
  EXPECT_DOUBLE_EQ(quantity_value(m, Quantity::shape_index), -1);
  EXPECT_EQ(quantity_rgb(Quantity::k1, std::nan(""), {-1, 1}), palette::missing);
  // Ranges: symmetric for signed, percentiles for unsigned, NaNs ignored.
  std::vector<float> v;
  for (int i = -100; i <= 300; ++i) v.push_back(static_cast<float>(i));
  v.push_back(NAN);
  const ColorRange s = robust_range(v, Quantity::k1);
  EXPECT_EQ(s.lo, -s.hi);
  EXPECT_NEAR(s.hi, 292, 1);  // |values|: 0, 1, 1, ..., 100, 100, 101, ..., 300
  const ColorRange u = robust_range(v, Quantity::curvedness);
  EXPECT_NEAR(u.lo, -92, 1);
  EXPECT_NEAR(u.hi, 292, 1);
  EXPECT_EQ(robust_range(v, Quantity::shape_index).lo, -1);
  const ColorRange c = robust_range(std::vector<float>(10, 2.0f), Quantity::curvedness);
  EXPECT_LT(c.lo, 2);
  EXPECT_GT(c.hi, 2);
  EXPECT_EQ(parse_quantity("shape-index"), Quantity::shape_index);
  EXPECT_EQ(parse_quantity("gauss"), Quantity::gauss);
  EXPECT_THROW(parse_quantity("k3"), std::invalid_argument);
  EXPECT_EQ(parse_range("-2,3.5").hi, 3.5);
  EXPECT_THROW(parse_range("3,2"), std::invalid_argument);
  EXPECT_THROW(parse_range("1"), std::invalid_argument);
  EXPECT_THROW(parse_range("a,2"), std::invalid_argument);
  EXPECT_EQ(parse_up_axis("-y").axis, 1);
  EXPECT_TRUE(parse_up_axis("-y").negative);
  EXPECT_THROW(parse_up_axis("w"), std::invalid_argument);
  // The ridge classes come from the palette.
  EXPECT_EQ(ridge_class_rgb(3), palette::ridge_class[3]);
  EXPECT_EQ(umbilic_rgb(UmbilicKind::star), palette::star);
}

// Every map on the Bézier grid seen from straight above: vertices at or beyond the top of the
// range show the map's top colour, those at or below its bottom the bottom colour; and the
// Gaussian curvature's sign is the exact surface's (red where K > 0, blue where K < 0).
TEST(ColorMaps, BezierGridExtremesAndSignOfK) {
  const HeightField f = HeightField::from_name("bezier");
  const int n = 80;
  const TriMesh mesh = height_field_grid(f, 0, 1, 0, 1, n, n);
  const std::vector<MongeForm> forms = estimate_mesh(mesh, EstimateOptions{});
  RenderOptions o = picture(600, 600);
  o.automatic_view = false;
  o.view = {-90, 90};  // from +z, x to the right
  for (int qi = 0; qi < quantity_count; ++qi) {
    const Quantity q = static_cast<Quantity>(qi);
    if (q == Quantity::flags) continue;
    SCOPED_TRACE(quantity_info(q).name);
    const std::vector<float> values = quantity_values(forms, q);
    SurfaceColoring c{q, values, robust_range(values, q)};
    o.coloring = c;
    PictureLayout layout;
    const RgbImage img = render_ridges(view(mesh), RidgeReport{}, o, &layout);
    const bool diverging = quantity_info(q).map == ColorMapKind::diverging;
    int high = 0, high_ok = 0, low = 0, low_ok = 0;
    for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
      const int i = static_cast<int>(v % (n + 1)), j = static_cast<int>(v / (n + 1));
      if (i < 2 || j < 2 || i > n - 2 || j > n - 2) continue;  // pixels half off the mesh
      // A vertex whose neighbours are beyond the range too (the pixel is the vertex's colour).
      // Within 5% of the ends (the shape index's fixed range [-1, 1] is never quite reached).
      const double top = c.range.hi - 0.05 * (c.range.hi - c.range.lo), bottom = c.range.lo + 0.05 * (c.range.hi - c.range.lo);
      const float x = values[v];
      const bool above = x >= top && values[v - 1] >= top && values[v + 1] >= top && values[v - n - 1] >= top &&
                         values[v + n + 1] >= top;
      const bool below = x <= bottom && values[v - 1] <= bottom && values[v + 1] <= bottom &&
                         values[v - n - 1] <= bottom && values[v + n + 1] <= bottom;
      if (!above && !below) continue;
      double px, py;
      layout.project(&mesh.positions[3 * v], px, py);
      const std::uint8_t* p = img.at(static_cast<int>(px), static_cast<int>(py));
      ASSERT_FALSE(is_background(p));
      const double t = map_position(p, diverging);
      if (above) ++high, high_ok += t > 0.88;
      if (below) ++low, low_ok += t < 0.12;
    }
    EXPECT_GT(high + low, 10);
    EXPECT_GE(high_ok, 0.95 * high) << high_ok << " of " << high;
    EXPECT_GE(low_ok, 0.95 * low) << low_ok << " of " << low;
    if (q == Quantity::gauss) {
      // The sign of the exact K at every 7th vertex where |K| is a quarter of the range.
      int checked = 0, right = 0;
      for (std::size_t v = 0; v < mesh.num_vertices(); v += 7) {
        const int i = static_cast<int>(v % (n + 1)), j = static_cast<int>(v / (n + 1));
        if (i < 2 || j < 2 || i > n - 2 || j > n - 2) continue;
        const ExactQuantities e = exact_quantities(f, mesh.positions[3 * v], mesh.positions[3 * v + 1]);
        const double K = e.k1 * e.k2;
        if (std::abs(K) < 0.25 * c.range.hi) continue;
        double px, py;
        layout.project(&mesh.positions[3 * v], px, py);
        const std::uint8_t* p = img.at(static_cast<int>(px), static_cast<int>(py));
        ++checked;
        right += K > 0 ? p[0] > p[2] + 30 : p[2] > p[0] + 30;
      }
      EXPECT_GT(checked, 100);
      EXPECT_GE(right, 0.97 * checked) << right << " of " << checked;
    }
  }
}

// The ellipsoid's four umbilics are the zeros of k1 - k2: seen face on, each shows the bottom of
// the sequential map, and k1 - k2 grows toward the middle axis's ends (largest there).
TEST(ColorMaps, EllipsoidUmbilicsAtTheBottomOfK1MinusK2) {
  const Ellipsoid e(1, 0.8, 0.6);
  const TriMesh mesh = ellipsoid_mesh(e, ellipsoid_frequency(10000));
  const std::vector<MongeForm> forms = estimate_mesh(mesh, EstimateOptions{});
  const std::vector<float> values = quantity_values(forms, Quantity::k1_minus_k2);
  RenderOptions o = picture(500, 500);
  o.automatic_view = false;
  o.coloring = SurfaceColoring{Quantity::k1_minus_k2, values, robust_range(values, Quantity::k1_minus_k2)};
  for (const auto& u : e.umbilics()) {
    // Looking along the normal (x / a^2, 0, z / c^2): azimuth 0 or 180, elevation its angle.
    const double nx = u[0] / (e.a * e.a), nz = u[2] / (e.c * e.c);
    o.view = {nx > 0 ? 0.0 : 180.0, std::atan2(nz, std::abs(nx)) * 180 / M_PI};
    PictureLayout layout;
    const RgbImage img = render_ridges(view(mesh), RidgeReport{}, o, &layout);
    double px, py;
    layout.project(u.data(), px, py);
    EXPECT_LT(map_position(img.at(static_cast<int>(px), static_cast<int>(py)), false), 0.1) << u[0] << " " << u[2];
  }
  // From +y: (0, b, 0) at the top of the map, higher than the pole (0, 0, c) seen from +z.
  o.view = {90, 0};
  PictureLayout layout;
  RgbImage img = render_ridges(view(mesh), RidgeReport{}, o, &layout);
  double px, py;
  const double side[3] = {0, e.b, 0}, pole[3] = {0, 0, e.c};
  layout.project(side, px, py);
  const double t_side = map_position(img.at(static_cast<int>(px), static_cast<int>(py)), false);
  o.view = {0, 90};
  img = render_ridges(view(mesh), RidgeReport{}, o, &layout);
  layout.project(pole, px, py);
  const double t_pole = map_position(img.at(static_cast<int>(px), static_cast<int>(py)), false);
  EXPECT_GT(t_side, 0.85);
  EXPECT_GT(t_pole, 0.08);  // k1 - k2 = 0.34 there, 1.42 at (0, b, 0), 0 at the umbilics
  EXPECT_LT(t_pole, t_side - 0.3);
}

// Every signed map on the convex ellipsoid (outward normal): k1, k2, H < 0 and the shape index
// near -1 (a convex cap) are blue everywhere seen; K > 0 red; no vertex flagged (light grey).
TEST(ColorMaps, EllipsoidSignsOfEveryMap) {
  const Ellipsoid e(1, 0.8, 0.6);
  const TriMesh mesh = ellipsoid_mesh(e, ellipsoid_frequency(5000));
  const std::vector<MongeForm> forms = estimate_mesh(mesh, EstimateOptions{});
  RenderOptions o = picture(300, 300);
  o.automatic_view = false;
  o.view = {60, 30};
  o.legend = false;
  for (Quantity q : {Quantity::k1, Quantity::k2, Quantity::mean, Quantity::gauss, Quantity::shape_index, Quantity::flags}) {
    SCOPED_TRACE(quantity_info(q).name);
    const std::vector<float> values = quantity_values(forms, q);
    o.coloring = SurfaceColoring{q, values, robust_range(values, q)};
    const RgbImage img = render_ridges(view(mesh), RidgeReport{}, o);
    int seen = 0, right = 0;
    for (int y = 0; y < img.height; y += 3)
      for (int x = 0; x < img.width; x += 3) {
        const std::uint8_t* p = img.at(x, y);
        if (is_background(p)) continue;
        ++seen;
        if (q == Quantity::flags) right += std::abs(p[0] - p[2]) < 20;
        else if (q == Quantity::gauss) right += p[0] > p[2] + 20;
        else right += p[2] > p[0] + 20;
      }
    EXPECT_GT(seen, 2000);
    EXPECT_GE(right, 0.99 * seen) << right << " of " << seen;
  }
}

// CGAL's bunny00 (y up): with up y, its highest vertex is at the top of the silhouette and its
// lowest at the bottom; with the default z up it lies on its side.
TEST(Pictures, BunnyUprightWithUpY) {
  const char* tarball = "/usr/share/doc/libcgal-dev/data.tar.gz";
  if (!std::filesystem::exists(tarball)) GTEST_SKIP() << "no " << tarball << " (libcgal-dev)";
  testing::TempDir dir;
  const std::string cmd = std::string("tar -xzf ") + tarball + " -C " + dir.path("") + " data/meshes/bunny00.off";
  ASSERT_EQ(std::system(cmd.c_str()), 0);
  const TriMesh mesh = read_mesh(dir.path("data/meshes/bunny00.off"));
  std::size_t top = 0, bottom = 0;
  for (std::size_t v = 0; v < mesh.num_vertices(); ++v) {
    if (mesh.positions[3 * v + 1] > mesh.positions[3 * top + 1]) top = v;
    if (mesh.positions[3 * v + 1] < mesh.positions[3 * bottom + 1]) bottom = v;
  }
  auto silhouette_rows = [](const RgbImage& img) {
    int first = img.height, last = -1;
    for (int y = 0; y < img.height; ++y)
      for (int x = 0; x < img.width; ++x)
        if (!is_background(img.at(x, y))) {
          first = std::min(first, y), last = std::max(last, y);
          break;
        }
    return std::pair{first, last};
  };
  RenderOptions o = picture(400, 400);
  o.legend = false;
  o.up = parse_up_axis("y");
  PictureLayout layout;
  // The automatic view: y up on the screen, tilted by the elevation (25 degrees) only.
  render_ridges(view(mesh), RidgeReport{}, o, &layout);
  EXPECT_NEAR(layout.up[1], std::cos(25 * M_PI / 180), 1e-9);
  // From the side (elevation 0), the silhouette's top and bottom rows are the extremes in y.
  o.automatic_view = false;
  o.view = {default_view(view(mesh), o.up).azimuth, 0};
  const RgbImage up_y = render_ridges(view(mesh), RidgeReport{}, o, &layout);
  const auto [first, last] = silhouette_rows(up_y);
  double x, y_top, y_bottom;
  layout.project(&mesh.positions[3 * top], x, y_top);
  layout.project(&mesh.positions[3 * bottom], x, y_bottom);
  EXPECT_NEAR(y_top, first, 3);
  EXPECT_NEAR(y_bottom, last + 1, 3);
  // z up: the highest y is not at the top (the bunny lies on its side).
  o.up = {};
  const RgbImage up_z = render_ridges(view(mesh), RidgeReport{}, o, &layout);
  const auto [first_z, last_z] = silhouette_rows(up_z);
  layout.project(&mesh.positions[3 * top], x, y_top);
  EXPECT_GT(std::abs(y_top - first_z), 20);
  (void)last_z;
}

// The legend (left) and the colour bar (right) are in margins the model never reaches.
TEST(Pictures, LegendAndColourBarBesideTheModel) {
  const HeightField f = HeightField::from_name("bezier");
  const TriMesh mesh = height_field_grid(f, 0, 1, 0, 1, 40, 40);
  const std::vector<MongeForm> forms = estimate_mesh(mesh, EstimateOptions{});
  const RidgeReport report = extract_ridges(view(mesh), forms, RidgeOptions{});
  ASSERT_FALSE(report.lines.empty());
  const std::vector<float> values = quantity_values(forms, Quantity::mean);
  for (bool white : {true, false}) {
    RenderOptions o = picture(800, 500);
    o.white_background = white;
    o.coloring = SurfaceColoring{Quantity::mean, values, robust_range(values, Quantity::mean)};
    PictureLayout with_layout, bare_layout;
    const RgbImage with = render_ridges(view(mesh), report, o, &with_layout);
    o.draw_overlays = false;  // the same layout, without legend and bar: the model's own pixels
    const RgbImage bare = render_ridges(view(mesh), report, o, &bare_layout);
    ASSERT_GT(with_layout.legend[2], with_layout.legend[0]);
    ASSERT_GT(with_layout.colorbar[2], with_layout.colorbar[0]);
    EXPECT_EQ(with_layout.legend, bare_layout.legend);
    // The background of `bare` (row by row, it is a vertical gradient) is its left column.
    auto model_pixel = [&](int x, int y) {
      const std::uint8_t* p = bare.at(x, y);
      const std::uint8_t* b = bare.at(0, y);
      return std::abs(p[0] - b[0]) + std::abs(p[1] - b[1]) + std::abs(p[2] - b[2]) > 6;
    };
    int model = 0;
    for (int y = 0; y < bare.height; ++y)
      for (int x = 0; x < bare.width; ++x) model += model_pixel(x, y);
    EXPECT_GT(model, 0.15 * bare.width * bare.height);
    for (const auto& box : {with_layout.legend, with_layout.colorbar}) {
      int overlap = 0, drawn = 0;
      for (int y = box[1]; y < box[3]; ++y)
        for (int x = box[0]; x < box[2]; ++x) {
          overlap += model_pixel(x, y);
          drawn += std::memcmp(with.at(x, y), bare.at(x, y), 3) != 0;
        }
      EXPECT_EQ(overlap, 0) << "box " << box[0] << "," << box[1] << " - " << box[2] << "," << box[3];
      EXPECT_GT(drawn, 0.05 * (box[2] - box[0]) * (box[3] - box[1]));
    }
    // The colour bar shows the map's top colour near its top and bottom colour near its bottom.
    const auto& b = with_layout.colorbar;
    bool top_red = false, bottom_blue = false;
    for (int y = b[1]; y < b[3]; ++y)
      for (int x = b[0]; x < b[2]; ++x) {
        const std::uint8_t* p = with.at(x, y);
        if (y < (b[1] + b[3]) / 2 && std::abs(p[0] - 178) < 6 && std::abs(p[1] - 24) < 6 && std::abs(p[2] - 43) < 6) top_red = true;
        if (y > (b[1] + b[3]) / 2 && std::abs(p[0] - 33) < 6 && std::abs(p[1] - 102) < 6 && std::abs(p[2] - 172) < 6) bottom_blue = true;
      }
    EXPECT_TRUE(top_red);
    EXPECT_TRUE(bottom_blue);
  }
}

// Marker filters: on lines only, none, all.
TEST(Pictures, UmbilicMarkersFilter) {
  const TriMesh m = {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}};
  RidgeReport r;
  r.model_size = std::sqrt(2.0);
  Umbilic u;
  u.position = {0.2, 0.4, 0};
  u.kind = UmbilicKind::lemon;
  r.umbilics.push_back(u);  // 0: ends a line
  u.position = {0.5, 0.2, 0};
  r.umbilics.push_back(u);  // 1: on no line
  RidgeLine l;
  l.points = {0.2, 0.4, 0, 0.1, 0.1, 0};
  l.segment_types = {RidgeType::elliptic};
  l.umbilics = {0, -1};
  r.lines.push_back(l);
  RenderOptions o;
  o.width = o.height = 200;
  o.automatic_view = false;
  o.view = {0, 90};
  o.legend = false;
  o.marker_radius = 6;
  PictureLayout layout;
  auto lemon_at = [&](const RgbImage& img, std::size_t i) {
    double x, y;
    layout.project(r.umbilics[i].position.data(), x, y);
    const std::uint8_t* p = img.at(static_cast<int>(x), static_cast<int>(y));
    return std::abs(p[0] - palette::lemon[0]) < 4 && std::abs(p[1] - palette::lemon[1]) < 4 && p[2] < 4;
  };
  o.umbilics = UmbilicMarkers::on_lines;
  RgbImage img = render_ridges(view(m), r, o, &layout);
  EXPECT_TRUE(lemon_at(img, 0));
  EXPECT_FALSE(lemon_at(img, 1));
  o.umbilics = UmbilicMarkers::none;
  img = render_ridges(view(m), r, o, &layout);
  EXPECT_FALSE(lemon_at(img, 0));
  o.umbilics = UmbilicMarkers::automatic;  // two umbilics: fewer than the cap, all drawn
  img = render_ridges(view(m), r, o, &layout);
  EXPECT_TRUE(lemon_at(img, 0));
  EXPECT_TRUE(lemon_at(img, 1));
  o.max_umbilics = 1;  // above the cap: those on lines
  img = render_ridges(view(m), r, o, &layout);
  EXPECT_TRUE(lemon_at(img, 0));
  EXPECT_FALSE(lemon_at(img, 1));
  // Both on lines and still above the cap: the one ending the stronger line.
  l.points = {0.5, 0.2, 0, 0.6, 0.1, 0};
  l.umbilics = {1, -1};
  l.strength = 5;
  r.lines[0].strength = 1;
  r.lines.push_back(l);
  img = render_ridges(view(m), r, o, &layout);
  EXPECT_FALSE(lemon_at(img, 0));
  EXPECT_TRUE(lemon_at(img, 1));
  o.umbilics = UmbilicMarkers::on_lines;  // asked for: all those on lines
  img = render_ridges(view(m), r, o, &layout);
  EXPECT_TRUE(lemon_at(img, 0));
  EXPECT_TRUE(lemon_at(img, 1));
}

}  // namespace
}  // namespace jetridge
