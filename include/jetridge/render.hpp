// jetridge/render.hpp — a picture of the ridges: the shaded mesh, ridge lines in their
// colour classes, umbilic markers, written as PNG.
//
// A small software renderer: orthographic view of the mesh fitted to the image,
// z-buffered triangles with two-sided Lambert + ambient shading of interpolated
// vertex normals (light grey), then ridge segments as thick lines and markers as
// discs, depth-tested with a bias toward the viewer so that what lies on the
// visible side of the surface shows. Rendered at `supersample` times the size in
// each direction and box-filtered down (antialiasing). Rows are shared among
// threads (OpenMP); the picture does not depend on the number of threads.
#pragma once

#include <jetridge/mesh.hpp>
#include <jetridge/palette.hpp>
#include <jetridge/ridges.hpp>

#include <array>
#include <cstdint>
#include <optional>
#include <span>
#include <string>
#include <vector>

namespace jetridge {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // 3 per pixel, rows top to bottom
  const std::uint8_t* at(int x, int y) const { return &pixels[3 * (static_cast<std::size_t>(y) * width + x)]; }
};

// The world axis drawn upward on the screen: +x, +y, +z (default) or their opposites.
struct UpAxis {
  int axis = 2;      // 0 x, 1 y, 2 z
  bool negative = false;
};
// "x", "y", "z", "-x", "+y", ...; std::invalid_argument otherwise.
UpAxis parse_up_axis(const std::string& text);

// Viewing direction: the camera looks at the model from azimuth `azimuth` (degrees, around
// the up axis, from the next axis: from +x toward +y when z is up, from +z toward +x when y is
// up, from +y toward +z when x is up) and elevation `elevation` (degrees above the plane
// normal to the up axis); the up axis is up on screen.
struct ViewAngles {
  double azimuth = 30, elevation = 35;
};

// The view used when none is given: an open surface that mostly faces one way along the up
// axis (a height field) is seen from above that way, tilted (azimuth -60, elevation 55); one
// that faces sideways from that side, a little above; any other surface from elevation 25 and
// the azimuth (every 15 degrees, from 30) where its projection is widest across the picture.
ViewAngles default_view(const MeshView& mesh, UpAxis up = {});

// Colouring of the mesh by a per-vertex quantity (palette.hpp), with a colour bar.
struct SurfaceColoring {
  Quantity quantity = Quantity::k1;
  std::span<const float> values;  // one per vertex
  ColorRange range;               // e.g. robust_range(values, quantity)
};

// Which umbilics get a marker: all; those at an end of a drawn ridge line; none; automatic:
// all when there are at most `max_umbilics`, else those on lines (a scan has hundreds), and
// if they are still more, the `max_umbilics` ending the strongest lines.
enum class UmbilicMarkers : std::uint8_t { automatic, all, on_lines, none };

// Largest picture, and largest supersampled frame (width x height x supersample^2).
inline constexpr long long max_picture_pixels = 1LL << 26;

struct RenderOptions {
  int width = 1200, height = 900;
  bool automatic_view = true;  // default_view(mesh); otherwise `view`
  ViewAngles view;
  bool white_background = false;
  double line_width = 0;       // pixels; 0: 2.5 at 900 pixels high (scaled with min(width, height)), at least 1.5
  double marker_radius = 0;    // umbilic discs, pixels; 0: min(width, height) / 110
  bool turning_points = true;  // small white discs
  bool purple_points = true;   // small purple discs
  std::size_t max_points = 500;  // more turning (purple) points than this are listed, not drawn
  bool legend = true;          // classes present, with counts, in a margin at the left
  UpAxis up;
  std::optional<SurfaceColoring> coloring;  // plain light grey without; a colour bar at the right with
  UmbilicMarkers umbilics = UmbilicMarkers::automatic;
  std::size_t max_umbilics = 100;
  bool draw_overlays = true;   // false: legend and colour bar left out, their margins kept (tests)
  int supersample = 2;         // 1..4, lowered for pictures above 16 megapixels
  int threads = 0;             // 0: all cores
};

// Where things went in the picture (pixels, [x0, x1) x [y0, y1)); empty boxes have x0 == x1.
struct PictureLayout {
  std::array<int, 4> legend{}, colorbar{}, model{};  // model: the fitted projection's box
  // The orthographic camera: picture position of a world point.
  std::array<double, 3> right{}, up{};
  double cx = 0, cy = 0, scale = 1;  // per picture pixel
  int width = 0, height = 0;
  void project(const double* p, double& x, double& y) const {
    x = (p[0] * right[0] + p[1] * right[1] + p[2] * right[2] - cx) * scale + 0.5 * width;
    y = 0.5 * height - (p[0] * up[0] + p[1] * up[1] + p[2] * up[2] - cy) * scale;
  }
};

// The picture (std::invalid_argument on bad sizes, a mesh without faces, or colouring values
// that do not match the vertices).
RgbImage render_ridges(const MeshView& mesh, const RidgeReport& report, const RenderOptions& options = {},
                       PictureLayout* layout = nullptr);

// PNG (8-bit RGB) in memory, and to a file atomically (std::runtime_error on failure).
std::string encode_png(const RgbImage& image);
void write_png(const std::string& path, const RgbImage& image);

}  // namespace jetridge
