// The ridge picture renderer: a known triangle lit where expected, lines in their colour
// class in front of the surface and hidden behind it, umbilic markers, PNG bytes.
#include <jetridge/render.hpp>
#include <jetridge/ridge_io.hpp>

#include <gtest/gtest.h>

#include <chrono>
#include <cmath>
#include <cstring>

#include "io/temp_dir.hpp"

namespace jetridge {
namespace {

// The triangle (0,0,0) (1,0,0) (0,1,0), seen from +z: x to the right, y up, fitted to 90%
// of a 200x200 picture, so world (x, y) is pixel (100 + 180 (x - 0.5), 100 - 180 (y - 0.5)).
TriMesh corner_triangle() { return {{0, 0, 0, 1, 0, 0, 0, 1, 0}, {0, 1, 2}}; }

RenderOptions top_view() {
  RenderOptions o;
  o.width = 200;
  o.height = 200;
  o.automatic_view = false;
  o.view = {0, 90};
  o.legend = false;
  o.line_width = 2.5;
  return o;
}

double facing_shade() { return 0.25 + 0.6 * 0.8 / std::sqrt(0.64 + 0.25 + 0.1225) + 0.3 * 0.5 / std::sqrt(0.25 + 0.04 + 0.64); }

int px(double x) { return static_cast<int>(std::floor(100 + 180 * (x - 0.5))); }
int py(double y) { return static_cast<int>(std::floor(100 - 180 * (y - 0.5))); }

void expect_rgb(const RgbImage& img, int x, int y, Rgb8 c, int tol, const char* what) {
  const std::uint8_t* p = img.at(x, y);
  for (int k = 0; k < 3; ++k) EXPECT_NEAR(p[k], c[k], tol) << what << " at " << x << "," << y << " channel " << k;
}

RidgeLine straight(RidgeColor color, RidgeType type, std::array<double, 3> a, std::array<double, 3> b) {
  RidgeLine l;
  l.color = color;
  l.type = type;
  l.points = {a[0], a[1], a[2], b[0], b[1], b[2]};
  l.segment_types = {type};
  return l;
}

TEST(Render, TriangleIsLitInsideAndBackgroundOutside) {
  const TriMesh m = corner_triangle();
  const RgbImage img = render_ridges(view(m), RidgeReport{}, top_view());
  ASSERT_EQ(img.width, 200);
  ASSERT_EQ(img.height, 200);
  ASSERT_EQ(img.pixels.size(), 3u * 200 * 200);
  // Inside: light grey, every channel alike. Facing the viewer, the shading is
  // 0.25 + 0.6 (n . key) + 0.3 (n . fill), key (0.8, 0.5, -0.35) and fill (0.5, -0.2, 0.8)
  // in the frame (eye, up, right), normalized.
  const double shade = facing_shade();
  const std::uint8_t* in = img.at(px(0.25), py(0.25));
  EXPECT_NEAR(in[0], 255 * 0.80 * shade, 2);
  EXPECT_NEAR(in[1], 255 * 0.80 * shade, 2);
  EXPECT_NEAR(in[2], 255 * 0.78 * shade, 2);
  // Outside (beyond the hypotenuse, and beyond the fitted box): dark background.
  for (auto [x, y] : {std::pair{0.75, 0.75}, std::pair{-0.1, 0.5}, std::pair{0.5, 1.2}}) {
    const std::uint8_t* out = img.at(std::clamp(px(x), 0, 199), std::clamp(py(y), 0, 199));
    EXPECT_LT(out[0], 60) << x << "," << y;
  }
  // The triangle's corners land where the fit puts them: (0,0) near pixel (10, 190).
  EXPECT_GT(img.at(12, 187)[0], 100);
  EXPECT_LT(img.at(7, 193)[0], 60);
  // White background on request.
  RenderOptions white = top_view();
  white.white_background = true;
  const RgbImage w = render_ridges(view(m), RidgeReport{}, white);
  expect_rgb(w, px(0.75), py(0.75), {{255, 255, 255}}, 0, "white background");
}

TEST(Render, LinesInTheirColourInFrontAndHiddenBehind) {
  const TriMesh m = corner_triangle();
  RidgeReport r;
  r.model_size = std::sqrt(2.0);
  r.lines.push_back(straight(RidgeColor::red, RidgeType::elliptic, {0.1, 0.2, 0}, {0.6, 0.2, 0}));  // on the surface
  r.lines.push_back(straight(RidgeColor::blue, RidgeType::hyperbolic, {0.2, 0.05, 0.01}, {0.2, 0.6, 0.01}));  // just above
  r.lines.push_back(straight(RidgeColor::blue, RidgeType::elliptic, {0.1, 0.5, -1}, {0.4, 0.5, -1}));  // far behind
  const RgbImage img = render_ridges(view(m), r, top_view());
  expect_rgb(img, px(0.45), py(0.2), ridge_class_rgb(2), 2, "red elliptic line");
  expect_rgb(img, px(0.2), py(0.4), ridge_class_rgb(1), 2, "blue hyperbolic (green) line");
  // Behind the triangle: the surface shows, not the blue line.
  const std::uint8_t* hidden = img.at(px(0.25), py(0.5));
  EXPECT_NEAR(hidden[0], hidden[2], 6);
  EXPECT_GT(hidden[0], 100);
  // A dark outline beside the red line (4 px off its axis, at 2.5 px width).
  const int edge = py(0.2) - 2;
  const std::uint8_t* o = img.at(px(0.45), edge);
  EXPECT_LT(o[0] + o[1] + o[2], 3 * 120) << "outline";
  // A mixed line is coloured segment by segment.
  RidgeReport mixed;
  RidgeLine l;
  l.color = RidgeColor::red;
  l.type = RidgeType::mixed;
  l.points = {0.1, 0.3, 0, 0.3, 0.3, 0, 0.5, 0.3, 0};
  l.segment_types = {RidgeType::elliptic, RidgeType::hyperbolic};
  mixed.lines = {l};
  const RgbImage mi = render_ridges(view(m), mixed, top_view());
  expect_rgb(mi, px(0.18), py(0.3), ridge_class_rgb(2), 2, "red elliptic part");
  expect_rgb(mi, px(0.42), py(0.3), ridge_class_rgb(3), 2, "red hyperbolic (yellow) part");
}

TEST(Render, UmbilicMarkersByKindOnTheVisibleSide) {
  const TriMesh m = corner_triangle();
  RidgeReport r;
  r.model_size = std::sqrt(2.0);
  Umbilic u;
  u.position = {0.2, 0.4, 0};
  u.kind = UmbilicKind::lemon;
  r.umbilics.push_back(u);
  u.position = {0.5, 0.2, 0};
  u.kind = UmbilicKind::star;
  u.index = -0.5;
  r.umbilics.push_back(u);
  u.position = {0.2, 0.15, -2};  // behind the surface
  u.kind = UmbilicKind::monstar;
  r.umbilics.push_back(u);
  RenderOptions o = top_view();
  o.marker_radius = 6;
  const RgbImage img = render_ridges(view(m), r, o);
  expect_rgb(img, px(0.2), py(0.4), umbilic_rgb(UmbilicKind::lemon), 2, "lemon");
  expect_rgb(img, px(0.5), py(0.2), umbilic_rgb(UmbilicKind::star), 2, "star");
  const std::uint8_t* hidden = img.at(px(0.2), py(0.15));
  EXPECT_NEAR(hidden[0], hidden[1], 6) << "monstar behind the surface is not drawn";
  // A white ring around the disc: radius 6 px, the ring out to 1.35 times that. The lemon's
  // centre is at pixel coordinates (46, 118); 6.25 to 6.75 px above it is ring.
  expect_rgb(img, px(0.2), 111, {{255, 255, 255}}, 2, "white ring");
  // Beyond the ring and its dark outline, the surface again.
  const std::uint8_t* beyond = img.at(px(0.2), 107);
  EXPECT_NEAR(beyond[0], 255 * 0.8 * facing_shade(), 2);
}

TEST(Render, TurningAndPurplePointsUnlessTooMany) {
  const TriMesh m = corner_triangle();
  RidgeReport r;
  r.model_size = std::sqrt(2.0);
  r.turning_points = {{0.2, 0.4, 0}, {0.5, 0.2, 0}};
  r.purple_points = {{0.3, 0.3, 0}};
  RenderOptions o = top_view();
  o.marker_radius = 10;  // turning and purple discs: 4.2 px
  const RgbImage img = render_ridges(view(m), r, o);
  expect_rgb(img, px(0.2), py(0.4), {{255, 255, 255}}, 2, "turning point");
  expect_rgb(img, px(0.5), py(0.2), {{255, 255, 255}}, 2, "turning point");
  expect_rgb(img, px(0.3), py(0.3), {{140, 26, 217}}, 2, "purple point");
  o.max_points = 1;  // two turning points are too many; one purple point is not
  const RgbImage few = render_ridges(view(m), r, o);
  const std::uint8_t* t = few.at(px(0.2), py(0.4));
  EXPECT_LT(t[0], 235) << "turning points not drawn";
  EXPECT_NEAR(t[0], t[2], 6);
  expect_rgb(few, px(0.3), py(0.3), {{140, 26, 217}}, 2, "purple point still drawn");
}

TEST(Render, SameImageWhateverTheThreadsAndAViewMovesIt) {
  // A bumpy grid, more triangles than bands.
  TriMesh m;
  const int n = 60;
  for (int j = 0; j <= n; ++j)
    for (int i = 0; i <= n; ++i) {
      const double x = double(i) / n, y = double(j) / n;
      m.positions.insert(m.positions.end(), {x, y, 0.1 * std::sin(6 * x) * std::cos(5 * y)});
    }
  for (int j = 0; j < n; ++j)
    for (int i = 0; i < n; ++i) {
      const index_t a = j * (n + 1) + i, b = a + 1, c = a + n + 1, d = c + 1;
      m.triangles.insert(m.triangles.end(), {a, b, d, a, d, c});
    }
  RidgeReport r;
  r.model_size = 1.5;
  r.lines.push_back(straight(RidgeColor::blue, RidgeType::elliptic, {0.1, 0.5, 0.1}, {0.9, 0.5, 0.1}));
  RenderOptions o;
  o.width = 320;
  o.height = 240;
  o.threads = 1;
  const RgbImage one = render_ridges(view(m), r, o);
  o.threads = 2;
  const RgbImage two = render_ridges(view(m), r, o);
  EXPECT_EQ(one.pixels, two.pixels);
  // The automatic view of a height field is from above; another view gives another picture.
  const ViewAngles dv = default_view(view(m));
  EXPECT_EQ(dv.elevation, 55);
  o.automatic_view = false;
  o.view = {120, -20};
  const RgbImage other = render_ridges(view(m), r, o);
  EXPECT_NE(one.pixels, other.pixels);
  // A closed surface is seen from elevation 25, from the azimuth where it is widest across the
  // picture: a box long in x is seen from the side (azimuth +-90, not along x).
  TriMesh box = {{0, 0, 0, 4, 0, 0, 4, 1, 0, 0, 1, 0, 0, 0, 1, 4, 0, 1, 4, 1, 1, 0, 1, 1},
                 {0, 2, 1, 0, 3, 2, 4, 5, 6, 4, 6, 7, 0, 1, 5, 0, 5, 4, 1, 2, 6, 1, 6, 5, 2, 3, 7, 2, 7, 6, 3, 0, 4, 3, 4, 7}};
  const ViewAngles bv = default_view(view(box));
  EXPECT_EQ(bv.elevation, 25);
  EXPECT_NEAR(std::abs(bv.azimuth), 90, 15);  // 75: the footprint's diagonal is a little wider
  // With y up, the long axis x stays across the picture: seen along z (azimuth 0 from +z).
  const ViewAngles yv = default_view(view(box), parse_up_axis("y"));
  const double along_z = std::fmod(std::abs(yv.azimuth), 180.0);
  EXPECT_LE(std::min(along_z, 180 - along_z), 15);
}

TEST(Render, LegendListsThePresentClasses) {
  const TriMesh m = corner_triangle();
  RidgeReport r;
  r.lines.push_back(straight(RidgeColor::red, RidgeType::hyperbolic, {0.1, 0.2, 0}, {0.6, 0.2, 0}));
  RenderOptions o = top_view();
  o.width = 400;
  o.height = 400;
  const RgbImage without = render_ridges(view(m), r, o);
  o.legend = true;
  const RgbImage with = render_ridges(view(m), r, o);
  // The legend's swatch is a yellow bar near the top left.
  bool yellow = false;
  for (int y = 0; y < 60 && !yellow; ++y)
    for (int x = 0; x < 60 && !yellow; ++x) {
      const std::uint8_t* p = with.at(x, y);
      yellow = p[0] > 230 && p[1] > 190 && p[2] < 40;
    }
  EXPECT_TRUE(yellow);
  EXPECT_NE(with.pixels, without.pixels);
}

TEST(Render, PngBytesAndRefusals) {
  const TriMesh m = corner_triangle();
  RenderOptions o = top_view();
  o.width = 64;
  o.height = 48;
  const RgbImage img = render_ridges(view(m), RidgeReport{}, o);
  const std::string png = encode_png(img);
  ASSERT_GT(png.size(), 33u);
  EXPECT_EQ(png.substr(0, 8), std::string("\x89PNG\r\n\x1a\n", 8));
  auto be32 = [&](std::size_t at) {
    return (std::uint32_t(std::uint8_t(png[at])) << 24) | (std::uint32_t(std::uint8_t(png[at + 1])) << 16) |
           (std::uint32_t(std::uint8_t(png[at + 2])) << 8) | std::uint32_t(std::uint8_t(png[at + 3]));
  };
  EXPECT_EQ(png.substr(12, 4), "IHDR");
  EXPECT_EQ(be32(16), 64u);
  EXPECT_EQ(be32(20), 48u);
  EXPECT_EQ(png[24], 8);  // bit depth
  EXPECT_EQ(png[25], 2);  // RGB
  EXPECT_EQ(png.substr(png.size() - 8, 4), "IEND");
  testing::TempDir dir;
  write_png(dir.path("p.png"), img);
  EXPECT_EQ(testing::read_file(dir.path("p.png")), png);
  EXPECT_THROW(write_png(dir.path("missing/p.png"), img), std::runtime_error);
  EXPECT_EQ(dir.entries().size(), 1u);
  o.width = 8;
  EXPECT_THROW(render_ridges(view(m), RidgeReport{}, o), std::invalid_argument);
  EXPECT_THROW(render_ridges(MeshView{m.positions, {}}, RidgeReport{}, top_view()), std::invalid_argument);
  RgbImage bad = img;
  bad.pixels.pop_back();
  EXPECT_THROW(encode_png(bad), std::invalid_argument);
}

}  // namespace
}  // namespace jetridge
