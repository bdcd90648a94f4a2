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
#include <jetridge/ridges.hpp>

#include <array>
#include <cstdint>
#include <string>
#include <vector>

namespace jetridge {

struct RgbImage {
  int width = 0, height = 0;
  std::vector<std::uint8_t> pixels;  // 3 per pixel, rows top to bottom
  const std::uint8_t* at(int x, int y) const { return &pixels[3 * (static_cast<std::size_t>(y) * width + x)]; }
};

// Viewing direction: the camera looks at the model from azimuth `azimuth` (degrees, around
// +z from +x toward +y) and elevation `elevation` (degrees above the xy plane), z up on screen.
struct ViewAngles {
  double azimuth = 30, elevation = 35;
};

// The view used when none is given: azimuth 30, elevation 35; an open surface that mostly
// faces one way (a height field) is seen from above that way, tilted (elevation 55 over +z).
ViewAngles default_view(const MeshView& mesh);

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
  bool legend = true;          // classes present, with counts, top left
  int supersample = 2;         // 1..4, lowered for pictures above 16 megapixels
  int threads = 0;             // 0: all cores
};

// The picture (std::invalid_argument on bad sizes or a mesh without faces).
RgbImage render_ridges(const MeshView& mesh, const RidgeReport& report, const RenderOptions& options = {});

// PNG (8-bit RGB) in memory, and to a file atomically (std::runtime_error on failure).
std::string encode_png(const RgbImage& image);
void write_png(const std::string& path, const RgbImage& image);

}  // namespace jetridge
